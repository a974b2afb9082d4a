<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rtgnav_terrain</name>
  <version>0.1.0</version>
  <description>Terrain grids with named layers, 16-bit heightmap IO, a seeded lunar terrain generator, and the SE(2) to SE(3) mapping (surface pose and risk with gradients) shared by the simulator, planner and NMPC. Pure library.</description>
  <maintainer email="dev@rtgnav.invalid">rtgnav developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>rtgnav_cmake</buildtool_depend>
  <depend>libeigen3-dev</depend>
  <depend>libpng-dev</depend>
  <depend>rtgnav_msgs</depend>
  <depend>nav_msgs</depend>
  <test_depend>libgtest-dev</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
