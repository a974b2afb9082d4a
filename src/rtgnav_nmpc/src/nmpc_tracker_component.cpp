// nmpc_tracker: tracks /trajectory with rtgnav_nmpc's controller from /odom, publishing
// /cmd_vel (body speed and yaw rate) at control_rate_hz and ~/status (TrackingStatus) every
// step. Without a trajectory it holds still (zero twist); a new trajectory is tracked from
// its start time (one that starts later replaces the current one then), the inputs
// continuing from the last command (rate limits: no jump); a trajectory that is empty,
// malformed or already over is refused with a warning and the rover stopped. The terrain
// angles for the body mapping come from the odometry's attitude (the rover sits on the
// terrain). The power-aware mode takes the cap from /power/status and learns its power
// bias from /power/measured (each sample against the odometry of its instant).
// Each solve starts from the wheels' measured speed when they are still speeding up to the
// last command (it came late), from that command otherwise. With command_rate_hz set, the
// commands are streamed at that rate from the last step's plan (nmpc::CommandProfile, timed
// from when its first command left), each the plan's input command_lead_s on: a step that
// comes late then leaves the wheels on the plan, where one command per step left them
// holding the last one's speed (real time: a rover slowing on a climb lost that
// deceleration's credit, 4-12 W over the cap; docs/nmpc_real_time.md). When odometry
// comes again after a gap of odometry_gap_s or more (a link cut: the simulator's deadman
// braked the rover meanwhile), or a trajectory is taken that began longer ago, or this
// controller's first one began before now (respawned: the planner's transient-local one),
// the reference is taken up where the rover is on it, not raced back onto where it ran on
// to, and runs on at the rover's pace until the rover is up to its speed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>

#include "geometry_msgs/msg/twist.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_core/silence_watch.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_msgs/msg/spline_trajectory.hpp"
#include "rtgnav_msgs/msg/tracking_status.hpp"
#include "rtgnav_nmpc/nmpc_controller.hpp"
#include "rtgnav_planner/trajectory_message.hpp"
#include "rtgnav_power/motion_power.hpp"

