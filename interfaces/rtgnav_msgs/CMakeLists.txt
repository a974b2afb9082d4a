cmake_minimum_required(VERSION 3.16)
project(rtgnav_msgs CXX)

set(msg_files
  msg/MissionStatus.msg
  msg/PlannerStatus.msg
  msg/PowerForecast.msg
  msg/PowerSample.msg
  msg/PowerStatus.msg
  msg/SplineTrajectory.msg
  msg/TerrainLayer.msg
  msg/TerrainMap.msg
  msg/TrackingStatus.msg)
set(dependencies builtin_interfaces std_msgs nav_msgs)

find_package(rosidl_default_generators QUIET)
if(rosidl_default_generators_FOUND)
  # Dropped into a ROS 2 workspace: ROS 2's own pipeline, so `ros2 topic echo` decodes
  # rtgnav's topics (same .msg files, same wire types rtgnav_msgs::msg::dds_::Name_).
  find_package(ament_cmake REQUIRED)
  foreach(dependency IN LISTS dependencies)
    find_package(${dependency} REQUIRED)
  endforeach()
  rosidl_generate_interfaces(${PROJECT_NAME} ${msg_files} DEPENDENCIES ${dependencies})
  ament_export_dependencies(rosidl_default_runtime)
  ament_package()
else()
  find_package(rtgnav_interface_generator REQUIRED)
  rtgnav_generate_interfaces(MSGS ${msg_files} DEPENDENCIES ${dependencies})
endif()
