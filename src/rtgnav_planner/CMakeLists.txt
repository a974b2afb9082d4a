cmake_minimum_required(VERSION 3.16)
project(rtgnav_planner CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(rtgnav_terrain REQUIRED)
find_package(rtgnav_power REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED)  # gcc's libgomp: the optimiser's samples on all cores
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # Debian coinor-libipopt-dev (3.11)

add_library(rtgnav_planner SHARED src/path_search.cpp src/quintic_spline.cpp src/trajectory_evaluation.cpp
  src/trajectory_optimizer.cpp src/planner.cpp src/distance_field.cpp src/energy_budget.cpp
  src/ipopt_minimizer.cpp src/ipopt_clock.cpp src/mumps_memory_save.cpp src/corridor_check.cpp)
add_library(rtgnav_planner::rtgnav_planner ALIAS rtgnav_planner)
target_include_directories(rtgnav_planner PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(rtgnav_planner PUBLIC Eigen3::Eigen rtgnav_terrain::rtgnav_terrain rtgnav_power::rtgnav_power
  PRIVATE lbfgs PkgConfig::IPOPT OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})  # Debian liblbfgs-dev, coinor-libipopt-dev

find_package(rtgnav_core REQUIRED)
find_package(rtgnav_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
add_library(rtgnav_planner_components SHARED src/planner_component.cpp)
target_link_libraries(rtgnav_planner_components PUBLIC rtgnav_planner rtgnav_core::rtgnav_core rtgnav_msgs::rtgnav_msgs
  rtgnav_terrain::rtgnav_terrain_messages
  geometry_msgs::geometry_msgs nav_msgs::nav_msgs)
rtgnav_register_components(TARGET rtgnav_planner_components CLASSES rtgnav_planner::PlannerComponent)
rtgnav_add_component_executable(planner CLASS rtgnav_planner::PlannerComponent TARGET rtgnav_planner_components)

find_package(rtgnav_cmake REQUIRED)
rtgnav_install_library(TARGETS rtgnav_planner rtgnav_planner_components
  DEPENDENCIES Eigen3 rtgnav_terrain rtgnav_power rtgnav_core rtgnav_msgs geometry_msgs nav_msgs)

include(CTest)
if(BUILD_TESTING)
  rtgnav_compile_tests_at_o1()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_planner_foundations test/test_planner_foundations.cpp test/test_trajectory_evaluation.cpp
    test/test_trajectory_optimizer.cpp test/test_planner_modes.cpp)
  target_link_libraries(test_planner_foundations PRIVATE rtgnav_planner GTest::gtest_main)
  gtest_discover_tests(test_planner_foundations DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

  find_package(rtgnav_testing REQUIRED)
  add_executable(test_planner_component test/test_planner_component.cpp)
  target_link_libraries(test_planner_component PRIVATE rtgnav_testing::rtgnav_testing rtgnav_msgs::rtgnav_msgs
    geometry_msgs::geometry_msgs nav_msgs::nav_msgs GTest::gtest_main)
  set_target_properties(test_planner_component PROPERTIES CXX_STANDARD 20)
  target_compile_options(test_planner_component PRIVATE -Wno-missing-field-initializers)
  add_dependencies(test_planner_component rtgnav_planner_components)
  gtest_discover_tests(test_planner_component DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "RTGNAV_COMPONENT_PATH=${CMAKE_BINARY_DIR}/rtgnav_component_prefix;ROS_LOCALHOST_ONLY=1"
               TIMEOUT 120)
endif()
