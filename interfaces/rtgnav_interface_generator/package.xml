<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_interface_generator</name>
  <version>0.1.0</version>
  <description>CMake function rtgnav_generate_interfaces(): ROS 2 .msg files to Fast DDS C++ types (rosidl_adapter, then fastddsgen -typeros2 -cs).</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_export_depend>cmake</buildtool_export_depend>
  <!-- Debian packages (launch_scripts/debian-packages.txt): python3-rosidl, fastddsgen,
       libfastrtps-dev, libfastcdr-dev. Named here for documentation; colcon orders only
       packages of this workspace. -->
  <exec_depend>python3-rosidl</exec_depend>
  <exec_depend>fastddsgen</exec_depend>
  <build_export_depend>libfastrtps-dev</build_export_depend>
  <build_export_depend>libfastcdr-dev</build_export_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
