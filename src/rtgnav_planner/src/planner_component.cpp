// planner: plans on /terrain/map from /odom to each /goal_pose with rtgnav_planner's
// pipeline; publishes /trajectory (rtgnav_msgs/SplineTrajectory with its planned power
// profile) and /plan (nav_msgs/Path), transient local, and ~/status — a failure is a
// status with its reason, never an empty or stale trajectory. It replans from the current
// state on a new goal, when a new map puts an obstacle within the rover's half width of
// the rest of the trajectory, when the rover strays from it by more than
// replan_tracking_error_m, when odometry comes again after a gap of replan_odometry_gap_s
// (a link cut: the rover was on its own, its deadman braked it), and when power_budget
// releases a hold; a goal whose first plan
// failed is tried again on each new map; a trajectory starts at the instant of its start
// state (planning takes time); while a hold is requested it publishes a waiting
// trajectory at the current pose. A goal with a position that is not finite or no unit
// quaternion is refused (a failed status with the reason); the goal before it stands.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "geometry_msgs/msg/pose_stamped.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "nav_msgs/msg/path.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_core/silence_watch.hpp"
#include "rtgnav_msgs/msg/planner_status.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_terrain/terrain_map_message.hpp"
#include "rtgnav_msgs/msg/spline_trajectory.hpp"
#include "rtgnav_msgs/msg/terrain_map.hpp"
#include "rtgnav_planner/corridor_check.hpp"
#include "rtgnav_planner/distance_field.hpp"
#include "rtgnav_planner/planner.hpp"
#include "rtgnav_planner/trajectory_message.hpp"

namespace rtgnav_planner {

using namespace rtgnav;
namespace Status = rtgnav_msgs::msg::PlannerStatus_Constants;

double yaw_of(const geometry_msgs::msg::Quaternion& q) {
  return terrain::body_angles(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z())).yaw_rad;
}

// Why a goal cannot be planned to whatever the map, or "": a position that is not finite,
// an orientation that is no unit quaternion (all zeros, NaN: its yaw would be arbitrary).
std::string invalid_goal_reason(const geometry_msgs::msg::Pose& goal) {
  const auto& p = goal.position();
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
    return "its position (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) +
           ") is not finite";
  }
  const auto& q = goal.orientation();
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (!(std::abs(norm - 1.0) <= 0.01)) {  // NaN fails too
    return "its orientation (x " + std::to_string(q.x()) + ", y " + std::to_string(q.y()) + ", z " +
           std::to_string(q.z()) + ", w " + std::to_string(q.w()) + ") is not a unit quaternion";
  }
  return "";
}

