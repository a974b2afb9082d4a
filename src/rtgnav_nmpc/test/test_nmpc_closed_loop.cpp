// The NMPC in closed loop with rtgnav_sim's rover kinematics alone (no DDS): a figure-eight
// on the flat, a curved climb planned by rtgnav_planner, the power-aware mode against a
// 10 % resistance mismatch, and what happens when solves fail or inputs are bad.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_nmpc/nmpc_controller.hpp"
#include "rtgnav_planner/ipopt_clock.hpp"
#include "rtgnav_planner/mumps_memory_save.hpp"
#include "rtgnav_planner/planner.hpp"
#include "rtgnav_power/motion_power.hpp"
#include "rtgnav_sim/rover_kinematics.hpp"

using namespace rtgnav;

namespace {

// A figure-eight (lemniscate of Gerono) x = A sin(theta), y = A/2 sin(2 theta), its phase
// ramping up from rest over ramp_s so the rover can start on it.
class FigureEight : public nmpc::TrackingReference {
 public:
  FigureEight(double amplitude_m, double period_s, double ramp_s)
      : A_(amplitude_m), rate_(2 * M_PI / period_s), ramp_s_(ramp_s), duration_s_(ramp_s + period_s) {}
  double duration_s() const override { return duration_s_; }
  nmpc::ReferencePoint at(double t) const override {
    t = std::clamp(t, 0.0, duration_s_);
    double theta, theta_dot;
    if (t < ramp_s_) {
      theta = 0.5 * rate_ * (t - ramp_s_ / M_PI * std::sin(M_PI * t / ramp_s_));
      theta_dot = 0.5 * rate_ * (1 - std::cos(M_PI * t / ramp_s_));
    } else {
      theta = 0.5 * rate_ * ramp_s_ + rate_ * (t - ramp_s_);
      theta_dot = rate_;
    }
    if (t >= duration_s_) theta_dot = 0;
    const Eigen::Vector2d tangent(A_ * std::cos(theta), A_ * std::cos(2 * theta));        // d(x, y)/dtheta
    const Eigen::Vector2d bend(-A_ * std::sin(theta), -2 * A_ * std::sin(2 * theta));     // d2(x, y)/dtheta2
    nmpc::ReferencePoint p;
    p.pose = {A_ * std::sin(theta), 0.5 * A_ * std::sin(2 * theta), std::atan2(tangent.y(), tangent.x())};
    p.v_m_s = tangent.norm() * theta_dot;
    p.omega_rad_s = (tangent.x() * bend.y() - tangent.y() * bend.x()) / tangent.squaredNorm() * theta_dot;
    return p;
  }

 private:
  double A_, rate_, ramp_s_, duration_s_;
};

terrain::TerrainGrid ground(double slope_x, double size_m = 50) {
  terrain::TerrainGrid map = terrain::TerrainGrid::covering({-size_m / 2, -size_m / 2}, {size_m, size_m}, 0.1);
  map.add_layer("traversability", 1.0f);
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) map.height_at_node(col, row) = float(slope_x * map.node_position(col, row).x());
  }
  return map;
}

struct ClosedLoop {
  double rms_lateral_m = 0, rms_speed_m_s = 0, peak_true_w = 0, peak_time_s = 0, max_bias_w = 0;
  int steps = 0, solved = 0, fallbacks = 0, stops = 0;
  nmpc::CommandSource last_source = nmpc::CommandSource::SafeStop;
  double last_speed_m_s = -1;
  double max_solve_ms = 0;
};

