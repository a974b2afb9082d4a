// The battery's energy books. Surplus P_avail - P_cons charges it (times the charge
// efficiency), a deficit discharges it (divided by the discharge efficiency); it never
// goes below empty or above full — the step splits at the moment either is reached, so a
// step of any length is exact for constant powers, and energy is summed with Kahan
// compensation so a long run does not drift.
#pragma once

namespace rtgnav::power {

struct BatteryConfig {
  double capacity_wh = 500.0;
  double soc0 = 0.9;                 // initial state of charge [0, 1]
  double reserve = 0.2;              // the state of charge the energy constraint keeps
  double max_discharge_w = 0.0;      // allowed discharge on top of P_avail: 0 = P_avail is a hard cap
  double charge_efficiency = 0.95;
  double discharge_efficiency = 1.0;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct BatteryStep {
  double energy_wh;          // after the step
  double wasted_wh;          // surplus that found the battery full
  double unmet_wh;           // deficit the empty battery could not cover (a brown-out)
};

class Battery {
 public:
  explicit Battery(const BatteryConfig& config);

  // Advances by dt with a constant net power P_avail - P_cons [W].
  BatteryStep step(double net_power_w, double dt_s);

  double energy_wh() const { return energy_wh_; }
  double soc() const { return energy_wh_ / config_.capacity_wh; }
  bool at_or_below_reserve() const { return soc() <= config_.reserve; }
  // What may be drawn above P_avail now: max_discharge_w while above the reserve.
  double discharge_allowance_w() const;
  const BatteryConfig& config() const { return config_; }
  double total_wasted_wh() const { return wasted_wh_; }
  double total_unmet_wh() const { return unmet_wh_; }
  // Back to books kept before (a restart): throws std::invalid_argument unless the energy is
  // within [0, capacity] and the totals are >= 0.
  void restore(double energy_wh, double wasted_wh, double unmet_wh);

 private:
  void add_energy(double delta_wh);

  BatteryConfig config_;
  double energy_wh_;
  double compensation_wh_ = 0.0;  // Kahan summation remainder
  double wasted_wh_ = 0.0;
  double unmet_wh_ = 0.0;
};

}  // namespace rtgnav::power