namespace rtgnav_nmpc {

using namespace rtgnav;
namespace Tracking = rtgnav_msgs::msg::TrackingStatus_Constants;

// Projected pose (x, y, yaw) and terrain angles from a 3D odometry pose.
struct OdometryPose {
  Eigen::Vector3d pose;
  nmpc::TerrainAngles angles;
};
OdometryPose odometry_pose(const nav_msgs::msg::Odometry& odom) {
  const auto& p = odom.pose().pose();
  const terrain::BodyAngles body =
      terrain::body_angles(Eigen::Quaterniond(p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z()));
  return {{p.position().x(), p.position().y(), body.yaw_rad}, {body.pitch_rad, body.attitude_rad}};
}

class NmpcTrackerComponent : public Node {
 public:
  explicit NmpcTrackerComponent(const NodeOptions& options) : Node("nmpc_tracker", options) {
    const std::string power_file = declare_parameter<std::string>("power_config_file", "");
    power_ = power_file.empty() ? power::PowerConfig{} : power::load_power_config(power_file);
    const std::string mode = declare_parameter<std::string>("mode", "paper");
    if (mode != "paper" && mode != "power_aware") {
      throw std::invalid_argument("nmpc_tracker: parameter 'mode' is '" + mode + "' (paper, power_aware)");
    }
    const double rate_hz = declare_parameter<double>("control_rate_hz", 20.0);
    if (!(rate_hz > 0)) throw std::invalid_argument("nmpc_tracker: parameter 'control_rate_hz' must be > 0");
    nmpc::ControllerConfig config;
    config.nmpc.dt_s = 1.0 / rate_hz;
    config.nmpc.power_aware = mode == "power_aware";
    config.nmpc.prediction_horizon = int(declare_parameter<int64_t>("prediction_horizon", 20));
    config.nmpc.control_horizon = int(declare_parameter<int64_t>("control_horizon", 10));
    config.nmpc.power_margin_w = declare_parameter<double>("power_margin_w", config.nmpc.power_margin_w);
    config.power_bias_time_constant_s =
        declare_parameter<double>("power_bias_time_constant_s", config.power_bias_time_constant_s);
    if (!(config.power_bias_time_constant_s > 0)) {
      throw std::invalid_argument("nmpc_tracker: parameter 'power_bias_time_constant_s' must be > 0");
    }
    config.deadline_s = declare_parameter<double>("deadline_s", config.deadline_s);
    config.cold_deadline_s = declare_parameter<double>("cold_deadline_s", config.cold_deadline_s);
    config.max_failures = int(declare_parameter<int64_t>("max_failures", config.max_failures));
    // Checked by the controller itself (an unknown one is refused by name when it is made).
    config.linear_solver = declare_parameter<std::string>("linear_solver", config.linear_solver);
    config.speed_lag_threshold_m_s = declare_parameter<double>("speed_lag_threshold_m_s", config.speed_lag_threshold_m_s);
    if (!(config.speed_lag_threshold_m_s >= 0)) {
      throw std::invalid_argument("nmpc_tracker: parameter 'speed_lag_threshold_m_s' must be >= 0");
    }
    const auto& limits = power_.rover.limits;
    config.nmpc.v_max_m_s = limits.v_max_m_s;
    config.nmpc.omega_max_rad_s = limits.omega_max_rad_s;
    config.nmpc.a_max_m_s2 = limits.a_lon_max_m_s2;
    const double command_rate_hz = declare_parameter<double>("command_rate_hz", 0.0);
    if (!(command_rate_hz == 0 || command_rate_hz >= rate_hz)) {
      throw std::invalid_argument("nmpc_tracker: parameter 'command_rate_hz' must be 0 (a command per control step) or >= "
                                  "control_rate_hz, not " + std::to_string(command_rate_hz));
    }
    const double command_lead_s = declare_parameter<double>("command_lead_s", 0.04);
    if (!(command_lead_s >= 0)) throw std::invalid_argument("nmpc_tracker: parameter 'command_lead_s' must be >= 0");
    stream_ = nmpc::CommandStream(command_lead_s);
    stale_after_s_ = declare_parameter<double>("stale_trajectory_s", 1.0);
    odometry_gap_s_ = declare_parameter<double>("odometry_gap_s", odometry_gap_s_);
    if (!(odometry_gap_s_ > 0)) throw std::invalid_argument("nmpc_tracker: parameter 'odometry_gap_s' must be > 0");
    power_status_ = SilenceWatch(declare_parameter<double>("power_status_timeout_s", 1.0));
    controller_ = std::make_unique<nmpc::NmpcController>(config, power_);
    controller_->set_power_limit(power_.cap_w());  // until /power/status
    mode_ = config.nmpc.power_aware ? Tracking::MODE_POWER_AWARE : Tracking::MODE_PAPER;

    cmd_publisher_ = create_publisher<geometry_msgs::msg::Twist>("/cmd_vel", QoS(10));
    status_publisher_ = create_publisher<rtgnav_msgs::msg::TrackingStatus>("~/status", QoS(10));
    trajectory_subscription_ = create_subscription<rtgnav_msgs::msg::SplineTrajectory>(
        "/trajectory", TransientLocalQoS(1),
        [this](const rtgnav_msgs::msg::SplineTrajectory& message) { take(message); });
    odom_subscription_ = create_subscription<nav_msgs::msg::Odometry>(
        "/odom", SensorDataQoS(), [this](std::shared_ptr<const nav_msgs::msg::Odometry> odom) { measure(std::move(odom)); });
    power_subscription_ = create_subscription<rtgnav_msgs::msg::PowerStatus>(
        "/power/status", QoS(10), [this](const rtgnav_msgs::msg::PowerStatus& status) {
          power_status_.heard(now());
          if (nominal_fallback_) {
            nominal_fallback_ = false;
            RTGNAV_INFO(get_logger(), "/power/status is back: tracking on its cap again");
          }
          if (std::isfinite(status.limit_w())) controller_->set_power_limit(status.limit_w());
        });
    // Every 100 Hz sample, not power_budget's 10 Hz summary: the bias learns a patch of
    // ground that resists more within 0.15 s, not half a second (real time: the rover sped
    // up on the old patch's bias, 4 W over the cap). Only the power-aware mode uses a bias:
    // the paper's mode does not take the 100 Hz stream (across a link, on a split graph).
    if (config.nmpc.power_aware) {
      measured_power_subscription_ = create_subscription<rtgnav_msgs::msg::PowerSample>(
          "/power/measured", SensorDataQoS(), [this](const rtgnav_msgs::msg::PowerSample& sample) {
            learn_bias(Time(sample.header().stamp()), sample.consumed_w());
          });
    }
    timer_ = create_timer(Duration::from_seconds(config.nmpc.dt_s), [this] { control(); });
    if (command_rate_hz > 0) {
      stream_timer_ = create_timer(Duration::from_seconds(1.0 / command_rate_hz), [this] { publish_command(false); });
    }
  }

