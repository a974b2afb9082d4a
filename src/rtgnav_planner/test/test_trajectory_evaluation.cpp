// Dense evaluation of a planned trajectory on the terrain, the CSV export, and the
// power-limited lower bound on duration.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "rtgnav_planner/trajectory_evaluation.hpp"

using namespace rtgnav;

namespace {

terrain::TerrainGrid ground(const std::function<double(double, double)>& height) {
  terrain::TerrainGrid grid = terrain::TerrainGrid::covering({0, 0}, {30, 30}, 0.1);
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      const Eigen::Vector2d p = grid.node_position(col, row);
      grid.height_at_node(col, row) = float(height(p.x(), p.y()));
    }
  }
  return grid;
}

// Constant velocity along +x from (x0, 15) for `seconds` at projected speed v.
planner::QuinticSpline<3> cruise(double x0, double v, double seconds) {
  planner::BoundaryState<3> start, end;
  start.position = {x0, 15, 0};
  start.velocity = {v, 0, 0};
  end.position = {x0 + v * seconds, 15, 0};
  end.velocity = start.velocity;
  return planner::QuinticSpline<3>::minimum_jerk(start, end, {}, {seconds});
}

TEST(TrajectoryEvaluation, CruisingOnTheFlatAndUpATenDegreeSlope) {
  const auto flat = ground([](double, double) { return 0.0; });
  const terrain::SurfaceMapper flat_mapper(flat);
  const power::PowerConfig power;
  const auto on_flat = planner::evaluate_trajectory(cruise(5, 0.5, 10), flat_mapper, power, 100.0);
  ASSERT_EQ(on_flat.samples.size(), 1001u);  // 10 s at 100 Hz, both ends
  for (const auto& s : on_flat.samples) ASSERT_NEAR(s.p_cons_w, 123.625, 1e-6);  // 100 + (36 + 10 + 1.25) 0.5
  EXPECT_NEAR(on_flat.profile.peak_consumed_w, 123.625, 1e-6);
  EXPECT_NEAR(on_flat.profile.energy_consumed_wh, 123.625 * 10 / 3600, 1e-9);

  const double pitch = 10 * M_PI / 180;
  const auto slope = ground([&](double x, double) { return std::tan(pitch) * x; });
  const terrain::SurfaceMapper slope_mapper(slope);
  // Body speed 0.5 m/s up the slope: P_cons = 144.7233 W (worked by hand in rtgnav_power's tests).
  const auto climbing = planner::evaluate_trajectory(cruise(5, 0.5 * std::cos(pitch), 10), slope_mapper, power);
  EXPECT_NEAR(climbing.profile.peak_consumed_w, 144.7233, 1e-3);
  EXPECT_NEAR(climbing.samples[500].phi_rad, pitch, 1e-6);
  EXPECT_NEAR(climbing.samples[500].v_body_m_s, 0.5, 1e-6);  // heights are float32
}

TEST(TrajectoryEvaluation, CsvHasTheExactHeaderAndOneRowPerSample) {
  const auto flat = ground([](double, double) { return 0.0; });
  const auto evaluation = planner::evaluate_trajectory(cruise(5, 0.5, 1), terrain::SurfaceMapper(flat), {});
  std::ostringstream csv;
  planner::write_csv(csv, evaluation.samples);
  std::istringstream lines(csv.str());
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header, "t,x,y,psi,v_B,a_B,omega,omegadot,phi,xi,P_lin,P_rot,P_res,P_cons");
  size_t rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 13);
  }
  EXPECT_EQ(rows, evaluation.samples.size());
}

TEST(PowerLimitedSpeed, HighestSteadySpeedWithinTheCap) {
  const power::RoverParameters rover;
  EXPECT_DOUBLE_EQ(planner::power_limited_speed(rover, 0.0, 200.0), rover.limits.v_max_m_s) << "161 W at 1 m/s";
  for (double pitch_deg : {0.0, 5.0, 10.0, 20.0}) {
    const double phi = pitch_deg * M_PI / 180;
    const double v = planner::power_limited_speed(rover, phi, 140.0);
    ASSERT_GT(v, 0.0);
    ASSERT_LT(v, rover.limits.v_max_m_s);
    // At v* the model draws exactly the cap: 100 + m g sin(phi) v + (C0 + C1 v + C2 v^2) v = 140.
    const double consumed = 100 + 150 * 1.62 * std::sin(phi) * v + (36 + 20 * v + 5 * v * v) * v;
    EXPECT_NEAR(consumed, 140.0, 1e-6) << pitch_deg << " deg";
  }
  EXPECT_DOUBLE_EQ(planner::power_limited_speed(rover, 0.0, 90.0), 0.0) << "the base load alone exceeds 90 W";
}

TEST(PowerLimitedSpeed, MinimumTimeOverAPath) {
  const auto flat = ground([](double, double) { return 0.0; });
  power::PowerConfig power;  // 200 W: v_max everywhere on the flat
  EXPECT_NEAR(planner::power_limited_minimum_time({{2, 2}, {12, 2}, {12, 7}}, terrain::SurfaceMapper(flat), power),
              15.0, 1e-9);
  power.sources.limit_w = 80.0;  // below the base load
  EXPECT_TRUE(std::isinf(planner::power_limited_minimum_time({{2, 2}, {12, 2}}, terrain::SurfaceMapper(flat), power)));
}

}  // namespace
