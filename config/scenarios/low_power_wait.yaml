# A small battery and a weak, low sun: the route's climbs need more energy than the
# sources give while driving, so the plan must wait to recharge (its waiting pieces).
scenario: {name: low_power_wait, seed: 9}
terrain:
  size_m: [40.0, 30.0]
  resolution_m: 0.1
  hills: {count: 2, height_m: [2.5, 3.5], radius_m: [8.0, 12.0]}
  craters: {count: 4, diameter_m: [2.0, 6.0]}
  rocks: {count: 20, diameter_m: [0.1, 0.4]}
power:
  base_w: 100.0
  rtg_w: 110.0
  solar_w: {peak_w: 60.0, sun_elevation_deg: 8.0, sun_azimuth_deg: 180.0, shadowing: true}
  battery: {capacity_wh: 2.0, soc0: 0.3, reserve: 0.2, max_discharge_w: 60.0}
mission:
  start: {x_m: 4.0, y_m: 15.0, yaw_rad: 0.0}
  goal: {x_m: 36.0, y_m: 15.0, yaw_rad: 0.0}
