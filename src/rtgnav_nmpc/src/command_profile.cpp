#include "rtgnav_nmpc/command_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rtgnav::nmpc {

CommandProfile::CommandProfile(double step_s, const Eigen::Vector2d& from, std::vector<Eigen::Vector2d> planned)
    : step_s_(step_s), from_(from), planned_(std::move(planned)) {
  if (!(step_s > 0)) throw std::invalid_argument("CommandProfile: needs a step > 0");
}

Eigen::Vector2d CommandProfile::at(double t_s) const {
  if (planned_.empty()) return from_;
  const double steps = t_s / step_s_;
  if (!(steps > 0)) return from_;  // before the start (and NaN)
  const size_t j = size_t(std::floor(steps));
  if (j >= planned_.size()) return planned_.back();
  const Eigen::Vector2d& before = j == 0 ? from_ : planned_[j - 1];
  return before + (steps - double(j)) * (planned_[j] - before);
}

CommandProfile CommandProfile::starting_no_faster_than(double speed_m_s) const {
  const double lower_m_s = std::min(0.0, speed_m_s - from_.x());
  CommandProfile lowered = *this;
  lowered.from_.x() += lower_m_s;
  for (Eigen::Vector2d& input : lowered.planned_) input.x() += lower_m_s;
  return lowered;
}

void CommandStream::take(const CommandProfile& plan, double now_s) {
  plan_ = taken_ ? plan.starting_no_faster_than(plan_.at(now_s - sent_s_).x()) : plan;
  sent_s_ = now_s;
  taken_ = true;
}

}  // namespace rtgnav::nmpc
