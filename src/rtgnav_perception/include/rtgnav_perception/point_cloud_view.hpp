// A read-only view of a sensor_msgs/PointCloud2's bytes and layout, so the perception
// library reads clouds without depending on any message or middleware type.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rtgnav::perception {

struct PointFieldView {
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = 0;  // sensor_msgs/PointField constants: 7 = FLOAT32
  uint32_t count = 1;
};

struct PointCloudView {
  const uint8_t* data = nullptr;
  size_t data_size = 0;
  uint32_t width = 0, height = 0, point_step = 0, row_step = 0;
  bool is_bigendian = false;
  std::vector<PointFieldView> fields;

  size_t point_count() const { return size_t(width) * height; }
};

struct XyzLayout {
  uint32_t x_offset, y_offset, z_offset;
  // x, y, z at 0, 4, 8 in a 16-byte point: the bytes are already PCL's PointXYZ layout.
  bool matches_pcl_point_xyz(uint32_t point_step) const {
    return x_offset == 0 && y_offset == 4 && z_offset == 8 && point_step == 16;
  }
};

// The float32 x, y, z fields of a readable cloud, or nullopt and the reason it cannot be
// read (missing field, wrong type, point_step or row_step too small for the fields,
// data shorter than the layout, big-endian).
std::optional<XyzLayout> xyz_layout(const PointCloudView& cloud, std::string* reason);

}  // namespace rtgnav::perception
