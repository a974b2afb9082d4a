cmake_minimum_required(VERSION 3.16)
project(rtgnav_perception CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(rtgnav_terrain REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common filters)
find_package(octomap REQUIRED)
find_package(rtgnav_core REQUIRED)
find_package(rtgnav_msgs REQUIRED)
find_package(sensor_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(std_msgs REQUIRED)

# The pipeline: PCL and OctoMap only in its .cpp files (pimpl), so users include neither.
add_library(rtgnav_perception SHARED
  src/point_cloud_view.cpp
  src/pose_history.cpp
  src/scan_voxel_sets.cpp
  src/terrain_perception.cpp
  src/traversability.cpp)
add_library(rtgnav_perception::rtgnav_perception ALIAS rtgnav_perception)
target_include_directories(rtgnav_perception PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_include_directories(rtgnav_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(rtgnav_perception PRIVATE ${PCL_DEFINITIONS})
find_package(OpenMP REQUIRED)  # gcc's libgomp: the traversability cells on all cores
target_link_libraries(rtgnav_perception PUBLIC rtgnav_terrain::rtgnav_terrain
  PRIVATE ${PCL_LIBRARIES} ${OCTOMAP_LIBRARIES} OpenMP::OpenMP_CXX)

add_library(rtgnav_perception_components SHARED src/terrain_perception_component.cpp)
target_link_libraries(rtgnav_perception_components PUBLIC rtgnav_perception rtgnav_core::rtgnav_core
  rtgnav_terrain::rtgnav_terrain_messages
  rtgnav_msgs::rtgnav_msgs sensor_msgs::sensor_msgs nav_msgs::nav_msgs std_msgs::std_msgs)
rtgnav_register_components(TARGET rtgnav_perception_components CLASSES rtgnav_perception::TerrainPerceptionComponent)
rtgnav_add_component_executable(terrain_perception CLASS rtgnav_perception::TerrainPerceptionComponent
                                TARGET rtgnav_perception_components)

find_package(rtgnav_cmake REQUIRED)
rtgnav_install_library(TARGETS rtgnav_perception rtgnav_perception_components
  DEPENDENCIES rtgnav_terrain rtgnav_core rtgnav_msgs sensor_msgs nav_msgs std_msgs)

include(CTest)
if(BUILD_TESTING)
  rtgnav_compile_tests_at_o1()
  find_package(GTest REQUIRED)
  find_package(rtgnav_sim REQUIRED)
  include(GoogleTest)
  add_executable(test_terrain_perception test/test_terrain_perception.cpp)
  target_link_libraries(test_terrain_perception PRIVATE rtgnav_perception rtgnav_sim::rtgnav_sim GTest::gtest_main)
  gtest_discover_tests(test_terrain_perception DISCOVERY_MODE PRE_TEST)

  # The private insertion against OctoMap's own: the test includes OctoMap.
  add_executable(test_scan_voxel_sets test/test_scan_voxel_sets.cpp)
  target_include_directories(test_scan_voxel_sets PRIVATE src)
  target_include_directories(test_scan_voxel_sets SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(test_scan_voxel_sets PRIVATE rtgnav_perception ${OCTOMAP_LIBRARIES} GTest::gtest_main)
  gtest_discover_tests(test_scan_voxel_sets DISCOVERY_MODE PRE_TEST)

  find_package(rtgnav_testing REQUIRED)
  add_executable(test_terrain_perception_component test/test_terrain_perception_component.cpp)
  target_link_libraries(test_terrain_perception_component PRIVATE rtgnav_testing::rtgnav_testing
    rtgnav_terrain::rtgnav_terrain_messages rtgnav_sim::rtgnav_sim rtgnav_msgs::rtgnav_msgs sensor_msgs::sensor_msgs nav_msgs::nav_msgs std_msgs::std_msgs
    GTest::gtest_main)
  set_target_properties(test_terrain_perception_component PROPERTIES CXX_STANDARD 20)
  target_compile_options(test_terrain_perception_component PRIVATE -Wno-missing-field-initializers)
  add_dependencies(test_terrain_perception_component rtgnav_perception_components)
  gtest_discover_tests(test_terrain_perception_component DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "RTGNAV_COMPONENT_PATH=${CMAKE_BINARY_DIR}/rtgnav_component_prefix;ROS_LOCALHOST_ONLY=1")
endif()
