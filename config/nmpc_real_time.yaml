# nmpc_tracker parameters for real time, loaded after nmpc.yaml by the launch files
# (mission_composed, mission_ground_side); the discrete-event missions use nmpc.yaml alone.
nmpc_tracker:
  ros__parameters:
    # Commands land a tick or two late at times in real time, and a late one on a climb the
    # rover eases off for loses that tick's deceleration credit (4-12 W); and a 10 ms sample
    # can spike where a streamed command steps up (202.3 W in a CI split launch with 5 W, not
    # explained). The rows aim 8 W under the cap, as the planner's plans (planner_real_time.yaml):
    # with 5 W, about 2 in 100 launched runs went over (200.8, 202.3 W: 5.8 and 7.3 W over
    # the rows' aim); with 8 W one of 216 (a link cut's resume, 201.5 W; the launches 187.7-
    # 194.8 W: docs/nmpc_real_time.md, "8 W for planner and controller"). Before: 8 of 10
    # within with 5 W, 4 of 10 with 3 W, 0 of 8 with 1 W.
    power_margin_w: 8.0
    # And the commands streamed at 100 Hz from each step's plan (command_lead_s in nmpc.yaml),
    # so that a step that comes late leaves the wheels on the plan, not holding the last
    # command's speed without its deceleration's credit. Split launches of mission_saddle,
    # alternated with one command per step: at most 197.0 W over 7 launches against 195.9-
    # 200.8 W over 6 (docs/nmpc_real_time.md, "Commands streamed from the plan").
    command_rate_hz: 100.0
