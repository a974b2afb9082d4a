# The paper's setting (V.A): a 150 kg rover, 1.2 m x 2 m with panels, base load 100 W,
# cap 200 W (RTG 110 W + solar 90 W), lunar gravity, across a crater field whose slopes
# make planners without a power term exceed the cap.
scenario: {name: lunar_paper, seed: 18}
terrain:
  size_m: [40.0, 30.0]
  resolution_m: 0.1
  gravity_m_s2: 1.62
  hills: {count: 6, height_m: [2.2, 2.7], radius_m: [10.0, 14.0]}   # climbs no route avoids (heights re-tuned when the planner began aiming 2 % inside its kinematic limits)
  craters: {count: 8, diameter_m: [2.0, 8.0], depth_to_diameter: 0.2, rim_height_to_diameter: 0.04}
  rocks: {count: 40, diameter_m: [0.1, 0.5]}
  roughness: {amplitude_m: 0.02, wavelength_m: 1.0}
rover:
  mass_kg: 150.0
  inertia_z_kg_m2: 68.0
power:
  base_w: 100.0
  rtg_w: 110.0
  solar_w: 90.0
  limit_w: 200.0
sim:
  # 32 channels x 512 azimuths at 2 Hz: at <= 1 m/s the rover moves 0.5 m between turns, so
  # each cell within the 20 m range is seen ~40 times. 32 x 1024 at 10 Hz (the sim's
  # default) runs 2.3x slower here, and its table differs a little (2.7x against 6.2x real time, README:
  # "The mission").
  lidar: {channels: 32, horizontal_samples: 512, rate_hz: 2.0}
mission:
  start: {x_m: 4.0, y_m: 15.0, yaw_rad: 0.0}
  goal: {x_m: 36.0, y_m: 15.0, yaw_rad: 0.0}
