// The inputs a control step plans ahead, as a function of time: from the input the step
// was solved from (U_-1, at the step's start) linearly to each planned input, reached at
// the end of its step (the wheels ramp from one command to the next), held after the
// last. Between solves the tracker streams commands from it, so that a solve that comes
// late leaves the wheels following the plan instead of holding the last command's speed.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace rtgnav::nmpc {

class CommandProfile {
 public:
  CommandProfile() = default;  // zero, always
  // From `from` at t = 0 (the step's start); `planned[j]` is reached at (j + 1) step_s;
  // empty `planned`: `from` held.
  CommandProfile(double step_s, const Eigen::Vector2d& from, std::vector<Eigen::Vector2d> planned);

  // (v, omega) at t_s: `from` before 0, the last planned input after the end.
  Eigen::Vector2d at(double t_s) const;

  // This plan lowered, every speed by as much as `speed_m_s` is below its start (never
  // raised): its accelerations from where the wheels are, when a late solve finds them
  // further on a slowdown than it was solved from (ramping to its start from there, they
  // would speed up harder than planned).
  CommandProfile starting_no_faster_than(double speed_m_s) const;

 private:
  double step_s_ = 1;
  Eigen::Vector2d from_ = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> planned_;
};

// The commands streamed from the latest plan: each plan timed from when its first command
// leaves (in real time the clock runs on during a solve: timed from its step, the wheels
// caught up, 0.40-0.45 against 0.36 m/s^2 planned, 205.6 W), lowered to where the last plan
// has taken the wheels if that is slower, and each command its input `lead_s` on (about
// the time the wheels take to reach a command: nmpc_tracker's command_lead_s).
class CommandStream {
 public:
  explicit CommandStream(double lead_s) : lead_s_(lead_s) {}
  void take(const CommandProfile& plan, double now_s);
  Eigen::Vector2d command_at(double now_s) const { return plan_.at(now_s - sent_s_ + lead_s_); }

 private:
  double lead_s_;
  CommandProfile plan_;  // zero until the first
  double sent_s_ = 0;
  bool taken_ = false;
};

}  // namespace rtgnav::nmpc
