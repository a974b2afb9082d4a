<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_testing</name>
  <version>0.1.0</version>
  <description>A test kit for rtgnav components in isolation: fixtures, fake inputs, recorders, simulated time under the test's control, readable failures.</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>rtgnav_cmake</buildtool_depend>

  <depend>rtgnav_core</depend>
  <depend>libgtest-dev</depend>
  <test_depend>std_msgs</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
