# mission_small's terrain with the goal on the saddle between its two hills instead of on
# the top of one: a 16 m route whose climb makes the 200 W cap bind. The launched real-time
# missions' test (tests/launch/test_mission_launch.cpp) drives it: mission_small's hill-top
# goal is ringed by flanks steeper than the rover's 25 deg tilt limit, so the energy
# planner circles the hill as perception shows them (60.5 s, 17 replans composed), and in
# real time such a circle ended "stuck" (no 0.5 m of progress in 60 s) in a CI run.
scenario: {name: mission_saddle, seed: 4}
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
  goal: {x_m: 20.0, y_m: 5.5, yaw_rad: 0.0}
  timeout_s: 120.0
  goal_tolerance_m: 0.3
  prior_map_resolution_m: 1.0
nmpc:
  power_aware: true
sim:
  lidar: {channels: 16, horizontal_samples: 360, rate_hz: 5.0, range_m: 15.0}
