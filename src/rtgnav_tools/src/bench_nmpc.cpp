// rtgnav bench nmpc: the NMPC's solve times over a long closed loop — a 50 m energy plan
// across a generated lunar terrain, tracked at 20 Hz by rtgnav_nmpc against rtgnav_sim's
// rover kinematics — for prediction horizons 20 and 40 (control horizon half of it), and
// at 20 in the power-aware mode (its power rows under the 200 W cap, no measured bias),
// with the real deadline (25 ms) and warm starts as the component runs them; each with both
// linear solvers (Eigen's LDL^T in MA27's place, the default, and MUMPS).
#include "bench_nmpc.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "planner_map.hpp"
#include "rtgnav_nmpc/nmpc_controller.hpp"
#include "rtgnav_planner/planner.hpp"
#include "rtgnav_sim/rover_kinematics.hpp"
#include "rtgnav_terrain/lunar_terrain.hpp"
#include "statistics.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

namespace {

struct HorizonResult {
  int horizon;
  bool power_aware;
  std::string linear_solver;
  std::vector<double> solve_ms, iterations;
  int steps = 0, fallbacks = 0, stops = 0;
  double rms_lateral_m = 0;
};

HorizonResult track(int horizon, bool power_aware, const std::string& linear_solver,
                    const nmpc::TrackingReference& reference, const terrain::SurfaceMapper& mapper,
                    const power::PowerConfig& power, bool progress) {
  nmpc::ControllerConfig config;
  config.linear_solver = linear_solver;
  config.nmpc.prediction_horizon = horizon;
  config.nmpc.control_horizon = horizon / 2;
  config.nmpc.power_aware = power_aware;
  nmpc::NmpcController controller(config, power);
  controller.set_power_limit(power.cap_w());  // as nmpc_tracker, until /power/status
  const nmpc::ReferencePoint start = reference.at(0);
  sim::RoverKinematics rover(mapper, {}, start.pose.x(), start.pose.y(), start.pose.z());
  const auto angles = nmpc::angles_on(mapper);
  HorizonResult result{horizon, power_aware, linear_solver, {}, {}};
  double lateral2 = 0;
  const double dt = config.nmpc.dt_s, end_s = reference.duration_s() + 2.0;
  for (double t = 0; t < end_s; t += dt) {
    const auto& s = rover.state();
    const nmpc::ControlOutput out = controller.step({s.x_m, s.y_m, s.psi_rad}, reference, t, angles);
    rover.command(out.v_body_m_s, out.omega_body_rad_s, rover.time_s());
    rover.step_to(rover.time_s() + dt);
    if (out.source == nmpc::CommandSource::Arrived) continue;  // no solve at the goal
    ++result.steps;
    result.solve_ms.push_back(out.solve_time_ms);
    result.iterations.push_back(out.iterations);
    result.fallbacks += out.source == nmpc::CommandSource::Fallback;
    result.stops += out.source == nmpc::CommandSource::SafeStop;
    lateral2 += out.cross_track_error_m * out.cross_track_error_m;
    if (progress && result.steps % 200 == 0) std::fprintf(stderr, "\rN_p = %d: %.0f / %.0f s", horizon, t, end_s);
  }
  if (progress) std::fprintf(stderr, "\n");
  result.rms_lateral_m = std::sqrt(lateral2 / std::max(1, result.steps));
  return result;
}

}  // namespace

int bench_nmpc(bool json) {
  const power::PowerConfig power;
  terrain::LunarTerrainParameters p;
  p.size_m = {60.0, 30.0};
  p.seed = 7;
  p.hills.count = 4;
  p.craters.count = 6;
  p.rocks.count = 60;
  const Eigen::Vector3d start(5, 15, 0), goal(55, 15, 0);
  p.keep_clear = {{start.head<2>(), 3.0}, {goal.head<2>(), 3.0}};
  const auto world = terrain::generate_lunar_terrain(p);
  const terrain::SurfaceMapper mapper(world.grid, rover_footprint(power.rover));
  planner::PlanRequest request;
  request.start_pose = start;
  request.goal_pose = goal;
  const planner::Plan plan = planner::plan_trajectory(planner_map(world.grid, power.rover), mapper, power, request,
                                                      planner::PlannerMode::Energy);
  const nmpc::SplineReference reference(plan.trajectory);
  if (!json) std::printf("nmpc: tracking a %.1f m, %.1f s energy plan at 20 Hz, deadline 25 ms\n", plan.length_m, plan.duration_s);
  std::vector<HorizonResult> results;
  for (const std::string solver : {"eigen_ldlt", "mumps"}) {
    for (const auto& [horizon, power_aware] : {std::pair{20, false}, std::pair{40, false}, std::pair{20, true}}) {
      results.push_back(track(horizon, power_aware, solver, reference, mapper, power, !json));
    }
  }
  if (json) {
    std::printf("{\"route_m\": %.1f", plan.length_m);
    for (const auto& r : results) {
      const std::string key = "np" + std::to_string(r.horizon) + (r.power_aware ? "_power_aware" : "") +
                              (r.linear_solver == "mumps" ? "_mumps" : "");
      const char* k = key.c_str();
      std::printf(", \"%s_median_ms\": %.3f, \"%s_p99_ms\": %.3f, \"%s_max_ms\": %.3f, \"%s_median_iterations\": %.0f, "
                  "\"%s_max_iterations\": %.0f, \"%s_solves\": %d, \"%s_fallbacks\": %d, \"%s_rms_lateral_m\": %.4f",
                  k, percentile(r.solve_ms, 0.5), k, percentile(r.solve_ms, 0.99), k, percentile(r.solve_ms, 1.0), k,
                  percentile(r.iterations, 0.5), k, percentile(r.iterations, 1.0), k, r.steps, k, r.fallbacks, k,
                  r.rms_lateral_m);
    }
    std::printf("}\n");
  } else {
    std::printf("%-6s %-12s %-11s %10s %10s %10s %12s %10s %8s %10s %14s\n", "N_p", "mode", "solver", "median_ms", "p99_ms",
                "max_ms", "median_iter", "max_iter", "solves", "fallbacks", "rms_lateral_m");
    for (const auto& r : results) {
      std::printf("%-6d %-12s %-11s %10.2f %10.2f %10.2f %12.0f %10.0f %8d %10d %14.4f\n", r.horizon,
                  r.power_aware ? "power_aware" : "paper", r.linear_solver.c_str(), percentile(r.solve_ms, 0.5),
                  percentile(r.solve_ms, 0.99), percentile(r.solve_ms, 1.0), percentile(r.iterations, 0.5),
                  percentile(r.iterations, 1.0), r.steps, r.fallbacks, r.rms_lateral_m);
    }
  }
  return 0;
}

}  // namespace rtgnav_tools
