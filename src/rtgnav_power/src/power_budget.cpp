#include "rtgnav_power/power_budget.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rtgnav::power {

PowerBudget::PowerBudget(const PowerConfig& config, const PowerBudgetOptions& options)
    : config_(config), options_(options), battery_(config.battery) {
  config_.validate();
}

PowerBudgetEvents PowerBudget::add_sample(double time_s, double consumed_w, double available_w) {
  if (!std::isfinite(time_s) || !std::isfinite(consumed_w) || !std::isfinite(available_w)) {
    throw std::invalid_argument("power sample: time_s=" + std::to_string(time_s) + ", consumed_w=" +
                                std::to_string(consumed_w) + ", available_w=" + std::to_string(available_w) +
                                " must be finite");
  }
  PowerBudgetEvents events;
  if (last_time_s_) {
    const double dt = time_s - *last_time_s_;
    if (dt <= 0) return events;  // out of order or repeated: the books already hold that instant
    // The previous sample held over the interval.
    battery_.step(last_available_w_ - last_consumed_w_, dt);
    energy_consumed_wh_ += last_consumed_w_ * dt / 3600.0;
    energy_available_wh_ += last_available_w_ * dt / 3600.0;
    if (over_limit_) time_over_limit_s_ += dt;
  }
  last_time_s_ = time_s;
  last_consumed_w_ = consumed_w;
  last_available_w_ = available_w;
  peak_consumed_w_ = std::max(peak_consumed_w_, consumed_w);

  const bool over = consumed_w > available_w + battery_.discharge_allowance_w();
  if (over && !over_limit_) {
    ++violation_count_;
    events.over_limit_started = true;
  }
  events.over_limit_ended = over_limit_ && !over;
  over_limit_ = over;

  const double soc = battery_.soc(), reserve = config_.battery.reserve;
  if (!warned_reserve_ && soc <= reserve + options_.reserve_warning_margin) {
    warned_reserve_ = events.reserve_approached = true;
  }
  if (warned_reserve_ && soc > reserve + options_.reserve_warning_margin + options_.resume_margin) {
    warned_reserve_ = false;  // a new episode may warn again
  }
  // Hold while the rover can still stop above the reserve: the rest of the trajectory's
  // draw is not known here, the present one is. At or below the reserve it is 0 s away.
  const double net_discharge_w = consumed_w - available_w;
  const double above_reserve_wh = battery_.energy_wh() - reserve * config_.battery.capacity_wh;
  const double seconds_to_reserve =
      above_reserve_wh <= 0 ? 0.0 : net_discharge_w > 0 ? above_reserve_wh * 3600.0 / net_discharge_w : INFINITY;
  if (!hold_ && seconds_to_reserve <= options_.hold_lead_s) {
    hold_ = events.hold_started = true;
    events.seconds_to_reserve = seconds_to_reserve;
  }
  if (hold_ && soc >= reserve + options_.resume_margin && seconds_to_reserve > options_.hold_lead_s) {
    hold_ = false;
    events.hold_released = true;
  }
  return events;
}

void PowerBudget::set_planned_profile(double start_time_s, double period_s, std::vector<double> planned_w) {
  plan_start_s_ = start_time_s;
  plan_period_s_ = period_s;
  planned_w_ = std::move(planned_w);
}

std::optional<double> PowerBudget::planned_consumed_at(double time_s) const {
  if (planned_w_.empty() || !(plan_period_s_ > 0)) return std::nullopt;
  const double index = (time_s - plan_start_s_) / plan_period_s_;
  if (index < 0 || index > static_cast<double>(planned_w_.size() - 1)) return std::nullopt;
  const size_t below = static_cast<size_t>(index);
  if (below + 1 >= planned_w_.size()) return planned_w_.back();
  const double fraction = index - static_cast<double>(below);
  return planned_w_[below] + fraction * (planned_w_[below + 1] - planned_w_[below]);
}

PowerBudgetStatus PowerBudget::status(double now_s) const {
  PowerBudgetStatus s;
  s.stale = !last_time_s_ || now_s - *last_time_s_ > options_.sample_timeout_s;
  // Without fresh samples the nominal cap of the configuration stands in.
  s.available_w = s.stale ? config_.nominal_limit_w() : last_available_w_;
  s.limit_w = s.available_w + battery_.discharge_allowance_w();
  s.consumed_w = last_consumed_w_;
  s.margin_w = s.limit_w - s.consumed_w;
  s.base_w = config_.rover.base_load.total_w();
  s.motion_budget_w = s.limit_w - s.base_w;
  s.peak_consumed_w = peak_consumed_w_;
  s.planned_consumed_w = planned_consumed_at(now_s);
  s.battery_soc = battery_.soc();
  s.battery_energy_wh = battery_.energy_wh();
  s.energy_consumed_wh = energy_consumed_wh_;
  s.energy_available_wh = energy_available_wh_;
  s.time_over_limit_s = time_over_limit_s_;
  s.violation_count = violation_count_;
  s.over_limit = over_limit_ && !s.stale;
  s.hold_requested = hold_;
  return s;
}

}  // namespace rtgnav::power