 private:
  void take(const rtgnav_msgs::msg::SplineTrajectory& message) {
    try {
      planner::QuinticSpline<3> spline = planner::spline_from_message(message);
      const Time start(message.start_time());
      const double ended_s = (now() - start).seconds() - spline.duration();
      if (ended_s > stale_after_s_) {
        throw std::invalid_argument("it ended " + std::to_string(ended_s) + " s ago");
      }
      pending_.reset();
      // A replan that starts ahead of the rover on the trajectory it follows: that one until
      // then (at rest at the new start meanwhile would be a stop). It continues the planner's
      // timing of that one: its start is put back as far as a resume put that one back.
      // (One that starts before now, from the odometry, is where the rover was: tracked now.)
      if (reference_ && start > now()) {
        pending_.emplace(
            Pending{nmpc::SplineReference(std::move(spline)), start + shift_, message.trajectory_id(), shift_});
        return;
      }
      track(nmpc::SplineReference(std::move(spline)), start, message.trajectory_id());
    } catch (const std::exception& error) {
      reference_.reset();
      pending_.reset();
      trajectory_id_ = message.trajectory_id();
      refusal_ = "refused trajectory " + std::to_string(message.trajectory_id()) + ": " + error.what() + "; stopping";
      RTGNAV_WARN(get_logger(), "%s", refusal_.c_str());
    }
  }

  // `continued`: a pending replan that continues the trajectory before, with how far its
  // start was put back from the message's.
  void track(nmpc::SplineReference reference, Time start, uint32_t id, std::optional<Duration> continued = {}) {
    reference_.emplace(std::move(reference));
    start_ = start;
    shift_ = continued.value_or(Duration(0));
    trajectory_id_ = id;
    controller_->reset();  // a new problem: no warm start from the old one (inputs continue)
    RTGNAV_INFO(get_logger(), "tracking trajectory %u (%.1f s)", trajectory_id_, reference_->duration_s());
    // A continued replan goes on as the one before did (a resume pending, the wait for the
    // rover). Any other that began more than odometry_gap_s ago, or this controller's first
    // (respawned, it cannot know the rover followed it since its start), is taken up where
    // the rover is on it; a replan from the odometry starts where the rover was.
    if (continued) {
      tracked_before_ = true;
      return;
    }
    const double began_s = (now() - start).seconds();
    resume_.reset();
    waiting_for_the_rover_ = false;
    if (began_s > odometry_gap_s_ || (!tracked_before_ && began_s > 0)) {
      resume_ = Resume{start, "trajectory " + std::to_string(id) + " began " + format_seconds(began_s) + " s ago"};
    }
    tracked_before_ = true;
  }

