# planner parameters for real time, loaded after planner.yaml by the launch files
# (mission_composed, mission_ground_side); the discrete-event missions use planner.yaml alone.
planner:
  ros__parameters:
    # Plans 8 W under the cap, where nmpc_real_time.yaml's rows aim: the controller can follow
    # them (with 1 W here and 5 W there, the rows held the rover below what a climb's plan
    # asked), and what real time adds on top (late commands, the spike where a streamed
    # command steps: up to 2.8 W over the rows' aim in launches, 9.5 W once after a link cut)
    # stays under the cap. On the true terrain the plans drew 181.8-194.2 W in 216 real-time
    # runs of mission_saddle
    # (docs/nmpc_real_time.md, "8 W for planner and controller").
    power_headroom_w: 8.0
