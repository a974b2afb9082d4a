<!-- Perception: LiDAR scans and the prior map in, the terrain map out. -->
<profile ns="/" node="terrain_perception">
  <topics publish="ALLOW">
    <topic>terrain/map</topic>
    <topic>terrain/traversability</topic>
  </topics>
  <topics subscribe="ALLOW">
    <topic>clock</topic>
    <topic>odom</topic>
    <topic>points</topic>
    <topic>terrain/prior</topic>
    <topic>~/save_octree</topic>
  </topics>
</profile>
