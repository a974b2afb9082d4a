<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_tools</name>
  <version>0.1.0</version>
  <description>The rtgnav command: benchmarks (and, with later work, launch, mission, topic, node, report).</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>rtgnav_cmake</buildtool_depend>
  <depend>rtgnav_perception</depend>
  <depend>rtgnav_sim</depend>
  <depend>rtgnav_terrain</depend>
  <depend>rtgnav_planner</depend>
  <depend>rtgnav_power</depend>
  <depend>rtgnav_nmpc</depend>
  <depend>rtgnav_core</depend>
  <depend>rtgnav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>libcli11-dev</depend>
  <depend>libyaml-cpp-dev</depend>
  <depend>libssl-dev</depend>
  <depend>libxml2-dev</depend>
  <test_depend>libgtest-dev</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
