// The planner's front end (A* with energy and risk) and its trajectory representation
// (minimum-jerk piecewise quintics).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "rtgnav_planner/corridor_check.hpp"
#include "rtgnav_planner/distance_field.hpp"
#include "rtgnav_planner/path_search.hpp"
#include "rtgnav_planner/quintic_spline.hpp"

using namespace rtgnav;
using planner::BoundaryState;
using planner::QuinticSpline;

namespace {

TEST(QuinticSpline, RestToRestSinglePieceIsTheClassicMinimumJerkCurve) {
  BoundaryState<2> start, end;
  end.position = {4.0, -2.0};
  const auto spline = QuinticSpline<2>::minimum_jerk(start, end, {}, {2.0});
  for (double t = 0; t <= 2.0; t += 0.1) {
    const double s = t / 2.0;
    const Eigen::Vector2d expected = end.position * (10 * s * s * s - 15 * s * s * s * s + 6 * std::pow(s, 5));
    EXPECT_LT((spline.position(t) - expected).norm(), 1e-12) << t;
  }
}

TEST(QuinticSpline, MeetsBoundaryStatesAndWaypointsContinuousToTheFourthDerivative) {
  BoundaryState<3> start, end;
  start.position = {0, 0, 0.1};
  start.velocity = {0.3, 0.1, 0};
  start.acceleration = {0.05, -0.02, 0.01};
  end.position = {10, 4, 1.2};
  end.velocity = {0.2, 0, 0};
  const std::vector<Eigen::Vector3d> waypoints = {{2, 1, 0.3}, {5, 3, 0.5}, {8, 3.5, 1.0}};
  const std::vector<double> durations = {3.0, 4.0, 3.5, 2.5};
  const auto spline = QuinticSpline<3>::minimum_jerk(start, end, waypoints, durations);
  EXPECT_LT((spline.position(0) - start.position).norm(), 1e-10);
  EXPECT_LT((spline.velocity(0) - start.velocity).norm(), 1e-10);
  EXPECT_LT((spline.acceleration(0) - start.acceleration).norm(), 1e-10);
  const double T = spline.duration();
  EXPECT_DOUBLE_EQ(T, 13.0);
  EXPECT_LT((spline.position(T) - end.position).norm(), 1e-10);
  EXPECT_LT((spline.velocity(T) - end.velocity).norm(), 1e-10);
  EXPECT_LT((spline.acceleration(T) - end.acceleration).norm(), 1e-10);
  double joint = 0;
  for (size_t j = 0; j + 1 < durations.size(); ++j) {
    joint += durations[j];
    EXPECT_LT((spline.position(joint) - waypoints[j]).norm(), 1e-10) << "waypoint " << j;
    for (int order = 0; order <= 4; ++order) {
      // Just before and after the joint, the same value: continuous in this derivative.
      const double h = 1e-7;
      const double gap = (spline.derivative(joint - h, order) - spline.derivative(joint + h, order)).norm();
      EXPECT_LT(gap, 1e-4) << "joint " << j << " derivative " << order;
    }
  }
}

TEST(QuinticSpline, JerkCostIsTheIntegralOfSquaredJerk) {
  BoundaryState<2> start, end;
  end.position = {6, 2};
  end.velocity = {0.5, 0};
  const auto spline = QuinticSpline<2>::minimum_jerk(start, end, {{2, 2}, {4, 1}}, {2.0, 3.0, 2.5});
  // Simpson's rule with many panels on each piece (jerk^2 is a quartic: exact up to rounding).
  double numeric = 0, begin = 0;
  for (double T : spline.durations()) {
    const int panels = 100;
    const double h = T / panels;
    for (int k = 0; k <= panels; ++k) {
      const double weight = (k == 0 || k == panels) ? 1 : (k % 2 ? 4 : 2);
      // Sample just inside the piece so a joint belongs to the piece being integrated.
      const double t = begin + std::clamp(k * h, 1e-12, T - 1e-12);
      numeric += weight * spline.jerk(t).squaredNorm() * h / 3;
    }
    begin += T;
  }
  EXPECT_NEAR(spline.jerk_cost(), numeric, 1e-6 * numeric);
}

// The jerk cost as a function of the free variables (inner waypoints and durations),
// differentiated through the system's adjoint, against central differences.
TEST(MinimumJerkSystem, AdjointGradientMatchesCentralDifferences) {
  planner::BoundaryState<2> start, end;
  start.velocity = {0.4, 0.1};
  end.position = {9, 3};
  end.acceleration = {0.0, -0.05};
  std::vector<Eigen::Vector2d> waypoints = {{2, 1.5}, {5, 1}, {7, 2.5}};
  std::vector<double> durations = {3.0, 2.5, 3.5, 2.0};
  auto cost = [&](const std::vector<Eigen::Vector2d>& q, const std::vector<double>& T) {
    return QuinticSpline<2>::minimum_jerk(start, end, q, T).jerk_cost();
  };
  const planner::MinimumJerkSystem<2> system(start, end, waypoints, durations);
  std::vector<QuinticSpline<2>::Coefficients> dc;
  std::vector<double> dT_explicit, dT;
  system.spline().jerk_cost_gradient(&dc, &dT_explicit);
  std::vector<Eigen::Vector2d> dq;
  system.backpropagate(dc, &dq, &dT);
  const double h = 1e-6;
  for (size_t j = 0; j < waypoints.size(); ++j) {
    for (int d = 0; d < 2; ++d) {
      auto plus = waypoints, minus = waypoints;
      plus[j][d] += h;
      minus[j][d] -= h;
      const double numeric = (cost(plus, durations) - cost(minus, durations)) / (2 * h);
      EXPECT_NEAR(dq[j][d], numeric, 1e-5 * std::max(1.0, std::abs(numeric))) << "waypoint " << j << " dim " << d;
    }
  }
  for (size_t i = 0; i < durations.size(); ++i) {
    auto plus = durations, minus = durations;
    plus[i] += h;
    minus[i] -= h;
    const double numeric = (cost(waypoints, plus) - cost(waypoints, minus)) / (2 * h);
    const double analytic = dT[i] + dT_explicit[i];
    EXPECT_NEAR(analytic, numeric, 1e-5 * std::max(1.0, std::abs(numeric))) << "duration " << i;
  }
}

TEST(QuinticSpline, BadDurationsAreErrors) {
  BoundaryState<1> start, end;
  EXPECT_THROW(QuinticSpline<1>::minimum_jerk(start, end, {}, {0.0}), std::invalid_argument);
  EXPECT_THROW(QuinticSpline<1>::minimum_jerk(start, end, {}, {1.0, 2.0}), std::invalid_argument);
}

TEST(QuinticSpline, RestsAndAppendsAtTheEnd) {
  BoundaryState<2> start, end;
  end.position = {3.0, 1.0};
  auto spline = QuinticSpline<2>::minimum_jerk(start, end, {}, {2.0});
  spline.append(QuinticSpline<2>::at_rest(end.position, 5.0));
  BoundaryState<2> back;
  back.position = end.position;
  spline.append(QuinticSpline<2>::minimum_jerk(back, start, {}, {2.0}));
  ASSERT_EQ(spline.pieces(), 3u);
  EXPECT_DOUBLE_EQ(spline.duration(), 9.0);
  for (double t : {2.0, 3.0, 6.99}) {
    EXPECT_LT((spline.position(t) - end.position).norm(), 1e-9) << t;
    EXPECT_LT(spline.velocity(t).norm(), 1e-9) << t;
  }
  EXPECT_LT(spline.position(9.0).norm(), 1e-9) << "back at the start";
  EXPECT_NEAR(spline.jerk_cost(), 2 * QuinticSpline<2>::minimum_jerk(start, end, {}, {2.0}).jerk_cost(), 1e-9)
      << "a rest has no jerk";
  EXPECT_THROW(spline.append(QuinticSpline<2>::at_rest({1.0, 1.0}, 1.0)), std::invalid_argument) << "a jump";
  EXPECT_THROW(QuinticSpline<2>::at_rest({0.0, 0.0}, 0.0), std::invalid_argument);
  // Rebuilt from its pieces (as a received message is), it is the same curve.
  std::vector<QuinticSpline<2>::Coefficients> pieces;
  for (size_t i = 0; i < spline.pieces(); ++i) pieces.push_back(spline.coefficients(i));
  const auto rebuilt = QuinticSpline<2>::from_pieces(spline.durations(), pieces);
  for (double t = 0; t <= 9.0; t += 0.25) EXPECT_EQ(rebuilt.position(t), spline.position(t)) << t;
  EXPECT_THROW(QuinticSpline<2>::from_pieces({1.0}, {}), std::invalid_argument);
  EXPECT_THROW(QuinticSpline<2>::from_pieces({-1.0}, {pieces[0]}), std::invalid_argument);
  pieces[0](2, 1) = NAN;
  EXPECT_THROW(QuinticSpline<2>::from_pieces({1.0}, {pieces[0]}), std::invalid_argument);
}

terrain::TerrainGrid field(const std::function<double(double, double)>& height,
                           const std::function<float(double, double)>& traversable) {
  terrain::TerrainGrid map = terrain::TerrainGrid::covering({0, 0}, {30, 30}, 0.2);
  terrain::Layer& t = map.add_layer("traversability", 1.0f);
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      const Eigen::Vector2d p = map.node_position(col, row);
      map.height_at_node(col, row) = float(height(p.x(), p.y()));
      t(Eigen::Index(row), Eigen::Index(col)) = traversable(p.x(), p.y());
    }
  }
  return map;
}

