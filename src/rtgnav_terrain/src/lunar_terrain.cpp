#include "rtgnav_terrain/lunar_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rtgnav::terrain {
namespace {

// Cumulative size-frequency exponents b of N(>D) ~ D^-b. Small lunar craters sit near
// the equilibrium slope b ~ 2 (Gault 1970); boulder counts are steeper, typically b ~ 2-3,
// and 2.5 is taken as the middle.
constexpr double kCraterSizeExponent = 2.0;
constexpr double kRockSizeExponent = 2.5;
// Boulders: half-ellipsoids whose height is this fraction of the diameter (partly buried).
constexpr double kRockHeightToDiameterMin = 0.4;
constexpr double kRockHeightToDiameterMax = 0.6;
// Ejecta (R/r)^3 fades smoothly to zero between these multiples of the rim radius (below
// 4 % of the rim height there), so each crater touches a bounded patch of the grid.
constexpr double kEjectaFadeStartToRadius = 3.0;
constexpr double kEjectaEndToRadius = 5.0;
// Keep-clear areas stay off a crater's rim and steep outer flank (ejecta < 30 % of the rim).
constexpr double kCraterClearToRadius = 1.5;
// Random placements tried per feature before it is left out.
constexpr int kPlacementAttempts = 200;
// Finest roughness octave: two grid cells (the Nyquist limit of the grid).
constexpr double kFinestWavelengthToResolution = 2.0;
// Guards against a typo such as resolution_m: 0.0001 allocating gigabytes.
constexpr double kMaxNodes = 1e8;

// Every random number comes from this one stream, in the order the generator draws them.
// The raw 64-bit output is mapped here rather than by std:: distributions, whose output
// differs between standard libraries.
class RandomStream {
 public:
  explicit RandomStream(uint64_t seed) : engine_(seed) {}
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform01(); }
  double uniform(const Range& range) { return uniform(range.min, range.max); }
  // Truncated power law N(>D) ~ D^-b on [min, max], by inverting its cumulative distribution.
  double power_law(const Range& range, double exponent) {
    const double u = uniform01();
    if (range.min == range.max) return range.min;
    const double low = std::pow(range.min, -exponent), high = std::pow(range.max, -exponent);
    return std::clamp(std::pow(low - u * (low - high), -1.0 / exponent), range.min, range.max);
  }

 private:
  std::mt19937_64 engine_;
};

// Heights accumulated in double over the grid's nodes (row-major, like the layer), so the
// order features are added in is the only thing that decides the rounding.
struct HeightField {
  Eigen::Vector2d origin_m;
  double resolution_m;
  size_t cols, rows;
  std::vector<double> height_m;

  double x(size_t col) const { return origin_m.x() + resolution_m * static_cast<double>(col); }
  double y(size_t row) const { return origin_m.y() + resolution_m * static_cast<double>(row); }

  // Adds profile(r^2) at every node strictly within radius of centre: only the nodes of
  // the bounding box are visited.
  template <class Profile>
  void add_disc(const Eigen::Vector2d& centre_m, double radius_m, Profile&& profile) {
    const auto node_span = [&](double centre, double origin, size_t count, size_t& first, size_t& last) {
      const double low = std::ceil((centre - radius_m - origin) / resolution_m);
      const double high = std::floor((centre + radius_m - origin) / resolution_m);
      const double max_index = static_cast<double>(count - 1);
      if (high < 0 || low > max_index) return false;
      first = static_cast<size_t>(std::max(low, 0.0));
      last = static_cast<size_t>(std::min(high, max_index));
      return true;
    };
    size_t col0, col1, row0, row1;
    if (!node_span(centre_m.x(), origin_m.x(), cols, col0, col1)) return;
    if (!node_span(centre_m.y(), origin_m.y(), rows, row0, row1)) return;
    const double radius2 = radius_m * radius_m;
    for (size_t row = row0; row <= row1; ++row) {
      const double dy = y(row) - centre_m.y();
      double* line = height_m.data() + row * cols;
      for (size_t col = col0; col <= col1; ++col) {
        const double dx = x(col) - centre_m.x();
        const double r2 = dx * dx + dy * dy;
        if (r2 < radius2) line[col] += profile(r2);
      }
    }
  }
};

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void require(bool ok, const std::string& name, const std::string& fault) {
  if (!ok) throw std::invalid_argument("terrain." + name + ": " + fault);
}

