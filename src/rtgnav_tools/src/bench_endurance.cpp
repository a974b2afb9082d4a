#include "bench_endurance.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <optional>
#include <vector>

#include "geometry_msgs/msg/pose_stamped.hpp"
#include "mission_runner.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_core/executor.hpp"
#include "rtgnav_msgs/msg/planner_status.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "scenario_world.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

namespace {

// This process's resident memory (VmRSS) [MiB].
double resident_mib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return NAN;
}

// The samples' own books: each /power/measured sample held until the next, as power_budget
// keeps them, and the energy booked up to each recent sample for its statuses to be
// checked against (a status names the sample behind it in consumed_stamp).
class SampleLedger {
 public:
  void add(Time stamp, double consumed_w) {
    if (last_) {
      const double dt = stamp.seconds() - last_->stamp.seconds();  // PowerBudget::add_sample's arithmetic
      if (dt <= 0) return;
      energy_wh_ += last_->consumed_w * dt / 3600.0;
    }
    last_ = Sample{stamp, consumed_w};
    recent_.push_back({stamp, energy_wh_});
    if (recent_.size() > 256) recent_.pop_front();
    ++count_;
  }
  std::optional<double> energy_at(Time stamp) const {
    for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
      if (it->first == stamp) return it->second;
    }
    return std::nullopt;
  }
  uint64_t count() const { return count_; }

 private:
  struct Sample {
    Time stamp;
    double consumed_w;
  };
  std::optional<Sample> last_;
  double energy_wh_ = 0;
  std::deque<std::pair<Time, double>> recent_;
  uint64_t count_ = 0;
};

struct MemorySample {
  double t_s, rss_mib;
};

template <typename Endpoint>
std::shared_ptr<Endpoint> endpoint_on(const std::vector<std::shared_ptr<Endpoint>>& endpoints, const std::string& topic) {
  for (const auto& endpoint : endpoints) {
    if (endpoint->get_topic_name() == topic) return endpoint;
  }
  return nullptr;
}

geometry_msgs::msg::PoseStamped goal_message(const Eigen::Vector3d& pose, Time stamp) {
  geometry_msgs::msg::PoseStamped goal;
  goal.header().frame_id("map");
  goal.header().stamp(stamp.to_msg());
  goal.pose().position().x(pose.x());
  goal.pose().position().y(pose.y());
  goal.pose().orientation().z(std::sin(pose.z() / 2));
  goal.pose().orientation().w(std::cos(pose.z() / 2));
  return goal;
}

}  // namespace

