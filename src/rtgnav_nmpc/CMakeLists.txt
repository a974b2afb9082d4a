cmake_minimum_required(VERSION 3.16)
project(rtgnav_nmpc CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(rtgnav_planner REQUIRED)
find_package(rtgnav_terrain REQUIRED)
find_package(rtgnav_power REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # Debian coinor-libipopt-dev (3.11, MUMPS)

add_library(rtgnav_nmpc SHARED src/unicycle_model.cpp src/tracking_reference.cpp src/nmpc_problem.cpp
  src/nmpc_controller.cpp src/command_profile.cpp src/eigen_ldlt_as_ma27.cpp)
add_library(rtgnav_nmpc::rtgnav_nmpc ALIAS rtgnav_nmpc)
target_include_directories(rtgnav_nmpc PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
# Ipopt's headers are in the public NmpcProblem (the TNLP): its include directory is public.
target_include_directories(rtgnav_nmpc SYSTEM PUBLIC ${IPOPT_INCLUDE_DIRS})
target_compile_definitions(rtgnav_nmpc PUBLIC HAVE_CSTDDEF)
target_link_libraries(rtgnav_nmpc PUBLIC Eigen3::Eigen rtgnav_planner::rtgnav_planner rtgnav_terrain::rtgnav_terrain
  rtgnav_power::rtgnav_power ${IPOPT_LINK_LIBRARIES})

find_package(rtgnav_core REQUIRED)
find_package(rtgnav_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
add_library(rtgnav_nmpc_components SHARED src/nmpc_tracker_component.cpp)
target_link_libraries(rtgnav_nmpc_components PUBLIC rtgnav_nmpc rtgnav_core::rtgnav_core rtgnav_msgs::rtgnav_msgs
  geometry_msgs::geometry_msgs nav_msgs::nav_msgs)
rtgnav_register_components(TARGET rtgnav_nmpc_components CLASSES rtgnav_nmpc::NmpcTrackerComponent)
rtgnav_add_component_executable(nmpc_tracker CLASS rtgnav_nmpc::NmpcTrackerComponent TARGET rtgnav_nmpc_components)

find_package(rtgnav_cmake REQUIRED)
rtgnav_install_library(TARGETS rtgnav_nmpc rtgnav_nmpc_components
  DEPENDENCIES Eigen3 rtgnav_planner rtgnav_terrain rtgnav_power rtgnav_core rtgnav_msgs geometry_msgs nav_msgs)

include(CTest)
if(BUILD_TESTING)
  rtgnav_compile_tests_at_o1()
  find_package(GTest REQUIRED)
  find_package(rtgnav_sim REQUIRED)
  include(GoogleTest)
  add_executable(test_nmpc test/test_unicycle_model.cpp test/test_tracking_reference.cpp test/test_nmpc_problem.cpp
    test/test_nmpc_closed_loop.cpp test/test_command_profile.cpp test/test_eigen_ldlt_as_ma27.cpp)
  target_link_libraries(test_nmpc PRIVATE rtgnav_nmpc rtgnav_sim::rtgnav_sim GTest::gtest_main)
  gtest_discover_tests(test_nmpc DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)

  find_package(rtgnav_testing REQUIRED)
  add_executable(test_nmpc_component test/test_nmpc_component.cpp)
  target_link_libraries(test_nmpc_component PRIVATE rtgnav_testing::rtgnav_testing rtgnav_nmpc rtgnav_msgs::rtgnav_msgs
    geometry_msgs::geometry_msgs nav_msgs::nav_msgs GTest::gtest_main)
  set_target_properties(test_nmpc_component PROPERTIES CXX_STANDARD 20)
  target_compile_options(test_nmpc_component PRIVATE -Wno-missing-field-initializers)
  add_dependencies(test_nmpc_component rtgnav_nmpc_components)
  gtest_discover_tests(test_nmpc_component DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "RTGNAV_COMPONENT_PATH=${CMAKE_BINARY_DIR}/rtgnav_component_prefix;ROS_LOCALHOST_ONLY=1"
               TIMEOUT 120)
endif()
