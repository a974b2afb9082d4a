cmake_minimum_required(VERSION 3.16)
project(rmw_dds_common CXX)

find_package(rtgnav_interface_generator REQUIRED)
rtgnav_generate_interfaces(
  MSGS
  msg/Gid.msg
  msg/NodeEntitiesInfo.msg
  msg/ParticipantEntitiesInfo.msg
)
