cmake_minimum_required(VERSION 3.16)
project(geometry_msgs CXX)

find_package(rtgnav_interface_generator REQUIRED)
rtgnav_generate_interfaces(
  MSGS
  msg/Accel.msg
  msg/Point.msg
  msg/Point32.msg
  msg/Pose.msg
  msg/PoseStamped.msg
  msg/PoseWithCovariance.msg
  msg/Quaternion.msg
  msg/Transform.msg
  msg/TransformStamped.msg
  msg/Twist.msg
  msg/TwistStamped.msg
  msg/TwistWithCovariance.msg
  msg/Vector3.msg
  DEPENDENCIES std_msgs)