const auto flat = [](double, double) { return 0.0; };
const auto open_field = [](double, double) { return 1.0f; };

TEST(PathSearch, StraightAcrossOpenFlatGround) {
  const auto map = field(flat, open_field);
  const auto path = planner::search_path(map, {}, {2, 2}, {26, 20});
  const double straight = std::hypot(24, 18);
  EXPECT_GE(path.length_m, straight - 1e-9);
  EXPECT_LT(path.length_m, straight * 1.09) << "8-connected grid: at most ~8 % longer";
  EXPECT_EQ(path.points.front(), Eigen::Vector2d(2, 2));
  EXPECT_EQ(path.points.back(), Eigen::Vector2d(26, 20));
}

TEST(PathSearch, GoesAroundAHillWhenTheDetourIsCheap) {
  // A 3 m hill of radius 5 m between start and goal.
  const auto hill = [](double x, double y) { return 3.0 * std::max(0.0, 1 - std::hypot(x - 15, y - 15) / 5); };
  const auto map = field(hill, open_field);
  const auto energy_aware = planner::search_path(map, {}, {3, 15}, {27, 15});
  planner::PathSearchConfig shortest;
  shortest.energy_weight = 0;
  const auto distance_only = planner::search_path(map, {}, {3, 15}, {27, 15}, shortest);
  EXPECT_GT(distance_only.climb_m, 2.5) << "straight over the top";
  EXPECT_LT(energy_aware.climb_m, 0.5) << "around it";
  EXPECT_LT(energy_aware.length_m, distance_only.length_m * 1.25) << "for a modest detour";
}

