# A 12 m route through craters and rocks, like the reference planners' benchmarks
# (Xu et al., SEB-Naver: 7-13 m routes). The paper's rover and cap (config/rover.yaml defaults).
scenario: {name: short_crater, seed: 3}
terrain:
  size_m: [20.0, 20.0]
  resolution_m: 0.1
  hills: {count: 1, height_m: [0.5, 1.5], radius_m: [6.0, 10.0]}
  craters: {count: 4, diameter_m: [2.0, 5.0]}
  rocks: {count: 25, diameter_m: [0.1, 0.5]}
  roughness: {amplitude_m: 0.02, wavelength_m: 1.0}
mission:
  start: {x_m: 4.0, y_m: 4.0, yaw_rad: 0.6}
  goal: {x_m: 14.0, y_m: 11.0, yaw_rad: 0.6}
