cmake_minimum_required(VERSION 3.16)
project(rtgnav_planner CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(rtgnav_terrain REQUIRED)
find_package(rtgnav_power REQUIRED)

add_library(rtgnav_planner SHARED src/path_search.cpp src/quintic_spline.cpp src/trajectory_evaluation.cpp
  src/trajectory_optimizer.cpp src/planner.cpp)
add_library(rtgnav_planner::rtgnav_planner ALIAS rtgnav_planner)
target_include_directories(rtgnav_planner PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(rtgnav_planner PUBLIC Eigen3::Eigen rtgnav_terrain::rtgnav_terrain rtgnav_power::rtgnav_power
  PRIVATE lbfgs)  # Debian liblbfgs-dev

find_package(rtgnav_cmake REQUIRED)
rtgnav_install_library(TARGETS rtgnav_planner DEPENDENCIES Eigen3 rtgnav_terrain rtgnav_power)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_planner_foundations test/test_planner_foundations.cpp test/test_trajectory_evaluation.cpp
    test/test_trajectory_optimizer.cpp test/test_planner_modes.cpp)
  target_link_libraries(test_planner_foundations PRIVATE rtgnav_planner GTest::gtest_main)
  gtest_discover_tests(test_planner_foundations DISCOVERY_MODE PRE_TEST)
endif()
