#include "mission_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "rtgnav_planner/trajectory_evaluation.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

const char* to_string(MissionEnding ending) {
  switch (ending) {
    case MissionEnding::ReachedGoal: return "reached_goal";
    case MissionEnding::Timeout: return "timeout";
    case MissionEnding::Stuck: return "stuck";
  }
  return "?";
}

TrackingSample tracking_sample(const MissionLog& log, const OdometrySample& odom) {
  TrackingSample sample;
  const TrackedTrajectory* active = nullptr;  // the last one received by then
  for (const auto& trajectory : log.trajectories) {
    if (trajectory.received_s <= odom.t_s) active = &trajectory;
  }
  if (!active || odom.t_s < active->start_s) return sample;
  sample.trajectory = active;
  sample.t_in_trajectory_s = odom.t_s - active->start_s;
  const double t = sample.t_in_trajectory_s;
  sample.reference = active->spline.position(t);
  const Eigen::Vector3d v = t < active->spline.duration() ? active->spline.velocity(t) : Eigen::Vector3d::Zero();
  sample.v_ref_m_s = std::hypot(v.x(), v.y());
  const Eigen::Vector2d offset = odom.pose.head<2>() - sample.reference.head<2>();
  sample.lateral_error_m = -std::sin(sample.reference.z()) * offset.x() + std::cos(sample.reference.z()) * offset.y();
  sample.speed_error_m_s = odom.v_body_m_s * std::cos(odom.pitch_rad) - sample.v_ref_m_s;  // forward (projected) speed
  return sample;
}

MissionMetrics evaluate_mission(const MissionLog& log, const terrain::SurfaceMapper& truth,
                                const power::PowerConfig& power) {
  MissionMetrics m;
  m.reached_goal = log.ending == MissionEnding::ReachedGoal;
  m.ending = to_string(log.ending);
  m.power_limit_w = power.cap_w();
  m.sim_time_s = log.goal_time_s;
  m.wall_time_s = log.wall_time_s;
  const double end_s = log.goal_time_s;

  // P_pmax over each trajectory's own window.
  for (size_t i = 0; i < log.trajectories.size(); ++i) {
    const auto& trajectory = log.trajectories[i];
    const double until = i + 1 < log.trajectories.size() ? log.trajectories[i + 1].received_s : end_s;
    const auto dense = planner::evaluate_trajectory(trajectory.spline, truth, power, 100.0, trajectory.start_s);
    for (const auto& sample : dense.samples) {
      if (sample.t_s >= trajectory.received_s - 1e-9 && sample.t_s <= until + 1e-9) {
        m.p_pmax_w = std::max(m.p_pmax_w, sample.p_cons_w);
      }
    }
  }

  // Tracking errors against the trajectory active at each odometry sample.
  double lateral2 = 0, speed2 = 0;
  size_t tracked = 0;
  for (const auto& odom : log.odometry) {
    if (odom.t_s > end_s) break;
    const TrackingSample sample = tracking_sample(log, odom);
    if (!sample.trajectory) continue;
    lateral2 += sample.lateral_error_m * sample.lateral_error_m;
    speed2 += sample.speed_error_m_s * sample.speed_error_m_s;
    ++tracked;
  }
  if (tracked > 0) {
    m.e_y_rms_m = std::sqrt(lateral2 / double(tracked));
    m.e_vx_rms_m_s = std::sqrt(speed2 / double(tracked));
  }

  // Measured power: peak, energy (trapezoid), time above the cap (each sample holds until the next).
  for (size_t i = 0; i < log.power.size() && log.power[i].t_s <= end_s; ++i) {
    const auto& sample = log.power[i];
    m.p_tmax_w = std::max(m.p_tmax_w, sample.consumed_w);
    if (i + 1 < log.power.size()) {
      const auto& next = log.power[i + 1];
      const double dt = std::min(next.t_s, end_s) - sample.t_s;
      if (dt <= 0) continue;
      m.energy_wh += 0.5 * (sample.consumed_w + next.consumed_w) * dt / 3600.0;
      if (sample.consumed_w > m.power_limit_w) m.violation_s += dt;
    }
  }
  for (size_t i = 0; i < log.battery.size(); ++i) {
    m.min_soc = std::min(m.min_soc, log.battery[i].soc);
    const double until_s = i + 1 < log.battery.size() ? std::min(log.battery[i + 1].t_s, end_s) : end_s;
    if (log.battery[i].hold_requested && until_s > log.battery[i].t_s) m.hold_s += until_s - log.battery[i].t_s;
  }

  double planning_s = 0;
  int plans = 0;
  for (const auto& report : log.plans) {
    if (!report.planned) continue;
    planning_s += report.planning_time_s;
    ++plans;
  }
  m.plan_time_ms = plans ? 1000.0 * planning_s / plans : 0.0;
  m.replans = std::max(0, int(log.trajectories.size()) - 1);
  m.duration_s = log.trajectories.empty() ? 0.0 : end_s - log.trajectories.front().start_s;
  return m;
}

std::string to_json(const MissionMetrics& m) {
  char buffer[1024];
  std::snprintf(buffer, sizeof buffer,
                "{\"planner\": \"%s\", \"reached_goal\": %s, \"ending\": \"%s\", \"p_pmax_w\": %.3f, \"p_tmax_w\": %.3f, "
                "\"power_limit_w\": %.3f, \"e_y_rms_m\": %.4f, \"e_vx_rms_m_s\": %.4f, \"plan_time_ms\": %.2f, "
                "\"duration_s\": %.3f, \"energy_wh\": %.4f, \"violation_s\": %.3f, \"min_soc\": %.4f, \"hold_s\": %.2f, "
                "\"replans\": %d, "
                "\"sim_time_s\": %.3f, \"wall_time_s\": %.3f}",
                m.planner.c_str(), m.reached_goal ? "true" : "false", m.ending.c_str(), m.p_pmax_w, m.p_tmax_w,
                m.power_limit_w, m.e_y_rms_m, m.e_vx_rms_m_s, m.plan_time_ms, m.duration_s, m.energy_wh, m.violation_s,
                m.min_soc, m.hold_s, m.replans, m.sim_time_s, m.wall_time_s);
  return buffer;
}

}  // namespace rtgnav_tools
