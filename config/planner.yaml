# planner parameters (ROS 2 parameter file), for the paper's rover:
#   install/rtgnav_planner/lib/rtgnav_planner/planner --ros-args --params-file config/planner.yaml
planner:
  ros__parameters:
    mode: energy                  # energy | baseline (no power term) | speedcap (baseline, v_max lowered until it fits)
    power_config_file: ""         # a rover.yaml-style file; empty: the paper's rover (config/rover.yaml's values)
    waypoint_spacing_m: 3.0       # front-end path resampled to one spline piece per ~3 m
    weight_time: 20.0             # rho_T: cost per second of duration against energy and smoothness
    power_sample_period_s: 0.1    # /trajectory's planned power profile
    power_headroom_w: 1.0         # plan this far under the cap: the perceived map's slopes are not the ground's
    replan_tracking_error_m: 1.0  # replan from the current state past this distance from the trajectory
    replan_min_interval_s: 1.0    # at most one map- or tracking-triggered replan per interval (each takes 0.1-0.8 s)
    replan_max_lookahead_s: 3.0   # a replan starts 1.5 x the last plan's latency ahead on the trajectory, at most this
    replan_odometry_gap_s: 0.5    # /odom again after this long without (a link cut; sim's deadman: 0.5 s): replan from the rover's odometry
    power_status_timeout_s: 1.0   # no /power/status this long (power_budget gone): a plan says it uses the nominal cap and last charge
    map_stale_after_s: 3.0        # no /terrain/map this long (perception gone; it sends 2 Hz): warn, plans say 'on a stale map'
