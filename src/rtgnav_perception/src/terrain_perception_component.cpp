// terrain_perception: /points + /odom -> OctoMap -> /terrain/map (rtgnav_msgs/TerrainMap)
// and /terrain/traversability (nav_msgs/OccupancyGrid: 0-100 cost, -1 unknown), both
// transient local. rtgnav::perception::TerrainPerception does the work.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>

#include "nav_msgs/msg/occupancy_grid.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_msgs/msg/terrain_map.hpp"
#include "rtgnav_perception/pose_history.hpp"
#include "rtgnav_perception/terrain_perception.hpp"
#include "rtgnav_terrain/heightmap_io.hpp"
#include "rtgnav_terrain/terrain_map_message.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"
#include "std_msgs/msg/string.hpp"

namespace rtgnav_perception {

using namespace rtgnav;
using perception::PerceptionConfig;

class TerrainPerceptionComponent : public Node {
 public:
  explicit TerrainPerceptionComponent(const NodeOptions& options) : Node("terrain_perception", options) {
    PerceptionConfig config;
    config.octree_resolution_m = declare_parameter<double>("octree_resolution_m", 0.2);
    config.max_insert_range_m = declare_parameter<double>("max_insert_range_m", 20.0);
    // (TerrainPerception refuses a value out of range by name; the clamp keeps a huge one huge.)
    config.surface_fusion_scans = int(std::clamp<int64_t>(
        declare_parameter<int64_t>("surface_fusion_scans", config.surface_fusion_scans), 0, perception::kMaxSurfaceFusionScans + 1));
    config.map_origin_m = vector2("map.origin_m", {0.0, 0.0});
    config.map_size_m = vector2("map.size_m", {60.0, 60.0});
    auto& f = config.filter;
    f.min_range_m = declare_parameter<double>("filter.min_range_m", f.min_range_m);
    f.max_range_m = declare_parameter<double>("filter.max_range_m", f.max_range_m);
    f.min_height_m = declare_parameter<double>("filter.min_height_m", f.min_height_m);
    f.max_height_m = declare_parameter<double>("filter.max_height_m", f.max_height_m);
    f.voxel_leaf_m = declare_parameter<double>("filter.voxel_leaf_m", f.voxel_leaf_m);
    f.outlier_removal = declare_parameter<bool>("filter.outlier_removal", f.outlier_removal);
    auto& t = config.traversability;
    t.window_radius_m = declare_parameter<double>("traversability.window_radius_m", t.window_radius_m);
    t.tilt_max_deg = declare_parameter<double>("traversability.tilt_max_deg", t.tilt_max_deg);
    t.step_max_m = declare_parameter<double>("traversability.step_max_m", t.step_max_m);
    t.roughness_max_m = declare_parameter<double>("traversability.roughness_max_m", t.roughness_max_m);
    mount_height_m_ = declare_parameter<double>("lidar.mount_height_m", 1.0);
    history_ = perception::PoseHistory(declare_parameter<double>("pose_history_s", 2.0));
    save_path_ = declare_parameter<std::string>("octree_save_path", "");
    perception_ = std::make_unique<perception::TerrainPerception>(config);

    const std::string prior = declare_parameter<std::string>("prior.heightmap_file", "");
    if (!prior.empty()) {
      terrain::HeightmapScale scale{declare_parameter<double>("prior.height_scale_m", 10.0),
                                    declare_parameter<double>("prior.offset_m", 0.0)};
      perception_->set_prior(terrain::load_heightmap(prior, config.map_origin_m,
                                                     declare_parameter<double>("prior.resolution_m", 1.0), scale));
    }

    // Or the prior from a topic (the simulator's sim.publish_prior_map, an orbital DEM
    // sent from the ground): what a graph started from launch files uses.
    const std::string prior_topic = declare_parameter<std::string>("prior.topic", "");
    if (!prior_topic.empty()) {
      prior_subscription_ = create_subscription<rtgnav_msgs::msg::TerrainMap>(
          prior_topic, TransientLocalQoS(1), [this](const rtgnav_msgs::msg::TerrainMap& prior) {
            try {
              perception_->set_prior(terrain::grid_from_message(prior));
              publish();
            } catch (const std::exception& e) {
              warn_once(std::string("prior map refused: ") + e.what());
            }
          });
    }

    map_publisher_ = create_publisher<rtgnav_msgs::msg::TerrainMap>("/terrain/map", TransientLocalQoS(1));
    grid_publisher_ = create_publisher<nav_msgs::msg::OccupancyGrid>("/terrain/traversability", TransientLocalQoS(1));
    odom_subscription_ = create_subscription<nav_msgs::msg::Odometry>(
        "/odom", SensorDataQoS(), [this](const nav_msgs::msg::Odometry& odom) { on_odom(odom); });
    // Clouds that come faster than they are inserted queue up to this depth; beyond it the
    // oldest are dropped (memory stays bounded under a flood), counted and reported.
    const auto queue_depth = declare_parameter<int64_t>("points_queue_depth", 5);
    if (queue_depth < 1) throw std::invalid_argument("points_queue_depth: must be at least 1");
    points_subscription_ = create_subscription<sensor_msgs::msg::PointCloud2>(
        "/points", SensorDataQoS().keep_last(size_t(queue_depth)),
        [this](std::shared_ptr<const sensor_msgs::msg::PointCloud2> cloud) {
          on_cloud(std::move(cloud));
          report_dropped_clouds();
        });
    // On request: a path on ~/save_octree writes the OctoMap there (.bt).
    save_subscription_ = create_subscription<std_msgs::msg::String>(
        "~/save_octree", QoS(1), [this](const std_msgs::msg::String& path) {
          const bool saved = perception_->save_octree(path.data());
          RTGNAV_LOG_(get_logger(), saved ? LogLevel::Info : LogLevel::Error, "%s the octree to %s",
                      saved ? "saved" : "could not save", path.data().c_str());
        });
    const double rate_hz = declare_parameter<double>("publish_rate_hz", 2.0);
    timer_ = create_timer(Duration::from_seconds(1.0 / rate_hz), [this] { publish(); });
    if (!prior.empty()) publish();
  }

