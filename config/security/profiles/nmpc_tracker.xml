<!-- The controller: the only publisher of /cmd_vel. -->
<profile ns="/" node="nmpc_tracker">
  <topics publish="ALLOW">
    <topic>cmd_vel</topic>
    <topic>~/status</topic>
  </topics>
  <topics subscribe="ALLOW">
    <topic>clock</topic>
    <topic>odom</topic>
    <topic>power/measured</topic>
    <topic>power/status</topic>
    <topic>trajectory</topic>
  </topics>
</profile>