TEST(PathSearch, ErrorsNameTheCause) {
  // A wall at x = 15 with no gap.
  const auto walled = field(flat, [](double x, double) { return std::abs(x - 15) < 0.3 ? 0.0f : 1.0f; });
  auto expect_error = [&](const terrain::TerrainGrid& map, Eigen::Vector2d start, Eigen::Vector2d goal,
                          const std::string& fragment) {
    try {
      planner::search_path(map, {}, start, goal);
      FAIL() << "expected: " << fragment;
    } catch (const planner::PlanningError& error) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  };
  expect_error(walled, {5, 5}, {25, 5}, "is unreachable");
  expect_error(walled, {5, 5}, {15, 5}, "is in an obstacle");
  expect_error(walled, {5, 5}, {45, 5}, "is off the map");
  expect_error(terrain::TerrainGrid::covering({0, 0}, {5, 5}, 1.0), {1, 1}, {2, 2}, "the terrain map is empty");
}

// A rover standing nearer a rock than the inflation (a rock seen late) drives out of the
// band; elsewhere the band stays blocked.
TEST(PathSearch, ARoverInsideTheInflatedBandDrivesOutOfIt) {
  const Eigen::Vector2d rock(10, 10);
  const auto map = field(flat, [&](double x, double y) { return (Eigen::Vector2d(x, y) - rock).norm() < 0.5 ? 0.0f : 1.0f; });
  const auto clearance = planner::clearance_map(map);
  const Eigen::Vector2d start(10, 11.1);  // ~0.7 m from the rock's edge: inside the 1 m band
  ASSERT_LT(clearance.height(start.x(), start.y()), 1.0);
  const auto path = planner::search_path(map, {}, start, {25, 25}, {}, &clearance);
  EXPECT_EQ(path.points.front(), start);
  for (size_t i = 1; i < path.points.size(); ++i) {
    const double from_start = (path.points[i] - start).norm(), clear = clearance.height(path.points[i].x(), path.points[i].y());
    EXPECT_TRUE(clear >= 1.0 - 1e-6 || from_start <= 1.0 + 1e-9)
        << "point " << i << " in the band " << from_start << " m from the start";
  }
  // Past the start's disc the band blocks: a goal the rover would reach only through it.
  try {
    planner::search_path(map, {}, {25, 25}, {10, 11.1}, {}, &clearance);
    FAIL() << "a goal inside the band";
  } catch (const planner::PlanningError& error) {
    EXPECT_NE(std::string(error.what()).find("the rover does not fit there"), std::string::npos) << error.what();
  }
}

