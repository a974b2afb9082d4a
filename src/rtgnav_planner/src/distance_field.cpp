#include "rtgnav_planner/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rtgnav::planner {
namespace {

// 1D squared distance transform of f (Felzenszwalb & Huttenlocher 2012): the lower
// envelope of parabolas rooted at each sample.
void transform_1d(const std::vector<double>& f, std::vector<double>& d) {
  const int n = int(f.size());
  std::vector<int> v(static_cast<size_t>(n));
  std::vector<double> z(static_cast<size_t>(n) + 1);
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      s = ((f[size_t(q)] + double(q) * q) - (f[size_t(v[size_t(k)])] + double(v[size_t(k)]) * v[size_t(k)])) /
          (2.0 * q - 2.0 * v[size_t(k)]);
      if (s > z[size_t(k)] || k == 0) break;
      --k;
    }
    if (s <= z[size_t(k)]) {  // k == 0 and the new parabola is lower everywhere
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    ++k;
    v[size_t(k)] = q;
    z[size_t(k)] = s;
    z[size_t(k) + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[size_t(k) + 1] < q) ++k;
    const double delta = q - v[size_t(k)];
    d[size_t(q)] = delta * delta + f[size_t(v[size_t(k)])];
  }
}

}  // namespace

terrain::TerrainGrid clearance_map(const terrain::TerrainGrid& map, double cap_m, float obstacle_below,
                                   const char* traversability_layer) {
  terrain::TerrainGrid clearance(map.origin_m(), map.resolution_m(), map.cols(), map.rows());
  const terrain::Layer& traversability = map.layer(traversability_layer);
  const size_t cols = map.cols(), rows = map.rows();
  const double far = std::pow(cap_m / map.resolution_m(), 2) + 1;  // "infinitely" far, in cells^2
  std::vector<double> squared(cols * rows);
  for (size_t i = 0; i < squared.size(); ++i) squared[i] = traversability.data()[i] <= obstacle_below ? 0.0 : far;
  std::vector<double> line, out;
  for (size_t row = 0; row < rows; ++row) {  // along x
    line.assign(squared.begin() + long(row * cols), squared.begin() + long((row + 1) * cols));
    out.resize(cols);
    transform_1d(line, out);
    std::copy(out.begin(), out.end(), squared.begin() + long(row * cols));
  }
  line.resize(rows);
  out.resize(rows);
  for (size_t col = 0; col < cols; ++col) {  // then along y
    for (size_t row = 0; row < rows; ++row) line[row] = squared[row * cols + col];
    transform_1d(line, out);
    for (size_t row = 0; row < rows; ++row) squared[row * cols + col] = out[row];
  }
  terrain::Layer& distance = clearance.elevation();
  for (size_t i = 0; i < squared.size(); ++i) {
    distance.data()[i] = float(std::min(cap_m, std::sqrt(squared[i]) * map.resolution_m()));
  }
  return clearance;
}

}  // namespace rtgnav::planner