  // The odometry, and the projected motion state it implies for the power bias.
  void measure(std::shared_ptr<const nav_msgs::msg::Odometry> odom) {
    const OdometryPose here = odometry_pose(*odom);
    const Time stamp(odom->header().stamp());
    const Eigen::Vector2d end_speed(odom->twist().twist().linear().x() * std::cos(here.angles.pitch_rad),
                                    odom->twist().twist().angular().z() * std::cos(here.angles.attitude_rad));
    const double wheel_speed_m_s = odom->twist().twist().linear().x();
    wheel_rate_m_s2_ = 0;
    const double tick_s = odom_ ? (stamp - Time(odom_->header().stamp())).seconds() : 0.0;
    if (tick_s >= odometry_gap_s_ && Time(odom_->header().stamp()).nanoseconds() > 0) {
      const Time last_heard(odom_->header().stamp());
      resume_ = Resume{last_heard - Duration::from_seconds(odometry_gap_s_),
                       "odometry again after " + format_seconds(tick_s) + " s without"};
    }
    if (tick_s > 1e-4) {
      wheel_rate_m_s2_ = (wheel_speed_m_s - odom_->twist().twist().linear().x()) / tick_s;
      // A power sample is the mean over its tick: paired with the mean speeds over the tick
      // and the change of those means, not with the speeds at its end. Against the end's, a
      // tick where the ramp to a command starts or stops reads the acceleration a tick
      // early: ~25 W off at 0.9 m/s, at every command, which a 100 Hz bias would follow.
      const Eigen::Vector2d mean_speed = 0.5 * (end_speed + last_end_speed_);
      power::MotionState state;
      state.xdot_m_s = mean_speed.x() * std::cos(here.pose.z());
      state.ydot_m_s = mean_speed.x() * std::sin(here.pose.z());
      state.psi_rad = here.pose.z();
      state.omega_rad_s = mean_speed.y();
      state.phi_rad = here.angles.pitch_rad;
      state.xi_rad = here.angles.attitude_rad;
      if (!measured_history_.empty() && last_tick_s_ > 0) {
        const MotionSample& before = measured_history_.back();
        const double spacing_s = 0.5 * (last_tick_s_ + tick_s);  // between the two ticks' midpoints
        state.xddot_m_s2 = (state.xdot_m_s - before.state.xdot_m_s) / spacing_s;
        state.yddot_m_s2 = (state.ydot_m_s - before.state.ydot_m_s) / spacing_s;
        state.omegadot_rad_s2 = (state.omega_rad_s - before.state.omega_rad_s) / spacing_s;
        measured_history_.push_back({stamp, state, true});
      } else {
        measured_history_.push_back({stamp, state, false});  // no rate yet: no bias from it
      }
      if (measured_history_.size() > kMeasuredHistory) measured_history_.pop_front();
    }
    last_end_speed_ = end_speed;
    last_tick_s_ = tick_s;
    odom_ = std::move(odom);
    learn_bias_from_samples_awaiting(stamp);
  }

  struct MotionSample {
    Time stamp;
    power::MotionState state;
    bool complete;  // its accelerations known
  };
  static constexpr size_t kMeasuredHistory = 64;  // 0.64 s of 100 Hz odometry

  // The measured state at exactly `stamp` (odometry and power samples share the sim's tick), or null.
  const MotionSample* measured_at(Time stamp) const {
    for (auto it = measured_history_.rbegin(); it != measured_history_.rend(); ++it) {
      if (it->stamp == stamp) return it->complete ? &*it : nullptr;
      if (it->stamp < stamp) break;
    }
    return nullptr;
  }