// Runs the controller against the kinematics at its control rate for the reference's
// duration (plus settle_s). The power the rover truly draws is `truth`'s model at the
// kinematics' state; in the power-aware mode it is fed back as the measurement.
ClosedLoop run(nmpc::NmpcController& controller, const nmpc::TrackingReference& reference,
               const terrain::SurfaceMapper& mapper, const power::RoverParameters& truth, double settle_s = 2.0) {
  const auto& config = controller.config().nmpc;
  sim::KinematicsLimits limits;
  limits.v_max_m_s = 1.0;
  limits.omega_max_rad_s = config.omega_max_rad_s;
  limits.a_max_m_s2 = config.a_max_m_s2;
  limits.omegadot_max_rad_s2 = config.omegadot_max_rad_s2;
  const nmpc::ReferencePoint start = reference.at(0);
  sim::RoverKinematics rover(mapper, limits, start.pose.x(), start.pose.y(), start.pose.z());
  ClosedLoop result;
  double lateral2 = 0, speed2 = 0;
  const double dt = config.dt_s;
  for (double t = 0; t < reference.duration_s() + settle_s; t += dt) {
    const auto& s = rover.state();
    const nmpc::ControlOutput out = controller.step({s.x_m, s.y_m, s.psi_rad}, reference, t, nmpc::angles_on(mapper));
    rover.command(out.v_body_m_s, out.omega_body_rad_s, rover.time_s());
    rover.step_to(rover.time_s() + dt);
    ++result.steps;
    result.solved += out.source == nmpc::CommandSource::Solved;
    result.fallbacks += out.source == nmpc::CommandSource::Fallback;
    result.stops += out.source == nmpc::CommandSource::SafeStop;
    if (!out.warning.empty()) std::printf("t = %.2f s: %s\n", t, out.warning.c_str());
    result.max_solve_ms = std::max(result.max_solve_ms, out.solve_time_ms);
    result.last_source = out.source;
    result.last_speed_m_s = out.v_body_m_s;
    // Errors after the step, against the reference at the same time.
    const auto& after = rover.state();
    const nmpc::ReferencePoint r = reference.at(t + dt);
    const Eigen::Vector2d e(after.x_m - r.pose.x(), after.y_m - r.pose.y());
    const double lateral = -std::sin(r.pose.z()) * e.x() + std::cos(r.pose.z()) * e.y();
    lateral2 += lateral * lateral;
    // The kinematics report the mean speed over the step: against the reference's mid-step speed.
    speed2 += std::pow(after.v_projected_m_s - reference.at(t + 0.5 * dt).v_m_s, 2);
    const power::MotionState state = rover.motion_state();
    const double true_w = power::motion_power(truth, state).consumed.value_w;
    if (true_w > result.peak_true_w) result.peak_time_s = t;
    result.peak_true_w = std::max(result.peak_true_w, true_w);
    result.max_bias_w = std::max(result.max_bias_w, controller.power_bias_w());
    controller.add_power_measurement(true_w, state, rover.time_s());
  }
  result.rms_lateral_m = std::sqrt(lateral2 / result.steps);
  result.rms_speed_m_s = std::sqrt(speed2 / result.steps);
  std::printf("closed loop: %d steps, rms lateral %.4f m, rms speed %.4f m/s, peak %.2f W at %.2f s, %d solved, %d fallbacks, "
              "%d stops, slowest solve %.1f ms\n",
              result.steps, result.rms_lateral_m, result.rms_speed_m_s, result.peak_true_w, result.peak_time_s, result.solved,
              result.fallbacks, result.stops, result.max_solve_ms);
  return result;
}

nmpc::ControllerConfig generous_deadline() {
  nmpc::ControllerConfig config;
  config.deadline_s = 1.0;  // tests check behaviour, not timing (the benchmark does)
  config.cold_deadline_s = 5.0;  // the first, cold solve: over 1 s under AddressSanitizer (a clean CI run)
  return config;
}

TEST(NmpcClosedLoop, TracksAFigureEight) {
  const terrain::TerrainGrid map = ground(0.0);
  const terrain::SurfaceMapper mapper(map);
  nmpc::NmpcController controller(generous_deadline());
  const FigureEight eight(3.0, 40.0, 8.0);
  const ClosedLoop loop = run(controller, eight, mapper, power::RoverParameters{});
  EXPECT_LT(loop.rms_lateral_m, 0.05);
  EXPECT_LT(loop.rms_speed_m_s, 0.03);
  EXPECT_EQ(loop.fallbacks, 0);
  EXPECT_EQ(loop.stops, 0);
  EXPECT_EQ(loop.last_source, nmpc::CommandSource::Arrived) << "stopped at the goal";
  EXPECT_EQ(loop.last_speed_m_s, 0.0);
}

TEST(NmpcClosedLoop, TracksACurvedClimbFromThePlanner) {
  const terrain::TerrainGrid map = ground(std::tan(8 * M_PI / 180));
  const terrain::SurfaceMapper mapper(map);
  const power::PowerConfig power;
  planner::PlanRequest request;
  request.start_pose = {-15, -8, 0};
  request.goal_pose = {10, 6, 0.6};
  const planner::Plan plan = planner::plan_trajectory(map, mapper, power, request, planner::PlannerMode::Energy);
  const nmpc::SplineReference reference(plan.trajectory);
  nmpc::NmpcController controller(generous_deadline());
  const ClosedLoop loop = run(controller, reference, mapper, power.rover);
  EXPECT_LT(loop.rms_lateral_m, 0.05);
  EXPECT_LT(loop.rms_speed_m_s, 0.03);
  EXPECT_EQ(loop.fallbacks, 0);
  EXPECT_EQ(loop.stops, 0);
}