class PlannerComponent : public Node {
 public:
  explicit PlannerComponent(const NodeOptions& options) : Node("planner", options) {
    const std::string power_file = declare_parameter<std::string>("power_config_file", "");
    power_ = power_file.empty() ? power::PowerConfig{} : power::load_power_config(power_file);
    mode_ = planner::parse_planner_mode(declare_parameter<std::string>("mode", "energy"));
    config_.waypoint_spacing_m = declare_parameter<double>("waypoint_spacing_m", config_.waypoint_spacing_m);
    config_.optimizer.weight_time = declare_parameter<double>("weight_time", config_.optimizer.weight_time);
    power_sample_period_s_ = declare_parameter<double>("power_sample_period_s", 0.1);
    replan_tracking_error_m_ = declare_parameter<double>("replan_tracking_error_m", 1.0);
    replan_min_interval_s_ = declare_parameter<double>("replan_min_interval_s", 1.0);
    max_lookahead_s_ = declare_parameter<double>("replan_max_lookahead_s", 3.0);
    replan_odometry_gap_s_ = declare_parameter<double>("replan_odometry_gap_s", 0.5);
    if (!(replan_odometry_gap_s_ > 0)) {
      throw std::invalid_argument("planner: parameter 'replan_odometry_gap_s' must be > 0 s");
    }
    // Plans keep this far under the cap: the perceived map's slopes are not the ground's.
    config_.optimizer.cap_headroom_w = declare_parameter<double>("power_headroom_w", 1.0);
    power_status_ = SilenceWatch(declare_parameter<double>("power_status_timeout_s", 1.0));
    map_watch_ = SilenceWatch(declare_parameter<double>("map_stale_after_s", 3.0));
    if (!(config_.optimizer.cap_headroom_w >= 0)) {
      throw std::invalid_argument("planner: parameter 'power_headroom_w' must be >= 0 W");
    }

    trajectory_publisher_ = create_publisher<rtgnav_msgs::msg::SplineTrajectory>("/trajectory", TransientLocalQoS(1));
    path_publisher_ = create_publisher<nav_msgs::msg::Path>("/plan", TransientLocalQoS(1));
    status_publisher_ = create_publisher<rtgnav_msgs::msg::PlannerStatus>("~/status", TransientLocalQoS(1));
    map_subscription_ = create_subscription<rtgnav_msgs::msg::TerrainMap>(
        "/terrain/map", TransientLocalQoS(1), [this](std::shared_ptr<const rtgnav_msgs::msg::TerrainMap> map) {
          // Converted once here, with its clearance map: the corridor check and every plan on it share them.
          try {
            auto grid = std::make_shared<const terrain::TerrainGrid>(terrain::grid_from_message(*map));
            map_clearance_ = std::make_shared<const terrain::TerrainGrid>(planner::clearance_map(*grid));
            map_ = std::move(grid);
            map_watch_.heard(now());
            if (warned_map_stale_) RTGNAV_INFO(get_logger(), "/terrain/map is back: planning on fresh maps again");
            warned_map_stale_ = false;
          } catch (const std::exception& error) {  // the last good map stays
            publish_status(Status::STATE_FAILED, std::string("bad terrain map: ") + error.what());
            return;
          }
          if (pending_goal_ || failed_goal_) {  // a goal that failed on the last map may not on this one
            plan();
          } else if (active_ && may_replan() && trajectory_needs_replan_on_new_map()) {
            plan();
          }
        });
    odom_subscription_ = create_subscription<nav_msgs::msg::Odometry>(
        "/odom", SensorDataQoS(), [this](std::shared_ptr<const nav_msgs::msg::Odometry> odom) {
          const double gap_s = odom_ ? (Time(odom->header().stamp()) - Time(odom_->header().stamp())).seconds() : 0.0;
          const bool after_a_gap = gap_s >= replan_odometry_gap_s_ && Time(odom_->header().stamp()).nanoseconds() > 0;
          odom_ = std::move(odom);
          if (pending_goal_ && map_) {
            plan();
          } else if (active_ && after_a_gap && planned_time_s() < active_->duration()) {
            // Where the rover is, not where the trajectory went on to without it: from there
            // the controller raced back 1-2 m at v_max on a climb (real time: over the cap).
            RTGNAV_INFO(get_logger(), "replanning: odometry again after %.2f s without", gap_s);
            plan(true);
          } else if (active_ && may_replan() && tracking_error_m() > replan_tracking_error_m_) {
            RTGNAV_INFO(get_logger(), "replanning: %.2f m off the trajectory", tracking_error_m());
            plan();
          }
        });
    power_subscription_ = create_subscription<rtgnav_msgs::msg::PowerStatus>(
        "/power/status", QoS(10), [this](const rtgnav_msgs::msg::PowerStatus& status) {
          power_status_.heard(now());
          // A report with a battery in it (a default message has none).
          if (status.battery_capacity_wh() > 0 && std::isfinite(status.battery_soc())) battery_soc_ = status.battery_soc();
          if (status.hold_requested() && !holding_) {
            holding_ = true;
            hold();
          } else if (!status.hold_requested() && holding_) {
            holding_ = false;
            if (has_goal_) plan();  // released: on to the goal from where the rover is
          }
        });
    goal_subscription_ = create_subscription<geometry_msgs::msg::PoseStamped>(
        "/goal_pose", TransientLocalQoS(1), [this](const geometry_msgs::msg::PoseStamped& goal) {
          if (const std::string why = invalid_goal_reason(goal.pose()); !why.empty()) {
            publish_status(Status::STATE_FAILED, "goal rejected: " + why);  // the goal before it stands
            return;
          }
          goal_ = goal;
          has_goal_ = true;
          pending_goal_ = true;
          failed_goal_ = false;
          plan();
        });
    // Says when a source goes quiet even while nothing is planned (the rover on its way).
    watch_timer_ = create_timer(Duration::from_seconds(1.0), [this] {
      warn_when_map_stale();
      warn_when_power_status_stopped();
    });
  }

