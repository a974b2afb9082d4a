#include "rtgnav_terrain/terrain_map_message.hpp"

#include <stdexcept>

namespace rtgnav::terrain {

nav_msgs::msg::MapMetaData map_meta_data(const TerrainGrid& grid, const builtin_interfaces::msg::Time& stamp) {
  nav_msgs::msg::MapMetaData info;
  info.map_load_time(stamp);
  info.resolution(float(grid.resolution_m()));
  info.width(uint32_t(grid.cols()));
  info.height(uint32_t(grid.rows()));
  info.origin().position().x(grid.origin_m().x() - grid.resolution_m() / 2);
  info.origin().position().y(grid.origin_m().y() - grid.resolution_m() / 2);
  return info;
}

rtgnav_msgs::msg::TerrainMap terrain_map_message(const TerrainGrid& grid,
                                                 const std::vector<std::pair<std::string, std::string>>& layers,
                                                 const builtin_interfaces::msg::Time& stamp) {
  rtgnav_msgs::msg::TerrainMap message;
  message.header().stamp(stamp);
  message.header().frame_id("map");
  message.info(map_meta_data(grid, stamp));
  for (const auto& [name, unit] : layers) {
    rtgnav_msgs::msg::TerrainLayer layer;
    layer.name(name);
    layer.unit(unit);
    const Layer& data = grid.layer(name);
    layer.data().assign(data.data(), data.data() + data.size());
    message.layers().push_back(std::move(layer));
  }
  return message;
}

TerrainGrid grid_from_message(const rtgnav_msgs::msg::TerrainMap& message) {
  const auto& info = message.info();
  const double res = info.resolution();
  TerrainGrid grid(Eigen::Vector2d(info.origin().position().x() + res / 2, info.origin().position().y() + res / 2), res,
                   info.width(), info.height());
  for (const auto& layer : message.layers()) {
    if (layer.data().size() != size_t(info.width()) * info.height()) {
      throw std::invalid_argument("terrain map layer '" + layer.name() + "' has " + std::to_string(layer.data().size()) +
                                  " cells, the grid " + std::to_string(size_t(info.width()) * info.height()));
    }
    Layer& target = layer.name() == TerrainGrid::kElevation ? grid.elevation() : grid.add_layer(layer.name());
    std::copy(layer.data().begin(), layer.data().end(), target.data());
  }
  return grid;
}

}  // namespace rtgnav::terrain
