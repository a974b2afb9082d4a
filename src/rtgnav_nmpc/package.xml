<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_nmpc</name>
  <version>0.1.0</version>
  <description>NMPC trajectory tracking with Ipopt (exact derivatives, warm starts, deadline and fallback), the paper's mode and a power-aware one, and the nmpc_tracker component.</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>rtgnav_cmake</buildtool_depend>
  <depend>rtgnav_planner</depend>
  <depend>rtgnav_terrain</depend>
  <depend>rtgnav_power</depend>
  <depend>libeigen3-dev</depend>
  <depend>coinor-libipopt-dev</depend>
  <depend>rtgnav_core</depend>
  <depend>rtgnav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <test_depend>libgtest-dev</test_depend>
  <test_depend>rtgnav_testing</test_depend>
  <test_depend>rtgnav_sim</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
