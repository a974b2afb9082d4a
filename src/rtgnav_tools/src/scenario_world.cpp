#include "scenario_world.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "rtgnav_terrain/heightmap_io.hpp"
#include "rtgnav_core/yaml_text.hpp"

namespace rtgnav_tools {
namespace {

using rtgnav::terrain::Range;

constexpr double kMaxSeed = 9007199254740992.0;  // 2^53: every whole number up to it is a double
constexpr double kMaxFeatures = 10000;           // hills, craters or rocks: the shipped scenarios use at most 60

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
    throw std::runtime_error(path_ + ":" + std::to_string(at.Mark().line + 1) + ": key '" + key + "' " + what);
  }
  void allow_only(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& keys) const {
    if (!map || map.IsNull()) return;
    if (!map.IsMap()) fail(map, prefix, "must be a map");
    for (const auto& entry : map) {
      if (!entry.first.IsScalar()) fail(entry.first, prefix, "has a key that is not a name");
      const auto key = entry.first.as<std::string>();
      if (!keys.count(key)) fail(entry.first, prefix + "." + key, "is not a known key");
    }
  }
  double number(const YAML::Node& map, const std::string& key, const std::string& qualified, double fallback) const {
    if (!map || !map[key] || map[key].IsNull()) return fallback;
    try {
      return map[key].as<double>();
    } catch (const YAML::Exception&) {
      fail(map[key], qualified, "must be a number");
    }
  }
  // A whole number in [0, max] (a count or a seed: converted to an integer type).
  double whole_number(const YAML::Node& map, const std::string& key, const std::string& qualified, double fallback,
                      double max) const {
    const double value = number(map, key, qualified, fallback);
    if (!(value >= 0 && value <= max && value == std::floor(value))) {
      fail(map[key], qualified, "must be a whole number from 0 to " + std::to_string(uint64_t(max)));
    }
    return value;
  }
  Range range(const YAML::Node& map, const std::string& key, const std::string& qualified, Range fallback) const {
    if (!map || !map[key] || map[key].IsNull()) return fallback;
    const YAML::Node value = map[key];
    if (!value.IsSequence() || value.size() != 2) fail(value, qualified, "must be [min, max]");
    try {
      return {value[0].as<double>(), value[1].as<double>()};
    } catch (const YAML::Exception&) {
      fail(value, qualified, "must be two numbers");
    }
  }
  Eigen::Vector2d pair(const YAML::Node& map, const std::string& key, const std::string& qualified,
                       Eigen::Vector2d fallback) const {
    const Range r = range(map, key, qualified, {fallback.x(), fallback.y()});
    return {r.min, r.max};
  }

 private:
  std::string path_;
};

ScenarioWorld read_scenario_world(const std::string& path, const YAML::Node& root);

}  // namespace

ScenarioWorld load_scenario_world(const std::string& path) {
  try {
    return read_scenario_world(path, rtgnav::load_yaml_file(path));
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read the scenario file");
  } catch (const YAML::Exception& error) {  // a syntax error, or what the readers did not name themselves
    throw std::runtime_error(path + ":" + std::to_string(error.mark.line + 1) + ": " + error.msg);
  }
}