// The paper's mode tracks the planned power profile and goes over the cap when the world
// resists 10 % more than the model says; the power-aware mode, fed the measured power,
// holds the closed loop's peak at the cap.
TEST(NmpcClosedLoop, PowerAwareModeHoldsTheCapUnderAResistanceMismatch) {
  const terrain::TerrainGrid map = ground(std::tan(10 * M_PI / 180));
  const terrain::SurfaceMapper mapper(map);
  const power::PowerConfig power;  // the paper's rover, cap 200 W
  planner::PlanRequest request;
  request.start_pose = {-18, 0, 0};
  request.goal_pose = {12, 0, 0};
  const planner::Plan plan = planner::plan_trajectory(map, mapper, power, request, planner::PlannerMode::Energy);
  std::printf("planned peak %.2f W of %.2f W\n", plan.planned_peak_w, plan.power_limit_w);
  const nmpc::SplineReference reference(plan.trajectory);
  power::RoverParameters truth = power.rover;
  truth.resistance.c0_n *= 1.1;
  truth.resistance.c1_n_s_m *= 1.1;
  truth.resistance.c2_n_s2_m2 *= 1.1;

  nmpc::NmpcController paper(generous_deadline(), power);
  const ClosedLoop followed = run(paper, reference, mapper, truth);
  EXPECT_GT(followed.peak_true_w, plan.power_limit_w) << "the paper's mode follows the plan into the mismatch";

  nmpc::ControllerConfig config = generous_deadline();
  config.nmpc.power_aware = true;
  nmpc::NmpcController aware(config, power);
  aware.set_power_limit(plan.power_limit_w);
  const ClosedLoop held = run(aware, reference, mapper, truth, 6.0);
  EXPECT_LE(held.peak_true_w, plan.power_limit_w);
  EXPECT_EQ(held.fallbacks + held.stops, 0);
  std::printf("largest bias learned: %.2f W\n", held.max_bias_w);
  EXPECT_GT(held.max_bias_w, 1.0) << "measured above the model";
}

// A solve with no last good solution to fall back on (the first, and the first after a
// stop) has cold_deadline_s; warm ones deadline_s. With a warm deadline no solve can meet,
// each stop is followed by a cold solve that succeeds, not by braking for good.
TEST(NmpcController, ASolveWithoutAFallbackHasTheColdDeadline) {
  const terrain::TerrainGrid map = ground(0.0);
  const terrain::SurfaceMapper mapper(map);
  nmpc::ControllerConfig config;
  config.deadline_s = 1e-9;      // every warm solve is late
  config.cold_deadline_s = 1.0;  // every cold one in time
  nmpc::NmpcController controller(config);
  const FigureEight eight(3.0, 40.0, 8.0);
  const Eigen::Vector3d start = eight.at(0).pose;
  using Source = nmpc::CommandSource;
  std::vector<Source> expected = {Source::Solved};
  for (int cycle = 0; cycle < 2; ++cycle) {
    for (int i = 0; i < config.max_failures; ++i) expected.push_back(Source::Fallback);
    expected.push_back(Source::SafeStop);
    expected.push_back(Source::Solved);
  }
  for (size_t i = 0; i < expected.size(); ++i) {
    const auto out = controller.step(start, eight, 0.05 * double(i), nmpc::angles_on(mapper));
    EXPECT_EQ(int(out.source), int(expected[i])) << "step " << i << ": " << out.warning;
  }
}

// The controller's Ipopt reads rtgnav's user-space clock (rtgnav_planner's ipopt_clock.cpp),
// not getrusage(), through librtgnav_nmpc's own link to libipopt too.
TEST(NmpcController, ItsIpoptReadsTheUserSpaceClock) {
  const terrain::TerrainGrid map = ground(0.0);
  const terrain::SurfaceMapper mapper(map);
  nmpc::NmpcController controller(generous_deadline());
  const FigureEight eight(3.0, 40.0, 8.0);
  const long before = planner::ipopt_clock_reads();
  const auto out = controller.step(eight.at(0).pose, eight, 0.0, nmpc::angles_on(mapper));
  ASSERT_EQ(int(out.source), int(nmpc::CommandSource::Solved)) << out.warning;
  ASSERT_GT(out.iterations, 0);
  const long reads = planner::ipopt_clock_reads() - before;
  std::printf("nmpc: %ld clock reads in %d iterations\n", reads, out.iterations);
  EXPECT_GT(reads, 2L * out.iterations);
}

// MUMPS's save-size bookkeeping is rtgnav_planner's mumps_memory_save.cpp (no walk of its
// structure), and the solves come out the same to the bit as with MUMPS's own: 60 steps of
// the figure-eight, the second time with MUMPS's own computation switched back on.
// 60 steps along a figure eight on flat ground (power-aware when `power_aware`, under a
// cap of 110 W that binds), the rover doing what it is told (an Euler step), so a
// difference in one command shows in every later step.
std::vector<nmpc::ControlOutput> drive_the_eight(const std::string& linear_solver, bool power_aware = false) {
  const terrain::TerrainGrid map = ground(0.0);
  const terrain::SurfaceMapper mapper(map);
  const FigureEight eight(3.0, 40.0, 8.0);
  nmpc::ControllerConfig config = generous_deadline();
  config.linear_solver = linear_solver;
  config.nmpc.power_aware = power_aware;
  nmpc::NmpcController controller(config);
  if (power_aware) controller.set_power_limit(110.0);
  std::vector<nmpc::ControlOutput> outputs;
  Eigen::Vector3d pose = eight.at(0).pose;
  for (int i = 0; i < 60; ++i) {
    outputs.push_back(controller.step(pose, eight, 0.05 * i, nmpc::angles_on(mapper)));
    const nmpc::ControlOutput& out = outputs.back();
    pose += 0.05 * Eigen::Vector3d(out.v_m_s * std::cos(pose.z()), out.v_m_s * std::sin(pose.z()), out.omega_rad_s);
  }
  return outputs;
}

