<!-- The simulator: the rover itself, and the simulation's clock. -->
<profile ns="/" node="terrain_sim">
  <topics publish="ALLOW">
    <topic>clock</topic>
    <topic>odom</topic>
    <topic>points</topic>
    <topic>power/measured</topic>
    <topic>terrain/prior</topic>
  </topics>
  <topics subscribe="ALLOW">
    <topic>clock</topic>
    <topic>cmd_vel</topic>
  </topics>
</profile>
