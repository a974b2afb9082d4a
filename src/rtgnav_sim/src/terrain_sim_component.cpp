// terrain_sim: drives a differential-drive rover over generated (or loaded) lunar terrain.
// Follows /cmd_vel; publishes /odom (3D pose), /power/measured (rtgnav_power's model of
// the actual motion on the true terrain, with mismatch and noise), /points (a ray-cast
// LiDAR) and — as the clock source of a split graph — /clock at a real-time factor.
// Parameter names follow the scenario schema: terrain.*, mission.start.*, sim.*.
#include <cmath>
#include <memory>
#include <map>
#include <random>
#include <set>
#include <type_traits>

#include "geometry_msgs/msg/twist.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rosgraph_msgs/msg/clock.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_core/parameter_file.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_power/power_config.hpp"
#include "rtgnav_sim/lidar.hpp"
#include "rtgnav_sim/point_cloud_message.hpp"
#include "rtgnav_sim/power_sensor.hpp"
#include "rtgnav_sim/rover_kinematics.hpp"
#include "rtgnav_terrain/heightmap_io.hpp"
#include "rtgnav_terrain/lunar_terrain.hpp"
#include "rtgnav_terrain/terrain_map_message.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"

namespace rtgnav_sim {

using namespace rtgnav;

class TerrainSimComponent : public Node {
 public:
  explicit TerrainSimComponent(const NodeOptions& options) : Node("terrain_sim", options) {
    // A scenario file gives the defaults of every parameter below (its keys are their
    // names); -p and parameter files still override it.
    scenario_path_ = declare_parameter<std::string>("scenario_file", "");
    if (!scenario_path_.empty()) {
      for (auto& entry : load_flat_yaml_file(scenario_path_)) scenario_.emplace(entry.name, std::move(entry));
    }
    std::string power_file = declare_parameter<std::string>("power_config_file", "");
    if (power_file.empty()) power_file = scenario_path_;  // its rover: and power: sections
    power_ = power_file.empty() ? power::PowerConfig{} : power::load_power_config(power_file);
    const double start_x = param<double>("mission.start.x_m", 5.0);
    const double start_y = param<double>("mission.start.y_m", 5.0);
    const double start_yaw = param<double>("mission.start.yaw_rad", 0.0);
    const double goal_x = param<double>("mission.goal.x_m", 50.0);
    const double goal_y = param<double>("mission.goal.y_m", 45.0);
    make_terrain({{start_x, start_y}, {goal_x, goal_y}});
    mapper_ = std::make_unique<terrain::SurfaceMapper>(
        terrain_.grid, terrain::FootprintSampling{power_.rover.footprint_length_m, power_.rover.footprint_width_m});
    check_start(start_x, start_y, start_yaw);

    sim::KinematicsLimits limits;
    limits.v_max_m_s = power_.rover.limits.v_max_m_s;
    limits.omega_max_rad_s = power_.rover.limits.omega_max_rad_s;
    limits.a_max_m_s2 = power_.rover.limits.a_lon_max_m_s2;
    limits.omegadot_max_rad_s2 = param<double>("sim.omegadot_max_rad_s2", 1.0);
    limits.command_timeout_s = command_timeout_s_ = param<double>("sim.command_timeout_s", 0.5);
    limits.slip_per_radian = param<double>("sim.slip_per_radian", 0.0);
    limits.drift_per_radian = param<double>("sim.drift_per_radian", 0.0);
    rover_ = std::make_unique<sim::RoverKinematics>(*mapper_, limits, start_x, start_y, start_yaw);

    sim::PowerSensorParameters sensor;
    sensor.resistance_mismatch_pct = param<double>("sim.mismatch.resistance_pct", 10.0);
    sensor.patch_size_m = param<double>("sim.mismatch.patch_size_m", 5.0);
    sensor.noise_w = param<double>("sim.noise.power_w", 0.0);
    sensor.seed = seed_;
    power_sensor_ = std::make_unique<sim::PowerSensor>(power_.rover, power_.sources, power_.options, sensor);
    odom_noise_m_ = param<double>("sim.noise.odom_m", 0.0);
    noise_rng_.seed(seed_ + 1);

    sim::LidarParameters lidar;
    lidar.channels = static_cast<int>(param<int64_t>("sim.lidar.channels", 32));
    lidar.horizontal_samples = static_cast<int>(param<int64_t>("sim.lidar.horizontal_samples", 1024));
    const auto fov = param<std::vector<double>>("sim.lidar.vertical_fov_deg", {-25.0, 15.0});
    if (fov.size() != 2) throw std::invalid_argument("sim.lidar.vertical_fov_deg: needs [min, max]");
    lidar.vertical_fov_min_deg = fov[0];
    lidar.vertical_fov_max_deg = fov[1];
    lidar.range_m = param<double>("sim.lidar.range_m", 20.0);
    lidar.rate_hz = param<double>("sim.lidar.rate_hz", 10.0);
    lidar.mount_height_m = param<double>("sim.lidar.mount_height_m", 1.0);
    lidar.noise_m = param<double>("sim.lidar.noise_m", 0.0);
    lidar_ = std::make_unique<sim::Lidar>(terrain_.grid, lidar);
    lidar_mount_height_m_ = lidar.mount_height_m;

    start_time_ = now();
    odom_publisher_ = create_publisher<nav_msgs::msg::Odometry>("/odom", QoS(10));
    power_publisher_ = create_publisher<rtgnav_msgs::msg::PowerSample>("/power/measured", QoS(10));
    points_publisher_ = create_publisher<sensor_msgs::msg::PointCloud2>("/points", QoS(5));
    cmd_subscription_ = create_subscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", QoS(10), [this](const geometry_msgs::msg::Twist& twist) {
          rover_->command(twist.linear().x(), twist.angular().z(), seconds_since_start());
        });
    // 100 Hz: five steps per 20 Hz /cmd_vel, so each command's ramp spans whole steps (at 50 Hz
    // the 2.5-step period aliased into 15-30 W swings of the measured power).
    const double rate_hz = param<double>("sim.rate_hz", 100.0);
    step_timer_ = create_timer(Duration::from_seconds(1.0 / rate_hz), [this] { step(); });
    if (lidar.rate_hz > 0) lidar_timer_ = create_timer(Duration::from_seconds(1.0 / lidar.rate_hz), [this] { scan(); });
    if (param<bool>("sim.publish_clock", false)) start_clock();
    if (param<bool>("sim.publish_prior_map", false)) publish_prior_map();
    reject_unknown_scenario_keys();
    RTGNAV_INFO(get_logger(), "terrain %zu x %zu nodes at %.2f m, %zu craters, %zu rocks; rover at (%.2f, %.2f)",
                terrain_.grid.cols(), terrain_.grid.rows(), terrain_.grid.resolution_m(), terrain_.craters.size(),
                terrain_.rocks.size(), start_x, start_y);
  }

  const terrain::LunarTerrain& terrain() const { return terrain_; }

 private:
  // declare_parameter with the scenario file's value, if it has one, as the default.
  template <typename T>
  T param(const std::string& name, const T& fallback) {
    consumed_.insert(name);
    const auto found = scenario_.find(name);
    if (found == scenario_.end()) return declare_parameter<T>(name, fallback);
    return declare_parameter<T>(name, scenario_value<T>(found->second));
  }

  template <typename T>
  T scenario_value(const ParameterFileEntry& entry) const {
    const ParameterValue& value = entry.value;
    // A scenario may write 60 for 60.0: numbers widen to what the parameter holds.
    if constexpr (std::is_same_v<T, double>) {
      if (value.type() == ParameterType::Integer) return double(value.get<int64_t>());
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      if (value.type() == ParameterType::IntegerArray) {
        const auto integers = value.get<std::vector<int64_t>>();
        return std::vector<double>(integers.begin(), integers.end());
      }
    }
    try {
      return value.get<T>();
    } catch (const ParameterTypeError& error) {
      throw std::invalid_argument(scenario_path_ + ":" + std::to_string(entry.line) + ": key '" + entry.name +
                                  "': " + error.what());
    }
  }

  // Keys of the simulator's own sections that no parameter reads are typos: errors.
  void reject_unknown_scenario_keys() const {
    for (const auto& [name, entry] : scenario_) {
      const bool ours = name.rfind("terrain.", 0) == 0 || name.rfind("sim.", 0) == 0;
      if (ours && !consumed_.count(name) && name != "terrain.gravity_m_s2") {
        throw std::invalid_argument(scenario_path_ + ":" + std::to_string(entry.line) + ": unknown key '" + name + "'");
      }
    }
  }

  void make_terrain(const std::vector<Eigen::Vector2d>& keep_clear) {
    terrain::LunarTerrainParameters p;
    const auto size = param<std::vector<double>>("terrain.size_m", {60.0, 60.0});
    const auto origin = param<std::vector<double>>("terrain.origin_m", {0.0, 0.0});
    if (size.size() != 2) throw std::invalid_argument("terrain.size_m: needs [x, y]");
    if (origin.size() != 2) throw std::invalid_argument("terrain.origin_m: needs [x, y]");
    p.size_m = {size[0], size[1]};
    p.origin_m = {origin[0], origin[1]};
    p.resolution_m = param<double>("terrain.resolution_m", 0.1);
    if (!(p.resolution_m > 0)) {
      throw std::invalid_argument("terrain.resolution_m = " + std::to_string(p.resolution_m) + ": must be > 0");
    }
    seed_ = static_cast<uint64_t>(param<int64_t>("scenario.seed", 1));
    p.seed = seed_;
    auto range = [this](const std::string& name, terrain::Range fallback) {
      const auto v = param<std::vector<double>>(name, {fallback.min, fallback.max});
      if (v.size() != 2) throw std::invalid_argument(name + ": needs [min, max]");
      return terrain::Range{v[0], v[1]};
    };
    p.hills.count = static_cast<int>(param<int64_t>("terrain.hills.count", p.hills.count));
    p.hills.height_m = range("terrain.hills.height_m", p.hills.height_m);
    p.hills.radius_m = range("terrain.hills.radius_m", p.hills.radius_m);
    p.craters.count = static_cast<int>(param<int64_t>("terrain.craters.count", p.craters.count));
    p.craters.diameter_m = range("terrain.craters.diameter_m", p.craters.diameter_m);
    p.craters.depth_to_diameter = param<double>("terrain.craters.depth_to_diameter", p.craters.depth_to_diameter);
    p.craters.rim_height_to_diameter =
        param<double>("terrain.craters.rim_height_to_diameter", p.craters.rim_height_to_diameter);
    p.rocks.count = static_cast<int>(param<int64_t>("terrain.rocks.count", p.rocks.count));
    p.rocks.diameter_m = range("terrain.rocks.diameter_m", p.rocks.diameter_m);
    p.roughness.amplitude_m = param<double>("terrain.roughness.amplitude_m", p.roughness.amplitude_m);
    p.roughness.wavelength_m = param<double>("terrain.roughness.wavelength_m", p.roughness.wavelength_m);
    for (const auto& point : keep_clear) p.keep_clear.emplace_back(point, 3.0);  // start and goal stay drivable

    const std::string heightmap = param<std::string>("terrain.heightmap.file", "");
    terrain::HeightmapScale scale;
    scale.height_scale_m = param<double>("terrain.heightmap.height_scale_m", 10.0);
    scale.offset_m = param<double>("terrain.heightmap.offset_m", 0.0);
    if (!heightmap.empty()) {
      terrain_.grid = terrain::load_heightmap(heightmap, p.origin_m, p.resolution_m, scale);
    } else {
      terrain_ = terrain::generate_lunar_terrain(p);
    }
  }

  void check_start(double x, double y, double yaw) {
    if (!terrain_.grid.contains(x, y)) {
      throw std::invalid_argument("mission.start (" + std::to_string(x) + ", " + std::to_string(y) +
                                  ") is off the terrain map");
    }
    const auto risk = mapper_->risk(x, y, yaw);
    if (risk.step_m > power_.rover.limits.step_max_m) {
      throw std::invalid_argument("mission.start (" + std::to_string(x) + ", " + std::to_string(y) +
                                  ") is on a boulder or step: " + std::to_string(risk.step_m) +
                                  " m under the footprint > rover.limits.step_max_m");
    }
  }

  double seconds_since_start() const { return (now() - start_time_).seconds(); }

  void step() {
    const double t = seconds_since_start();
    rover_->step_to(t);
    // The deadman, said once each way: a split graph that loses its controller (a link
    // down, a process gone) shows why the rover stopped.
    if (rover_->command_timed_out() != deadman_braking_) {
      deadman_braking_ = !deadman_braking_;
      if (deadman_braking_) {
        RTGNAV_INFO(get_logger(), "deadman: no /cmd_vel for %.2f s: braking to a stop", command_timeout_s_);
      } else if (deadman_braked_) {
        RTGNAV_INFO(get_logger(), "/cmd_vel again: following the commands");
      }
      deadman_braked_ = deadman_braked_ || deadman_braking_;
    }
    const auto& s = rover_->state();
    const Eigen::Vector3d panel_normal = s.surface.normal;
    const auto reading =
        power_sensor_->read(rover_->motion_state(), s.x_m, s.y_m, t, panel_normal, /*shadowed=*/false);
    const Time stamp = now();

    nav_msgs::msg::Odometry odom;
    odom.header().stamp(stamp.to_msg());
    odom.header().frame_id("map");
    odom.child_frame_id("base_link");
    const Eigen::Vector3d position = rover_->position();
    std::normal_distribution<double> noise(0.0, std::max(odom_noise_m_, 0.0));
    const double nx = odom_noise_m_ > 0 ? noise(noise_rng_) : 0, ny = odom_noise_m_ > 0 ? noise(noise_rng_) : 0;
    odom.pose().pose().position().x(position.x() + nx);
    odom.pose().pose().position().y(position.y() + ny);
    odom.pose().pose().position().z(position.z());
    const Eigen::Quaterniond& q = s.surface.orientation;
    odom.pose().pose().orientation().x(q.x());
    odom.pose().pose().orientation().y(q.y());
    odom.pose().pose().orientation().z(q.z());
    odom.pose().pose().orientation().w(q.w());
    odom.twist().twist().linear().x(s.v_body_m_s);
    odom.twist().twist().angular().z(s.omega_body_rad_s);
    odom_publisher_->publish(odom);

    rtgnav_msgs::msg::PowerSample sample;
    sample.header().stamp(stamp.to_msg());
    sample.header().frame_id("base_link");
    sample.consumed_w(reading.measured_consumed_w);
    sample.base_w(power_.rover.base_load.total_w());
    sample.motion_w(reading.true_power.motion.value_w);
    sample.linear_w(reading.true_power.linear.value_w);
    sample.rotational_w(reading.true_power.rotational.value_w);
    sample.resistance_w(reading.true_power.resistance.value_w);
    sample.available_w(reading.available_w);
    sample.rtg_w(reading.rtg_w);
    sample.solar_w(reading.solar_w);
    power_publisher_->publish(sample);
  }

  void scan() {
    const auto& s = rover_->state();
    const Eigen::Vector3d sensor = rover_->position() + lidar_mount_height_m_ * s.surface.normal;
    const auto points = lidar_->scan(sensor, s.surface.orientation, &noise_rng_);
    auto cloud = std::make_unique<sensor_msgs::msg::PointCloud2>();
    cloud->header().stamp(now().to_msg());
    cloud->header().frame_id("lidar");
    sim::fill_point_cloud(*cloud, points);
    points_publisher_->publish(std::move(cloud));
  }

  // The coarse DEM a mission starts from (what orbital imagery would give): the true terrain
  // every mission.prior_map_resolution_m, once, on /terrain/prior (transient local), for
  // perception's prior.topic in a launched graph. (A null in the scenario file reads as the
  // 1 m default here; 0 gives no prior.)
  void publish_prior_map() {
    const double resolution_m = param<double>("mission.prior_map_resolution_m", 1.0);
    if (!(resolution_m > 0)) return;
    prior_publisher_ = create_publisher<rtgnav_msgs::msg::TerrainMap>("/terrain/prior", TransientLocalQoS(1));
    prior_publisher_->publish(terrain::terrain_map_message(terrain::resampled(terrain_.grid, resolution_m),
                                                           {{terrain::TerrainGrid::kElevation, "m"}}, now().to_msg()));
  }

  // As the clock source of a split graph: simulated time = real_time_factor x wall time.
  void start_clock() {
    const double factor = param<double>("sim.real_time_factor", 1.0);
    if (!(factor > 0)) throw std::invalid_argument("sim.real_time_factor must be > 0 when sim.publish_clock is set");
    clock_publisher_ = create_publisher<rosgraph_msgs::msg::Clock>("/clock", QoS(1));
    const auto wall_start = std::chrono::steady_clock::now();
    const Time sim_start = get_context()->time_source()->now();
    clock_timer_ = create_wall_timer(std::chrono::milliseconds(10), [this, factor, wall_start, sim_start] {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const Time sim_now = sim_start + Duration::from_seconds(factor * wall);
      get_context()->time_source()->set(sim_now);  // this process follows its own clock
      rosgraph_msgs::msg::Clock clock;
      clock.clock(sim_now.to_msg());
      clock_publisher_->publish(clock);
    });
  }

  std::string scenario_path_;
  std::map<std::string, ParameterFileEntry> scenario_;
  std::set<std::string> consumed_;
  power::PowerConfig power_;
  terrain::LunarTerrain terrain_;
  uint64_t seed_ = 1;
  std::unique_ptr<terrain::SurfaceMapper> mapper_;
  std::unique_ptr<sim::RoverKinematics> rover_;
  std::unique_ptr<sim::PowerSensor> power_sensor_;
  std::unique_ptr<sim::Lidar> lidar_;
  double lidar_mount_height_m_ = 1.0, odom_noise_m_ = 0.0;
  std::mt19937_64 noise_rng_;
  Time start_time_;
  std::shared_ptr<Publisher<nav_msgs::msg::Odometry>> odom_publisher_;
  std::shared_ptr<Publisher<rtgnav_msgs::msg::PowerSample>> power_publisher_;
  std::shared_ptr<Publisher<sensor_msgs::msg::PointCloud2>> points_publisher_;
  std::shared_ptr<Publisher<rosgraph_msgs::msg::Clock>> clock_publisher_;
  std::shared_ptr<Publisher<rtgnav_msgs::msg::TerrainMap>> prior_publisher_;
  double command_timeout_s_ = 0.5;
  bool deadman_braking_ = true;  // no command yet: standing, nothing to say
  bool deadman_braked_ = false;
  std::shared_ptr<Subscription<geometry_msgs::msg::Twist>> cmd_subscription_;
  std::shared_ptr<Timer> step_timer_, lidar_timer_, clock_timer_;
};

}  // namespace rtgnav_sim

RTGNAV_REGISTER_COMPONENT(rtgnav_sim::TerrainSimComponent)