TEST(NmpcController, MumpsSkipsItsSaveSizesAndSolvesTheSame) {
  const long before = planner::mumps_memory_save_calls();
  const std::vector<nmpc::ControlOutput> skipped = drive_the_eight("mumps");
  const long calls = planner::mumps_memory_save_calls() - before;
  ASSERT_TRUE(planner::set_mumps_memory_save_computed(true)) << "MUMPS's own DMUMPS_COMPUTE_MEMORY_SAVE not found";
  const std::vector<nmpc::ControlOutput> computed = drive_the_eight("mumps");
  planner::set_mumps_memory_save_computed(false);
  int iterations = 0;
  for (size_t i = 0; i < skipped.size(); ++i) {
    ASSERT_EQ(int(skipped[i].source), int(nmpc::CommandSource::Solved)) << "step " << i << ": " << skipped[i].warning;
    EXPECT_EQ(skipped[i].iterations, computed[i].iterations) << "step " << i;
    EXPECT_EQ(skipped[i].v_m_s, computed[i].v_m_s) << "step " << i;
    EXPECT_EQ(skipped[i].omega_rad_s, computed[i].omega_rad_s) << "step " << i;
    iterations += skipped[i].iterations;
  }
  std::printf("nmpc: %ld save-size calls in %d iterations\n", calls, iterations);
  // Each iteration factorises at least once and solves at least once, each call asking.
  EXPECT_GE(calls, 2L * iterations);
}

// Eigen's LDL^T in MA27's place (the default) against MUMPS on the same closed loops: both
// solve the same problems to Ipopt's tolerance, so the commands agree to well under the
// rovers' resolution, and MUMPS is not called at all.
TEST(NmpcController, EigensLdltAndMumpsTrackTheSame) {
  for (const bool power_aware : {false, true}) {
    const long before = planner::mumps_memory_save_calls();
    const std::vector<nmpc::ControlOutput> eigen = drive_the_eight("eigen_ldlt", power_aware);
    EXPECT_EQ(planner::mumps_memory_save_calls(), before) << "MUMPS called with linear_solver eigen_ldlt";
    const std::vector<nmpc::ControlOutput> mumps = drive_the_eight("mumps", power_aware);
    int eigen_iterations = 0, mumps_iterations = 0;
    double largest_difference = 0.0;
    for (size_t i = 0; i < eigen.size(); ++i) {
      ASSERT_EQ(int(eigen[i].source), int(nmpc::CommandSource::Solved)) << "step " << i << ": " << eigen[i].warning;
      ASSERT_EQ(int(mumps[i].source), int(nmpc::CommandSource::Solved)) << "step " << i << ": " << mumps[i].warning;
      largest_difference = std::max({largest_difference, std::abs(eigen[i].v_m_s - mumps[i].v_m_s),
                                     std::abs(eigen[i].omega_rad_s - mumps[i].omega_rad_s)});
      eigen_iterations += eigen[i].iterations;
      mumps_iterations += mumps[i].iterations;
    }
    std::printf("power_aware %d: largest command difference %.2e, iterations %d (Eigen) and %d (MUMPS)\n",
                int(power_aware), largest_difference, eigen_iterations, mumps_iterations);
    EXPECT_LT(largest_difference, 1e-4);
    EXPECT_LE(eigen_iterations, mumps_iterations * 11 / 10);
    if (power_aware) {  // the cap bound: slower than the same loop without power rows
      const std::vector<nmpc::ControlOutput> free = drive_the_eight("eigen_ldlt", false);
      double slowed_m_s = 0.0;
      for (size_t i = 0; i < eigen.size(); ++i) slowed_m_s = std::max(slowed_m_s, free[i].v_m_s - eigen[i].v_m_s);
      EXPECT_GT(slowed_m_s, 0.01);
    }
  }
}

TEST(NmpcController, RefusesAnUnknownLinearSolverByName) {
  nmpc::ControllerConfig config;
  config.linear_solver = "ma57";
  try {
    nmpc::NmpcController controller(config);
    FAIL() << "constructed with linear_solver ma57";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'ma57'"), std::string::npos) << error.what();
  }
}