 private:
  void publish_status(uint8_t state, const std::string& reason, const planner::Plan* plan = nullptr) {
    rtgnav_msgs::msg::PlannerStatus status;
    status.header().stamp(now().to_msg());
    status.state(state);
    status.reason(reason);
    status.trajectory_id(trajectory_id_);
    status.planner_mode(planner::to_string(mode_));
    if (plan) {
      status.planning_time_s(plan->planning_time_ms / 1000);
      status.planned_peak_power_w(plan->planned_peak_w);
      status.power_limit_w(plan->power_limit_w);
      status.duration_s(plan->duration_s);
      status.lower_bound_s(plan->lower_bound_s);
    }
    status_publisher_->publish(status);
    // A failed goal is tried again on every map (several a second): the same reason is said once.
    if (state == Status::STATE_FAILED && reason != last_failure_) RTGNAV_WARN(get_logger(), "no plan: %s", reason.c_str());
    last_failure_ = state == Status::STATE_FAILED ? reason : "";
  }

  // Replans for tracking or map changes at most every replan_min_interval_s (each takes
  // tens to hundreds of milliseconds).
  bool may_replan() const { return (now() - active_start_).seconds() >= replan_min_interval_s_; }

  // Time into the active trajectory (its waits included) now.
  double planned_time_s() const { return std::clamp((now() - active_start_).seconds(), 0.0, active_->duration()); }

  double tracking_error_m() const {
    if (!active_ || !odom_ || now() < active_start_) return 0.0;  // not started: the rover is on the one before
    const Eigen::Vector3d expected = active_->position(planned_time_s());
    return std::hypot(odom_->pose().pose().position().x() - expected.x(),
                      odom_->pose().pose().position().y() - expected.y());
  }

  // When the odometry was measured; now for a stamp that is unset, in the future or over a
  // second old (a hand-published /odom), which would start a trajectory long over.
  Time odometry_instant() const {
    const Time stamp(odom_->header().stamp()), current = now();
    const double age_s = (current - stamp).seconds();
    return age_s >= 0 && age_s <= 1.0 ? stamp : current;
  }

  // The active trajectory checked on a new map. A map on which it cannot be evaluated (NaN
  // heights under it: cells no prior and no scan covered) is a reason to plan again, not to
  // stop the component (an exception out of a callback ends the process).
  bool trajectory_needs_replan_on_new_map() {
    try {
      return corridor_blocked() || over_the_cap();
    } catch (const std::exception& error) {
      RTGNAV_WARN(get_logger(), "replanning: the trajectory cannot be checked on the new map: %s", error.what());
      return true;
    }
  }

  // Does the new map put an obstacle within half the rover's width of what is left to drive?
  // planner::first_newly_blocked on the active trajectory's rest.
  bool corridor_blocked() {
    const auto blocked = planner::first_newly_blocked(*active_, planned_time_s(), *map_clearance_, *planned_clearance_,
                                                      0.5 * power_.rover.footprint_width_m, map_->resolution_m());
    if (blocked) {
      RTGNAV_INFO(get_logger(), "replanning: the new map blocks the trajectory at (%.1f, %.1f) m: clearance %.2f m, "
                  "%.2f m when planned", blocked->position_m.x(), blocked->position_m.y(), blocked->clearance_m,
                  blocked->planned_clearance_m);
    }
    return blocked.has_value();
  }

