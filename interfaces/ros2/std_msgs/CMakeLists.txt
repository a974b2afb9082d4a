cmake_minimum_required(VERSION 3.16)
project(std_msgs CXX)

find_package(rtgnav_interface_generator REQUIRED)
rtgnav_generate_interfaces(
  MSGS
  msg/Bool.msg
  msg/ColorRGBA.msg
  msg/Empty.msg
  msg/Float32.msg
  msg/Float64.msg
  msg/Header.msg
  msg/Int32.msg
  msg/Int64.msg
  msg/String.msg
  msg/UInt32.msg
  msg/UInt8.msg
  DEPENDENCIES builtin_interfaces)
