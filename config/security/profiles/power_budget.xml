<!-- The power budget: the battery's books. -->
<profile ns="/" node="power_budget">
  <topics publish="ALLOW">
    <topic>power/forecast</topic>
    <topic>power/status</topic>
  </topics>
  <topics subscribe="ALLOW">
    <topic>clock</topic>
    <topic>odom</topic>
    <topic>power/measured</topic>
    <topic>trajectory</topic>
  </topics>
</profile>
