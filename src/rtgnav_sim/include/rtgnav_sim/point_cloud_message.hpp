// A simulated LiDAR scan as sensor_msgs/PointCloud2 (x, y, z, intensity as FLOAT32, the
// LidarPoint layout). Header-only, for the terrain_sim component and tests that feed
// perception (the sim library itself knows nothing of messages).
#pragma once

#include <cstdint>
#include <vector>

#include "rtgnav_sim/lidar.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"

namespace rtgnav::sim {

// Fills everything but the header.
inline void fill_point_cloud(sensor_msgs::msg::PointCloud2& cloud, const std::vector<LidarPoint>& points) {
  static_assert(sizeof(LidarPoint) == 4 * sizeof(float), "LidarPoint is four packed floats");
  cloud.height(1);
  cloud.width(static_cast<uint32_t>(points.size()));
  cloud.fields().clear();
  const char* names[] = {"x", "y", "z", "intensity"};
  for (uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::msg::PointField field;
    field.name(names[i]);
    field.offset(4 * i);
    field.datatype(sensor_msgs::msg::PointField_Constants::FLOAT32);
    field.count(1);
    cloud.fields().push_back(field);
  }
  cloud.is_bigendian(false);
  cloud.point_step(sizeof(LidarPoint));
  cloud.row_step(static_cast<uint32_t>(sizeof(LidarPoint) * points.size()));
  const auto* bytes = reinterpret_cast<const uint8_t*>(points.data());
  cloud.data().assign(bytes, bytes + cloud.row_step());
  cloud.is_dense(true);
}

}  // namespace rtgnav::sim
