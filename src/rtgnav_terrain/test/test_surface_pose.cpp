// The SE(2) -> SE(3) mapping: planes of known slope at several headings, and every
// gradient against central differences on rough ground.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "rtgnav_terrain/surface_pose.hpp"

using namespace rtgnav::terrain;

namespace {

TerrainGrid grid_from(const std::function<double(double, double)>& height, double resolution = 0.1) {
  TerrainGrid grid = TerrainGrid::covering({0, 0}, {20, 20}, resolution);
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      const Eigen::Vector2d p = grid.node_position(col, row);
      grid.height_at_node(col, row) = static_cast<float>(height(p.x(), p.y()));
    }
  }
  return grid;
}

TEST(SurfacePose, PlaneOfKnownSlopeAtSeveralHeadings) {
  const double a = 0.2, b = -0.1;  // h = a x + b y: |grad| = 0.2236, attitude atan(0.2236) = 12.60 deg
  const TerrainGrid grid = grid_from([&](double x, double y) { return 1.0 + a * x + b * y; });
  const SurfaceMapper mapper(grid);
  for (double psi : {0.0, 0.5, M_PI / 2, 2.0, M_PI, -1.0}) {
    const SurfacePose p = mapper.pose(10.0, 10.0, psi);
    const double along = a * std::cos(psi) + b * std::sin(psi);    // slope along the heading
    const double across = -a * std::sin(psi) + b * std::cos(psi);  // to the left
    EXPECT_NEAR(p.height_m, 1.0 + a * 10 + b * 10, 1e-5) << psi;
    EXPECT_NEAR(p.pitch_rad, std::atan(along), 1e-6) << psi;
    EXPECT_NEAR(p.roll_rad, std::atan(across / std::sqrt(1 + along * along)), 1e-6) << psi;
    EXPECT_NEAR(p.attitude_rad, std::atan(std::hypot(a, b)), 1e-6) << psi;
    const Eigen::Vector3d normal = Eigen::Vector3d(-a, -b, 1).normalized();
    EXPECT_LT((p.normal - normal).norm(), 1e-6) << psi;
    // The orientation maps body z to the normal and body x along the heading.
    EXPECT_LT((p.orientation * Eigen::Vector3d::UnitZ() - normal).norm(), 1e-6) << psi;
    const Eigen::Vector3d x_axis = p.orientation * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(std::atan2(x_axis.y(), x_axis.x()), std::remainder(psi, 2 * M_PI), 1e-6) << psi;
    // ... and back: heading, pitch and attitude from the orientation alone (odometry).
    const BodyAngles angles = body_angles(p.orientation);
    EXPECT_NEAR(angles.yaw_rad, std::remainder(psi, 2 * M_PI), 1e-9) << psi;
    EXPECT_NEAR(angles.pitch_rad, p.pitch_rad, 1e-9) << psi;
    EXPECT_NEAR(angles.attitude_rad, p.attitude_rad, 1e-9) << psi;
    const SurfaceRisk r = mapper.risk(10.0, 10.0, psi);
    EXPECT_NEAR(r.roughness_m, 0.0, 1e-5);
    EXPECT_NEAR(r.step_m, 0.0, 1e-5);
  }
}

TEST(SurfacePose, FlatGroundIsLevel) {
  const TerrainGrid grid = grid_from([](double, double) { return 0.5; });
  const SurfacePose p = SurfaceMapper(grid).pose(5, 5, 1.0);
  EXPECT_NEAR(p.attitude_rad, 0.0, 1e-12);
  EXPECT_LT(p.d_attitude.norm(), 1e-9);
  EXPECT_NEAR(p.height_m, 0.5, 1e-7);
}

// Rough ground: sums of sines (not the generator: an independent, smooth surface).
double rough(double x, double y) {
  return 0.3 * std::sin(0.7 * x + 0.2) * std::cos(0.5 * y) + 0.05 * std::sin(3.1 * x - 2.3 * y) + 0.1 * x;
}

void expect_gradient(const std::function<double(const Eigen::Vector3d&)>& value, const Eigen::Vector3d& gradient,
                     const Eigen::Vector3d& at, const std::string& what) {
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6;
    Eigen::Vector3d plus = at, minus = at;
    plus[k] += h;
    minus[k] -= h;
    const double numeric = (value(plus) - value(minus)) / (2 * h);
    EXPECT_LT(std::abs(gradient[k] - numeric) / std::max(1.0, std::abs(numeric)), 1e-5)
        << what << " d/d" << "xyp"[k] << " at " << at.transpose() << ": analytic " << gradient[k] << " numeric "
        << numeric;
  }
}