// An infeasible bound (a cap below the base load) injected mid-run: the controller follows
// its last good solution for max_failures steps, then brakes to a stop within its rate
// limits; bad inputs stop it at once with a warning.
TEST(NmpcController, FallsBackThenStopsAndRefusesBadInput) {
  const terrain::TerrainGrid map = ground(0.0);
  const terrain::SurfaceMapper mapper(map);
  nmpc::ControllerConfig config = generous_deadline();
  config.nmpc.power_aware = true;
  nmpc::NmpcController controller(config, power::PowerConfig{});
  controller.set_power_limit(200.0);
  const FigureEight eight(3.0, 40.0, 8.0);
  sim::RoverKinematics rover(mapper, {}, 0, 0, eight.at(0).pose.z());
  double t = 0;
  auto step = [&] {
    const auto& s = rover.state();
    const Eigen::Vector2d before = controller.last_input();
    const nmpc::ControlOutput out = controller.step({s.x_m, s.y_m, s.psi_rad}, eight, t, nmpc::angles_on(mapper));
    // Its plan (what nmpc_tracker streams between steps): from the input before to this
    // step's at its end; a braking stop's command held.
    const Eigen::Vector2d input(out.v_m_s, out.omega_rad_s);
    EXPECT_LT((out.plan.at(config.nmpc.dt_s) - input).norm(), 1e-12);
    EXPECT_LT((out.plan.at(0.0) - (out.source == nmpc::CommandSource::SafeStop ? input : before)).norm(), 1e-12);
    rover.command(out.v_body_m_s, out.omega_body_rad_s, rover.time_s());
    rover.step_to(rover.time_s() + config.nmpc.dt_s);
    t += config.nmpc.dt_s;
    return out;
  };
  for (int i = 0; i < 200; ++i) ASSERT_EQ(step().source, nmpc::CommandSource::Solved) << i;
  const double speed = controller.last_input().x();
  EXPECT_GT(speed, 0.3);
  controller.set_power_limit(50.0);  // below the 100 W base load: no input satisfies it
  for (int i = 0; i < config.max_failures; ++i) {
    const auto out = step();
    EXPECT_EQ(out.source, nmpc::CommandSource::Fallback) << i;
    EXPECT_FALSE(out.warning.empty());
  }
  double previous = controller.last_input().x();
  for (int i = 0; i < 40; ++i) {
    const auto out = step();
    EXPECT_EQ(out.source, nmpc::CommandSource::SafeStop) << i;
    EXPECT_LE(out.v_m_s, previous + 1e-12);
    EXPECT_GE(out.v_m_s, previous - config.nmpc.a_max_m_s2 * config.nmpc.dt_s - 1e-12) << "within the rate limit";
    previous = out.v_m_s;
  }
  EXPECT_EQ(previous, 0.0) << "stopped";
  controller.set_power_limit(200.0);
  EXPECT_EQ(step().source, nmpc::CommandSource::Solved) << "solvable again: tracking resumes";

  const auto nan_pose = controller.step({NAN, 0, 0}, eight, t, nmpc::angles_on(mapper));
  EXPECT_EQ(nan_pose.source, nmpc::CommandSource::SafeStop);
  EXPECT_EQ(nan_pose.v_body_m_s, 0.0);
  EXPECT_NE(nan_pose.warning.find("odometry"), std::string::npos) << nan_pose.warning;
  const nmpc::SplineReference empty{planner::QuinticSpline<3>{}};
  const auto no_pieces = controller.step({0, 0, 0}, empty, 0.0, nmpc::angles_on(mapper));
  EXPECT_EQ(no_pieces.v_body_m_s, 0.0);
  EXPECT_NE(no_pieces.warning.find("empty"), std::string::npos) << no_pieces.warning;
  const auto stale = controller.step({0, 0, 0}, eight, eight.duration_s() + 30.0, nmpc::angles_on(mapper));
  EXPECT_EQ(stale.v_body_m_s, 0.0);
  EXPECT_NE(stale.warning.find("ended"), std::string::npos) << stale.warning;
}

}  // namespace

