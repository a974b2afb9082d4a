// The simulator's models without DDS: kinematics, LiDAR, power sensor.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "rtgnav_sim/heightfield_ray_caster.hpp"
#include "rtgnav_sim/lidar.hpp"
#include "rtgnav_sim/power_sensor.hpp"
#include "rtgnav_sim/rover_kinematics.hpp"

using namespace rtgnav;

namespace {

terrain::TerrainGrid grid_from(const std::function<double(double, double)>& height, double size = 40.0,
                               double resolution = 0.1) {
  terrain::TerrainGrid grid = terrain::TerrainGrid::covering({0, 0}, {size, size}, resolution);
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      const Eigen::Vector2d p = grid.node_position(col, row);
      grid.height_at_node(col, row) = static_cast<float>(height(p.x(), p.y()));
    }
  }
  return grid;
}

TEST(Kinematics, ConstantCommandOnFlatGroundTracesACircle) {
  const auto grid = grid_from([](double, double) { return 0.0; });
  const terrain::SurfaceMapper mapper(grid);
  sim::KinematicsLimits limits;
  limits.a_max_m_s2 = 100;  // no ramp: the circle from the first instant
  limits.omegadot_max_rad_s2 = 100;
  limits.command_ramp_s = 0;
  sim::RoverKinematics rover(mapper, limits, 20.0, 15.0, 0.0);
  const double v = 0.5, omega = 0.25, radius = v / omega;  // 2 m
  const double dt = 0.02;
  double t = 0;
  rover.command(v, omega, t);
  rover.step_to(t += dt);  // reach the commanded speeds
  const Eigen::Vector2d centre(rover.state().x_m - radius * std::sin(rover.state().psi_rad),
                               rover.state().y_m + radius * std::cos(rover.state().psi_rad));
  for (int i = 0; i < 1000; ++i) {
    rover.command(v, omega, t);
    rover.step_to(t += dt);
    const Eigen::Vector2d p(rover.state().x_m, rover.state().y_m);
    ASSERT_NEAR((p - centre).norm(), radius, 1e-9) << "step " << i;
  }
  EXPECT_NEAR(rover.state().omega_projected_rad_s, omega, 1e-12);
}

// A new command is reached at a constant rate over command_ramp_s (within a_max), not in
// one step at the rate limit.
TEST(Kinematics, CommandsRampOverTheRampTime) {
  const auto grid = grid_from([](double, double) { return 0.0; });
  const terrain::SurfaceMapper mapper(grid);
  sim::KinematicsLimits limits;  // a_max 0.5 m/s^2, ramp 0.05 s
  sim::RoverKinematics rover(mapper, limits, 20.0, 15.0, 0.0);
  rover.command(0.02, 0.0, 0.0);  // +0.02 m/s: 0.4 m/s^2 over 0.05 s
  for (int step = 1; step <= 5; ++step) {
    rover.step_to(0.01 * step);
    EXPECT_NEAR(rover.state().v_body_m_s, 0.004 * step, 1e-12) << "step " << step;
  }
  rover.step_to(0.08);
  EXPECT_NEAR(rover.state().v_body_m_s, 0.02, 1e-12) << "holds the command";
  rover.command(0.52, 0.0, 0.08);  // +0.5 m/s: capped at a_max, 1 s
  rover.step_to(0.58);
  EXPECT_NEAR(rover.state().v_body_m_s, 0.27, 1e-12);
}

// In real time the simulator's steps are uneven (a step late by the scheduler, then a short
// one): the acceleration the power model takes must still be the ramp's, whatever the steps.
TEST(Kinematics, AccelerationIsTheRampsRateWhateverTheStepLengths) {
  const auto grid = grid_from([](double, double) { return 0.0; });
  const terrain::SurfaceMapper mapper(grid);
  sim::KinematicsLimits limits;  // a_max 0.5 m/s^2
  limits.command_ramp_s = 0;     // the ramp at a_max from 0 to 0.5 m/s: 1 s
  limits.omegadot_max_rad_s2 = 1.0;
  sim::RoverKinematics rover(mapper, limits, 20.0, 20.0, 0.0);
  rover.command(0.5, 0.2, 0.0);
  const double steps_s[] = {0.01, 0.0198, 0.00084, 0.01, 0.03, 0.001, 0.002, 0.0251, 0.01};
  double t = 0;
  for (const double step_s : steps_s) {
    rover.step_to(t += step_s);
    ASSERT_LT(rover.state().v_body_m_s, 0.5) << "still ramping";
    EXPECT_NEAR(rover.state().a_projected_m_s2, 0.5, 1e-9) << "after the step of " << step_s << " s";
    EXPECT_NEAR(rover.state().omegadot_projected_rad_s2, 1.0, 1e-9) << "after the step of " << step_s << " s";
  }
}