  ~TerrainPerceptionComponent() override {
    if (!save_path_.empty() && !perception_->save_octree(save_path_)) {
      RTGNAV_ERROR(get_logger(), "could not save the octree to %s", save_path_.c_str());
    }
  }

 private:
  Eigen::Vector2d vector2(const std::string& name, std::vector<double> fallback) {
    const auto v = declare_parameter<std::vector<double>>(name, fallback);
    if (v.size() != 2) throw std::invalid_argument(name + ": needs two numbers");
    return {v[0], v[1]};
  }

  void on_odom(const nav_msgs::msg::Odometry& odom) {
    perception::StampedPose pose;
    pose.time_s = Time(odom.header().stamp()).seconds();
    const auto& p = odom.pose().pose();
    pose.position = {p.position().x(), p.position().y(), p.position().z()};
    pose.orientation = Eigen::Quaterniond(p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z());
    history_.add(pose);
    insert_waiting_clouds();
  }

  // A cloud ahead of the odometry waits for it: the two topics come on separate readers, so a
  // cloud may be taken before the odometry of its instant (before the executor took turns,
  // the flood test skipped 2 of 3 clouds taken for that).
  void on_cloud(std::shared_ptr<const sensor_msgs::msg::PointCloud2> cloud) {
    const double stamp = Time(cloud->header().stamp()).seconds();
    if (history_.is_too_far_ahead(stamp)) {
      waiting_clouds_.push_back(std::move(cloud));
      if (waiting_clouds_.size() > points_subscription_->get_qos().depth()) {
        waiting_clouds_.pop_front();
        warn_once("no odometry for clouds as new as the ones waiting for it: the oldest skipped");
      }
      return;
    }
    insert(*cloud);
  }

  void insert_waiting_clouds() {
    while (!waiting_clouds_.empty()) {
      const double stamp = Time(waiting_clouds_.front()->header().stamp()).seconds();
      if (history_.is_too_far_ahead(stamp)) return;  // still ahead: clouds are in order
      insert(*waiting_clouds_.front());
      waiting_clouds_.pop_front();
    }
  }

  void insert(const sensor_msgs::msg::PointCloud2& cloud) {
    const double stamp = Time(cloud.header().stamp()).seconds();
    const auto rover = history_.at(stamp);
    if (!rover) {
      // The same text for each such cloud: with its stamp in it, a flood logged one line per cloud.
      warn_once("no rover pose at a cloud's stamp (older than the pose history): cloud skipped");
      return;
    }
    perception::PointCloudView view;
    view.data = cloud.data().data();  // read in place: no copy of the cloud
    view.data_size = cloud.data().size();
    view.width = cloud.width();
    view.height = cloud.height();
    view.point_step = cloud.point_step();
    view.row_step = cloud.row_step();
    view.is_bigendian = cloud.is_bigendian();
    for (const auto& field : cloud.fields()) {
      view.fields.push_back({field.name(), field.offset(), field.datatype(), field.count()});
    }
    Eigen::Isometry3d sensor = Eigen::Isometry3d::Identity();
    sensor.translate(rover->position + mount_height_m_ * (rover->orientation * Eigen::Vector3d::UnitZ()));
    sensor.rotate(rover->orientation);
    const auto result = perception_->add_scan(view, sensor);
    if (!result.accepted) warn_once(result.warning);
  }