int bench_endurance(const EnduranceOptions& options) {
  ScenarioWorld world;
  std::vector<std::shared_ptr<Node>> components;
  const auto context = mission_context(false, "warn");
  try {
    world = load_scenario_world(options.scenario);
    components = load_mission_components(options.scenario, world, planner::PlannerMode::Energy, context, "/tmp");
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rtgnav bench endurance: %s\n", error.what());
    return 2;
  }
  // The waypoints: the goal, then back to the start facing the way back, and so on.
  const Eigen::Vector2d there = world.goal.head<2>(), back = world.start.head<2>();
  const std::vector<Eigen::Vector3d> waypoints = {
      world.goal, {back.x(), back.y(), std::atan2(back.y() - there.y(), back.x() - there.x())}};

  auto watch = std::make_shared<Node>("endurance", sim_time_options(context));
  Eigen::Vector2d position = world.start.head<2>();
  double speed_m_s = 0, min_soc = INFINITY, max_booking_error_wh = 0;
  uint64_t statuses_checked = 0;
  SampleLedger ledger;
  auto odometry = watch->create_subscription<nav_msgs::msg::Odometry>(
      "/odom", SensorDataQoS(), [&](const nav_msgs::msg::Odometry& odom) {
        position = {odom.pose().pose().position().x(), odom.pose().pose().position().y()};
        speed_m_s = odom.twist().twist().linear().x();
      });
  auto samples = watch->create_subscription<rtgnav_msgs::msg::PowerSample>(
      "/power/measured", QoS(10),
      [&](const rtgnav_msgs::msg::PowerSample& sample) { ledger.add(Time(sample.header().stamp()), sample.consumed_w()); });
  auto statuses = watch->create_subscription<rtgnav_msgs::msg::PowerStatus>(
      "/power/status", QoS(10), [&](const rtgnav_msgs::msg::PowerStatus& status) {
        if (status.battery_capacity_wh() > 0) min_soc = std::min(min_soc, status.battery_soc());
        if (const auto booked = ledger.energy_at(Time(status.consumed_stamp()))) {
          max_booking_error_wh = std::max(max_booking_error_wh, std::abs(status.energy_consumed_wh() - *booked));
          ++statuses_checked;
        }
      });
  std::string planner_reason;  // of the planner's last failure
  auto planner_status = watch->create_subscription<rtgnav_msgs::msg::PlannerStatus>(
      "/planner/status", TransientLocalQoS(1), [&](const rtgnav_msgs::msg::PlannerStatus& status) {
        if (status.state() == rtgnav_msgs::msg::PlannerStatus_Constants::STATE_FAILED) planner_reason = status.reason();
      });
  auto goals = watch->create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose", TransientLocalQoS(1));

  std::shared_ptr<PublisherBase> published;
  std::shared_ptr<SubscriptionBase> booked;
  for (const auto& component : components) {
    if (!published) published = endpoint_on(component->get_publishers(), "/power/measured");
    if (component->get_name() == "power_budget") booked = endpoint_on(component->get_subscriptions(), "/power/measured");
  }
  if (!published || !booked) {
    std::fprintf(stderr, "rtgnav bench endurance: no /power/measured between the simulator and power_budget\n");
    return 2;
  }

  DiscreteEventExecutor executor(context, /*publish_clock=*/true);
  for (const auto& node : components) executor.add_node(node);
  executor.add_node(watch);

  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  executor.spin_for(Duration::from_seconds(0.5));  // odometry and a first map before the goal
  size_t target = 0, legs = 0, stuck_legs = 0;
  goals->publish(goal_message(waypoints[target], executor.now()));
  const double end_s = options.sim_hours * 3600.0;
  double leg_start_s = executor.now().seconds(), next_memory_s = std::min(60.0, end_s), next_progress_wall_s = 30;
  std::vector<MemorySample> memory;
  while (executor.now().seconds() < end_s) {
    executor.spin_for(Duration::from_seconds(0.5));
    const double now_s = executor.now().seconds();
    if ((position - waypoints[target].head<2>()).norm() < world.goal_tolerance_m && std::abs(speed_m_s) < 0.05) {
      ++legs;
      target = 1 - target;
      leg_start_s = now_s;
      goals->publish(goal_message(waypoints[target], executor.now()));
    } else if (now_s - leg_start_s > options.leg_timeout_s) {
      // A waypoint not reached: on to the next one, as a mission would; the run fails.
      ++stuck_legs;
      std::fprintf(stderr, "endurance: t %.0f s: waypoint (%.1f, %.1f) not reached in %.0f s (the planner: %s); on to the next\n",
                   now_s, waypoints[target].x(), waypoints[target].y(), options.leg_timeout_s,
                   planner_reason.empty() ? "no failure" : planner_reason.c_str());
      target = 1 - target;
      leg_start_s = now_s;
      goals->publish(goal_message(waypoints[target], executor.now()));
    }
    if (now_s >= next_memory_s) {
      memory.push_back({now_s, resident_mib()});
      next_memory_s += options.rss_period_s;
    }
    if (wall_s() >= next_progress_wall_s) {
      std::fprintf(stderr, "endurance: t %7.0f of %.0f s, %zu legs, RSS %.1f MiB, %lu samples booked\n", now_s, end_s,
                   legs, resident_mib(), static_cast<unsigned long>(booked->intra_process_message_count()));
      next_progress_wall_s += 30;
    }
  }
  memory.push_back({executor.now().seconds(), resident_mib()});

  const uint64_t published_count = published->published_count();
  const uint64_t booked_count = booked->intra_process_message_count() + booked->dds_message_count();
  const uint64_t dropped = booked->dropped_message_count();
  // Rounding only: the two sums add the same terms in the same order.
  const bool stuck = stuck_legs > 0;
  const bool books_whole = published_count == booked_count && dropped == 0 && ledger.count() == published_count &&
                           statuses_checked > 0 && max_booking_error_wh <= 1e-9;
  double rss_max = 0;
  for (const auto& m : memory) rss_max = std::max(rss_max, m.rss_mib);
  const double sim_s = executor.now().seconds();
  if (options.json) {
    std::printf("{\"scenario\": \"%s\", \"sim_time_s\": %.1f, \"wall_time_s\": %.1f, \"legs\": %zu, \"legs_not_reached\": %zu, "
                "\"rss_first_mib\": %.1f, \"rss_last_mib\": %.1f, \"rss_max_mib\": %.1f, \"rss_mib\": [",
                world.name.c_str(), sim_s, wall_s(), legs, stuck_legs, memory.front().rss_mib,
                memory.back().rss_mib, rss_max);
    for (size_t i = 0; i < memory.size(); ++i) std::printf("%s[%.0f, %.1f]", i ? ", " : "", memory[i].t_s, memory[i].rss_mib);
    std::printf("], \"samples_published\": %lu, \"samples_booked\": %lu, \"samples_dropped\": %lu, "
                "\"statuses_checked\": %lu, \"booking_error_max_wh\": %.3g, \"min_soc\": %.4f}\n",
                static_cast<unsigned long>(published_count), static_cast<unsigned long>(booked_count),
                static_cast<unsigned long>(dropped), static_cast<unsigned long>(statuses_checked), max_booking_error_wh,
                min_soc);
  } else {
    std::printf("%s: %.0f s simulated in %.0f s, %zu legs, %zu waypoints not reached\n", world.name.c_str(), sim_s,
                wall_s(), legs, stuck_legs);
    for (const auto& m : memory) std::printf("  RSS at t %6.0f s: %.1f MiB\n", m.t_s, m.rss_mib);
    std::printf("  /power/measured: %lu published, %lu booked by power_budget, %lu dropped; energy booked matches the "
                "samples' own sum to %.3g Wh over %lu statuses; lowest charge %.1f %%\n",
                static_cast<unsigned long>(published_count), static_cast<unsigned long>(booked_count),
                static_cast<unsigned long>(dropped), max_booking_error_wh, static_cast<unsigned long>(statuses_checked),
                100 * min_soc);
  }
  return stuck || !books_whole ? 3 : 0;
}

}  // namespace rtgnav_tools
