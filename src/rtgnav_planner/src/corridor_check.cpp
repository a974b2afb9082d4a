#include "rtgnav_planner/corridor_check.hpp"

namespace rtgnav::planner {

std::optional<BlockedPoint> first_newly_blocked(const QuinticSpline<3>& trajectory, double from_s,
                                                const terrain::TerrainGrid& clearance_now,
                                                const terrain::TerrainGrid& clearance_planned, double min_clearance_m,
                                                double closer_by_m, double step_s) {
  for (double t = from_s; t <= trajectory.duration(); t += step_s) {
    const Eigen::Vector3d p = trajectory.position(t);
    if (!clearance_now.contains(p.x(), p.y())) continue;
    const double now_m = clearance_now.height(p.x(), p.y()), planned_m = clearance_planned.height(p.x(), p.y());
    if (now_m < min_clearance_m && now_m < planned_m - closer_by_m) return BlockedPoint{p.head<2>(), now_m, planned_m};
  }
  return std::nullopt;
}

}  // namespace rtgnav::planner
