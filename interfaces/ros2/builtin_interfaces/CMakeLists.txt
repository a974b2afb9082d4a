cmake_minimum_required(VERSION 3.16)
project(builtin_interfaces CXX)

find_package(rtgnav_interface_generator REQUIRED)
rtgnav_generate_interfaces(
  MSGS
  msg/Duration.msg
  msg/Time.msg
)
