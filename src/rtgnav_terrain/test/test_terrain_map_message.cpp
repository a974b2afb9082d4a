// TerrainGrid <-> TerrainMap: the cell-corner origin of MapMetaData against the grid's
// node-centred one, layers by name, a round trip, a layer of the wrong size; resampled().
#include <gtest/gtest.h>

#include "rtgnav_terrain/terrain_map_message.hpp"

using namespace rtgnav::terrain;

TEST(TerrainMapMessage, RoundTripKeepsGeometryAndLayers) {
  TerrainGrid grid({2.0, -1.0}, 0.5, 7, 4);  // nodes from (2, -1), 0.5 m apart
  Layer& slope = grid.add_layer("slope");
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      grid.height_at_node(col, row) = float(10 * row + col);
      slope(Eigen::Index(row), Eigen::Index(col)) = float(-0.5 * col);
    }
  }
  builtin_interfaces::msg::Time stamp;
  stamp.sec(12);
  const auto message = terrain_map_message(grid, {{"elevation", "m"}, {"slope", "rad"}}, stamp);
  EXPECT_EQ(message.header().frame_id(), "map");
  EXPECT_EQ(message.header().stamp().sec(), 12);
  EXPECT_EQ(message.info().width(), 7u);
  EXPECT_EQ(message.info().height(), 4u);
  EXPECT_DOUBLE_EQ(message.info().origin().position().x(), 1.75);  // half a cell before the first node
  EXPECT_DOUBLE_EQ(message.info().origin().position().y(), -1.25);
  ASSERT_EQ(message.layers().size(), 2u);
  EXPECT_EQ(message.layers()[1].unit(), "rad");
  EXPECT_FLOAT_EQ(message.layers()[0].data()[2 * 7 + 3], 23.0f);  // row-major: row 2, column 3

  const TerrainGrid back = grid_from_message(message);
  EXPECT_EQ(back.origin_m(), grid.origin_m());
  EXPECT_EQ(back.elevation(), grid.elevation());
  EXPECT_EQ(back.layer("slope"), grid.layer("slope"));

  auto short_layer = message;
  short_layer.layers()[1].data().pop_back();
  EXPECT_THROW(grid_from_message(short_layer), std::invalid_argument);
}

TEST(TerrainMapMessage, ResampledSamplesTheSurfaceOnTheCoarserGrid) {
  TerrainGrid fine = TerrainGrid::covering({0, 0}, {10, 6}, 0.1);
  for (size_t row = 0; row < fine.rows(); ++row) {
    for (size_t col = 0; col < fine.cols(); ++col) {
      const auto p = fine.node_position(col, row);
      fine.height_at_node(col, row) = float(0.3 * p.x() - 0.1 * p.y());  // a plane: bilinear is exact
    }
  }
  const TerrainGrid coarse = resampled(fine, 1.0);
  EXPECT_EQ(coarse.cols(), 11u);
  EXPECT_EQ(coarse.rows(), 7u);
  EXPECT_NEAR(coarse.height_at_node(4, 3), 0.3 * 4 - 0.1 * 3, 1e-5);
  EXPECT_NEAR(coarse.height(7.5, 2.5), 0.3 * 7.5 - 0.1 * 2.5, 1e-5);
}