  // On a new map the rest of the trajectory may draw more than the cap where the map it was
  // planned on was coarser (the prior) or had not seen a slope: energy and speedcap plans
  // are replanned (the baseline ignores the cap by design).
  bool over_the_cap() {
    if (mode_ == planner::PlannerMode::Baseline) return false;
    const terrain::SurfaceMapper mapper = mapper_on(*map_);
    const auto dense = planner::evaluate_trajectory(*active_, mapper, power_, 1.0 / power_sample_period_s_);
    const double now_s = planned_time_s();
    for (const auto& sample : dense.samples) {
      if (sample.t_s >= now_s && sample.p_cons_w > power_.cap_w()) {
        RTGNAV_INFO(get_logger(), "replanning: on the new map the trajectory draws %.1f W at (%.1f, %.1f) m, over the "
                    "cap %.1f W", sample.p_cons_w, sample.x_m, sample.y_m, power_.cap_w());
        return true;
      }
    }
    return false;
  }

  // A waiting trajectory at the current pose while power_budget holds the rover.
  void hold() {
    if (!odom_) return;
    const auto& pose = odom_->pose().pose();
    auto message = std::make_unique<rtgnav_msgs::msg::SplineTrajectory>();
    message->header().stamp(now().to_msg());
    message->header().frame_id("map");
    message->start_time(now().to_msg());
    message->trajectory_id(++trajectory_id_);
    const Eigen::Vector3d here{pose.position().x(), pose.position().y(), yaw_of(pose.orientation())};
    planner::append_pieces(*message, planner::QuinticSpline<3>::at_rest(here, 3600.0), {true});  // until released
    message->power_sample_period_s(power_sample_period_s_);
    message->planned_power_w().push_back(power_.rover.base_load.total_w());
    message->power_limit_w(power_.cap_w());
    trajectory_publisher_->publish(std::move(message));
    active_.reset();
    publish_status(Status::STATE_WAITING, "holding: power_budget asks to recharge");
  }

  // `from_odometry`: from the rover's odometry even when it follows the active trajectory.
  void plan(bool from_odometry = false) {
    if (holding_) return;  // the hold's waiting trajectory stands until released
    if (!map_ || !odom_) {
      publish_status(Status::STATE_WAITING, !map_ ? "no terrain map yet" : "no odometry yet");
      return;
    }
    const bool no_trajectory_for_goal = pending_goal_ || failed_goal_;  // not a replan: nothing to follow
    pending_goal_ = false;
    try {
      const std::shared_ptr<const terrain::TerrainGrid> map = map_;  // alive for the mapper's references
      const std::shared_ptr<const terrain::TerrainGrid> clearance = map_clearance_;
      const terrain::TerrainGrid& grid = *map;
      const terrain::SurfaceMapper mapper = mapper_on(grid);
      planner::PlanRequest request;
      // The new trajectory starts at the instant of its start state, not when it is
      // published: planning takes 0.2 s here and seconds under load, time the rover drives
      // on. Stamped at publishing, the rover was that far ahead of the new reference.
      Time start_time;
      if (active_ && !from_odometry && tracking_error_m() <= replan_tracking_error_m_) {
        // The rover follows the active trajectory: start from its state a little ahead, so
        // the new one is continuous in velocity and acceleration for the controller and
        // starts after it arrives: 1.5 x the last plan's latency (0 in a discrete-event
        // mission, where planning takes no simulated time; seconds on a loaded machine,
        // where the rover otherwise drove past the branch point before the plan came).
        const double lookahead_s = std::min(1.5 * planning_latency_s_, max_lookahead_s_);
        const double t = std::min(planned_time_s() + lookahead_s, active_->duration());
        request.start_pose = active_->position(t);
        request.start_velocity = active_->velocity(t);
        request.start_acceleration = active_->acceleration(t);
        start_time = active_start_ + Duration::from_seconds(t);
      } else {
        // From the rover's odometry (projected velocity, acceleration unknown: zero).
        start_time = odometry_instant();
        const auto& pose = odom_->pose().pose();
        request.start_pose = {pose.position().x(), pose.position().y(), yaw_of(pose.orientation())};
        const double v = odom_->twist().twist().linear().x();
        request.start_velocity = {v * std::cos(request.start_pose.z()), v * std::sin(request.start_pose.z()),
                                  odom_->twist().twist().angular().z()};
      }
      request.goal_pose = {goal_.pose().position().x(), goal_.pose().position().y(), yaw_of(goal_.pose().orientation())};
      // The energy budget starts from the battery as power_budget reports it now, not as
      // the configuration had it at the start (a replan late in a drive planned on a full
      // battery's charge).
      power::PowerConfig power_now = power_;
      if (battery_soc_) power_now.battery.soc0 = std::clamp(*battery_soc_, 0.0, 1.0);
      warn_when_power_status_stopped();
      warn_when_map_stale();
      const Time asked = now();
      const planner::Plan plan = planner::plan_trajectory(grid, mapper, power_now, request, mode_, config_,
                                                          clearance.get());
      planning_latency_s_ = (now() - asked).seconds();
      publish_plan(plan, mapper, start_time);
      active_ = plan.trajectory;
      active_start_ = start_time;
      planned_clearance_ = clearance;
      failed_goal_ = false;
      publish_status(Status::STATE_PLANNED, map_stale_reason(), &plan);
      RTGNAV_INFO(get_logger(), "planned %.1f m in %.0f ms: %.1f s, peak %.1f W of %.1f W", plan.length_m,
                  plan.planning_time_ms, plan.duration_s, plan.planned_peak_w, plan.power_limit_w);
    } catch (const std::exception& error) {
      // A goal's first plan that fails is tried again on the next map: the map fills in as
      // the rover sees more (a start on cells not perceived yet). A replan that fails leaves
      // the controller on the trajectory it has, unwatched. (Watching it and trying again
      // was tried: mission_small's energy run then replanned onto a loop round the hill and
      // ended stuck; README, "Known limits".)
      active_.reset();
      failed_goal_ = no_trajectory_for_goal;
      publish_status(Status::STATE_FAILED, error.what());
    }
  }

