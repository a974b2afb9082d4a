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

namespace {

// The trajectory being followed at time t: the last one received by then.
const TrackedTrajectory* active_at(const MissionLog& log, double t) {
  const TrackedTrajectory* active = nullptr;
  for (const auto& trajectory : log.trajectories) {
    if (trajectory.received_s <= t) active = &trajectory;
  }
  return active;
}

}  // namespace

MissionMetrics evaluate_mission(const MissionLog& log, const terrain::SurfaceMapper& truth,
                                const power::PowerConfig& power) {
  MissionMetrics m;
  m.reached_goal = log.ending == MissionEnding::ReachedGoal;
  m.ending = to_string(log.ending);
  m.power_limit_w = power.nominal_limit_w() + power.battery.max_discharge_w;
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
    const TrackedTrajectory* active = active_at(log, odom.t_s);
    if (!active || odom.t_s < active->start_s) continue;
    const double t = odom.t_s - active->start_s;
    const Eigen::Vector3d ref = active->spline.position(t);
    const Eigen::Vector3d ref_velocity = t < active->spline.duration() ? active->spline.velocity(t) : Eigen::Vector3d::Zero();
    const Eigen::Vector2d offset = odom.pose.head<2>() - ref.head<2>();
    const double lateral = -std::sin(ref.z()) * offset.x() + std::cos(ref.z()) * offset.y();
    const double forward = odom.v_body_m_s * std::cos(odom.pitch_rad);
    lateral2 += lateral * lateral;
    speed2 += std::pow(forward - std::hypot(ref_velocity.x(), ref_velocity.y()), 2);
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
  for (const auto& reading : log.battery) m.min_soc = std::min(m.min_soc, reading.soc);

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
                "\"duration_s\": %.3f, \"energy_wh\": %.4f, \"violation_s\": %.3f, \"min_soc\": %.4f, \"replans\": %d, "
                "\"sim_time_s\": %.3f, \"wall_time_s\": %.3f}",
                m.planner.c_str(), m.reached_goal ? "true" : "false", m.ending.c_str(), m.p_pmax_w, m.p_tmax_w,
                m.power_limit_w, m.e_y_rms_m, m.e_vx_rms_m_s, m.plan_time_ms, m.duration_s, m.energy_wh, m.violation_s,
                m.min_soc, m.replans, m.sim_time_s, m.wall_time_s);
  return buffer;
}

}  // namespace rtgnav_tools
