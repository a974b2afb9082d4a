#include "rtgnav_perception/point_cloud_view.hpp"

namespace rtgnav::perception {

std::optional<XyzLayout> xyz_layout(const PointCloudView& cloud, std::string* reason) {
  auto fail = [&](const std::string& why) -> std::optional<XyzLayout> {
    if (reason) *reason = why;
    return std::nullopt;
  };
  constexpr uint8_t kFloat32 = 7;
  uint32_t offsets[3];
  const char* names[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    const PointFieldView* found = nullptr;
    for (const auto& field : cloud.fields) {
      if (field.name == names[axis]) found = &field;
    }
    if (!found) return fail(std::string("no '") + names[axis] + "' field");
    if (found->datatype != kFloat32 || found->count != 1) {
      return fail(std::string("field '") + names[axis] + "' is not one float32 (datatype " +
                  std::to_string(found->datatype) + ", count " + std::to_string(found->count) + ")");
    }
    if (found->offset + 4 > cloud.point_step) {
      return fail(std::string("field '") + names[axis] + "' at offset " + std::to_string(found->offset) +
                  " does not fit in point_step " + std::to_string(cloud.point_step));
    }
    offsets[axis] = found->offset;
  }
  if (cloud.is_bigendian) return fail("big-endian clouds are not supported");
  if (size_t(cloud.row_step) < size_t(cloud.width) * cloud.point_step) {
    return fail("row_step " + std::to_string(cloud.row_step) + " < width " + std::to_string(cloud.width) +
                " x point_step " + std::to_string(cloud.point_step));
  }
  if (cloud.data_size < size_t(cloud.row_step) * cloud.height) {
    return fail("data holds " + std::to_string(cloud.data_size) + " bytes, the layout needs " +
                std::to_string(size_t(cloud.row_step) * cloud.height));
  }
  return XyzLayout{offsets[0], offsets[1], offsets[2]};
}

}  // namespace rtgnav::perception
