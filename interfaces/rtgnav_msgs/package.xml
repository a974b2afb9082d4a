<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_msgs</name>
  <version>0.1.0</version>
  <description>rtgnav's own messages: power samples and budget, spline trajectories, terrain maps, mission status.</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <!-- rtgnav's Fast DDS build; in a ROS 2 workspace (ROS_VERSION=2) the rosidl pipeline instead -->
  <buildtool_depend condition="$ROS_VERSION != 2">rtgnav_interface_generator</buildtool_depend>
  <buildtool_depend condition="$ROS_VERSION == 2">ament_cmake</buildtool_depend>
  <buildtool_depend condition="$ROS_VERSION == 2">rosidl_default_generators</buildtool_depend>
  <exec_depend condition="$ROS_VERSION == 2">rosidl_default_runtime</exec_depend>

  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>nav_msgs</depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
