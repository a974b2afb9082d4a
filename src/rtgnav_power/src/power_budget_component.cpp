// power_budget: keeps the rover's power books while it drives (rtgnav::power::PowerBudget
// does the work). Subscribes /power/measured, /odom, /trajectory; publishes /power/status
// at rate_hz and /power/forecast (available power over the coming horizon). With
// books_file set, the books are written there every books_save_period_s and on exit, and
// read back on start: a respawned power_budget goes on from the battery it left.
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_msgs/msg/power_forecast.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_msgs/msg/spline_trajectory.hpp"
#include "rtgnav_power/power_budget.hpp"

namespace rtgnav_power {

using rtgnav::power::PowerBudget;
using rtgnav::power::PowerBudgetOptions;
using rtgnav::power::PowerConfig;

class PowerBudgetComponent : public rtgnav::Node {
 public:
  explicit PowerBudgetComponent(const rtgnav::NodeOptions& options) : Node("power_budget", options) {
    const std::string config_file = declare_parameter<std::string>("power_config_file", "");
    config_ = config_file.empty() ? PowerConfig{} : rtgnav::power::load_power_config(config_file);
    config_.validate();
    PowerBudgetOptions budget_options;
    budget_options.sample_timeout_s = declare_parameter<double>("sample_timeout_s", 1.0);
    sample_timeout_s_ = budget_options.sample_timeout_s;
    budget_options.reserve_warning_margin = declare_parameter<double>("reserve_warning_margin", 0.05);
    budget_options.resume_margin = declare_parameter<double>("resume_margin", 0.05);
    budget_options.hold_lead_s = declare_parameter<double>("hold_lead_s", budget_options.hold_lead_s);
    budget_ = std::make_unique<PowerBudget>(config_, budget_options);
    const double rate_hz = declare_parameter<double>("rate_hz", 10.0, positive("rate_hz"));
    forecast_horizon_s_ = declare_parameter<double>("forecast_horizon_s", 60.0);
    forecast_period_s_ = declare_parameter<double>("forecast_period_s", 1.0, positive("forecast_period_s"));
    start_time_ = now();

    status_publisher_ = create_publisher<rtgnav_msgs::msg::PowerStatus>("/power/status", rtgnav::QoS(10));
    forecast_publisher_ = create_publisher<rtgnav_msgs::msg::PowerForecast>("/power/forecast", rtgnav::QoS(1));
    sample_subscription_ = create_subscription<rtgnav_msgs::msg::PowerSample>(
        "/power/measured", rtgnav::SensorDataQoS(),
        [this](const rtgnav_msgs::msg::PowerSample& sample) { on_sample(sample); });
    odom_subscription_ = create_subscription<nav_msgs::msg::Odometry>(
        "/odom", rtgnav::SensorDataQoS(), [this](const nav_msgs::msg::Odometry& odom) { on_odom(odom); });
    trajectory_subscription_ = create_subscription<rtgnav_msgs::msg::SplineTrajectory>(
        "/trajectory", rtgnav::TransientLocalQoS(1),
        [this](const rtgnav_msgs::msg::SplineTrajectory& trajectory) {
          budget_->set_planned_profile(rtgnav::Time(trajectory.start_time()).seconds(),
                                       trajectory.power_sample_period_s(), trajectory.planned_power_w());
        });
    timer_ = create_timer(rtgnav::Duration::from_seconds(1.0 / rate_hz), [this] { publish(); });

    books_file_ = declare_parameter<std::string>("books_file", "");
    const double save_period_s = declare_parameter<double>("books_save_period_s", 1.0, positive("books_save_period_s"));
    books_max_gap_s_ = declare_parameter<double>("books_max_gap_s", 60.0, positive("books_max_gap_s"));
    if (!books_file_.empty()) {
      read_books();
      books_timer_ = create_timer(rtgnav::Duration::from_seconds(save_period_s), [this] { save_books(); });
    }
  }

  ~PowerBudgetComponent() override {
    if (!books_file_.empty()) save_books();
  }

 private:
  static rtgnav::ParameterDescriptor positive(const std::string& name) {
    rtgnav::ParameterDescriptor descriptor;
    descriptor.description = name + " must be > 0";
    descriptor.floating_point_range = rtgnav::FloatingPointRange{1e-6, 1e6, 0.0};
    return descriptor;
  }

  double mission_time_s() const { return (now() - start_time_).seconds(); }