  void publish_plan(const planner::Plan& plan, const terrain::SurfaceMapper& mapper, Time start_time) {
    const Time stamp = now();
    auto message = std::make_unique<rtgnav_msgs::msg::SplineTrajectory>();
    message->header().stamp(stamp.to_msg());
    message->header().frame_id("map");
    message->start_time(start_time.to_msg());
    message->trajectory_id(++trajectory_id_);
    message->planner_mode(plan.mode == planner::PlannerMode::Energy     ? rtgnav_msgs::msg::SplineTrajectory_Constants::MODE_ENERGY
                          : plan.mode == planner::PlannerMode::Baseline ? rtgnav_msgs::msg::SplineTrajectory_Constants::MODE_BASELINE
                                                                        : rtgnav_msgs::msg::SplineTrajectory_Constants::MODE_SPEEDCAP);
    planner::append_pieces(*message, plan.trajectory, plan.piece_is_wait);
    const auto dense = planner::evaluate_trajectory(plan.trajectory, mapper, power_, 1.0 / power_sample_period_s_);
    message->power_sample_period_s(power_sample_period_s_);
    for (const auto& sample : dense.samples) message->planned_power_w().push_back(sample.p_cons_w);
    message->power_limit_w(plan.power_limit_w);
    message->planned_peak_power_w(plan.planned_peak_w);
    message->planned_energy_wh(plan.energy_wh);
    message->planning_time_s(plan.planning_time_ms / 1000);

    auto path = std::make_unique<nav_msgs::msg::Path>();
    path->header(message->header());
    for (double t = 0; t <= plan.trajectory.duration() + 1e-9; t += 0.5) {
      const Eigen::Vector3d p = plan.trajectory.position(t);
      geometry_msgs::msg::PoseStamped pose;
      pose.header().stamp((start_time + Duration::from_seconds(t)).to_msg());
      pose.header().frame_id("map");
      pose.pose().position().x(p.x());
      pose.pose().position().y(p.y());
      pose.pose().position().z(mapper.pose(p.x(), p.y(), p.z()).height_m);
      pose.pose().orientation().z(std::sin(p.z() / 2));
      pose.pose().orientation().w(std::cos(p.z() / 2));
      path->poses().push_back(pose);
    }
    trajectory_publisher_->publish(std::move(message));
    path_publisher_->publish(std::move(path));
  }

