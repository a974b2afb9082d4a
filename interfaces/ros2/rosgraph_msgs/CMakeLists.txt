cmake_minimum_required(VERSION 3.16)
project(rosgraph_msgs CXX)

find_package(rtgnav_interface_generator REQUIRED)
rtgnav_generate_interfaces(
  MSGS
  msg/Clock.msg
  DEPENDENCIES builtin_interfaces)
