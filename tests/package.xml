<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_tests</name>
  <version>0.1.0</version>
  <description>rtgnav's integration tests: what needs several packages or processes (wire format of every interface package, the generic message codec, the topic and node tools, ...).</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>rtgnav_cmake</buildtool_depend>

  <test_depend>builtin_interfaces</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rmw_dds_common</test_depend>
  <test_depend>rtgnav_msgs</test_depend>
  <test_depend>rtgnav_core</test_depend>
  <test_depend>rtgnav_testing</test_depend>
  <test_depend>rtgnav_tools</test_depend>
  <test_depend>cyclonedds-dev</test_depend>
  <test_depend>cyclonedds-tools</test_depend>
  <test_depend>libgtest-dev</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
