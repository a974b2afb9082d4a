<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_core</name>
  <version>0.1.0</version>
  <description>rtgnav's component framework on Fast DDS: contexts, nodes, topics, parameters, timers, executors, composable components, ROS 2 wire conventions. No robotics in it.</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>rtgnav_cmake</buildtool_depend>

  <depend>builtin_interfaces</depend>
  <depend>rosgraph_msgs</depend>
  <depend>rmw_dds_common</depend>
  <depend>std_msgs</depend>
  <depend>libfastrtps-dev</depend>
  <depend>libyaml-cpp-dev</depend>
  <depend>libssl-dev</depend>

  <test_depend>libgtest-dev</test_depend>
  <test_depend>libbenchmark-dev</test_depend>
  <build_depend>sensor_msgs</build_depend>  <!-- the benchmark -->

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