namespace {

// Rest to rest from (0, 0) to (1, 0) in 4 s.
nmpc::SplineReference one_metre_ahead() {
  planner::BoundaryState<3> from, to;
  to.position = {1.0, 0.0, 0.0};
  return nmpc::SplineReference(planner::QuinticSpline<3>::minimum_jerk(from, to, {}, {4.0}));
}

// Past the reference's end with its goal behind the rover (an overshoot on a final climb):
// a forward-only rover must turn to it, not stand (the NMPC's horizon sees no way forward).
TEST(NmpcController, PastTheEndWithTheGoalBehindTurnsToItAndDrivesWithinTheMissionsTolerance) {
  const terrain::TerrainGrid map = ground(0.0);
  const terrain::SurfaceMapper mapper(map);
  const nmpc::SplineReference reference = one_metre_ahead();
  nmpc::NmpcController controller(generous_deadline());
  sim::RoverKinematics rover(mapper, {}, 1.6, 0.1, 0.0);  // 0.6 m past the goal, facing away
  const double dt = controller.config().nmpc.dt_s;
  double t = reference.duration_s() + 1.0;
  nmpc::CommandSource source = nmpc::CommandSource::SafeStop;
  int turning = 0;
  double peak_w = 0, previous_omega = 0;
  for (int i = 0; i < 600; ++i, t += dt) {
    const auto& s = rover.state();
    const nmpc::ControlOutput out = controller.step({s.x_m, s.y_m, s.psi_rad}, reference, t, nmpc::angles_on(mapper));
    source = out.source;
    if (source == nmpc::CommandSource::TurningToGoal) {
      ++turning;
      // Towards turn_rate_rad_s from the last command, within the rate limit (no jump).
      EXPECT_LE(std::abs(out.omega_rad_s - previous_omega), controller.config().nmpc.omegadot_max_rad_s2 * dt + 1e-12);
      EXPECT_LE(std::abs(out.omega_rad_s), std::max(std::abs(previous_omega), controller.config().turn_rate_rad_s) + 1e-12);
      EXPECT_NE(out.warning.find("turning to face it"), std::string::npos) << out.warning;
    }
    previous_omega = out.omega_rad_s;
    rover.command(out.v_body_m_s, out.omega_body_rad_s, rover.time_s());
    rover.step_to(rover.time_s() + dt);
    if (source == nmpc::CommandSource::TurningToGoal) {
      peak_w = std::max(peak_w, power::motion_power(power::RoverParameters{}, rover.motion_state()).consumed.value_w);
    }
  }
  // Within the missions' goal tolerance (0.3 m) and stopped; without the turn it stood 0.6 m off.
  const double distance_m = std::hypot(rover.state().x_m - 1.0, rover.state().y_m);
  EXPECT_LT(distance_m, 0.25)
      << "at (" << rover.state().x_m << ", " << rover.state().y_m << "), heading " << rover.state().psi_rad;
  EXPECT_LT(std::abs(rover.state().v_body_m_s), 1e-3);
  EXPECT_NE(int(source), int(nmpc::CommandSource::TurningToGoal)) << "not turning for ever";
  EXPECT_GT(turning, 20) << "a half turn at 0.3 rad/s takes seconds";
  EXPECT_LE(peak_w, 200.0) << "turning in place within the paper's cap";
}

// A turn to the goal of one trajectory must not carry over to the next: past the end of a
// new trajectory with its goal 1 rad off the heading (under a quarter turn), the controller
// tracks; only a goal behind (over a quarter turn) starts a turn in place.
TEST(NmpcController, ATurnToTheGoalEndsWhenANewTrajectoryTakesOver) {
  const terrain::TerrainGrid map = ground(0.0);
  const terrain::SurfaceMapper mapper(map);
  const nmpc::SplineReference first = one_metre_ahead();
  nmpc::NmpcController controller(generous_deadline());
  const double end_s = first.duration_s() + 0.1;
  ASSERT_EQ(controller.step({1.6, 0.1, 0.0}, first, end_s, nmpc::angles_on(mapper)).source,
            nmpc::CommandSource::TurningToGoal)
      << "0.6 m past the goal, facing away";

  const nmpc::SplineReference second = one_metre_ahead();
  EXPECT_EQ(controller.step({0.0, 0.0, 0.0}, second, 0.0, nmpc::angles_on(mapper)).source,
            nmpc::CommandSource::Solved);
  const double heading_error_rad = 1.0, distance_m = 0.5;
  const Eigen::Vector3d beside_the_goal{1.0 - distance_m * std::cos(heading_error_rad),
                                        -distance_m * std::sin(heading_error_rad), 0.0};
  const nmpc::ControlOutput out = controller.step(beside_the_goal, second, end_s, nmpc::angles_on(mapper));
  EXPECT_NE(int(out.source), int(nmpc::CommandSource::TurningToGoal)) << out.warning;
}

}  // namespace

