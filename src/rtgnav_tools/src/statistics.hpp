// Order statistics for the benchmarks: the q-quantile (nearest rank) of a sample.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace rtgnav_tools {

// q in [0, 1]; throws std::invalid_argument on an empty sample.
inline double percentile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("percentile of an empty sample");
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, size_t(q * double(values.size() - 1) + 0.5))];
}

}  // namespace rtgnav_tools