TEST(ClearanceMap, EuclideanDistanceToTheNearestObstacle) {
  terrain::TerrainGrid map = terrain::TerrainGrid::covering({0, 0}, {10, 10}, 0.1);
  terrain::Layer& t = map.add_layer("traversability", 1.0f);
  t(50, 50) = 0.0f;  // one obstacle cell at (5, 5)
  const auto clearance = planner::clearance_map(map, 20.0);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(5, 5), Eigen::Vector2d(8, 9), Eigen::Vector2d(0.3, 6.1), Eigen::Vector2d(9.9, 0.2)}) {
    EXPECT_NEAR(clearance.height(p.x(), p.y()), (p - Eigen::Vector2d(5, 5)).norm(), 1e-5) << p.transpose();
  }
  const auto sample = clearance.sample(7.05, 5.05);
  EXPECT_NEAR(sample.dh_dx, 1.0, 0.05) << "the distance grows away from the obstacle";
  terrain::TerrainGrid open = terrain::TerrainGrid::covering({0, 0}, {5, 5}, 0.5);
  open.add_layer("traversability", 1.0f);
  EXPECT_FLOAT_EQ(planner::clearance_map(open, 3.0).height(2, 2), 3.0f) << "no obstacle: the cap";
}

TEST(CorridorCheck, OnlyAnObstacleThatCameCloserBlocks) {
  // A straight drive along y = 5 from x = 1 to x = 19, past a rock 0.8 m off the line at
  // x = 6: inside the 1 m half width, but already there when the trajectory was planned.
  BoundaryState<3> start, end;
  start.position = {1.0, 5.0, 0.0};
  end.position = {19.0, 5.0, 0.0};
  const auto drive = QuinticSpline<3>::minimum_jerk(start, end, {}, {20.0});
  terrain::TerrainGrid planned = terrain::TerrainGrid::covering({0, 0}, {20, 10}, 0.1);
  planned.add_layer("traversability", 1.0f)(58, 60) = 0.0f;  // (6.0, 5.8)
  const auto planned_clearance = planner::clearance_map(planned);
  EXPECT_FALSE(planner::first_newly_blocked(drive, 0, planned_clearance, planned_clearance, 1.0, 0.1))
      << "the same map again: no replan";
  // A new rock 0.3 m off the line at x = 12 blocks; the old one still does not.
  terrain::TerrainGrid seen = planned;
  seen.layer("traversability")(53, 120) = 0.0f;  // (12.0, 5.3)
  const auto blocked = planner::first_newly_blocked(drive, 0, planner::clearance_map(seen), planned_clearance, 1.0, 0.1);
  ASSERT_TRUE(blocked);
  EXPECT_NEAR(blocked->position_m.x(), 12.0, 1.0);
  EXPECT_LT(blocked->clearance_m, 1.0);
  EXPECT_GT(blocked->planned_clearance_m, blocked->clearance_m + 0.1);
  // Past the new rock already: nothing ahead blocks.
  EXPECT_FALSE(planner::first_newly_blocked(drive, 16.0, planner::clearance_map(seen), planned_clearance, 1.0, 0.1));
}

TEST(PathSearch, ResampledWaypointsAreEvenlySpaced) {
  const std::vector<Eigen::Vector2d> polyline = {{0, 0}, {3, 0}, {3, 4}};
  const auto points = planner::resample_path(polyline, 1.0);
  ASSERT_EQ(points.size(), 8u);  // 7 m of polyline: start, 6 inner points, goal
  for (size_t i = 1; i < points.size(); ++i) EXPECT_NEAR((points[i] - points[i - 1]).norm(), 1.0, 0.3);
  EXPECT_EQ(points.back(), Eigen::Vector2d(3, 4));
}

}  // namespace