void require_finite_at_least(double value, double low, bool strict, const std::string& name) {
  require(std::isfinite(value), name, number(value) + " must be finite");
  require(strict ? value > low : value >= low, name,
          number(value) + " must be " + (strict ? "> " : ">= ") + number(low));
}

void require_count(int count, const std::string& name) {
  require(count >= 0, name, std::to_string(count) + " must be >= 0");
}

void require_positive_range(const Range& range, const std::string& name) {
  require(std::isfinite(range.min) && std::isfinite(range.max), name,
          "[" + number(range.min) + ", " + number(range.max) + "] must be finite");
  require(range.min > 0, name, "min " + number(range.min) + " must be > 0");
  require(range.min <= range.max, name, "min " + number(range.min) + " > max " + number(range.max));
}

void validate(const LunarTerrainParameters& p) {
  require_finite_at_least(p.resolution_m, 0.0, true, "resolution_m");
  require(std::isfinite(p.size_m.x()) && std::isfinite(p.size_m.y()) && p.size_m.x() > 0 && p.size_m.y() > 0, "size_m",
          "[" + number(p.size_m.x()) + ", " + number(p.size_m.y()) + "] must be > 0");
  require(p.size_m.minCoeff() >= 0.5 * p.resolution_m, "size_m",
          number(p.size_m.minCoeff()) + " is less than one resolution_m cell (" + number(p.resolution_m) + ")");
  const double nodes = (p.size_m.x() / p.resolution_m + 1) * (p.size_m.y() / p.resolution_m + 1);
  require(nodes <= kMaxNodes, "resolution_m",
          number(p.resolution_m) + " gives " + number(nodes) + " nodes, more than " + number(kMaxNodes));
  require(std::isfinite(p.origin_m.x()) && std::isfinite(p.origin_m.y()), "origin_m", "must be finite");

  require_count(p.hills.count, "hills.count");
  require_positive_range(p.hills.height_m, "hills.height_m");
  require_positive_range(p.hills.radius_m, "hills.radius_m");

  require_count(p.craters.count, "craters.count");
  require_positive_range(p.craters.diameter_m, "craters.diameter_m");
  require_finite_at_least(p.craters.depth_to_diameter, 0.0, false, "craters.depth_to_diameter");
  require_finite_at_least(p.craters.rim_height_to_diameter, 0.0, false, "craters.rim_height_to_diameter");

  require_count(p.rocks.count, "rocks.count");
  require_positive_range(p.rocks.diameter_m, "rocks.diameter_m");

  require_finite_at_least(p.roughness.amplitude_m, 0.0, false, "roughness.amplitude_m");
  require_finite_at_least(p.roughness.wavelength_m, 0.0, true, "roughness.wavelength_m");

  for (size_t i = 0; i < p.keep_clear.size(); ++i) {
    const std::string name = "keep_clear[" + std::to_string(i) + "]";
    require(p.keep_clear[i].first.allFinite(), name + ".centre_m", "must be finite");
    require_finite_at_least(p.keep_clear[i].second, 0.0, false, name + ".radius_m");
  }
}

// A random centre for a feature of the given radius: inside the grid's extent (wholly, if
// it fits) and at least clear_radius_m from every keep-clear area. Draws two numbers per
// attempt; nothing if every attempt lands in a keep-clear area.
std::optional<Eigen::Vector2d> place(RandomStream& random, const TerrainGrid& grid, double radius_m,
                                     double clear_radius_m,
                                     const std::vector<std::pair<Eigen::Vector2d, double>>& keep_clear) {
  const Eigen::Vector2d low = grid.origin_m(), high = grid.origin_m() + grid.size_m();
  const auto span = [&](int axis) {
    const bool fits = high[axis] - low[axis] >= 2 * radius_m;
    return fits ? Range{low[axis] + radius_m, high[axis] - radius_m} : Range{low[axis], high[axis]};
  };
  const Range x_span = span(0), y_span = span(1);
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    const double x_m = random.uniform(x_span);
    const double y_m = random.uniform(y_span);
    const Eigen::Vector2d centre_m(x_m, y_m);
    const bool clear = std::all_of(keep_clear.begin(), keep_clear.end(), [&](const auto& area) {
      return (centre_m - area.first).norm() >= area.second + clear_radius_m;
    });
    if (clear) return centre_m;
  }
  return std::nullopt;
}

