# nmpc_tracker parameters (ROS 2 parameter file), for the paper's rover:
#   install/rtgnav_nmpc/lib/rtgnav_nmpc/nmpc_tracker --ros-args --params-file config/nmpc.yaml
nmpc_tracker:
  ros__parameters:
    mode: paper                   # paper (the paper's NMPC) | power_aware (P_cons <= cap over the horizon, measured bias)
    power_config_file: ""         # a rover.yaml-style file: limits and the power model; empty: the paper's rover
    control_rate_hz: 20.0         # the NMPC's steps (a solve each); its step dt = 1 / rate
    command_rate_hz: 0.0          # /cmd_vel rate: 0, one command per step; >= control_rate_hz, streamed from the last step's plan between steps (real time: nmpc_real_time.yaml)
    command_lead_s: 0.04          # streamed: each command the plan's speed this far on: the wheels' 50 ms ramp to a command, less terrain_sim's 10 ms step (a streamed command reaches it before its next step, which ramps from the step before)
    prediction_horizon: 20        # N_p steps (1 s at 20 Hz)
    control_horizon: 10           # N_c <= N_p; inputs held after N_c
    deadline_s: 0.025             # a solve past this falls back to the last good solution
    cold_deadline_s: 0.045        # a solve without one (after a stop; several times slower): past this, brake
    max_failures: 3               # fallbacks in a row before braking to a stop
    linear_solver: eigen_ldlt     # Ipopt's KKT solves: eigen_ldlt (Eigen's sparse LDL^T in MA27's place; 30-40 % faster here) | mumps (Debian's Ipopt's own)
    speed_lag_threshold_m_s: 0.0005 # wheels (odometry) this far below the last command (it came late): solve from their speed; a fallback takes its solved change from it
    power_margin_w: 1.0           # power_aware: the power rows aim this far under the cap (real time: 5.0, nmpc_real_time.yaml)
    power_bias_time_constant_s: 0.05 # power_aware: the bias (measured - model, every /power/measured sample) filtered with this time constant
    stale_trajectory_s: 1.0       # refuse a /trajectory that ended more than this before it arrived
    odometry_gap_s: 0.5           # /odom again after this long without (a link cut; sim's deadman: 0.5 s): the reference resumes where the rover is on it
    power_status_timeout_s: 1.0   # no /power/status this long (power_budget gone): the configured nominal cap
