cmake_minimum_required(VERSION 3.16)
project(rtgnav_sim CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(rtgnav_terrain REQUIRED)
find_package(rtgnav_power REQUIRED)
find_package(rtgnav_core REQUIRED)
find_package(rtgnav_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(sensor_msgs REQUIRED)
find_package(rosgraph_msgs REQUIRED)
find_package(OpenMP REQUIRED)  # gcc's libgomp: the LiDAR's rays on all cores

# The simulator's models: no DDS.
add_library(rtgnav_sim SHARED src/heightfield_ray_caster.cpp src/lidar.cpp src/power_sensor.cpp src/rover_kinematics.cpp)
add_library(rtgnav_sim::rtgnav_sim ALIAS rtgnav_sim)
target_include_directories(rtgnav_sim PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(rtgnav_sim PUBLIC rtgnav_terrain::rtgnav_terrain rtgnav_power::rtgnav_power PRIVATE OpenMP::OpenMP_CXX)

add_library(rtgnav_sim_components SHARED src/terrain_sim_component.cpp)
target_link_libraries(rtgnav_sim_components PUBLIC rtgnav_sim rtgnav_core::rtgnav_core rtgnav_msgs::rtgnav_msgs
  rtgnav_terrain::rtgnav_terrain_messages
  geometry_msgs::geometry_msgs nav_msgs::nav_msgs sensor_msgs::sensor_msgs rosgraph_msgs::rosgraph_msgs)
rtgnav_register_components(TARGET rtgnav_sim_components CLASSES rtgnav_sim::TerrainSimComponent)
rtgnav_add_component_executable(terrain_sim CLASS rtgnav_sim::TerrainSimComponent TARGET rtgnav_sim_components)

find_package(rtgnav_cmake REQUIRED)
rtgnav_install_library(TARGETS rtgnav_sim rtgnav_sim_components
  DEPENDENCIES rtgnav_terrain rtgnav_power rtgnav_core rtgnav_msgs geometry_msgs nav_msgs sensor_msgs rosgraph_msgs)

include(CTest)
if(BUILD_TESTING)
  rtgnav_compile_tests_at_o1()
  find_package(GTest REQUIRED)
  find_package(rtgnav_testing REQUIRED)
  include(GoogleTest)
  add_executable(test_sim_models test/test_sim_models.cpp)
  target_link_libraries(test_sim_models PRIVATE rtgnav_sim GTest::gtest_main)
  gtest_discover_tests(test_sim_models DISCOVERY_MODE PRE_TEST)

  add_executable(test_terrain_sim_component test/test_terrain_sim_component.cpp)
  target_link_libraries(test_terrain_sim_component PRIVATE rtgnav_testing::rtgnav_testing rtgnav_power::rtgnav_power
    rtgnav_terrain::rtgnav_terrain rtgnav_terrain::rtgnav_terrain_messages
    rtgnav_msgs::rtgnav_msgs geometry_msgs::geometry_msgs nav_msgs::nav_msgs sensor_msgs::sensor_msgs GTest::gtest_main)
  set_target_properties(test_terrain_sim_component PROPERTIES CXX_STANDARD 20)
  target_compile_options(test_terrain_sim_component PRIVATE -Wno-missing-field-initializers)
  add_dependencies(test_terrain_sim_component rtgnav_sim_components)
  gtest_discover_tests(test_terrain_sim_component DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "RTGNAV_COMPONENT_PATH=${CMAKE_BINARY_DIR}/rtgnav_component_prefix;ROS_LOCALHOST_ONLY=1")
endif()
