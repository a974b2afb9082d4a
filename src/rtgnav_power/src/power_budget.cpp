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
  if (sampled_) {
    const double dt = time_s - books_.time_s;
    if (dt <= 0) return events;  // out of order or repeated: the books already hold that instant
    // The previous sample held over the interval.
    battery_.step(books_.last_available_w - books_.last_consumed_w, dt);
    books_.energy_consumed_wh += books_.last_consumed_w * dt / 3600.0;
    books_.energy_available_wh += books_.last_available_w * dt / 3600.0;
    if (books_.over_limit) books_.time_over_limit_s += dt;
  }
  sampled_ = true;
  books_.time_s = time_s;
  books_.last_consumed_w = consumed_w;
  books_.last_available_w = available_w;
  books_.peak_consumed_w = std::max(books_.peak_consumed_w, consumed_w);

  const bool over = consumed_w > available_w + battery_.discharge_allowance_w();
  if (over && !books_.over_limit) {
    ++books_.violation_count;
    events.over_limit_started = true;
  }
  events.over_limit_ended = books_.over_limit && !over;
  books_.over_limit = over;

  const double soc = battery_.soc(), reserve = config_.battery.reserve;
  if (!books_.warned_reserve && soc <= reserve + options_.reserve_warning_margin) {
    books_.warned_reserve = events.reserve_approached = true;
  }
  if (books_.warned_reserve && soc > reserve + options_.reserve_warning_margin + options_.resume_margin) {
    books_.warned_reserve = false;  // a new episode may warn again
  }
  // Hold while the rover can still stop above the reserve: the rest of the trajectory's
  // draw is not known here, the present one is. At or below the reserve it is 0 s away.
  const double net_discharge_w = consumed_w - available_w;
  const double above_reserve_wh = battery_.energy_wh() - reserve * config_.battery.capacity_wh;
  const double seconds_to_reserve =
      above_reserve_wh <= 0 ? 0.0 : net_discharge_w > 0 ? above_reserve_wh * 3600.0 / net_discharge_w : INFINITY;
  if (!books_.hold_requested && seconds_to_reserve <= options_.hold_lead_s) {
    books_.hold_requested = events.hold_started = true;
    events.seconds_to_reserve = seconds_to_reserve;
  }
  if (books_.hold_requested && soc >= reserve + options_.resume_margin && seconds_to_reserve > options_.hold_lead_s) {
    books_.hold_requested = false;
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
  s.stale = !sampled_ || now_s - books_.time_s > options_.sample_timeout_s;
  // Without fresh samples the nominal cap of the configuration stands in.
  s.available_w = s.stale ? config_.nominal_limit_w() : books_.last_available_w;
  s.limit_w = s.available_w + battery_.discharge_allowance_w();
  s.consumed_w = books_.last_consumed_w;
  s.margin_w = s.limit_w - s.consumed_w;
  s.base_w = config_.rover.base_load.total_w();
  s.motion_budget_w = s.limit_w - s.base_w;
  s.peak_consumed_w = books_.peak_consumed_w;
  s.planned_consumed_w = planned_consumed_at(now_s);
  s.battery_soc = battery_.soc();
  s.battery_energy_wh = battery_.energy_wh();
  s.energy_consumed_wh = books_.energy_consumed_wh;
  s.energy_available_wh = books_.energy_available_wh;
  s.time_over_limit_s = books_.time_over_limit_s;
  s.violation_count = books_.violation_count;
  s.over_limit = books_.over_limit && !s.stale;
  s.hold_requested = books_.hold_requested;
  return s;
}

std::optional<PowerBooks> PowerBudget::books() const {
  if (!sampled_) return std::nullopt;
  PowerBooks books = books_;
  books.battery_energy_wh = battery_.energy_wh();
  books.battery_wasted_wh = battery_.total_wasted_wh();
  books.battery_unmet_wh = battery_.total_unmet_wh();
  return books;
}

void PowerBudget::restore(const PowerBooks& books) {
  battery_.restore(books.battery_energy_wh, books.battery_wasted_wh, books.battery_unmet_wh);
  books_ = books;
  sampled_ = true;
}

}  // namespace rtgnav::power