// Smooth compact bumps, (1 - (r/R)^2)^3: C2 at the edge, no transcendental functions.
void add_hills(const LunarTerrainParameters::Hills& hills, const TerrainGrid& grid, RandomStream& random,
               HeightField& field) {
  const Eigen::Vector2d low = grid.origin_m(), high = grid.origin_m() + grid.size_m();
  for (int i = 0; i < hills.count; ++i) {
    const double x_m = random.uniform(low.x(), high.x());
    const double y_m = random.uniform(low.y(), high.y());
    const double height_m = random.uniform(hills.height_m);
    const double radius_m = random.uniform(hills.radius_m);
    const double inverse_radius2 = 1.0 / (radius_m * radius_m);
    field.add_disc({x_m, y_m}, radius_m, [&](double r2) {
      const double falloff = 1.0 - r2 * inverse_radius2;
      return height_m * falloff * falloff * falloff;
    });
  }
}

std::vector<CraterFeature> add_craters(const LunarTerrainParameters& p, const TerrainGrid& grid, RandomStream& random,
                                       HeightField& field) {
  std::vector<CraterFeature> craters;
  for (int i = 0; i < p.craters.count; ++i) {
    const double diameter_m = random.power_law(p.craters.diameter_m, kCraterSizeExponent);
    const double radius_m = 0.5 * diameter_m;
    const auto centre_m = place(random, grid, radius_m, kCraterClearToRadius * radius_m, p.keep_clear);
    if (!centre_m) continue;
    const CraterFeature crater{*centre_m, diameter_m, p.craters.depth_to_diameter * diameter_m,
                               p.craters.rim_height_to_diameter * diameter_m};
    const double fade_start_m = kEjectaFadeStartToRadius * radius_m;
    const double fade_length_m = (kEjectaEndToRadius - kEjectaFadeStartToRadius) * radius_m;
    // Added to the surface, not replacing it: overlapping craters superpose.
    field.add_disc(crater.centre_m, kEjectaEndToRadius * radius_m, [&](double r2) {
      const double r_m = std::sqrt(r2);
      const double height_m = crater_profile(r_m, crater.diameter_m, crater.depth_m, crater.rim_height_m);
      if (r_m <= fade_start_m) return height_m;
      const double t = (r_m - fade_start_m) / fade_length_m;
      return height_m * (1.0 - t * t * (3.0 - 2.0 * t));
    });
    craters.push_back(crater);
  }
  return craters;
}

// Boulders: half-ellipsoids standing on the local surface.
std::vector<RockFeature> add_rocks(const LunarTerrainParameters& p, const TerrainGrid& grid, RandomStream& random,
                                   HeightField& field) {
  std::vector<RockFeature> rocks;
  for (int i = 0; i < p.rocks.count; ++i) {
    const double diameter_m = random.power_law(p.rocks.diameter_m, kRockSizeExponent);
    const double height_m = diameter_m * random.uniform(kRockHeightToDiameterMin, kRockHeightToDiameterMax);
    const double radius_m = 0.5 * diameter_m;
    const auto centre_m = place(random, grid, radius_m, radius_m, p.keep_clear);
    if (!centre_m) continue;
    const double inverse_radius2 = 1.0 / (radius_m * radius_m);
    field.add_disc(*centre_m, radius_m, [&](double r2) { return height_m * std::sqrt(1.0 - r2 * inverse_radius2); });
    rocks.push_back({*centre_m, diameter_m, height_m});
  }
  return rocks;
}

// One octave of value noise: uniform values in [-1, 1] on a square lattice of the
// octave's wavelength (shifted by a random offset so octaves do not share lattice
// points), blended between lattice points with the quintic fade 6t^5 - 15t^4 + 10t^3.
class ValueNoiseOctave {
 public:
  ValueNoiseOctave(double wavelength_m, const HeightField& field, RandomStream& random) {
    // Separate statements: the order of function arguments' evaluation is unspecified.
    const double offset_x_m = random.uniform(0.0, wavelength_m);
    const double offset_y_m = random.uniform(0.0, wavelength_m);
    // Per grid column (row): the lattice cell it falls in and its fade weight.
    const auto axis = [&](size_t count, double offset_m, std::vector<size_t>& index, std::vector<double>& fade) {
      index.resize(count);
      fade.resize(count);
      for (size_t node = 0; node < count; ++node) {
        const double u = (field.resolution_m * static_cast<double>(node) + offset_m) / wavelength_m;
        const double cell = std::floor(u), t = u - cell;
        index[node] = static_cast<size_t>(cell);
        fade[node] = t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
      }
      return index.back() + 2;  // lattice points along this axis
    };
    lattice_cols_ = axis(field.cols, offset_x_m, col_index_, col_fade_);
    const size_t lattice_rows = axis(field.rows, offset_y_m, row_index_, row_fade_);
    values_.resize(lattice_cols_ * lattice_rows);
    for (double& value : values_) value = random.uniform(-1.0, 1.0);
  }