TEST(Kinematics, ClimbingAtBodySpeedMovesAtItsProjection) {
  const double slope = std::tan(15 * M_PI / 180);
  const auto grid = grid_from([&](double x, double) { return slope * x; });
  const terrain::SurfaceMapper mapper(grid);
  sim::KinematicsLimits limits;
  limits.a_max_m_s2 = 100;
  sim::RoverKinematics rover(mapper, limits, 10.0, 20.0, 0.0);
  double t = 0;
  for (int i = 0; i < 100; ++i) {
    rover.command(0.8, 0.0, t);
    rover.step_to(t += 0.05);
  }
  EXPECT_NEAR(rover.state().surface.pitch_rad, 15 * M_PI / 180, 1e-6);
  EXPECT_NEAR(rover.state().v_projected_m_s, 0.8 * std::cos(15 * M_PI / 180), 1e-6);
  EXPECT_NEAR(rover.position().z(), slope * rover.state().x_m, 1e-4) << "on the surface";
  const auto motion = rover.motion_state();
  EXPECT_NEAR(motion.phi_rad, 15 * M_PI / 180, 1e-6);
  EXPECT_NEAR(power::motion_power(power::RoverParameters{}, motion).body_speed_m_s, 0.8, 1e-6);
}

TEST(Kinematics, SlipsClimbingAndDriftsDownACrossSlope) {
  // A cross slope rising to the left (+y) by 10 deg, driving along +x.
  const double rise = std::tan(10 * M_PI / 180);
  const auto grid = grid_from([&](double, double y) { return rise * y; });
  const terrain::SurfaceMapper mapper(grid);
  sim::KinematicsLimits limits;
  limits.a_max_m_s2 = 100;
  limits.drift_per_radian = 0.5;
  sim::RoverKinematics rover(mapper, limits, 10.0, 20.0, 0.0);
  double t = 0;
  for (int i = 0; i < 100; ++i) {
    rover.command(0.5, 0.0, t);
    rover.step_to(t += 0.05);
  }
  ASSERT_GT(rover.state().surface.roll_rad, 0.0);
  // Sideways at 0.5 * roll * 0.5 m/s for about 5 s: downhill, to the right (-y).
  const double expected = -0.5 * rover.state().surface.roll_rad * 0.5 * 5.0;
  EXPECT_NEAR(rover.state().y_m - 20.0, expected, 0.01);
  // Climbing a 20 deg slope with slip 1 per radian: 35 % slower over the ground.
  const auto hill = grid_from([](double x, double) { return std::tan(20 * M_PI / 180) * x; });
  const terrain::SurfaceMapper hill_mapper(hill);
  limits.drift_per_radian = 0;
  limits.slip_per_radian = 1.0;
  sim::RoverKinematics climber(hill_mapper, limits, 10.0, 20.0, 0.0);
  t = 0;
  for (int i = 0; i < 20; ++i) {
    climber.command(0.5, 0.0, t);
    climber.step_to(t += 0.05);
  }
  const double phi = 20 * M_PI / 180;
  EXPECT_NEAR(climber.state().v_projected_m_s, 0.5 * std::cos(phi) * (1 - phi), 1e-6);
}

TEST(Kinematics, DeadmanBrakesWithoutCommands) {
  const auto grid = grid_from([](double, double) { return 0.0; });
  const terrain::SurfaceMapper mapper(grid);
  sim::KinematicsLimits limits;  // a_max 0.5 m/s^2, timeout 0.5 s
  sim::RoverKinematics rover(mapper, limits, 20.0, 20.0, 0.0);
  double t = 0;
  for (; t < 3.0; t += 0.02) {
    rover.command(1.0, 0.0, t);
    rover.step_to(t + 0.02);
  }
  EXPECT_NEAR(rover.state().v_body_m_s, 1.0, 1e-9);
  const double last_command = t;
  for (; t < last_command + 0.4 - 1e-9; t += 0.02) rover.step_to(t + 0.02);
  EXPECT_NEAR(rover.state().v_body_m_s, 1.0, 1e-9) << "still within the timeout";
  for (; t < last_command + 3.0; t += 0.02) rover.step_to(t + 0.02);
  EXPECT_TRUE(rover.command_timed_out());
  EXPECT_DOUBLE_EQ(rover.state().v_body_m_s, 0.0);  // 1 m/s at 0.5 m/s^2: stopped 2 s later
}

