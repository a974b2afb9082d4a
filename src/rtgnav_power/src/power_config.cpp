#include "rtgnav_power/power_config.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "rtgnav_core/yaml_text.hpp"  // header-only, yaml-cpp alone

namespace rtgnav::power {
namespace {

[[noreturn]] void fail_at(const YAML::Node& at, const std::string& source, const std::string& key,
                          const std::string& what) {
  std::ostringstream message;
  message << source << ":" << (at.Mark().line >= 0 ? at.Mark().line + 1 : 0) << ": key '" << key << "' " << what;
  throw ConfigError(message.str());
}

// Reads one YAML map strictly: every key must be known, every value of the right type.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, const std::string& source)
      : node_(node), path_(std::move(path)), source_(source) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(node_, "must be a map");
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const { fail_at(at, source_, path_, what); }

  void allow_only(const std::set<std::string>& keys) const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (!keys.count(key)) {
        std::string known;
        for (const auto& k : keys) known += (known.empty() ? "" : ", ") + k;
        fail_at(entry.first, source_, qualified(key), "is not a known key (known: " + known + ")");
      }
    }
  }

  bool has(const std::string& key) const { return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull(); }
  YAML::Node raw(const std::string& key) const { return node_[key]; }
  Section child(const std::string& key) const { return Section(node_ ? node_[key] : YAML::Node(), qualified(key), source_); }

  // A number; `valid` says whether it is in range and `rule` how to say it is not.
  void number(const std::string& key, double& out, const std::function<bool(double)>& valid = nullptr,
              const char* rule = "") const {
    if (!has(key)) return;
    const YAML::Node value = node_[key];
    double parsed;
    try {
      parsed = value.as<double>();
    } catch (const YAML::Exception&) {
      fail_at(value, source_, qualified(key), "must be a number, not '" + scalar_text(value) + "'");
    }
    if (!std::isfinite(parsed) || (valid && !valid(parsed))) {
      fail_at(value, source_, qualified(key), "= " + scalar_text(value) + " is out of range: must be " + rule);
    }
    out = parsed;
  }

  void boolean(const std::string& key, bool& out) const {
    if (!has(key)) return;
    try {
      out = node_[key].as<bool>();
    } catch (const YAML::Exception&) {
      fail_at(node_[key], source_, qualified(key), "must be true or false, not '" + scalar_text(node_[key]) + "'");
    }
  }

  std::string qualified(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  static std::string scalar_text(const YAML::Node& node) { return node.IsScalar() ? node.Scalar() : "(a map or list)"; }

  YAML::Node node_;
  std::string path_;
  const std::string& source_;
};

const auto positive = [](double v) { return v > 0; };
const auto non_negative = [](double v) { return v >= 0; };
const auto fraction = [](double v) { return v >= 0 && v <= 1; };
const auto efficiency = [](double v) { return v > 0 && v <= 1; };

void read_rover(const Section& rover, RoverParameters& out) {
  rover.allow_only({"mass_kg", "inertia_z_kg_m2", "resistance", "limits", "footprint_m"});
  rover.number("mass_kg", out.mass_kg, positive, "> 0 kg");
  rover.number("inertia_z_kg_m2", out.inertia_z_kg_m2, positive, "> 0 kg m^2");
  const Section resistance = rover.child("resistance");
  resistance.allow_only({"c0_n", "c1_n_s_m", "c2_n_s2_m2"});
  resistance.number("c0_n", out.resistance.c0_n, non_negative, ">= 0 N");
  resistance.number("c1_n_s_m", out.resistance.c1_n_s_m, non_negative, ">= 0 N s/m");
  resistance.number("c2_n_s2_m2", out.resistance.c2_n_s2_m2, non_negative, ">= 0 N s^2/m^2");
  const Section limits = rover.child("limits");
  limits.allow_only({"v_max_m_s", "a_lon_max_m_s2", "a_lat_max_m_s2", "omega_max_rad_s", "tilt_max_deg", "step_max_m"});
  limits.number("v_max_m_s", out.limits.v_max_m_s, positive, "> 0 m/s");
  limits.number("a_lon_max_m_s2", out.limits.a_lon_max_m_s2, positive, "> 0 m/s^2");
  limits.number("a_lat_max_m_s2", out.limits.a_lat_max_m_s2, positive, "> 0 m/s^2");
  limits.number("omega_max_rad_s", out.limits.omega_max_rad_s, positive, "> 0 rad/s");
  limits.number("tilt_max_deg", out.limits.tilt_max_deg, [](double v) { return v > 0 && v < 90; }, "in (0, 90) deg");
  limits.number("step_max_m", out.limits.step_max_m, non_negative, ">= 0 m");
  const Section footprint = rover.child("footprint_m");
  footprint.allow_only({"length", "width"});
  footprint.number("length", out.footprint_length_m, positive, "> 0 m");
  footprint.number("width", out.footprint_width_m, positive, "> 0 m");
}

