<!-- The planner: goal, map, pose and power in, the trajectory out. -->
<profile ns="/" node="planner">
  <topics publish="ALLOW">
    <topic>plan</topic>
    <topic>trajectory</topic>
    <topic>~/status</topic>
  </topics>
  <topics subscribe="ALLOW">
    <topic>clock</topic>
    <topic>goal_pose</topic>
    <topic>odom</topic>
    <topic>power/status</topic>
    <topic>terrain/map</topic>
  </topics>
</profile>
