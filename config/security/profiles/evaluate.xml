<!-- The mission's evaluator: it watches the graph and sends the goal. -->
<profile ns="/" node="rtgnav_evaluate">
  <topics publish="ALLOW">
    <topic>goal_pose</topic>
  </topics>
  <topics subscribe="ALLOW">
    <topic>clock</topic>
    <topic>odom</topic>
    <topic>trajectory</topic>
    <topic>power/measured</topic>
    <topic>power/status</topic>
    <topic>planner/status</topic>
    <topic>nmpc_tracker/status</topic>
  </topics>
</profile>
