<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>builtin_interfaces</name>
  <version>0.1.0</version>
  <description>Time and Duration, the builtin types of ROS 2 interfaces. Field-for-field identical to ROS 2 Jazzy's, built as Fast DDS types for rtgnav.</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>rtgnav_interface_generator</buildtool_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
