// The paper's metrics of a mission run (DESIGN.md "Metrics"), from its log and ground
// truth only — independent of the components that drove the rover:
//   P_pmax  peak P_cons along the trajectory being tracked (each one from its arrival to
//           the next), sampled at 100 Hz with the true terrain's angles
//   P_tmax  peak power the simulated rover drew (/power/measured)
//   e_y     RMS cross-track offset of the odometry from the reference pose at the same time
//   e_vx    RMS of forward (projected) speed minus the reference speed
// and planning time, duration, energy, time above the cap, lowest state of charge, replans.
#pragma once

#include <string>

#include "mission_log.hpp"
#include "rtgnav_power/power_config.hpp"
#include "rtgnav_terrain/surface_pose.hpp"

namespace rtgnav_tools {

// The reference the rover was tracking at an odometry sample (the last trajectory received
// by then, once started) and the errors against it.
struct TrackingSample {
  const TrackedTrajectory* trajectory = nullptr;  // null: not tracking yet
  double t_in_trajectory_s = 0;
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  double v_ref_m_s = 0, lateral_error_m = 0, speed_error_m_s = 0;
};
TrackingSample tracking_sample(const MissionLog& log, const OdometrySample& odom);

struct MissionMetrics {
  std::string planner;
  bool reached_goal = false;
  std::string ending;
  double p_pmax_w = 0, p_tmax_w = 0, power_limit_w = 0;
  double e_y_rms_m = 0, e_vx_rms_m_s = 0;
  double plan_time_ms = 0;     // mean over the plans made
  double duration_s = 0;       // from the first trajectory's start to the end of the mission
  double energy_wh = 0;        // measured power integrated over the mission
  double violation_s = 0;      // time the measured power spent above the cap
  double min_soc = 1;
  double hold_s = 0;           // time power_budget held the rover to recharge (each report holds to the next)
  int replans = 0;
  double sim_time_s = 0, wall_time_s = 0;
};

MissionMetrics evaluate_mission(const MissionLog& log, const rtgnav::terrain::SurfaceMapper& truth,
                                const rtgnav::power::PowerConfig& power);

// One JSON object with the keys of issue 9 (`planner, reached_goal, p_pmax_w, ...`).
std::string to_json(const MissionMetrics& metrics);

}  // namespace rtgnav_tools
