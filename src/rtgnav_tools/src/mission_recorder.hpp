// What a mission run and a watched (split) run share: the `mission` node, which records
// from the topics what the evaluator needs and sends the goal, and the rules that end a
// mission — the rover stopped within the goal tolerance, the timeout passed, or no 0.5 m of
// progress for stuck_after_s outside a planned standstill.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "mission_log.hpp"
#include "rtgnav_core/node.hpp"
#include "rtgnav_core/publisher.hpp"
#include "scenario_world.hpp"

namespace geometry_msgs::msg {
class PoseStamped;
}

namespace rtgnav_tools {

class MissionRecorder {
 public:
  // Records into `log` (which must outlive the recorder).
  MissionRecorder(const rtgnav::NodeOptions& options, MissionLog& log);
  const std::shared_ptr<rtgnav::Node>& node() const { return node_; }
  // The scenario's goal on /goal_pose (reliable, transient local), stamped now.
  void send_goal(const ScenarioWorld& world);
  // Subscriptions on /goal_pose seen (the planner, once discovered).
  size_t goal_subscribers() const;

 private:
  struct Subscriptions;
  MissionLog& log_;
  std::shared_ptr<rtgnav::Node> node_;
  std::shared_ptr<Subscriptions> subscriptions_;
  std::shared_ptr<rtgnav::Publisher<geometry_msgs::msg::PoseStamped>> goal_publisher_;
};

class MissionEndings {
 public:
  MissionEndings(const ScenarioWorld& world, double stuck_after_s, double start_s);
  // Called every so often with the sim time: the ending, once there is one.
  std::optional<MissionEnding> check(const MissionLog& log, double now_s);
  // "energy: t   12.5 s,   8.3 m to go, 180.2 W of 200.0 W, soc  90.0 %, 2 replans"
  std::string progress(const MissionLog& log, const std::string& label, double now_s) const;

 private:
  const ScenarioWorld& world_;
  double stuck_after_s_;
  double best_distance_m_ = INFINITY, best_time_s_;
};

}  // namespace rtgnav_tools
