#include "rtgnav_power/battery.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rtgnav::power {
namespace {

void require(bool ok, const std::string& field, double value, const char* rule) {
  if (!ok) throw std::invalid_argument("battery." + field + " = " + std::to_string(value) + ": must be " + rule);
}

}  // namespace

void BatteryConfig::validate() const {
  require(capacity_wh > 0 && std::isfinite(capacity_wh), "capacity_wh", capacity_wh, "> 0");
  require(soc0 >= 0 && soc0 <= 1, "soc0", soc0, "in [0, 1]");
  require(reserve >= 0 && reserve <= 1, "reserve", reserve, "in [0, 1]");
  require(max_discharge_w >= 0 && std::isfinite(max_discharge_w), "max_discharge_w", max_discharge_w, ">= 0");
  require(charge_efficiency > 0 && charge_efficiency <= 1, "charge_efficiency", charge_efficiency, "in (0, 1]");
  require(discharge_efficiency > 0 && discharge_efficiency <= 1, "discharge_efficiency", discharge_efficiency,
          "in (0, 1]");
}

Battery::Battery(const BatteryConfig& config) : config_(config) {
  config_.validate();
  energy_wh_ = config_.soc0 * config_.capacity_wh;
}

void Battery::add_energy(double delta_wh) {
  const double corrected = delta_wh - compensation_wh_;
  const double total = energy_wh_ + corrected;
  compensation_wh_ = (total - energy_wh_) - corrected;
  energy_wh_ = total;
}

BatteryStep Battery::step(double net_power_w, double dt_s) {
  if (!std::isfinite(net_power_w) || !std::isfinite(dt_s) || dt_s < 0) {
    throw std::invalid_argument("battery step: net_power_w=" + std::to_string(net_power_w) +
                                ", dt_s=" + std::to_string(dt_s) + " must be finite, dt_s >= 0");
  }
  BatteryStep result{0.0, 0.0, 0.0};
  if (net_power_w > 0) {
    const double stored_rate_wh_s = net_power_w * config_.charge_efficiency / 3600.0;
    const double to_full_s = (config_.capacity_wh - energy_wh_) / stored_rate_wh_s;
    if (to_full_s <= dt_s) {
      energy_wh_ = config_.capacity_wh;  // full: exact, and the remainder of the surplus is lost
      compensation_wh_ = 0.0;
      result.wasted_wh = net_power_w * (dt_s - std::max(to_full_s, 0.0)) / 3600.0;
    } else {
      add_energy(stored_rate_wh_s * dt_s);
    }
  } else if (net_power_w < 0) {
    const double drawn_rate_wh_s = -net_power_w / config_.discharge_efficiency / 3600.0;
    const double to_empty_s = energy_wh_ / drawn_rate_wh_s;
    if (to_empty_s <= dt_s) {
      energy_wh_ = 0.0;  // empty: what is still drawn is not supplied
      compensation_wh_ = 0.0;
      result.unmet_wh = -net_power_w * (dt_s - std::max(to_empty_s, 0.0)) / 3600.0;
    } else {
      add_energy(-drawn_rate_wh_s * dt_s);
    }
  }
  wasted_wh_ += result.wasted_wh;
  unmet_wh_ += result.unmet_wh;
  result.energy_wh = energy_wh_;
  return result;
}

void Battery::restore(double energy_wh, double wasted_wh, double unmet_wh) {
  require(energy_wh >= 0 && energy_wh <= config_.capacity_wh, "energy_wh (restored)", energy_wh,
          "in [0, capacity_wh]");
  require(wasted_wh >= 0 && std::isfinite(wasted_wh), "wasted_wh (restored)", wasted_wh, ">= 0");
  require(unmet_wh >= 0 && std::isfinite(unmet_wh), "unmet_wh (restored)", unmet_wh, ">= 0");
  energy_wh_ = energy_wh;
  compensation_wh_ = 0.0;
  wasted_wh_ = wasted_wh;
  unmet_wh_ = unmet_wh;
}

double Battery::discharge_allowance_w() const {
  return soc() > config_.reserve ? config_.max_discharge_w : 0.0;
}

}  // namespace rtgnav::power
