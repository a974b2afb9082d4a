#include "rtgnav_planner/energy_budget.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "rtgnav_planner/path_search.hpp"

namespace rtgnav::planner {
namespace {

constexpr double kRateHz = 100.0;
constexpr int kMaxWaits = 8;
constexpr double kAtRest = 1e-3;  // start velocity/acceleration below which the rover can wait where it is

// A part of the route between two stops (or the start and the goal), with the wait before it.
struct Segment {
  TrajectoryProblem problem;
  OptimizedTrajectory solved;
  double wait_before_s = 0;
};

// A place to stop: where segment `segment` starts (inner < 0) or its inner waypoint `inner`,
// reached at time_s from the start of the whole trajectory.
struct Stop {
  size_t segment;
  int inner;
  double time_s;
};

std::string text(double value, const char* format = "%.2f") {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string at(const Eigen::Vector3d& p) { return "(" + text(p.x(), "%.1f") + ", " + text(p.y(), "%.1f") + ")"; }

bool at_rest(const BoundaryState<3>& state) {
  return state.velocity.norm() < kAtRest && state.acceleration.norm() < kAtRest;
}

BudgetedTrajectory assemble(const std::vector<Segment>& segments, const terrain::SurfaceMapper& terrain,
                            const power::PowerConfig& power) {
  BudgetedTrajectory out;
  for (const Segment& segment : segments) {
    if (segment.wait_before_s > 0) {
      out.trajectory.append(QuinticSpline<3>::at_rest(segment.solved.trajectory.position(0), segment.wait_before_s));
      out.piece_is_wait.push_back(true);
      out.wait_s += segment.wait_before_s;
    }
    out.trajectory.append(segment.solved.trajectory);
    out.piece_is_wait.insert(out.piece_is_wait.end(), segment.solved.trajectory.pieces(), false);
  }
  out.dense = evaluate_trajectory(out.trajectory, terrain, power, kRateHz);
  return out;
}

// Every place the rover can stop, in time order: where each segment starts (the first
// only if the rover starts at rest) and each segment's inner waypoints.
std::vector<Stop> stops_of(const std::vector<Segment>& segments) {
  std::vector<Stop> stops;
  double t = 0;
  for (size_t s = 0; s < segments.size(); ++s) {
    if (at_rest(segments[s].problem.start)) stops.push_back({s, -1, t});
    t += segments[s].wait_before_s;
    const auto& durations = segments[s].solved.durations;
    for (size_t i = 0; i + 1 < durations.size(); ++i) {
      t += durations[i];
      stops.push_back({s, int(i), t});
    }
    t += durations.back();
  }
  return stops;
}

// Splits segment s at its inner waypoint `inner` (the rover stops there and waits wait_s)
// and re-solves both halves from the whole's solution.
void split_at(std::vector<Segment>& segments, size_t s, size_t inner, double wait_s, const SegmentSolver& solve) {
  const Segment whole = segments[s];
  const auto& q = whole.solved.waypoints;
  const auto& d = whole.solved.durations;
  BoundaryState<3> stopped;
  stopped.position = q[inner];
  Segment before{whole.problem, {}, whole.wait_before_s}, after{whole.problem, {}, wait_s};
  before.problem.end = stopped;
  before.problem.waypoints.assign(q.begin(), q.begin() + long(inner));
  before.problem.durations.assign(d.begin(), d.begin() + long(inner) + 1);
  after.problem.start = stopped;
  after.problem.waypoints.assign(q.begin() + long(inner) + 1, q.end());
  after.problem.durations.assign(d.begin() + long(inner) + 1, d.end());
  before.solved = solve(before.problem);
  after.solved = solve(after.problem);
  segments[s] = std::move(before);
  segments.insert(segments.begin() + long(s) + 1, std::move(after));
}

}  // namespace

BudgetedTrajectory budget_energy(const TrajectoryProblem& problem, const OptimizedTrajectory& drive,
                                 TrajectoryEvaluation drive_dense, const SegmentSolver& solve,
                                 const terrain::SurfaceMapper& terrain, const power::PowerConfig& power) {
  const auto& battery = power.battery;
  std::vector<Segment> segments{{problem, drive, 0.0}};
  BudgetedTrajectory result;
  result.trajectory = drive.trajectory;
  result.piece_is_wait.assign(drive.trajectory.pieces(), false);
  result.dense = std::move(drive_dense);
  for (int waits = 0;; ++waits) {
    const auto& soc = result.dense.profile.battery_soc;
    const auto& time_s = result.dense.profile.time_s;
    size_t crossing = 0;
    while (crossing < soc.size() && soc[crossing] >= battery.reserve) ++crossing;
    if (crossing == soc.size()) return result;
    const Eigen::Vector3d crossing_at = result.trajectory.position(time_s[crossing] - time_s[0]);
    if (waits == kMaxWaits) {
      throw PlanningError("after " + std::to_string(kMaxWaits) + " recharging waits the battery still falls to " +
                          text(100 * soc[crossing], "%.1f") + " % (reserve " + text(100 * battery.reserve, "%.0f") +
                          " %) at " + at(crossing_at));
    }
    // The dip: from the crossing until the charge is back above the reserve; and where
    // the descent into it begins (the foot of the climb).
    double lowest = soc[crossing];
    for (size_t j = crossing; j < soc.size() && soc[j] < battery.reserve; ++j) lowest = std::min(lowest, soc[j]);
    size_t top = crossing;
    while (top > 0 && soc[top - 1] >= soc[top]) --top;
    const double descent_starts_s = time_s[top] - time_s[0];
    // Where to stop, among the stops before the crossing, with room in the battery for
    // what the dip needs (room: up to full at the highest charge between the stop and
    // the crossing — above that a longer wait only spills): the last one before the
    // descent begins (at the foot of the climb); else the first one on the descent (the
    // charge stays high); else the one with the most room (the next round waits again).
    const std::vector<Stop> stops = stops_of(segments);
    const double needed_wh = (battery.reserve + 0.01 - lowest) * battery.capacity_wh;
    const double crossing_s = time_s[crossing] - time_s[0];
    auto room_wh = [&](const Stop& stop) {
      const double charged_s = stop.time_s + (stop.inner < 0 ? segments[stop.segment].wait_before_s : 0.0);
      double highest = 0;
      for (size_t i = std::min(crossing, size_t(std::lround(charged_s * kRateHz))); i <= crossing; ++i) {
        highest = std::max(highest, soc[i]);
      }
      return (1.0 - highest) * battery.capacity_wh;
    };
    const Stop* stop = nullptr;
    for (const Stop& candidate : stops) {
      if (candidate.time_s <= descent_starts_s + 1e-9 && room_wh(candidate) >= needed_wh) stop = &candidate;
    }
    for (const Stop& candidate : stops) {
      if (stop || candidate.time_s > crossing_s) break;
      if (candidate.time_s > descent_starts_s + 1e-9 && room_wh(candidate) >= needed_wh) stop = &candidate;
    }
    for (const Stop& candidate : stops) {
      if (stop && room_wh(*stop) >= needed_wh) break;
      if (candidate.time_s <= crossing_s && (!stop || room_wh(candidate) > room_wh(*stop))) stop = &candidate;
    }
    if (!stop) {
      throw PlanningError("the battery falls below its reserve at " + at(crossing_at) +
                          " before the first place the rover, moving at the start, can stop and recharge");
    }
    const Eigen::Vector3d where = result.trajectory.position(stop->time_s);
    const double room = room_wh(*stop);
    if (room < 1e-3 * battery.capacity_wh) {
      throw PlanningError("from " + at(where) + " to " + at(crossing_at) + " the route needs " +
                          text(needed_wh, "%.3f") + " Wh more than the battery holds above its reserve (" +
                          text((1.0 - battery.reserve) * battery.capacity_wh, "%.3f") +
                          " Wh): it is full there, and no wait can store more");
    }
    const double base_w = power.rover.base_load.total_w();
    const double available_w =
        power.sources.available_w(time_s[0] + stop->time_s, terrain.pose(where.x(), where.y(), where.z()).normal);
    if (available_w <= base_w) {
      throw PlanningError("the route needs " + text(needed_wh, "%.3f") +
                          " Wh more than the battery holds above its reserve, and standing still at " + at(where) +
                          " the sources (" + text(available_w, "%.1f") +
                          " W) do not even cover the base load: waiting cannot recharge it");
    }
    const double wait_s = std::min(needed_wh, room) * 3600.0 / (battery.charge_efficiency * (available_w - base_w));
    if (stop->inner >= 0) {
      split_at(segments, stop->segment, size_t(stop->inner), wait_s, solve);
    } else {
      Segment& segment = segments[stop->segment];
      segment.wait_before_s += wait_s;
      if (segment.problem.start.velocity.squaredNorm() + segment.problem.start.acceleration.squaredNorm() > 0) {
        segment.problem.start.velocity.setZero();  // nearly at rest: wait at rest, then drive from rest
        segment.problem.start.acceleration.setZero();
        segment.solved = solve(segment.problem);
      }
    }
    result = assemble(segments, terrain, power);
  }
}

}  // namespace rtgnav::planner
