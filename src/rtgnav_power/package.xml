<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_power</name>
  <version>0.1.0</version>
  <description>The rover power model (motion power with analytic gradients, RTG and solar sources, battery, smooth power-limit penalty, trajectory power profiles) and the power_budget component.</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>rtgnav_cmake</buildtool_depend>

  <depend>libeigen3-dev</depend>
  <depend>libyaml-cpp-dev</depend>
  <!-- the power_budget component -->
  <depend>rtgnav_core</depend>
  <depend>rtgnav_msgs</depend>
  <depend>nav_msgs</depend>

  <test_depend>libgtest-dev</test_depend>
  <test_depend>rtgnav_testing</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
