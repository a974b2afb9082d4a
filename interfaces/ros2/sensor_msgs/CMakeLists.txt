cmake_minimum_required(VERSION 3.16)
project(sensor_msgs CXX)

find_package(rtgnav_interface_generator REQUIRED)
rtgnav_generate_interfaces(
  MSGS
  msg/PointCloud2.msg
  msg/PointField.msg
  DEPENDENCIES std_msgs)