  // A power sample teaches the bias against the motion state of its own instant; over DDS
  // it may come before that instant's odometry (another topic), so it waits for it a little.
  void learn_bias(Time stamp, double consumed_w) {
    if (!std::isfinite(consumed_w)) return;
    if (const MotionSample* state = measured_at(stamp)) {
      controller_->add_power_measurement(consumed_w, state->state, stamp.seconds());
    } else if (!odom_ || Time(odom_->header().stamp()) < stamp) {
      samples_awaiting_odometry_.push_back({stamp, consumed_w});
      if (samples_awaiting_odometry_.size() > kSamplesAwaitingOdometry) samples_awaiting_odometry_.pop_front();
    }
  }
  void learn_bias_from_samples_awaiting(Time odometry_stamp) {
    while (!samples_awaiting_odometry_.empty() && samples_awaiting_odometry_.front().first <= odometry_stamp) {
      const auto [stamp, consumed_w] = samples_awaiting_odometry_.front();
      samples_awaiting_odometry_.pop_front();
      if (stamp == odometry_stamp) learn_bias(stamp, consumed_w);  // older: its odometry never came
    }
  }
  static constexpr size_t kSamplesAwaitingOdometry = 8;

  // power_budget gone quiet (killed, or its link cut): the last cap it sent may be anything
  // by now, the configured nominal one is what the rover was built for.
  void fall_back_to_nominal_cap_when_power_status_stops() {
    if (nominal_fallback_ || !power_status_.silent(now())) return;
    nominal_fallback_ = true;
    controller_->set_power_limit(power_.cap_w());
    RTGNAV_WARN(get_logger(), "no /power/status for %.1f s: tracking on the configured nominal cap %.1f W",
                power_status_.timeout_s(), power_.cap_w());
  }

  // The plan's command for now: its speed command_lead_s on (the wheels' ramp to a command,
  // less the simulator's step: config/nmpc.yaml), in the body frame at the terrain under the
  // rover now. The stream's tick skips an instant a control step has sent its own at.
  geometry_msgs::msg::Twist publish_command(bool control_step) {
    const Time time = now();
    geometry_msgs::msg::Twist twist;
    if (!control_step && time == last_command_time_) return twist;
    last_command_time_ = time;
    const Eigen::Vector2d u = stream_.command_at(time.seconds());
    const nmpc::TerrainAngles angles = odom_ ? odometry_pose(*odom_).angles : nmpc::TerrainAngles{};
    twist.linear().x(u.x() / std::cos(angles.pitch_rad));
    twist.angular().z(u.y() / std::cos(angles.attitude_rad));
    cmd_publisher_->publish(twist);
    commanded_body_m_s_ = twist.linear().x();
    return twist;
  }

  static std::string format_seconds(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", seconds);
    return text;
  }

  // The rover was on its own for a while: odometry came again after a gap (a link cut: the
  // simulator's deadman stopped it if longer than its timeout), or this controller takes up
  // a trajectory that began a while ago, or its first (respawned). The reference ran on
  // meanwhile; from there the NMPC raced back 1-2 m at v_max on a climb, its solves failing
  // at the cap (real time: 203.2 W). It resumes where the rover is on it: the time it passes
  // nearest, searched from `from` (a gap before the last odometry; a trajectory's start) to now.
  struct Resume {
    Time from;
    std::string why;
  };
  void resume_reference_at_the_rover(const Resume& resume) {
    const double now_s = (now() - start_).seconds();
    const double from_s = std::clamp((resume.from - start_).seconds(), 0.0, std::max(now_s, 0.0));
    const Eigen::Vector3d here = odometry_pose(*odom_).pose;
    const double resumed_s = nmpc::nearest_time(*reference_, here.head<2>(), from_s, std::max(from_s, now_s));
    if (now_s - resumed_s < controller_->config().nmpc.dt_s) return;  // on it, to a control step
    waiting_for_the_rover_ = true;
    last_waited_ = now();
    put_the_reference_back(Duration::from_seconds(now_s - resumed_s));
    controller_->reset();
    RTGNAV_WARN(get_logger(), "%s: the reference resumes at the rover, %.2f s back", resume.why.c_str(),
                now_s - resumed_s);
  }