void read_power(const Section& power, PowerConfig& out) {
  power.allow_only({"base_w", "rtg_w", "rtg_half_life_years", "solar_w", "limit_w", "regenerative", "battery",
                    "regeneration_blend_w"});
  if (power.has("base_w") && power.raw("base_w").IsMap()) {
    const Section base = power.child("base_w");
    base.allow_only({"perception", "planning", "control", "misc"});
    base.number("perception", out.rover.base_load.perception_w, non_negative, ">= 0 W");
    base.number("planning", out.rover.base_load.planning_w, non_negative, ">= 0 W");
    base.number("control", out.rover.base_load.control_w, non_negative, ">= 0 W");
    base.number("misc", out.rover.base_load.misc_w, non_negative, ">= 0 W");
  } else {
    double total = out.rover.base_load.total_w();
    power.number("base_w", total, non_negative, ">= 0 W");
    // A bare total keeps the default split (30/20/10/40 %) of the paper's 100 W.
    const double scale = total / out.rover.base_load.total_w();
    out.rover.base_load = {out.rover.base_load.perception_w * scale, out.rover.base_load.planning_w * scale,
                           out.rover.base_load.control_w * scale, out.rover.base_load.misc_w * scale};
  }
  power.number("rtg_w", out.sources.rtg.power_w, non_negative, ">= 0 W");
  if (power.has("rtg_half_life_years")) {
    double half_life = 87.7;
    power.number("rtg_half_life_years", half_life, positive, "> 0 years (null: constant)");
    out.sources.rtg.half_life_years = half_life;
  }
  if (power.has("solar_w") && power.raw("solar_w").IsMap()) {
    const Section solar = power.child("solar_w");
    solar.allow_only({"peak_w", "sun_elevation_deg", "sun_azimuth_deg", "shadowing"});
    out.sources.solar.sun_model = true;
    solar.number("peak_w", out.sources.solar.peak_w, non_negative, ">= 0 W");
    solar.number("sun_elevation_deg", out.sources.solar.sun_elevation_deg,
                 [](double v) { return v >= -90 && v <= 90; }, "in [-90, 90] deg");
    solar.number("sun_azimuth_deg", out.sources.solar.sun_azimuth_deg);
    solar.boolean("shadowing", out.sources.solar.shadowing);
  } else {
    power.number("solar_w", out.sources.solar.constant_w, non_negative, ">= 0 W");
  }
  if (power.has("limit_w")) {
    double limit = 0;
    power.number("limit_w", limit, positive, "> 0 W (null: rtg_w + solar_w)");
    out.sources.limit_w = limit;
  }
  power.boolean("regenerative", out.options.regenerative);
  power.number("regeneration_blend_w", out.options.regeneration_blend_w, non_negative, ">= 0 W");
  const Section battery = power.child("battery");
  battery.allow_only({"capacity_wh", "soc0", "reserve", "max_discharge_w", "charge_efficiency",
                      "discharge_efficiency"});
  battery.number("capacity_wh", out.battery.capacity_wh, positive, "> 0 Wh");
  battery.number("soc0", out.battery.soc0, fraction, "in [0, 1]");
  battery.number("reserve", out.battery.reserve, fraction, "in [0, 1]");
  battery.number("max_discharge_w", out.battery.max_discharge_w, non_negative, ">= 0 W");
  battery.number("charge_efficiency", out.battery.charge_efficiency, efficiency, "in (0, 1]");
  battery.number("discharge_efficiency", out.battery.discharge_efficiency, efficiency, "in (0, 1]");
}

}  // namespace

double PowerConfig::nominal_limit_w() const { return sources.available_w(0.0); }

void PowerConfig::validate() const {
  rover.validate();
  battery.validate();
  const double base = rover.base_load.total_w();
  const double cap = cap_w();
  if (cap < base) {
    throw std::invalid_argument("power: the cap " + std::to_string(cap) + " W (" +
                                (sources.limit_w ? std::string("limit_w") : std::string("rtg_w + solar_w")) +
                                ") is below the base load " + std::to_string(base) +
                                " W: the rover could not even stand still");
  }
}

PowerConfig parse_power_config(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = rtgnav::load_yaml_document(yaml_text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(source_name + ":" + std::to_string(error.mark.line + 1) + ": " + error.msg);
  }
  PowerConfig config;
  if (!root || root.IsNull()) return config;
  const Section top(root, "", source_name);
  // A scenario file holds more sections; those are read elsewhere.
  top.allow_only({"scenario", "terrain", "rover", "power", "mission", "planner", "nmpc", "sim"});
  if (top.has("terrain") && root["terrain"].IsMap()) {
    top.child("terrain").number("gravity_m_s2", config.rover.gravity_m_s2, positive, "> 0 m/s^2");
  }
  read_rover(top.child("rover"), config.rover);
  read_power(top.child("power"), config);
  try {
    config.validate();
  } catch (const std::invalid_argument& error) {
    throw ConfigError(source_name + ": " + error.what());
  }
  return config;
}

PowerConfig load_power_config(const std::string& path) {
  std::string text;
  try {
    text = rtgnav::read_yaml_text_file(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ":0: cannot read the file");
  }
  return parse_power_config(text, path);
}

}  // namespace rtgnav::power
