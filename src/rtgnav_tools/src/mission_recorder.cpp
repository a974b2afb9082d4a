#include "mission_recorder.hpp"

#include <cmath>
#include <cstdio>

#include "geometry_msgs/msg/pose_stamped.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_core/subscription.hpp"
#include "rtgnav_msgs/msg/planner_status.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_msgs/msg/spline_trajectory.hpp"
#include "rtgnav_msgs/msg/tracking_status.hpp"
#include "rtgnav_planner/trajectory_message.hpp"
#include "rtgnav_terrain/surface_pose.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

struct MissionRecorder::Subscriptions {
  std::shared_ptr<SubscriptionBase> odom, power, status, trajectory, planner, tracker;
};

MissionRecorder::MissionRecorder(const NodeOptions& options, MissionLog& log)
    : log_(log), node_(std::make_shared<Node>("mission", options)), subscriptions_(std::make_shared<Subscriptions>()) {
  Subscriptions& s = *subscriptions_;
  s.odom = node_->create_subscription<nav_msgs::msg::Odometry>(
      "/odom", SensorDataQoS(), [this](const nav_msgs::msg::Odometry& odom) {
        OdometrySample sample;
        sample.t_s = Time(odom.header().stamp()).seconds();
        const auto& q = odom.pose().pose().orientation();
        const terrain::BodyAngles body = terrain::body_angles(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()));
        sample.pitch_rad = body.pitch_rad;
        sample.pose = {odom.pose().pose().position().x(), odom.pose().pose().position().y(), body.yaw_rad};
        sample.v_body_m_s = odom.twist().twist().linear().x();
        log_.odometry.push_back(sample);
      });
  s.power = node_->create_subscription<rtgnav_msgs::msg::PowerSample>(
      "/power/measured", QoS(10), [this](const rtgnav_msgs::msg::PowerSample& sample) {
        log_.power.push_back({Time(sample.header().stamp()).seconds(), sample.consumed_w()});
      });
  s.status = node_->create_subscription<rtgnav_msgs::msg::PowerStatus>(
      "/power/status", QoS(10), [this](const rtgnav_msgs::msg::PowerStatus& status) {
        log_.battery.push_back(
            {Time(status.header().stamp()).seconds(), status.battery_soc(), status.limit_w(), status.hold_requested()});
      });
  s.trajectory = node_->create_subscription<rtgnav_msgs::msg::SplineTrajectory>(
      "/trajectory", TransientLocalQoS(1), [this](const rtgnav_msgs::msg::SplineTrajectory& message) {
        try {
          log_.trajectories.push_back({node_->now().seconds(), Time(message.start_time()).seconds(),
                                       message.trajectory_id(), planner::spline_from_message(message)});
        } catch (const std::invalid_argument&) {
          // The tracker refuses it too (and says why): nothing is followed.
        }
      });
  s.planner = node_->create_subscription<rtgnav_msgs::msg::PlannerStatus>(
      "/planner/status", TransientLocalQoS(1), [this](const rtgnav_msgs::msg::PlannerStatus& status) {
        namespace S = rtgnav_msgs::msg::PlannerStatus_Constants;
        if (status.state() == S::STATE_PLANNED || status.state() == S::STATE_FAILED) {
          log_.plans.push_back({Time(status.header().stamp()).seconds(), status.state() == S::STATE_PLANNED,
                                status.planning_time_s(), status.reason()});
        }
      });
  s.tracker = node_->create_subscription<rtgnav_msgs::msg::TrackingStatus>(
      "/nmpc_tracker/status", QoS(10), [this](const rtgnav_msgs::msg::TrackingStatus& status) {
        log_.tracker.push_back({Time(status.header().stamp()).seconds(), int(status.source()), status.power_bias_w(),
                                status.commanded_speed_m_s()});
      });
  goal_publisher_ = node_->create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose", TransientLocalQoS(1));
}

void MissionRecorder::send_goal(const ScenarioWorld& world) {
  geometry_msgs::msg::PoseStamped goal;
  goal.header().frame_id("map");
  goal.header().stamp(node_->now().to_msg());
  goal.pose().position().x(world.goal.x());
  goal.pose().position().y(world.goal.y());
  goal.pose().orientation().z(std::sin(world.goal.z() / 2));
  goal.pose().orientation().w(std::cos(world.goal.z() / 2));
  goal_publisher_->publish(goal);
}

size_t MissionRecorder::goal_subscribers() const { return goal_publisher_->get_subscription_count(); }

MissionEndings::MissionEndings(const ScenarioWorld& world, double stuck_after_s, double start_s)
    : world_(world), stuck_after_s_(stuck_after_s), best_time_s_(start_s) {}

std::optional<MissionEnding> MissionEndings::check(const MissionLog& log, double now_s) {
  if (log.odometry.empty()) return now_s >= world_.timeout_s ? std::optional(MissionEnding::Timeout) : std::nullopt;
  const OdometrySample& last = log.odometry.back();
  const double distance = (last.pose.head<2>() - world_.goal.head<2>()).norm();
  if (distance <= world_.goal_tolerance_m && std::abs(last.v_body_m_s) < 0.05) return MissionEnding::ReachedGoal;
  if (!log.trajectories.empty()) {  // a planned standstill (a recharging wait) is no lack of progress
    const TrackedTrajectory& active = log.trajectories.back();
    const double t = now_s - active.start_s;
    if (t < active.spline.duration() && active.spline.velocity(std::max(0.0, t)).head<2>().norm() < 1e-3) best_time_s_ = now_s;
  }
  if (distance < best_distance_m_ - 0.5) {
    best_distance_m_ = distance;
    best_time_s_ = now_s;
  }
  if (now_s - best_time_s_ > stuck_after_s_) return MissionEnding::Stuck;
  if (now_s >= world_.timeout_s) return MissionEnding::Timeout;
  return std::nullopt;
}

std::string MissionEndings::progress(const MissionLog& log, const std::string& label, double now_s) const {
  const double distance =
      log.odometry.empty() ? NAN : (log.odometry.back().pose.head<2>() - world_.goal.head<2>()).norm();
  const double power_w = log.power.empty() ? 0.0 : log.power.back().consumed_w;
  const double soc = log.battery.empty() ? 1.0 : log.battery.back().soc;
  char line[200];
  std::snprintf(line, sizeof(line), "%s: t %6.1f s, %6.1f m to go, %6.1f W of %5.1f W, soc %5.1f %%, %zu replans",
                label.c_str(), now_s, distance, power_w, world_.power.cap_w(), 100 * soc,
                log.trajectories.empty() ? size_t(0) : log.trajectories.size() - 1);
  return line;
}

}  // namespace rtgnav_tools