  // The books a power_budget before this one left, to go on from at the first sample.
  void read_books() {
    std::error_code ignored;
    if (!std::filesystem::exists(books_file_, ignored)) return;
    try {
      saved_books_ = rtgnav::power::load_power_books(books_file_);
    } catch (const rtgnav::power::BooksError& error) {
      // Kept for a look, not written over; the books start from the configuration.
      const std::string aside = books_file_ + ".unreadable";
      std::filesystem::rename(books_file_, aside, ignored);
      RTGNAV_ERROR(get_logger(), "%s: moved to %s; the books start from soc0 %.1f %%", error.what(), aside.c_str(),
                   100 * config_.battery.soc0);
    }
  }

  // At the first sample: the saved books if they end shortly before it (a respawn), not if
  // they are from another run (simulated time started again) or too old to bridge.
  void resume_books_before(double first_sample_s) {
    const rtgnav::power::PowerBooks books = *saved_books_;
    saved_books_.reset();
    const double gap_s = first_sample_s - books.time_s;
    if (gap_s < 0 || gap_s > books_max_gap_s_) {
      RTGNAV_WARN(get_logger(), "the books in %s end at t = %.2f s, the first sample is at t = %.2f s: not this "
                  "run's books (more than books_max_gap_s = %.0f s apart, or later); starting from soc0 %.1f %%",
                  books_file_.c_str(), books.time_s, first_sample_s, books_max_gap_s_, 100 * config_.battery.soc0);
      return;
    }
    try {
      budget_->restore(books);
    } catch (const std::invalid_argument& error) {
      RTGNAV_ERROR(get_logger(), "%s: %s; starting from soc0", books_file_.c_str(), error.what());
      return;
    }
    RTGNAV_INFO(get_logger(), "resumed the books of %s: battery at %.1f %% at t = %.2f s, %.2f s before this sample",
                books_file_.c_str(), 100 * budget_->battery().soc(), books.time_s, gap_s);
  }

  void save_books() {
    const auto books = budget_->books();
    if (!books) return;
    try {
      rtgnav::power::save_power_books(books_file_, *books);
    } catch (const rtgnav::power::BooksError& error) {
      if (!warned_books_) RTGNAV_ERROR(get_logger(), "%s", error.what());
      warned_books_ = true;
    }
  }

  void on_sample(const rtgnav_msgs::msg::PowerSample& sample) {
    const double t = rtgnav::Time(sample.header().stamp()).seconds();
    if (saved_books_) resume_books_before(t);
    rtgnav::power::PowerBudgetEvents events;
    try {
      events = budget_->add_sample(t, sample.consumed_w(), sample.available_w());
      last_sample_stamp_ = sample.header().stamp();
    } catch (const std::invalid_argument& error) {
      RTGNAV_WARN(get_logger(), "ignoring power sample: %s", error.what());
      return;
    }
    const auto status = budget_->status(t);
    if (events.over_limit_started) {
      RTGNAV_WARN(get_logger(), "consumption %.1f W exceeds the cap %.1f W (episode %u)", status.consumed_w,
                  status.limit_w, status.violation_count);
    }
    if (events.reserve_approached) {
      RTGNAV_WARN(get_logger(), "battery at %.1f %%, near its reserve of %.1f %%", 100 * status.battery_soc,
                  100 * config_.battery.reserve);
    }
    if (events.hold_started) {
      RTGNAV_WARN(get_logger(), "battery at %.1f %%, %.1f s from its reserve of %.1f %% at this draw: "
                  "requesting a hold to recharge", 100 * status.battery_soc, events.seconds_to_reserve,
                  100 * config_.battery.reserve);
    }
    if (events.hold_released) RTGNAV_INFO(get_logger(), "battery recharged to %.1f %%: hold released", 100 * status.battery_soc);
  }

  void on_odom(const nav_msgs::msg::Odometry& odom) {
    // The panels lie in the body x-y plane: their normal is body z, R(q) e_z.
    const auto& q = odom.pose().pose().orientation();
    panel_normal_ = Eigen::Vector3d(2 * (q.x() * q.z() + q.w() * q.y()), 2 * (q.y() * q.z() - q.w() * q.x()),
                                    1 - 2 * (q.x() * q.x() + q.y() * q.y()));
  }