namespace {

ScenarioWorld read_scenario_world(const std::string& path, const YAML::Node& root) {
  const Reader read(path);
  if (!root.IsMap() && !root.IsNull()) read.fail(root, "(top)", "must be a map of sections");
  ScenarioWorld world;
  world.power = rtgnav::power::load_power_config(path);  // rover:, power:, terrain.gravity_m_s2
  const YAML::Node scenario = root["scenario"];
  read.allow_only(scenario, "scenario", {"name", "seed"});
  world.name = scenario && scenario["name"] ? scenario["name"].as<std::string>() : "scenario";

  rtgnav::terrain::LunarTerrainParameters p;
  p.seed = uint64_t(read.whole_number(scenario, "seed", "scenario.seed", 1, kMaxSeed));
  const YAML::Node t = root["terrain"];
  read.allow_only(t, "terrain", {"size_m", "origin_m", "resolution_m", "gravity_m_s2", "hills", "craters", "rocks",
                                 "roughness", "heightmap"});
  p.size_m = read.pair(t, "size_m", "terrain.size_m", p.size_m);
  p.origin_m = read.pair(t, "origin_m", "terrain.origin_m", p.origin_m);
  p.resolution_m = read.number(t, "resolution_m", "terrain.resolution_m", p.resolution_m);
  if (t) {
    read.allow_only(t["hills"], "terrain.hills", {"count", "height_m", "radius_m"});
    p.hills.count = int(read.whole_number(t["hills"], "count", "terrain.hills.count", p.hills.count, kMaxFeatures));
    p.hills.height_m = read.range(t["hills"], "height_m", "terrain.hills.height_m", p.hills.height_m);
    p.hills.radius_m = read.range(t["hills"], "radius_m", "terrain.hills.radius_m", p.hills.radius_m);
    read.allow_only(t["craters"], "terrain.craters", {"count", "diameter_m", "depth_to_diameter", "rim_height_to_diameter"});
    p.craters.count = int(read.whole_number(t["craters"], "count", "terrain.craters.count", p.craters.count, kMaxFeatures));
    p.craters.diameter_m = read.range(t["craters"], "diameter_m", "terrain.craters.diameter_m", p.craters.diameter_m);
    p.craters.depth_to_diameter = read.number(t["craters"], "depth_to_diameter", "terrain.craters.depth_to_diameter",
                                              p.craters.depth_to_diameter);
    p.craters.rim_height_to_diameter = read.number(t["craters"], "rim_height_to_diameter",
                                                   "terrain.craters.rim_height_to_diameter", p.craters.rim_height_to_diameter);
    read.allow_only(t["rocks"], "terrain.rocks", {"count", "diameter_m"});
    p.rocks.count = int(read.whole_number(t["rocks"], "count", "terrain.rocks.count", p.rocks.count, kMaxFeatures));
    p.rocks.diameter_m = read.range(t["rocks"], "diameter_m", "terrain.rocks.diameter_m", p.rocks.diameter_m);
    read.allow_only(t["roughness"], "terrain.roughness", {"amplitude_m", "wavelength_m"});
    p.roughness.amplitude_m = read.number(t["roughness"], "amplitude_m", "terrain.roughness.amplitude_m", p.roughness.amplitude_m);
    p.roughness.wavelength_m = read.number(t["roughness"], "wavelength_m", "terrain.roughness.wavelength_m",
                                           p.roughness.wavelength_m);
  }
  const YAML::Node m = root["mission"];
  read.allow_only(m, "mission", {"start", "goal", "timeout_s", "goal_tolerance_m", "prior_map_resolution_m"});
  for (const auto& [node_name, target] : {std::pair<const char*, Eigen::Vector3d*>{"start", &world.start}, {"goal", &world.goal}}) {
    const YAML::Node pose = m ? m[node_name] : YAML::Node();
    read.allow_only(pose, std::string("mission.") + node_name, {"x_m", "y_m", "yaw_rad"});
    *target = {read.number(pose, "x_m", std::string("mission.") + node_name + ".x_m", target->x()),
               read.number(pose, "y_m", std::string("mission.") + node_name + ".y_m", target->y()),
               read.number(pose, "yaw_rad", std::string("mission.") + node_name + ".yaw_rad", target->z())};
  }
  world.timeout_s = read.number(m, "timeout_s", "mission.timeout_s", world.timeout_s);
  world.goal_tolerance_m = read.number(m, "goal_tolerance_m", "mission.goal_tolerance_m", world.goal_tolerance_m);
  if (m && m["prior_map_resolution_m"] && m["prior_map_resolution_m"].IsNull()) {
    world.prior_map_resolution_m = 0.0;
  } else {
    world.prior_map_resolution_m =
        read.number(m, "prior_map_resolution_m", "mission.prior_map_resolution_m", world.prior_map_resolution_m);
  }
  const YAML::Node nmpc = root["nmpc"];
  if (nmpc) read.allow_only(nmpc, "nmpc", {"power_aware"});
  if (nmpc && nmpc["power_aware"]) {
    try {
      world.power_aware_tracking = nmpc["power_aware"].as<bool>();
    } catch (const YAML::Exception&) {
      read.fail(nmpc["power_aware"], "nmpc.power_aware", "must be true or false");
    }
  }
  p.keep_clear = {{world.start.head<2>(), 3.0}, {world.goal.head<2>(), 3.0}};
  const YAML::Node heightmap = t ? t["heightmap"] : YAML::Node();
  try {
    if (heightmap && !heightmap.IsNull()) {
      read.allow_only(heightmap, "terrain.heightmap", {"file", "height_scale_m", "offset_m"});
      if (!heightmap["file"]) read.fail(heightmap, "terrain.heightmap.file", "is missing");
      world.terrain.grid = rtgnav::terrain::load_heightmap(
          heightmap["file"].as<std::string>(), p.origin_m, p.resolution_m,
          {read.number(heightmap, "height_scale_m", "terrain.heightmap.height_scale_m", 10.0),
           read.number(heightmap, "offset_m", "terrain.heightmap.offset_m", 0.0)});
    } else {
      world.terrain = rtgnav::terrain::generate_lunar_terrain(p);
    }
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(path + ": " + error.what());
  }
  for (const auto& [what, pose] : {std::pair<const char*, Eigen::Vector3d>{"start", world.start}, {"goal", world.goal}}) {
    if (!world.terrain.grid.contains(pose.x(), pose.y())) {
      throw std::runtime_error(path + ": mission." + what + " (" + std::to_string(pose.x()) + ", " +
                               std::to_string(pose.y()) + ") is off the terrain");
    }
  }
  return world;
}

}  // namespace

}  // namespace rtgnav_tools
