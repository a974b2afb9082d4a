# power_budget parameters (ROS 2 parameter file), for the paper's rover:
#   install/rtgnav_power/lib/rtgnav_power/power_budget --ros-args --params-file config/power_budget.yaml
power_budget:
  ros__parameters:
    power_config_file: ""         # a rover.yaml-style file (or a scenario); empty: the paper's rover
    rate_hz: 10.0                 # /power/status
    sample_timeout_s: 1.0         # no /power/measured this long: report the configured nominal cap (state STALE)
    reserve_warning_margin: 0.05  # warn once the charge is this far above the reserve
    resume_margin: 0.05           # a hold is released at reserve + this
    hold_lead_s: 3.0              # hold this long before the reserve at the present draw (the time to stop)
    forecast_horizon_s: 60.0      # /power/forecast
    forecast_period_s: 1.0
    books_file: ""                # set: the books are saved there and a restart (respawn) goes on from them
    books_save_period_s: 1.0      # how often; a kill loses at most this much, bridged by the last sample
    books_max_gap_s: 60.0         # saved books ending longer before the first sample (or after it) are another run's