TEST(Lidar, ReturnsLieOnAFlatPlaneAndCountMatchesTheBeams) {
  const double ground = 2.0;
  const auto grid = grid_from([&](double, double) { return ground; }, 60.0, 0.2);
  sim::LidarParameters parameters;
  parameters.channels = 16;
  parameters.horizontal_samples = 360;
  parameters.vertical_fov_min_deg = -30;
  parameters.vertical_fov_max_deg = 10;
  parameters.range_m = 20;
  const sim::Lidar lidar(grid, parameters);
  const Eigen::Vector3d sensor(30.0, 30.0, ground + 1.0);
  const auto points = lidar.scan(sensor, Eigen::Quaterniond::Identity());
  // A beam at elevation e < 0 meets the plane 1 m below at range 1/sin(-e); those within
  // 20 m are the channels at or below asin(-1/20) = -2.87 deg.
  int hitting_channels = 0;
  for (int c = 0; c < 16; ++c) {
    const double e = (-30 + c * 40.0 / 15) * M_PI / 180;
    if (e < 0 && 1.0 / std::sin(-e) <= 20) ++hitting_channels;
  }
  EXPECT_EQ(points.size(), size_t(hitting_channels * 360));
  for (const auto& p : points) {
    ASSERT_NEAR(p.z, -1.0, 1e-3);  // on the plane, in the sensor frame
    ASSERT_GE(p.intensity, 0.0f);
  }
}

TEST(Lidar, HitsASlopedWallAtItsExactDistance) {
  // A ramp rising 45 deg from x = 25: the horizontal beam from (20, 20, 1) meets it at x = 26.
  const auto grid = grid_from([](double x, double) { return std::max(0.0, x - 25.0); }, 40.0, 0.1);
  sim::LidarParameters parameters;
  parameters.channels = 1;
  parameters.horizontal_samples = 1;
  parameters.vertical_fov_min_deg = parameters.vertical_fov_max_deg = 0;
  const sim::Lidar lidar(grid, parameters);
  EXPECT_NEAR(lidar.cast({20, 20, 1}, {1, 0, 0}), 6.0, 1e-3);
  EXPECT_LT(lidar.cast({20, 20, 1}, {-1, 0, 0}), 0.0) << "nothing behind within range";
}

// An independent reference: march the ray in 0.5 mm steps over grid.height() (the bilinear
// surface) and bisect the first step that ends at or below it.
double marched_range(const terrain::TerrainGrid& grid, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                     double range_m) {
  auto clearance = [&](double s) {
    const Eigen::Vector3d p = origin + s * direction;
    return p.z() - grid.height(p.x(), p.y());
  };
  const double step = 5e-4;
  for (double s = 0; s < range_m; s += step) {
    const double next = std::min(s + step, range_m);
    const Eigen::Vector3d p = origin + next * direction;
    if (!grid.contains(p.x(), p.y())) return -1;
    if (clearance(next) <= 0) {
      double above = s, below = next;
      for (int i = 0; i < 40; ++i) (clearance(0.5 * (above + below)) > 0 ? above : below) = 0.5 * (above + below);
      return 0.5 * (above + below);
    }
  }
  return -1;
}

