cmake_minimum_required(VERSION 3.16)
project(nav_msgs CXX)

find_package(rtgnav_interface_generator REQUIRED)
rtgnav_generate_interfaces(
  MSGS
  msg/MapMetaData.msg
  msg/OccupancyGrid.msg
  msg/Odometry.msg
  msg/Path.msg
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs)