namespace {

// The energy planner's trajectory from `start` to `goal` on `map`.
planner::Plan energy_plan(const terrain::TerrainGrid& map, const terrain::SurfaceMapper& mapper,
                          const power::PowerConfig& power, const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  planner::PlanRequest request;
  request.start_pose = start;
  request.goal_pose = goal;
  return planner::plan_trajectory(map, mapper, power, request, planner::PlannerMode::Energy);
}

// The power-aware loop as in real time: the rover stepped at the simulator's 100 Hz with
// its 50 ms command ramp, every third command landing 20 ms late (a step held up by a plan
// or a scan). Each step's measured power is the model's (no mismatch: the bias stays near
// 0, so only the late commands move the peak). Returns the peak over the 10 ms samples.
// With every_warm_solve_late, each warm solve misses its deadline (a loaded machine): the
// rover drives on fallbacks, braking after max_failures of them, then a cold solve.
double peak_with_late_commands(bool measured_speed_given, bool every_warm_solve_late = false) {
  const terrain::TerrainGrid map = ground(std::tan(10 * M_PI / 180));
  const terrain::SurfaceMapper mapper(map);
  const power::PowerConfig power;
  const planner::Plan plan = energy_plan(map, mapper, power, {-18, 0, 0}, {12, 0, 0});
  const nmpc::SplineReference reference(plan.trajectory);
  nmpc::ControllerConfig config = generous_deadline();
  if (every_warm_solve_late) config.deadline_s = 1e-9;
  config.nmpc.power_aware = true;
  nmpc::NmpcController controller(config, power);
  controller.set_power_limit(plan.power_limit_w);
  const double dt = config.nmpc.dt_s, tick = 0.01;
  int fallbacks = 0;
  sim::KinematicsLimits limits;  // command_ramp_s 0.05, as the simulator's
  const nmpc::ReferencePoint start = reference.at(0);
  sim::RoverKinematics rover(mapper, limits, start.pose.x(), start.pose.y(), start.pose.z());
  double peak_w = 0;
  int from_measured = 0;
  const int steps = int((reference.duration_s() + 2.0) / dt);
  for (int k = 0; k < steps; ++k) {
    const auto& s = rover.state();
    const double t = k * dt;
    controller.add_power_measurement(power::motion_power(power.rover, rover.motion_state()).consumed.value_w,
                                     rover.motion_state(), rover.time_s());
    const nmpc::ControlOutput out = controller.step({s.x_m, s.y_m, s.psi_rad}, reference, t, nmpc::angles_on(mapper),
                                                    measured_speed_given ? s.v_body_m_s : std::nan(""));
    from_measured += out.from_measured_speed;
    fallbacks += out.source == nmpc::CommandSource::Fallback;
    const int late_ticks = k % 3 == 1 ? 2 : 0;
    for (int i = 1; i <= 5; ++i) {
      if (i == late_ticks + 1) rover.command(out.v_body_m_s, out.omega_body_rad_s, rover.time_s());
      rover.step_to(t + i * tick);
      peak_w = std::max(peak_w, power::motion_power(power.rover, rover.motion_state()).consumed.value_w);
    }
  }
  std::printf("late commands, measured speed %s%s: peak %.2f W of %.2f W, %d steps from the measured speed, %d fallbacks\n",
              measured_speed_given ? "given" : "not given", every_warm_solve_late ? ", every warm solve late" : "",
              peak_w, plan.power_limit_w, from_measured, fallbacks);
  EXPECT_EQ(from_measured > 0, measured_speed_given);
  EXPECT_EQ(fallbacks > 0, every_warm_solve_late);
  return peak_w;
}

}  // namespace

// A command that lands late finds the wheels still ramping to the one before; solved from
// that last command, the next asks for a harder ramp than it was solved for and the peak
// goes over the cap. Solved from the wheels' measured speed, it stays within it.
TEST(NmpcClosedLoop, PowerAwareModeSolvedFromTheWheelsSpeedHoldsTheCapWhenCommandsComeLate) {
  const double cap_w = power::PowerConfig{}.cap_w();
  EXPECT_GT(peak_with_late_commands(false), cap_w + 1.0) << "the cause: late commands ramp harder than solved";
  EXPECT_LE(peak_with_late_commands(true), cap_w);
}

// A fallback leaves after the deadline, often onto wheels still ramping to the command
// before: its solution's input, applied as it is, ramped harder than solved (real time:
// 215 W on the flat; here 212.5 W). Applied as its solution's change from the wheels, it
// holds the cap (198.2 W).
TEST(NmpcClosedLoop, PowerAwareFallbacksTakeTheirChangeFromTheWheelsSpeedWhenCommandsComeLate) {
  EXPECT_LE(peak_with_late_commands(true, true), power::PowerConfig{}.cap_w());
}

// By hand: 0.50 m/s rising at 0.4 m/s^2, 10 ms old, towards 0.51: 0.504 now; 30 ms old it
// would be 0.512, past the command: 0.51. Falling towards 0.2 likewise; no rate: as measured.
TEST(NmpcController, TheWheelsSpeedNowCarriesTheOdometryOnToTheCommandNotPastIt) {
  EXPECT_NEAR(nmpc::wheel_speed_now(0.50, 0.4, 0.01, 0.51), 0.504, 1e-12);
  EXPECT_DOUBLE_EQ(nmpc::wheel_speed_now(0.50, 0.4, 0.03, 0.51), 0.51);
  EXPECT_NEAR(nmpc::wheel_speed_now(0.30, -0.5, 0.02, 0.20), 0.29, 1e-12);
  EXPECT_DOUBLE_EQ(nmpc::wheel_speed_now(0.30, -0.5, 0.5, 0.20), 0.20);
  EXPECT_DOUBLE_EQ(nmpc::wheel_speed_now(0.30, 0.0, 0.02, 0.40), 0.30);
  EXPECT_DOUBLE_EQ(nmpc::wheel_speed_now(0.30, -0.5, 0.02, 0.40), 0.30) << "a rate away from the command: not carried on";
}