  // After a resume the rover may be slower than its reference (stopped by the deadman where
  // the reference resumed, which moves on at speed). The reference then runs on at the
  // rover's pace, v / v_ref of the clock's, until the rover is up to its speed: the NMPC
  // speeds the rover up to the reference's speed rather than racing it back onto a
  // reference that ran ahead meanwhile (after a respawn: 0.36 m behind at v_max on a climb,
  // solves failing at the cap, 200.6-204.0 W).
  void let_the_reference_wait_for_the_rover() {
    const Time time = now();
    const double waited_s = (time - last_waited_).seconds();
    last_waited_ = time;
    const double reference_m_s = reference_->at((time - start_).seconds()).v_m_s;
    double rover_m_s = last_end_speed_.x();  // projected, at the last odometry
    if (!std::isfinite(rover_m_s)) rover_m_s = 0;  // bad odometry: the step stops the rover
    if (rover_m_s >= reference_m_s - kUpToSpeed_m_s) {
      waiting_for_the_rover_ = false;
      RTGNAV_INFO(get_logger(), "the rover is up to its reference's speed (%.2f m/s) again", reference_m_s);
      return;
    }
    const double behind = 1.0 - std::clamp(rover_m_s / reference_m_s, 0.0, 1.0);  // of the time waited
    put_the_reference_back(Duration::from_seconds(waited_s * behind));
  }
  void put_the_reference_back(Duration by) {
    start_ = start_ + by;
    shift_ = shift_ + by;
    if (pending_) {
      pending_->start = pending_->start + by;
      pending_->shift = pending_->shift + by;
    }
  }
  static constexpr double kUpToSpeed_m_s = 0.02;

  void control() {
    fall_back_to_nominal_cap_when_power_status_stops();
    if (pending_ && now() >= pending_->start) {
      Pending next = std::move(*pending_);
      pending_.reset();
      track(std::move(next.reference), next.start, next.id, next.shift);
    }
    if (waiting_for_the_rover_ && reference_ && odom_) let_the_reference_wait_for_the_rover();
    if (resume_ && reference_ && odom_) {
      resume_reference_at_the_rover(*resume_);
      resume_.reset();
    }
    nmpc::ControlOutput out;
    uint8_t source;
    if (!reference_) {
      out = controller_->stop(refusal_.empty() ? "" : refusal_);
      source = refusal_.empty() ? Tracking::SOURCE_IDLE : Tracking::SOURCE_SAFE_STOP;
    } else if (!odom_) {
      out = controller_->stop("no odometry yet: holding still");
      source = Tracking::SOURCE_SAFE_STOP;
    } else {
      const OdometryPose here = odometry_pose(*odom_);
      // The wheels' speed now, from odometry of this control period only (an older one says
      // nothing of a ramp under way now).
      const double odom_age_s = (now() - Time(odom_->header().stamp())).seconds();
      const double wheel_speed_m_s =
          odom_age_s <= controller_->config().nmpc.dt_s
              ? nmpc::wheel_speed_now(odom_->twist().twist().linear().x(), wheel_rate_m_s2_, odom_age_s, commanded_body_m_s_)
              : std::nan("");
      const nmpc::TerrainAngles angles = here.angles;  // the terrain under the rover, along the horizon too
      out = controller_->step(here.pose, *reference_, (now() - start_).seconds(),
                              [angles](const Eigen::Vector3d&) { return angles; }, wheel_speed_m_s);
      source = out.source == nmpc::CommandSource::Solved     ? Tracking::SOURCE_SOLVED
               : out.source == nmpc::CommandSource::Fallback ? Tracking::SOURCE_FALLBACK
               : out.source == nmpc::CommandSource::Arrived  ? Tracking::SOURCE_ARRIVED
               : out.source == nmpc::CommandSource::TurningToGoal ? Tracking::SOURCE_TURNING_TO_GOAL
                                                             : Tracking::SOURCE_SAFE_STOP;
    }
    if (stream_timer_) {
      stream_.take(out.plan, now().seconds());
      const geometry_msgs::msg::Twist sent_command = publish_command(true);
      out.v_body_m_s = sent_command.linear().x();  // ~/status: what was sent
      out.omega_body_rad_s = sent_command.angular().z();
    } else {
      geometry_msgs::msg::Twist twist;
      twist.linear().x(out.v_body_m_s);
      twist.angular().z(out.omega_body_rad_s);
      cmd_publisher_->publish(twist);
      commanded_body_m_s_ = out.v_body_m_s;
    }

    rtgnav_msgs::msg::TrackingStatus status;
    status.header().stamp(now().to_msg());
    status.header().frame_id("map");
    status.trajectory_id(reference_ ? trajectory_id_ : 0);
    status.mode(mode_);
    status.source(source);
    status.warning(out.warning);
    status.cross_track_error_m(out.cross_track_error_m);
    status.speed_error_m_s(out.speed_error_m_s);
    status.solve_time_s(out.solve_time_ms / 1000);
    status.iterations(out.iterations);
    status.solver_status(out.ipopt_status);
    status.commanded_speed_m_s(out.v_body_m_s);
    status.commanded_yaw_rate_rad_s(out.omega_body_rad_s);
    status.power_bias_w(controller_->power_bias_w());
    status.power_limit_w(controller_->power_limit_w());
    status.nominal_power_fallback(nominal_fallback_);
    status_publisher_->publish(status);
    if (!out.warning.empty() && out.warning != last_warning_) RTGNAV_WARN(get_logger(), "%s", out.warning.c_str());
    last_warning_ = out.warning;
  }