  void publish() {
    const rtgnav::Time stamp = now();
    const auto s = budget_->status(stamp.seconds());
    if (s.stale && !reported_stale_) {
      RTGNAV_WARN(get_logger(), "no power sample for %.1f s: reporting the nominal cap %.1f W",
                  sample_timeout_s_, s.available_w);
    }
    reported_stale_ = s.stale;
    rtgnav_msgs::msg::PowerStatus status;
    status.header().stamp(stamp.to_msg());
    status.header().frame_id("base_link");
    namespace States = rtgnav_msgs::msg::PowerStatus_Constants;
    status.state(s.stale ? States::STATE_STALE
                 : s.hold_requested ? States::STATE_RECHARGING
                 : s.over_limit ? States::STATE_OVER_LIMIT
                 : s.battery_soc <= config_.battery.reserve ? States::STATE_LOW_BATTERY
                                                            : States::STATE_NOMINAL);
    status.available_w(s.available_w);
    status.limit_w(s.limit_w);
    status.consumed_w(s.consumed_w);
    status.consumed_stamp(last_sample_stamp_);
    status.margin_w(s.margin_w);
    status.base_w(s.base_w);
    status.motion_budget_w(s.motion_budget_w);
    status.peak_consumed_w(s.peak_consumed_w);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    status.planned_consumed_w(s.planned_consumed_w.value_or(nan));
    status.planned_error_w(s.planned_consumed_w ? s.consumed_w - *s.planned_consumed_w : nan);
    status.over_limit(s.over_limit);
    status.hold_requested(s.hold_requested);
    status.nominal_fallback(s.stale);
    status.battery_soc(s.battery_soc);
    status.battery_reserve_soc(config_.battery.reserve);
    status.battery_energy_wh(s.battery_energy_wh);
    status.battery_capacity_wh(config_.battery.capacity_wh);
    status.energy_consumed_wh(s.energy_consumed_wh);
    status.energy_available_wh(s.energy_available_wh);
    status.time_over_limit_s(s.time_over_limit_s);
    status.violation_count(s.violation_count);
    status_publisher_->publish(status);
    publish_forecast(stamp);
  }

  void publish_forecast(rtgnav::Time stamp) {
    rtgnav_msgs::msg::PowerForecast forecast;
    forecast.header().stamp(stamp.to_msg());
    forecast.start_time(stamp.to_msg());
    forecast.period_s(forecast_period_s_);
    const double allowance = budget_->battery().discharge_allowance_w();
    const double t0 = mission_time_s();
    for (double dt = 0; dt <= forecast_horizon_s_ + 1e-9; dt += forecast_period_s_) {
      const double available = config_.sources.available_w(t0 + dt, panel_normal_);
      forecast.available_w().push_back(available);
      forecast.limit_w().push_back(available + allowance);
    }
    forecast_publisher_->publish(forecast);
  }

  PowerConfig config_;
  std::unique_ptr<PowerBudget> budget_;
  builtin_interfaces::msg::Time last_sample_stamp_;  // of the sample behind consumed_w (for the NMPC's bias)
  double forecast_horizon_s_ = 60.0, forecast_period_s_ = 1.0, sample_timeout_s_ = 1.0;
  rtgnav::Time start_time_;
  Eigen::Vector3d panel_normal_ = Eigen::Vector3d::UnitZ();
  bool reported_stale_ = false;
  std::string books_file_;
  double books_max_gap_s_ = 60.0;
  std::optional<rtgnav::power::PowerBooks> saved_books_;  // read at start, until the first sample
  bool warned_books_ = false;
  std::shared_ptr<rtgnav::Timer> books_timer_;
  std::shared_ptr<rtgnav::Publisher<rtgnav_msgs::msg::PowerStatus>> status_publisher_;
  std::shared_ptr<rtgnav::Publisher<rtgnav_msgs::msg::PowerForecast>> forecast_publisher_;
  std::shared_ptr<rtgnav::Subscription<rtgnav_msgs::msg::PowerSample>> sample_subscription_;
  std::shared_ptr<rtgnav::Subscription<nav_msgs::msg::Odometry>> odom_subscription_;
  std::shared_ptr<rtgnav::Subscription<rtgnav_msgs::msg::SplineTrajectory>> trajectory_subscription_;
  std::shared_ptr<rtgnav::Timer> timer_;
};

}  // namespace rtgnav_power

RTGNAV_REGISTER_COMPONENT(rtgnav_power::PowerBudgetComponent)
