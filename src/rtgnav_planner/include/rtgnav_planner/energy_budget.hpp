// The energy budget of a plan (issue 7, item 4): drive the route on the real battery
// (rtgnav_power's profile); where the charge would fall below the reserve, stop where the
// descent into the reserve begins — at the foot of the climb that needs the energy — and
// wait there at rest, charging with P_avail - P_base, long enough to stay above the reserve
// (1 % of capacity to spare); then look for the next dip. A stop at an inner waypoint splits
// the route there into two rest-to-rest pieces, each re-solved by the back end, so the
// trajectory stays continuous in position, velocity and acceleration through the wait.
// Waiting cannot help, and that is a PlanningError saying so, where the sources do not
// cover the base load at the stop, or where the descent needs more than the battery holds
// between full and its reserve.
#pragma once

#include <functional>
#include <vector>

#include "rtgnav_planner/trajectory_evaluation.hpp"
#include "rtgnav_planner/trajectory_optimizer.hpp"

namespace rtgnav::planner {

struct BudgetedTrajectory {
  QuinticSpline<3> trajectory;      // drive and waits: a wait is one constant piece
  std::vector<bool> piece_is_wait;  // per piece of `trajectory`
  double wait_s = 0;                // all waits together
  TrajectoryEvaluation dense;       // `trajectory` on the real battery at 100 Hz
};

// Re-solves one rest-to-rest (or start-to-rest, rest-to-goal) part of the route.
using SegmentSolver = std::function<OptimizedTrajectory(const TrajectoryProblem&)>;

// `drive` solves `problem`; `drive_dense` is its evaluate_trajectory on `power` at 100 Hz.
BudgetedTrajectory budget_energy(const TrajectoryProblem& problem, const OptimizedTrajectory& drive,
                                 TrajectoryEvaluation drive_dense, const SegmentSolver& solve,
                                 const terrain::SurfaceMapper& terrain, const power::PowerConfig& power);

}  // namespace rtgnav::planner
