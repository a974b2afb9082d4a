#include "rtgnav_power/power_sources.hpp"

#include <algorithm>
#include <cmath>

namespace rtgnav::power {
namespace {
constexpr double kSecondsPerYear = 365.25 * 86400.0;  // Julian year
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}  // namespace

double RtgSource::power_at(double mission_time_s) const {
  if (!half_life_years) return power_w;
  return power_w * std::exp2(-mission_time_s / (*half_life_years * kSecondsPerYear));
}

Eigen::Vector3d SolarSource::sun_direction() const {
  const double elevation = sun_elevation_deg * kDegToRad, azimuth = sun_azimuth_deg * kDegToRad;
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

double SolarSource::power_at(const Eigen::Vector3d& panel_normal, bool shadowed) const {
  if (!sun_model) return constant_w;
  if (sun_elevation_deg <= 0.0 || (shadowing && shadowed)) return 0.0;
  return peak_w * std::max(0.0, panel_normal.normalized().dot(sun_direction()));
}

double PowerSources::available_w(double mission_time_s, const Eigen::Vector3d& panel_normal, bool shadowed) const {
  if (limit_w) return *limit_w;
  return rtg.power_at(mission_time_s) + solar.power_at(panel_normal, shadowed);
}

}  // namespace rtgnav::power
