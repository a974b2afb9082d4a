# mission_saddle's terrain (two 2.5 m hills) with the goal in the far corner, for
# `rtgnav bench endurance`: it drives start -> goal -> start ... for hours of simulated
# time, a 25 m leg past the hills each way (about 33 s). Both ends lie on ground no steeper
# than 16 deg for 1.6 m around (the true terrain): at (26, 13), 24 deg within that circle,
# perception's estimate of one cell 0.7 m from the goal came out at 25.2-26.0 deg, over the
# rover's 25 deg tilt limit, on some passes, and the planner refused the goal (2 legs of 51).
scenario: {name: endurance_loop, seed: 4}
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
  goal: {x_m: 27.0, y_m: 14.0, yaw_rad: 0.0}
  timeout_s: 300.0
  goal_tolerance_m: 0.3
  prior_map_resolution_m: 1.0
nmpc:
  power_aware: true
sim:
  lidar: {channels: 16, horizontal_samples: 360, rate_hz: 5.0, range_m: 15.0}
