cmake_minimum_required(VERSION 3.16)
project(rtgnav_terrain CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)

add_library(rtgnav_terrain SHARED
  src/heightmap_io.cpp
  src/lunar_terrain.cpp
  src/surface_pose.cpp
  src/terrain_grid.cpp)
add_library(rtgnav_terrain::rtgnav_terrain ALIAS rtgnav_terrain)
target_include_directories(rtgnav_terrain PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(rtgnav_terrain PUBLIC Eigen3::Eigen PRIVATE PNG::PNG)

# TerrainGrid <-> rtgnav_msgs/TerrainMap, apart: the grid library itself knows no messages.
find_package(rtgnav_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
add_library(rtgnav_terrain_messages SHARED src/terrain_map_message.cpp)
add_library(rtgnav_terrain::rtgnav_terrain_messages ALIAS rtgnav_terrain_messages)
target_link_libraries(rtgnav_terrain_messages PUBLIC rtgnav_terrain rtgnav_msgs::rtgnav_msgs nav_msgs::nav_msgs)

find_package(rtgnav_cmake REQUIRED)
rtgnav_install_library(TARGETS rtgnav_terrain rtgnav_terrain_messages DEPENDENCIES Eigen3 rtgnav_msgs nav_msgs)

include(CTest)
if(BUILD_TESTING)
  rtgnav_compile_tests_at_o1()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_terrain test/test_surface_pose.cpp test/test_lunar_terrain.cpp test/test_heightmap_io.cpp)
  target_link_libraries(test_terrain PRIVATE rtgnav_terrain PNG::PNG GTest::gtest_main)  # tests write PNGs by hand
  gtest_discover_tests(test_terrain DISCOVERY_MODE PRE_TEST)
  add_executable(test_terrain_map_message test/test_terrain_map_message.cpp)
  target_link_libraries(test_terrain_map_message PRIVATE rtgnav_terrain_messages GTest::gtest_main)
  gtest_discover_tests(test_terrain_map_message DISCOVERY_MODE PRE_TEST)
endif()
