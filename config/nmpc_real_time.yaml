# nmpc_tracker parameters for real time, loaded after nmpc.yaml by the launch files
# (mission_composed, mission_ground_side); the discrete-event missions use nmpc.yaml alone.
nmpc_tracker:
  ros__parameters:
    # Commands land late at times in real time, and a late one on a climb the rover eases
    # off for loses that tick's deceleration credit (4-6 W): the rows aim 3 W under the cap,
    # not 1 W. Split launches of mission_saddle: 8 of 8 over the cap with 1 W, 1 of 8 with 3 W
    # (README, "The NMPC tracker").
    power_margin_w: 3.0