TEST(HeightfieldRayCaster, AgreesWithADenseMarchOnRoughTerrain) {
  // Rough ground: node heights uniform in [0, 0.4] m at 0.1 m (slopes up to 4) on a swell.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> bump(0.0, 0.4);
  const auto grid = grid_from([&](double x, double y) { return 0.5 * std::sin(0.3 * x) * std::cos(0.2 * y) + bump(rng); },
                              12.0, 0.1);
  const sim::HeightfieldRayCaster caster(grid);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int hits = 0, misses = 0, grazes_the_march_missed = 0;
  const int rays = 1500;
  for (int i = 0; i < rays; ++i) {
    const Eigen::Vector3d origin(1 + 10 * unit(rng), 1 + 10 * unit(rng), 1.5 + unit(rng));
    const double azimuth = 2 * M_PI * unit(rng), elevation = (-40 + 50 * unit(rng)) * M_PI / 180;
    const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                    std::sin(elevation));
    const double exact = caster.cast(origin, direction, 8.0);
    const double marched = marched_range(grid, origin, direction, 8.0);
    if (exact >= 0) {
      const Eigen::Vector3d p = origin + exact * direction;
      ASSERT_NEAR(p.z(), grid.height(p.x(), p.y()), 1e-6) << "ray " << i << ": the hit lies on the surface";
    }
    if (marched >= 0) {
      ASSERT_GE(exact, 0) << "ray " << i << " missed a surface the march found at " << marched;
      ASSERT_LE(exact, marched + 1e-6) << "ray " << i << " went past the first surface";
      if (exact < marched - 1e-3) ++grazes_the_march_missed;  // a graze shallower than a march step
      ++hits;
    } else {
      if (exact >= 0) ++grazes_the_march_missed;
      ++misses;
    }
  }
  EXPECT_GT(hits, rays / 4);
  EXPECT_GT(misses, rays / 20);
  EXPECT_LE(grazes_the_march_missed, rays / 100);
}

TEST(HeightfieldRayCaster, NoReturnFromUnderTheGroundOrOffTheGrid) {
  const auto grid = grid_from([](double, double) { return 1.0; }, 10.0, 0.1);
  const sim::HeightfieldRayCaster caster(grid);
  EXPECT_LT(caster.cast({5, 5, 0.5}, {0, 0, 1}, 10), 0.0) << "below the surface";
  EXPECT_LT(caster.cast({-1, 5, 2}, {0, 0, -1}, 10), 0.0) << "origin off the grid";
  EXPECT_LT(caster.cast({5, 5, 2}, {1, 0, 0}, 10), 0.0) << "leaves the grid above the ground";
  EXPECT_NEAR(caster.cast({5, 5, 2}, {0, 0, -1}, 10), 1.0, 1e-12) << "straight down";
  EXPECT_LT(caster.cast({5, 5, 2}, {0, 0, -1}, 0.9), 0.0) << "out of range";
  // Along a cell boundary with a rounding-sized sideways component (cos(3 pi / 2)): it
  // once crawled along the boundary in 1e-9 m steps.
  const Eigen::Vector3d along = Eigen::Vector3d(std::cos(1.5 * M_PI), -1, -1).normalized();
  EXPECT_NEAR(caster.cast({5, 5, 2}, along, 10), std::sqrt(2.0), 1e-9);
}

TEST(PowerSensor, WithoutMismatchAndNoiseItIsTheModelExactly) {
  power::RoverParameters rover;
  power::PowerSources sources;
  sim::PowerSensor sensor(rover, sources, {}, {});
  power::MotionState climb;
  climb.xdot_m_s = 0.5;
  climb.phi_rad = 0.2;
  climb.xi_rad = 0.2;
  const auto reading = sensor.read(climb, 3.0, 4.0, 10.0, Eigen::Vector3d::UnitZ(), false);
  EXPECT_EQ(reading.measured_consumed_w, power::motion_power(rover, climb).consumed.value_w);
  EXPECT_EQ(reading.available_w, 200.0);
}

TEST(PowerSensor, MismatchVariesByPatchWithinItsBoundAndRepeats) {
  power::RoverParameters rover;
  sim::PowerSensorParameters parameters;
  parameters.resistance_mismatch_pct = 10.0;
  sim::PowerSensor sensor(rover, {}, {}, parameters), again(rover, {}, {}, parameters);
  double lowest = 2, highest = 0;
  for (int i = 0; i < 100; ++i) {
    const double scale = sensor.resistance_scale_at(2.5 + 5 * i, 1.0);
    EXPECT_EQ(scale, again.resistance_scale_at(2.5 + 5 * i, 1.0));
    EXPECT_EQ(scale, sensor.resistance_scale_at(0.1 + 5 * i, 4.9)) << "constant within a patch";
    lowest = std::min(lowest, scale);
    highest = std::max(highest, scale);
  }
  EXPECT_GE(lowest, 0.9);
  EXPECT_LE(highest, 1.1);
  EXPECT_GT(highest - lowest, 0.1) << "patches differ";
}

}  // namespace