  // The rover's footprint on a map (the grid must outlive the mapper).
  terrain::SurfaceMapper mapper_on(const terrain::TerrainGrid& grid) const {
    return terrain::SurfaceMapper(grid, {power_.rover.footprint_length_m, power_.rover.footprint_width_m});
  }

  // power_budget gone quiet (killed, or its link cut): say what the plan is made on.
  void warn_when_power_status_stopped() {
    const bool stopped = power_status_.silent(now());
    if (stopped && !warned_power_status_stopped_) {
      RTGNAV_WARN(get_logger(), "no /power/status for %.1f s: planning on the configured nominal cap %.1f W and the "
                  "last reported charge %.1f %%", power_status_.silent_for_s(now()), power_.cap_w(),
                  100 * battery_soc_.value_or(power_.battery.soc0));
    }
    warned_power_status_stopped_ = stopped;
  }

  // perception gone quiet (killed, or its link cut): the plans go on on the last map, and say so.
  std::string map_stale_reason() const {
    if (!map_watch_.silent(now())) return "";
    char reason[96];
    std::snprintf(reason, sizeof reason, "on a stale map: no /terrain/map for %.1f s", map_watch_.silent_for_s(now()));
    return reason;
  }

  void warn_when_map_stale() {
    if (warned_map_stale_ || !map_ || !map_watch_.silent(now())) return;
    warned_map_stale_ = true;
    RTGNAV_WARN(get_logger(), "no /terrain/map for %.1f s (perception down?): planning on the last map",
                map_watch_.silent_for_s(now()));
  }

  power::PowerConfig power_;
  SilenceWatch power_status_, map_watch_;
  bool warned_map_stale_ = false;
  std::string last_failure_;  // the reason of the last status, when it was a failure
  bool warned_power_status_stopped_ = false;
  std::optional<double> battery_soc_;  // from /power/status, once it came
  planner::PlannerMode mode_ = planner::PlannerMode::Energy;
  planner::PlannerConfig config_;
  double power_sample_period_s_ = 0.1;
  double replan_tracking_error_m_ = 1.0, replan_min_interval_s_ = 1.0, replan_odometry_gap_s_ = 0.5;
  double planning_latency_s_ = 0;  // of the last plan, in node time
  double max_lookahead_s_ = 3.0;
  bool failed_goal_ = false;  // the goal's last plan failed: retry on the next map
  std::optional<planner::QuinticSpline<3>> active_;  // the trajectory being followed
  Time active_start_;  // the instant the active trajectory starts at
  bool has_goal_ = false, holding_ = false;
  std::shared_ptr<const terrain::TerrainGrid> map_;
  std::shared_ptr<const terrain::TerrainGrid> map_clearance_;      // planner::clearance_map(*map_), once per map
  std::shared_ptr<const terrain::TerrainGrid> planned_clearance_;  // of the map the active trajectory was planned on
  std::shared_ptr<const nav_msgs::msg::Odometry> odom_;
  geometry_msgs::msg::PoseStamped goal_;
  bool pending_goal_ = false;
  uint32_t trajectory_id_ = 0;
  std::shared_ptr<Publisher<rtgnav_msgs::msg::SplineTrajectory>> trajectory_publisher_;
  std::shared_ptr<Publisher<nav_msgs::msg::Path>> path_publisher_;
  std::shared_ptr<Publisher<rtgnav_msgs::msg::PlannerStatus>> status_publisher_;
  std::shared_ptr<Subscription<rtgnav_msgs::msg::TerrainMap>> map_subscription_;
  std::shared_ptr<Subscription<nav_msgs::msg::Odometry>> odom_subscription_;
  std::shared_ptr<Subscription<geometry_msgs::msg::PoseStamped>> goal_subscription_;
  std::shared_ptr<Subscription<rtgnav_msgs::msg::PowerStatus>> power_subscription_;
  std::shared_ptr<Timer> watch_timer_;
};

}  // namespace rtgnav_planner

RTGNAV_REGISTER_COMPONENT(rtgnav_planner::PlannerComponent)
