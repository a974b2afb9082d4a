// The rover's power books while it drives, without DDS: measured samples in, status out.
// power_budget (the component) is a thin shell around this class.
//
// Each measured sample holds until the next (zero-order hold): the battery integrates
// P_avail - P_cons over the interval, an episode over the cap starts when P_cons first
// exceeds the limit and ends when it falls back. A hold is requested (the planner waits
// at zero velocity, charging) before the battery reaches its reserve: once what is left
// above the reserve would last no longer than hold_lead_s at the present net discharge
// (the time the rover needs to stop), or at the reserve itself; it is released when the
// state of charge is back at reserve + resume_margin.
#pragma once

#include <optional>
#include <vector>

#include "rtgnav_power/battery.hpp"
#include "rtgnav_power/power_books.hpp"
#include "rtgnav_power/power_config.hpp"

namespace rtgnav::power {

struct PowerBudgetOptions {
  double reserve_warning_margin = 0.05;  // warn this far above the reserve [state of charge]
  double resume_margin = 0.05;           // release the hold this far above the reserve
  double hold_lead_s = 3.0;              // hold this long before the reserve at the present discharge [s]
  double sample_timeout_s = 1.0;         // no sample for longer: report the nominal cap
};

// What changed with a sample, for the component's once-per-episode warnings.
struct PowerBudgetEvents {
  bool over_limit_started = false;
  bool over_limit_ended = false;
  bool reserve_approached = false;  // state of charge fell to reserve + warning margin
  bool hold_started = false;
  bool hold_released = false;
  double seconds_to_reserve = 0;  // at hold_started: at the net discharge then (0 at or below the reserve)
};

struct PowerBudgetStatus {
  double available_w = 0, limit_w = 0, consumed_w = 0, margin_w = 0, base_w = 0, motion_budget_w = 0;
  double peak_consumed_w = 0;
  std::optional<double> planned_consumed_w;
  double battery_soc = 0, battery_energy_wh = 0;
  double energy_consumed_wh = 0, energy_available_wh = 0;
  double time_over_limit_s = 0;
  unsigned violation_count = 0;
  bool over_limit = false, hold_requested = false, stale = false;
};

class PowerBudget {
 public:
  PowerBudget(const PowerConfig& config, const PowerBudgetOptions& options = {});

  PowerBudgetEvents add_sample(double time_s, double consumed_w, double available_w);
  // The current trajectory's planned P_cons, sampled every period_s from start_time_s.
  void set_planned_profile(double start_time_s, double period_s, std::vector<double> planned_w);
  std::optional<double> planned_consumed_at(double time_s) const;

  PowerBudgetStatus status(double now_s) const;
  // The books as of the last sample (none before the first), and back to them: the next
  // sample then integrates from books.time_s as if no restart came between.
  std::optional<PowerBooks> books() const;
  void restore(const PowerBooks& books);
  const Battery& battery() const { return battery_; }

 private:
  PowerConfig config_;
  PowerBudgetOptions options_;
  Battery battery_;
  // Everything the budget has counted (its battery fields are battery_'s, filled in by
  // books()); as of the last sample once sampled_.
  PowerBooks books_;
  bool sampled_ = false;
  double plan_start_s_ = 0, plan_period_s_ = 0;
  std::vector<double> planned_w_;
};

}  // namespace rtgnav::power