// The bilinear surface has kinks on cell edges: a central difference straddling one
// measures the mean of two slopes. Poses whose footprint samples lie that close to an edge
// are skipped.
bool clear_of_cell_edges(const SurfaceMapper& mapper, const Eigen::Vector3d& at, double resolution) {
  const auto& f = mapper.footprint();
  for (int i = 0; i < f.samples_along; ++i) {
    for (int j = 0; j < f.samples_across; ++j) {
      const double u = f.length_m * (double(i) / (f.samples_along - 1) - 0.5);
      const double w = f.width_m * (double(j) / (f.samples_across - 1) - 0.5);
      for (double coordinate : {at.x() + u * std::cos(at.z()) - w * std::sin(at.z()),
                                at.y() + u * std::sin(at.z()) + w * std::cos(at.z())}) {
        const double fraction = coordinate / resolution - std::floor(coordinate / resolution);
        if (fraction < 1e-4 || fraction > 1 - 1e-4) return false;
      }
    }
  }
  return true;
}

TEST(SurfacePose, GradientsMatchCentralDifferences) {
  const TerrainGrid grid = grid_from(rough, 0.05);
  const SurfaceMapper mapper(grid);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> position(3.0, 17.0), heading(-M_PI, M_PI);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d at(position(rng), position(rng), heading(rng));
    if (!clear_of_cell_edges(mapper, at, grid.resolution_m())) continue;
    const SurfacePose p = mapper.pose(at.x(), at.y(), at.z());
    auto pose_at = [&](const Eigen::Vector3d& q) { return mapper.pose(q.x(), q.y(), q.z()); };
    expect_gradient([&](const Eigen::Vector3d& q) { return pose_at(q).height_m; }, p.d_height, at, "height");
    expect_gradient([&](const Eigen::Vector3d& q) { return pose_at(q).pitch_rad; }, p.d_pitch, at, "pitch");
    expect_gradient([&](const Eigen::Vector3d& q) { return pose_at(q).roll_rad; }, p.d_roll, at, "roll");
    expect_gradient([&](const Eigen::Vector3d& q) { return pose_at(q).attitude_rad; }, p.d_attitude, at, "attitude");
    for (int i = 0; i < 3; ++i) {
      expect_gradient([&](const Eigen::Vector3d& q) { return pose_at(q).normal[i]; }, p.d_normal.row(i).transpose(),
                      at, "normal[" + std::to_string(i) + "]");
    }
    const SurfaceRisk r = mapper.risk(at.x(), at.y(), at.z());
    auto risk_at = [&](const Eigen::Vector3d& q) { return mapper.risk(q.x(), q.y(), q.z()); };
    expect_gradient([&](const Eigen::Vector3d& q) { return risk_at(q).slope_rad; }, r.d_slope, at, "slope");
    expect_gradient([&](const Eigen::Vector3d& q) { return risk_at(q).roughness_m; }, r.d_roughness, at, "roughness");
    expect_gradient([&](const Eigen::Vector3d& q) { return risk_at(q).step_m; }, r.d_step, at, "step");
  }
}

TEST(SurfacePose, StepUnderTheFootprintIsMeasured) {
  // A 0.2 m ledge across x = 10: with the rover straddling it, the plane cannot fit both levels.
  const TerrainGrid grid = grid_from([](double x, double) { return x < 10.0 ? 0.0 : 0.2; }, 0.02);
  const SurfaceRisk r = SurfaceMapper(grid).risk(10.01, 10.0, 0.0);
  EXPECT_GT(r.step_m, 0.1);
  EXPECT_GT(r.roughness_m, 0.02);
  EXPECT_LT(SurfaceMapper(grid).risk(5.0, 10.0, 0.0).step_m, 1e-6);
}

TEST(SurfacePose, PoseAndRiskFromOneFitEqualEachAlone) {
  const TerrainGrid grid = grid_from([](double x, double y) { return 0.1 * x + 0.3 * std::sin(0.7 * x) * std::cos(0.5 * y); });
  const SurfaceMapper mapper(grid);
  for (const double psi : {-2.0, 0.0, 0.7}) {
    const auto [pose, risk] = mapper.pose_and_risk(8.3, 11.1, psi);
    const SurfacePose pose_alone = mapper.pose(8.3, 11.1, psi);
    const SurfaceRisk risk_alone = mapper.risk(8.3, 11.1, psi);
    EXPECT_EQ(pose.pitch_rad, pose_alone.pitch_rad);
    EXPECT_EQ(pose.attitude_rad, pose_alone.attitude_rad);
    EXPECT_EQ(pose.d_pitch, pose_alone.d_pitch);
    EXPECT_EQ(pose.normal, pose_alone.normal);
    EXPECT_EQ(risk.step_m, risk_alone.step_m);
    EXPECT_EQ(risk.roughness_m, risk_alone.roughness_m);
    EXPECT_EQ(risk.d_slope, risk_alone.d_slope);
    EXPECT_GT(risk.roughness_m, 0.0);  // the check compares something
  }
}

}  // namespace
