# A 100 m traverse with climbs: planning time and the power cap over a long route.
scenario: {name: traverse_100m, seed: 5}
terrain:
  size_m: [110.0, 40.0]
  resolution_m: 0.1
  hills: {count: 6, height_m: [1.5, 4.0], radius_m: [8.0, 16.0]}
  craters: {count: 12, diameter_m: [2.0, 10.0]}
  rocks: {count: 120, diameter_m: [0.1, 0.5]}
mission:
  start: {x_m: 5.0, y_m: 20.0, yaw_rad: 0.0}
  goal: {x_m: 105.0, y_m: 20.0, yaw_rad: 0.0}
