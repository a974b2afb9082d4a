#include "rtgnav_planner/quintic_spline.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rtgnav::planner {
namespace {

// d^k/dt^k of t^n at t: n! / (n-k)! t^(n-k), 0 for k > n.
double monomial_derivative(int n, int k, double t) {
  if (k > n) return 0.0;
  double factor = 1.0;
  for (int i = 0; i < k; ++i) factor *= double(n - i);
  return factor * std::pow(t, n - k);
}

}  // namespace

template <int Dim>
QuinticSpline<Dim> QuinticSpline<Dim>::minimum_jerk(const BoundaryState<Dim>& start, const BoundaryState<Dim>& end,
                                                    const std::vector<Vector>& inner_waypoints,
                                                    const std::vector<double>& durations) {
  const size_t pieces = durations.size();
  if (pieces == 0 || inner_waypoints.size() + 1 != pieces) {
    throw std::invalid_argument("quintic spline: " + std::to_string(durations.size()) + " durations need " +
                                std::to_string(durations.empty() ? 0 : durations.size() - 1) + " inner waypoints, got " +
                                std::to_string(inner_waypoints.size()));
  }
  for (size_t i = 0; i < pieces; ++i) {
    if (!(durations[i] > 0) || !std::isfinite(durations[i])) {
      throw std::invalid_argument("quintic spline: duration " + std::to_string(i) + " = " +
                                  std::to_string(durations[i]) + " must be > 0");
    }
  }
  // Unknowns: piece i's coefficients c_{i,0..5} at rows 6i..6i+5; one right-hand side per dimension.
  const Eigen::Index n = Eigen::Index(6 * pieces);
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, Dim);
  Eigen::Index row = 0;
  auto add_condition = [&](size_t piece, double t, int order, double sign) {
    for (int k = 0; k < 6; ++k) {
      const double value = monomial_derivative(k, order, t);
      if (value != 0.0) entries.emplace_back(row, Eigen::Index(6 * piece + k), sign * value);
    }
  };
  const Vector* start_states[3] = {&start.position, &start.velocity, &start.acceleration};
  for (int order = 0; order < 3; ++order, ++row) {
    add_condition(0, 0.0, order, 1.0);
    rhs.row(row) = start_states[order]->transpose();
  }
  for (size_t joint = 0; joint + 1 < pieces; ++joint, ++row) {
    add_condition(joint, durations[joint], 0, 1.0);  // the waypoint, from the left
    rhs.row(row) = inner_waypoints[joint].transpose();
    ++row;
    add_condition(joint + 1, 0.0, 0, 1.0);  // and from the right
    rhs.row(row) = inner_waypoints[joint].transpose();
    for (int order = 1; order <= 4; ++order) {  // continuity of derivatives 1..4
      ++row;
      add_condition(joint, durations[joint], order, 1.0);
      add_condition(joint + 1, 0.0, order, -1.0);
    }
  }
  const Vector* end_states[3] = {&end.position, &end.velocity, &end.acceleration};
  for (int order = 0; order < 3; ++order, ++row) {
    add_condition(pieces - 1, durations.back(), order, 1.0);
    rhs.row(row) = end_states[order]->transpose();
  }
  Eigen::SparseMatrix<double> system(n, n);
  system.setFromTriplets(entries.begin(), entries.end());
  // The system is banded (each condition touches at most two neighbouring pieces); a
  // sparse LU factorises it in O(N).
  Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
  solver.compute(system);
  if (solver.info() != Eigen::Success) throw std::runtime_error("quintic spline: singular boundary system");
  const Eigen::MatrixXd solution = solver.solve(rhs);

  QuinticSpline spline;
  spline.durations_ = durations;
  spline.coefficients_.resize(pieces);
  for (size_t i = 0; i < pieces; ++i) spline.coefficients_[i] = solution.block(Eigen::Index(6 * i), 0, 6, Dim);
  return spline;
}

template <int Dim>
double QuinticSpline<Dim>::duration() const {
  double total = 0;
  for (double t : durations_) total += t;
  return total;
}

template <int Dim>
typename QuinticSpline<Dim>::Vector QuinticSpline<Dim>::derivative(double t, int order) const {
  t = std::clamp(t, 0.0, duration());
  size_t piece = 0;
  while (piece + 1 < durations_.size() && t > durations_[piece]) {
    t -= durations_[piece];
    ++piece;
  }
  Vector value = Vector::Zero();
  for (int k = order; k < 6; ++k) value += monomial_derivative(k, order, t) * coefficients_[piece].row(k).transpose();
  return value;
}

template <int Dim>
double QuinticSpline<Dim>::jerk_cost() const {
  // jerk(t) = 6 c3 + 24 c4 t + 60 c5 t^2: integrate |jerk|^2 in closed form per piece.
  double total = 0;
  for (size_t i = 0; i < durations_.size(); ++i) {
    const double T = durations_[i];
    const auto& c = coefficients_[i];
    for (int d = 0; d < Dim; ++d) {
      const double a = 6 * c(3, d), b = 24 * c(4, d), e = 60 * c(5, d);
      total += a * a * T + a * b * T * T + (b * b + 2 * a * e) * T * T * T / 3 + b * e * T * T * T * T / 2 +
               e * e * std::pow(T, 5) / 5;
    }
  }
  return total;
}

template class QuinticSpline<1>;
template class QuinticSpline<2>;
template class QuinticSpline<3>;

}  // namespace rtgnav::planner