  power::PowerConfig power_;
  std::unique_ptr<nmpc::NmpcController> controller_;
  uint8_t mode_ = Tracking::MODE_PAPER;
  double stale_after_s_ = 1.0;
  double odometry_gap_s_ = 0.5;  // the simulator's deadman timeout (sim.command_timeout_s)
  std::optional<Resume> resume_;  // at the next control step with odometry
  bool waiting_for_the_rover_ = false;  // since the last resume, until the rover is up to speed
  bool tracked_before_ = false;
  Duration shift_{0};  // start_ put back from the message's start by resumes and waits
  Time last_waited_;
  SilenceWatch power_status_;
  bool nominal_fallback_ = false;
  std::optional<nmpc::SplineReference> reference_;
  struct Pending {
    nmpc::SplineReference reference;
    Time start;  // as the message's, put back by `shift`
    uint32_t id;
    Duration shift;
  };
  std::optional<Pending> pending_;  // the next trajectory, until its start
  Time start_;
  uint32_t trajectory_id_ = 0;
  std::string refusal_, last_warning_;
  std::shared_ptr<const nav_msgs::msg::Odometry> odom_;
  std::deque<MotionSample> measured_history_;  // recent measured states by odometry stamp
  Eigen::Vector2d last_end_speed_ = Eigen::Vector2d::Zero();  // projected v, omega at the last odometry
  double last_tick_s_ = 0;                      // between the last two odometries
  std::deque<std::pair<Time, double>> samples_awaiting_odometry_;  // power samples (stamp, W) ahead of their odometry
  double wheel_rate_m_s2_ = 0;    // of the wheels' speed, between the last two odometries
  double commanded_body_m_s_ = 0;  // the last /cmd_vel's speed
  nmpc::CommandStream stream_{0.04};  // the steps' plans, when streaming
  Time last_command_time_;
  std::shared_ptr<Publisher<geometry_msgs::msg::Twist>> cmd_publisher_;
  std::shared_ptr<Publisher<rtgnav_msgs::msg::TrackingStatus>> status_publisher_;
  std::shared_ptr<Subscription<rtgnav_msgs::msg::SplineTrajectory>> trajectory_subscription_;
  std::shared_ptr<Subscription<nav_msgs::msg::Odometry>> odom_subscription_;
  std::shared_ptr<Subscription<rtgnav_msgs::msg::PowerStatus>> power_subscription_;
  std::shared_ptr<Subscription<rtgnav_msgs::msg::PowerSample>> measured_power_subscription_;
  std::shared_ptr<Timer> timer_, stream_timer_;
};

}  // namespace rtgnav_nmpc

RTGNAV_REGISTER_COMPONENT(rtgnav_nmpc::NmpcTrackerComponent)