namespace {

// A climb that steepens, pitch atan(0.05 x) from x = 0 (21.8 deg at the goal, x = 8): the
// plan eases off as the slope grows, and the power rows count each step's deceleration as
// credit. The loop as in real time: the rover stepped at the simulator's 100 Hz with its
// 50 ms command ramp, every third step's command landing two ticks (20 ms) late. One
// command per step (`streamed` false) leaves the wheels at the last command's speed for
// those ticks, without the credit: 204.3 W (201.2 W one tick late, 198.1 W on time).
// Streamed from the last step's plan (nmpc::CommandStream, as nmpc_tracker's command_rate_hz;
// the lead 50 ms, since here a command applies from its own tick on, where terrain_sim ramps
// a streamed one from the step before: 40 ms there) they follow the plan: 198.1 W, one to
// three ticks late.
double peak_on_a_steepening_climb_with_late_steps(bool streamed) {
  terrain::TerrainGrid map = terrain::TerrainGrid::covering({-25, -25}, {50, 50}, 0.1);
  map.add_layer("traversability", 1.0f);
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      map.height_at_node(col, row) = float(0.025 * std::pow(std::max(map.node_position(col, row).x(), 0.0), 2));
    }
  }
  const terrain::SurfaceMapper mapper(map);
  const power::PowerConfig power;
  const Eigen::Vector3d goal(8, 0, 0);
  const planner::Plan plan = energy_plan(map, mapper, power, {-10, 0, 0}, goal);
  const nmpc::SplineReference reference(plan.trajectory);
  nmpc::ControllerConfig config = generous_deadline();
  config.nmpc.power_aware = true;
  nmpc::NmpcController controller(config, power);
  controller.set_power_limit(plan.power_limit_w);
  const double dt = config.nmpc.dt_s, tick = 0.01, lead_s = 0.05;  // lead: the kinematics' command ramp
  sim::KinematicsLimits limits;
  const nmpc::ReferencePoint start = reference.at(0);
  sim::RoverKinematics rover(mapper, limits, start.pose.x(), start.pose.y(), start.pose.z());
  double peak_w = 0, peak_x_m = 0;
  nmpc::CommandStream stream(lead_s);  // as nmpc_tracker's
  const int steps = int((reference.duration_s() + 2.0) / dt);
  for (int k = 0; k < steps; ++k) {
    const auto& s = rover.state();
    const double t = k * dt;
    controller.add_power_measurement(power::motion_power(power.rover, rover.motion_state()).consumed.value_w,
                                     rover.motion_state(), rover.time_s());
    const nmpc::ControlOutput out =
        controller.step({s.x_m, s.y_m, s.psi_rad}, reference, t, nmpc::angles_on(mapper), s.v_body_m_s);
    const int late_ticks = k % 3 == 1 ? 2 : 0;
    for (int i = 0; i < 5; ++i) {
      if (i == late_ticks) {
        stream.take(out.plan, rover.time_s());
        if (!streamed) rover.command(out.v_body_m_s, out.omega_body_rad_s, rover.time_s());
      }
      if (streamed) {
        const Eigen::Vector2d u = stream.command_at(rover.time_s());
        const auto& surface = rover.state().surface;
        rover.command(u.x() / std::cos(surface.pitch_rad), u.y() / std::cos(surface.attitude_rad), rover.time_s());
      }
      rover.step_to(t + (i + 1) * tick);
      const double power_w = power::motion_power(power.rover, rover.motion_state()).consumed.value_w;
      if (power_w > peak_w) peak_x_m = rover.state().x_m;
      peak_w = std::max(peak_w, power_w);
    }
  }
  const double distance_m = std::hypot(rover.state().x_m - goal.x(), rover.state().y_m - goal.y());
  std::printf("steepening climb, every third step two ticks late, %s: peak %.2f W at x = %.2f m of %.2f W, %.3f m from the goal\n",
              streamed ? "streamed from the plan" : "one command per step", peak_w, peak_x_m, plan.power_limit_w,
              distance_m);
  EXPECT_LT(distance_m, 0.1);
  return peak_w;
}

}  // namespace

TEST(NmpcClosedLoop, PowerAwareCommandsStreamedFromThePlanHoldTheCapWhenStepsComeLateOnASteepeningClimb) {
  const double cap_w = power::PowerConfig{}.cap_w();
  EXPECT_GT(peak_on_a_steepening_climb_with_late_steps(false), cap_w) << "the cause: a late step holds the speed";
  EXPECT_LE(peak_on_a_steepening_climb_with_late_steps(true), cap_w);
}