  double at(size_t col, size_t row) const {
    const double* below = values_.data() + row_index_[row] * lattice_cols_ + col_index_[col];
    const double* above = below + lattice_cols_;
    const double fx = col_fade_[col], fy = row_fade_[row];
    const double bottom = below[0] + fx * (below[1] - below[0]);
    const double top = above[0] + fx * (above[1] - above[0]);
    return bottom + fy * (top - bottom);
  }

 private:
  size_t lattice_cols_ = 0;
  std::vector<size_t> col_index_, row_index_;
  std::vector<double> col_fade_, row_fade_;
  std::vector<double> values_;
};

// Fractal value noise: octaves from wavelength_m down to two grid cells, each with half
// the wavelength and half the amplitude of the one before, then shifted to zero mean and
// scaled so its RMS over the grid is exactly amplitude_m.
void add_roughness(const LunarTerrainParameters::Roughness& roughness, RandomStream& random, HeightField& field) {
  if (roughness.amplitude_m == 0) return;
  const double finest_m = kFinestWavelengthToResolution * field.resolution_m;
  std::vector<ValueNoiseOctave> octaves;
  std::vector<double> weights;
  double wavelength_m = std::max(roughness.wavelength_m, finest_m), weight = 1.0;
  do {
    octaves.emplace_back(wavelength_m, field, random);
    weights.push_back(weight);
    wavelength_m *= 0.5;
    weight *= 0.5;
  } while (wavelength_m >= finest_m * (1 - 1e-9));  // a wavelength meant to equal the finest keeps its octave

  std::vector<double> noise(field.height_m.size());
  double sum = 0, sum2 = 0;
  for (size_t row = 0; row < field.rows; ++row) {
    for (size_t col = 0; col < field.cols; ++col) {
      double value = 0;
      for (size_t k = 0; k < octaves.size(); ++k) value += weights[k] * octaves[k].at(col, row);
      noise[row * field.cols + col] = value;
      sum += value;
      sum2 += value * value;
    }
  }
  const double count = static_cast<double>(noise.size());
  const double mean = sum / count;
  const double rms = std::sqrt(std::max(sum2 / count - mean * mean, 0.0));
  if (!(rms > 0)) return;
  const double gain = roughness.amplitude_m / rms;
  for (size_t i = 0; i < noise.size(); ++i) field.height_m[i] += gain * (noise[i] - mean);
}

}  // namespace

double crater_profile(double r_m, double diameter_m, double depth_m, double rim_height_m) {
  if (!(diameter_m > 0)) {
    throw std::invalid_argument("crater_profile: diameter_m = " + number(diameter_m) + " must be > 0");
  }
  const double radius_m = 0.5 * diameter_m;
  const double r = std::abs(r_m);
  if (r <= radius_m) {
    const double s = r / radius_m;
    return rim_height_m - depth_m + depth_m * s * s;  // parabolic bowl, floor at the centre
  }
  const double q = radius_m / r;
  return rim_height_m * q * q * q;  // ejecta blanket
}

LunarTerrain generate_lunar_terrain(const LunarTerrainParameters& parameters) {
  validate(parameters);
  LunarTerrain terrain;
  terrain.grid = TerrainGrid::covering(parameters.origin_m, parameters.size_m, parameters.resolution_m);
  const TerrainGrid& grid = terrain.grid;
  HeightField field{grid.origin_m(), grid.resolution_m(), grid.cols(), grid.rows(),
                    std::vector<double>(grid.cols() * grid.rows(), 0.0)};

  // The draw order is part of the format: hills, craters, rocks, then roughness.
  RandomStream random(parameters.seed);
  add_hills(parameters.hills, grid, random, field);
  terrain.craters = add_craters(parameters, grid, random, field);
  terrain.rocks = add_rocks(parameters, grid, random, field);
  add_roughness(parameters.roughness, random, field);

  Layer& elevation = terrain.grid.elevation();
  for (size_t row = 0; row < field.rows; ++row) {
    for (size_t col = 0; col < field.cols; ++col) {
      elevation(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(col)) =
          static_cast<float>(field.height_m[row * field.cols + col]);
    }
  }
  return terrain;
}

}  // namespace rtgnav::terrain
