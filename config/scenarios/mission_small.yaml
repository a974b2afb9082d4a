# The end-to-end test's mission: a 20 m route over a hill whose climb makes the 200 W
# cap bind (the paper's rover), a coarse LiDAR so the composed loop runs quickly.
scenario: {name: mission_small, seed: 4}
terrain:
  size_m: [30.0, 16.0]
  resolution_m: 0.1
  hills: {count: 2, height_m: [2.5, 2.5], radius_m: [8.0, 8.0]}
  craters: {count: 0}
  rocks: {count: 0}
  roughness: {amplitude_m: 0.01, wavelength_m: 1.0}
power:
  base_w: 100.0
  rtg_w: 110.0
  solar_w: 90.0
  limit_w: 200.0
mission:
  start: {x_m: 4.0, y_m: 8.0, yaw_rad: 0.0}
  goal: {x_m: 24.0, y_m: 8.0, yaw_rad: 0.0}
  timeout_s: 120.0
  goal_tolerance_m: 0.3
  prior_map_resolution_m: 1.0
nmpc:
  power_aware: true
sim:
  lidar: {channels: 16, horizontal_samples: 360, rate_hz: 5.0, range_m: 15.0}
