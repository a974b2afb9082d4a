// What a mission run records (from the topics, stamped with sim time) for the evaluator:
// everything the paper's metrics need, nothing of DDS.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "rtgnav_planner/quintic_spline.hpp"

namespace rtgnav_tools {

struct OdometrySample {
  double t_s;
  Eigen::Vector3d pose;           // projected x, y, yaw
  double pitch_rad;               // from the 3D attitude
  double v_body_m_s;              // what the wheels do
};

struct PowerMeasurement {
  double t_s;
  double consumed_w;              // /power/measured: what the rover drew
};

struct BatteryReading {
  double t_s;
  double soc, limit_w;            // /power/status
  bool hold_requested = false;    // power_budget asks the rover to stand and recharge
};

struct TrackedTrajectory {
  double received_s;              // when it arrived: it is followed from then until the next
  double start_s;                 // its start_time
  uint32_t id;
  rtgnav::planner::QuinticSpline<3> spline;
};

struct TrackerReport {
  double t_s;
  int source;                     // rtgnav_msgs/TrackingStatus SOURCE_*
  double power_bias_w;
  double commanded_speed_m_s;     // body speed sent on /cmd_vel
};

struct PlannerReport {
  double t_s;
  bool planned;                   // false: a failure (reason)
  double planning_time_s;
  std::string reason;
};

enum class MissionEnding { ReachedGoal, Timeout, Stuck };
const char* to_string(MissionEnding ending);

struct MissionLog {
  std::vector<OdometrySample> odometry;
  std::vector<PowerMeasurement> power;
  std::vector<BatteryReading> battery;
  std::vector<TrackedTrajectory> trajectories;
  std::vector<PlannerReport> plans;
  std::vector<TrackerReport> tracker;
  MissionEnding ending = MissionEnding::Timeout;
  double goal_time_s = 0;         // sim time the mission ended
  double wall_time_s = 0;
};

}  // namespace rtgnav_tools
