// Heightmaps as 16-bit grayscale images: height = offset_m + value / 65535 * height_scale_m.
// Row 0 of the image is the grid's top row (largest y), as images are viewed.
#pragma once

#include <stdexcept>
#include <string>

#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::terrain {

struct HeightmapError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct HeightmapScale {
  double height_scale_m = 10.0;  // height of the value 65535 above the offset
  double offset_m = 0.0;
};

// Loads a 16-bit (or 8-bit) PGM (P5) or PNG (by extension, .pgm or .png, any case) into a
// grid with the given origin and resolution, one node per pixel. PNG: grayscale without
// alpha, 8 or 16 bits (value / 255 or value / 65535). PGM: binary P5, header comments
// allowed, any maxval up to 65535 (two big-endian bytes a sample above 255), height
// fraction value / maxval. Throws HeightmapError naming the file and the fault (cannot
// open, not a PGM/PNG, bad header, truncated data, unsupported colour type or bit depth,
// unknown extension, fewer than 2 x 2 pixels, a non-positive scale or resolution).
TerrainGrid load_heightmap(const std::string& path, const Eigen::Vector2d& origin_m, double resolution_m,
                           const HeightmapScale& scale);
// Saves the elevation as a 16-bit image (.pgm: P5 with maxval 65535; .png: 16-bit
// grayscale), the grid's top row (largest y) first: heights outside [offset, offset +
// scale] are clamped (NaN to the offset). Throws HeightmapError naming the file.
void save_heightmap(const TerrainGrid& grid, const std::string& path, const HeightmapScale& scale);

}  // namespace rtgnav::terrain
