#include "rtgnav_planner/path_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace rtgnav::planner {
namespace {

struct Open {
  double f;
  size_t cell;
  bool operator>(const Open& o) const { return f > o.f; }
};

std::string position_text(const Eigen::Vector2d& p) {
  return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
}

// Of a cell in the inflated band within inflation_m of the start: passable, at nearly the
// cost of traversability 0+.
constexpr double kEscapePassability = 0.05;

}  // namespace

SearchPath search_path(const terrain::TerrainGrid& map, const power::RoverParameters& rover,
                       const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m, const PathSearchConfig& config,
                       const terrain::TerrainGrid* clearance) {
  if (map.cols() < 2 || map.rows() < 2 || !map.has_layer(config.traversability_layer)) {
    throw PlanningError("the terrain map is empty (no '" + std::string(config.traversability_layer) + "' layer)");
  }
  if (!map.contains(start_m.x(), start_m.y())) throw PlanningError("the start " + position_text(start_m) + " is off the map");
  if (!map.contains(goal_m.x(), goal_m.y())) throw PlanningError("the goal " + position_text(goal_m) + " is off the map");
  const terrain::Layer& traversability = map.layer(config.traversability_layer);
  const terrain::Layer& elevation = map.elevation();
  const int cols = int(map.cols()), rows = int(map.rows());
  const double res = map.resolution_m();
  auto cell_of = [&](const Eigen::Vector2d& p) {
    const int col = std::clamp(int(std::lround((p.x() - map.origin_m().x()) / res)), 0, cols - 1);
    const int row = std::clamp(int(std::lround((p.y() - map.origin_m().y()) / res)), 0, rows - 1);
    return size_t(row) * size_t(cols) + size_t(col);
  };
  const size_t start = cell_of(start_m), goal = cell_of(goal_m);
  auto near_start = [&](size_t cell) {
    return (map.node_position(cell % size_t(cols), cell / size_t(cols)) - start_m).norm() <= config.inflation_m;
  };
  // Passability of a cell: its traversability in (0, 1], unknown as configured, 0 blocked.
  auto passability = [&](size_t cell) {
    const float t = traversability.data()[cell];
    const double own = std::isnan(t) ? (config.allow_unknown ? config.unknown_traversability : 0.0) : double(t);
    if (clearance && clearance->elevation().data()[cell] < config.inflation_m) {
      // The body would not fit; but a rover already standing nearer an obstacle than that
      // (a rock seen late) drives out of the band it stands in, at the worst risk. Blocked
      // there too, replans from its odometry found no path ("1 cells searched") and the
      // rover was left on a trajectory it had strayed from.
      return own > 0 && near_start(cell) ? kEscapePassability : 0.0;
    }
    return own;
  };
  if (traversability.data()[goal] <= 0 || (std::isnan(traversability.data()[goal]) && !config.allow_unknown)) {
    throw PlanningError("the goal " + position_text(goal_m) + " is in an obstacle");
  }
  if (traversability.data()[start] <= 0) throw PlanningError("the start " + position_text(start_m) + " is in an obstacle");
  if (clearance && passability(goal) <= 0) {
    throw PlanningError("the goal " + position_text(goal_m) + " is within " + std::to_string(config.inflation_m) +
                        " m of an obstacle: the rover does not fit there");
  }
  if (!(rover.resistance.c0_n > 0)) throw PlanningError("rover.resistance.c0_n must be > 0 to weigh climbs");

  const double climb_cost_per_m = config.energy_weight * rover.mass_kg * rover.gravity_m_s2 / rover.resistance.c0_n;
  const size_t count = size_t(cols) * size_t(rows);
  std::vector<double> g(count, std::numeric_limits<double>::infinity());
  std::vector<size_t> parent(count, std::numeric_limits<size_t>::max());
  std::vector<uint8_t> closed(count, 0);
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  const Eigen::Vector2d goal_position = map.node_position(goal % size_t(cols), goal / size_t(cols));
  auto heuristic = [&](size_t cell) {  // straight-line distance: every edge costs at least its length
    return (map.node_position(cell % size_t(cols), cell / size_t(cols)) - goal_position).norm();
  };
  auto height = [&](size_t cell) {
    const float h = elevation.data()[cell];
    return std::isnan(h) ? 0.0 : double(h);  // unknown: no climb credited either way
  };
  g[start] = 0;
  open.push({heuristic(start), start});
  SearchPath result;
  static const int kSteps[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  while (!open.empty()) {
    const size_t cell = open.top().cell;
    open.pop();
    if (closed[cell]) continue;
    closed[cell] = 1;
    ++result.expanded;
    if (cell == goal) break;
    const int col = int(cell % size_t(cols)), row = int(cell / size_t(cols));
    for (const auto& step : kSteps) {
      const int c = col + step[0], r = row + step[1];
      if (c < 0 || r < 0 || c >= cols || r >= rows) continue;
      const size_t next = size_t(r) * size_t(cols) + size_t(c);
      const double pass = passability(next);
      if (closed[next] || pass <= 0) continue;
      const double length = res * std::hypot(step[0], step[1]);
      const double risk = 0.5 * ((1 - pass) + (1 - passability(cell)));
      const double climb = std::max(0.0, height(next) - height(cell));
      const double cost = length * (1 + config.risk_weight * risk) + climb_cost_per_m * climb;
      if (g[cell] + cost < g[next]) {
        g[next] = g[cell] + cost;
        parent[next] = cell;
        open.push({g[next] + heuristic(next), next});
      }
    }
  }
  if (!closed[goal]) {
    throw PlanningError("the goal " + position_text(goal_m) + " is unreachable from " + position_text(start_m) +
                        " (" + std::to_string(result.expanded) + " cells searched)");
  }
  std::vector<size_t> cells;
  for (size_t cell = goal; cell != start; cell = parent[cell]) cells.push_back(cell);
  cells.push_back(start);
  std::reverse(cells.begin(), cells.end());
  result.points.reserve(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    const Eigen::Vector2d p = i == 0 ? start_m
                              : i + 1 == cells.size() ? goal_m
                                                      : map.node_position(cells[i] % size_t(cols), cells[i] / size_t(cols));
    if (i > 0) {
      result.length_m += (p - result.points.back()).norm();
      result.climb_m += std::max(0.0, height(cells[i]) - height(cells[i - 1]));
    }
    result.points.push_back(p);
  }
  result.cost = g[goal];
  return result;
}

std::vector<Eigen::Vector2d> resample_path(const std::vector<Eigen::Vector2d>& points, double spacing_m) {
  if (points.size() < 2 || !(spacing_m > 0)) return points;
  std::vector<Eigen::Vector2d> result = {points.front()};
  double since_last = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    Eigen::Vector2d from = points[i - 1];
    double segment = (points[i] - from).norm();
    while (since_last + segment >= spacing_m) {
      const double along = spacing_m - since_last;
      from += (points[i] - from) * (along / segment);
      result.push_back(from);
      segment -= along;
      since_last = 0;
    }
    since_last += segment;
  }
  if ((result.back() - points.back()).norm() < 0.5 * spacing_m && result.size() > 1) result.pop_back();
  result.push_back(points.back());
  return result;
}

}  // namespace rtgnav::planner