  // At the first drop, then at most every 10 s while clouds are still being dropped.
  void report_dropped_clouds() {
    const uint64_t taken =
        points_subscription_->intra_process_message_count() + points_subscription_->dds_message_count();
    const uint64_t dropped = points_subscription_->dropped_message_count();
    const auto now_steady = std::chrono::steady_clock::now();
    if (dropped == reported_dropped_ || (reported_dropped_ > 0 && now_steady < next_drop_report_)) return;
    RTGNAV_WARN(get_logger(),
                "%llu point cloud(s) dropped so far, %llu taken: they come faster than they are inserted "
                "(the oldest go first; queue depth %zu)",
                static_cast<unsigned long long>(dropped), static_cast<unsigned long long>(taken),
                points_subscription_->get_qos().depth());
    reported_dropped_ = dropped;
    next_drop_report_ = now_steady + std::chrono::seconds(10);
  }

  void warn_once(const std::string& warning) {
    if (warning == last_warning_) return;  // one clear warning per kind of fault, not one per cloud
    RTGNAV_WARN(get_logger(), "%s", warning.c_str());
    last_warning_ = warning;
  }

  // At the rate whether or not the map changed: subscribers see the component alive. Not
  // before it holds anything (a prior or a scan): a map of unknown cells tells a planner
  // nothing and would replace the last map it had (a respawned perception's did, and the
  // planner then evaluated its trajectory on NaN heights).
  void publish() {
    if (perception_->map_version() == 0) return;
    published_version_ = perception_->map_version();
    const auto& map = perception_->map();
    const auto stamp = now().to_msg();
    auto message = std::make_unique<rtgnav_msgs::msg::TerrainMap>(terrain::terrain_map_message(
        map,
        {{terrain::TerrainGrid::kElevation, "m"}, {perception::kSlope, "rad"}, {perception::kRoughness, "m"},
         {perception::kStep, "m"}, {perception::kTraversability, "1"}, {perception::kObserved, "1"},
         {perception::kNormalX, "1"}, {perception::kNormalY, "1"}},
        stamp));
    message->map_version(uint32_t(published_version_));
    message->observed_fraction(float(perception_->observed_fraction()));
    const nav_msgs::msg::MapMetaData& info = message->info();

    auto grid = std::make_unique<nav_msgs::msg::OccupancyGrid>();
    grid->header(message->header());
    grid->info(info);
    const terrain::Layer& traversable = map.layer(perception::kTraversability);
    grid->data().resize(size_t(traversable.size()));
    for (Eigen::Index i = 0; i < traversable.size(); ++i) {
      const float t = traversable.data()[i];
      grid->data()[size_t(i)] = std::isnan(t) ? int8_t(-1) : int8_t(std::lround(100.0 * (1.0 - t)));
    }
    map_publisher_->publish(std::move(message));
    grid_publisher_->publish(std::move(grid));
  }

  std::unique_ptr<perception::TerrainPerception> perception_;
  perception::PoseHistory history_;
  std::deque<std::shared_ptr<const sensor_msgs::msg::PointCloud2>> waiting_clouds_;  // ahead of the odometry
  double mount_height_m_ = 1.0;
  std::string save_path_, last_warning_;
  uint64_t published_version_ = 0;
  uint64_t reported_dropped_ = 0;
  std::chrono::steady_clock::time_point next_drop_report_;
  std::shared_ptr<Publisher<rtgnav_msgs::msg::TerrainMap>> map_publisher_;
  std::shared_ptr<Publisher<nav_msgs::msg::OccupancyGrid>> grid_publisher_;
  std::shared_ptr<Subscription<nav_msgs::msg::Odometry>> odom_subscription_;
  std::shared_ptr<Subscription<sensor_msgs::msg::PointCloud2>> points_subscription_;
  std::shared_ptr<Subscription<std_msgs::msg::String>> save_subscription_;
  std::shared_ptr<Subscription<rtgnav_msgs::msg::TerrainMap>> prior_subscription_;
  std::shared_ptr<Timer> timer_;
};

}  // namespace rtgnav_perception

RTGNAV_REGISTER_COMPONENT(rtgnav_perception::TerrainPerceptionComponent)
