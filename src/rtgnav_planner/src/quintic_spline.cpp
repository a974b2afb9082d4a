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

// One condition row of the system: on `piece` at local time 0 or T, the `order`-th
// derivative, with a sign (joint continuity rows subtract the right piece's value).
struct ConditionTerm {
  size_t piece;
  bool at_end;
  int order;
  double sign;
};

template <int Dim>
struct MinimumJerkSystem<Dim>::Solver {
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  std::vector<std::vector<ConditionTerm>> rows;  // the terms of each row
  std::vector<std::pair<Eigen::Index, Eigen::Index>> waypoint_rows;  // left and right rows of each inner waypoint
};

template <int Dim>
MinimumJerkSystem<Dim>::MinimumJerkSystem(const BoundaryState<Dim>& start, const BoundaryState<Dim>& end,
                                          const std::vector<Vector>& inner_waypoints,
                                          const std::vector<double>& durations)
    : solver_(std::make_unique<Solver>()) {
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
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, Dim);
  auto& rows = solver_->rows;
  auto add_row = [&](std::vector<ConditionTerm> terms, const Vector& value) {
    rhs.row(Eigen::Index(rows.size())) = value.transpose();
    rows.push_back(std::move(terms));
  };
  const Vector zero = Vector::Zero();
  const Vector* start_states[3] = {&start.position, &start.velocity, &start.acceleration};
  for (int order = 0; order < 3; ++order) add_row({{0, false, order, 1.0}}, *start_states[order]);
  for (size_t joint = 0; joint + 1 < pieces; ++joint) {
    const Eigen::Index left = Eigen::Index(rows.size());
    add_row({{joint, true, 0, 1.0}}, inner_waypoints[joint]);        // the waypoint, from the left
    add_row({{joint + 1, false, 0, 1.0}}, inner_waypoints[joint]);   // and from the right
    solver_->waypoint_rows.emplace_back(left, left + 1);
    for (int order = 1; order <= 4; ++order) {                        // continuity of derivatives 1..4
      add_row({{joint, true, order, 1.0}, {joint + 1, false, order, -1.0}}, zero);
    }
  }
  const Vector* end_states[3] = {&end.position, &end.velocity, &end.acceleration};
  for (int order = 0; order < 3; ++order) add_row({{pieces - 1, true, order, 1.0}}, *end_states[order]);

  std::vector<Eigen::Triplet<double>> entries;
  for (size_t r = 0; r < rows.size(); ++r) {
    for (const ConditionTerm& term : rows[r]) {
      const double t = term.at_end ? durations[term.piece] : 0.0;
      for (int k = term.order; k < 6; ++k) {
        entries.emplace_back(Eigen::Index(r), Eigen::Index(6 * term.piece + k),
                             term.sign * monomial_derivative(k, term.order, t));
      }
    }
  }
  Eigen::SparseMatrix<double> system(n, n);
  system.setFromTriplets(entries.begin(), entries.end());
  // Banded (each row touches at most two neighbouring pieces): sparse LU is O(N).
  solver_->lu.compute(system);
  if (solver_->lu.info() != Eigen::Success) throw std::runtime_error("quintic spline: singular boundary system");
  const Eigen::MatrixXd solution = solver_->lu.solve(rhs);
  spline_.durations_ = durations;
  spline_.coefficients_.resize(pieces);
  for (size_t i = 0; i < pieces; ++i) spline_.coefficients_[i] = solution.block(Eigen::Index(6 * i), 0, 6, Dim);
}

template <int Dim>
MinimumJerkSystem<Dim>::~MinimumJerkSystem() = default;
template <int Dim>
MinimumJerkSystem<Dim>::MinimumJerkSystem(MinimumJerkSystem&&) noexcept = default;

template <int Dim>
void MinimumJerkSystem<Dim>::backpropagate(const std::vector<Coefficients>& cost_gradient,
                                           std::vector<Vector>* waypoint_gradient,
                                           std::vector<double>* duration_gradient) const {
  const size_t pieces = spline_.durations_.size();
  Eigen::MatrixXd g(Eigen::Index(6 * pieces), Dim);
  for (size_t i = 0; i < pieces; ++i) g.block(Eigen::Index(6 * i), 0, 6, Dim) = cost_gradient[i];
  const Eigen::MatrixXd lambda = solver_->lu.transpose().solve(g);  // dJ/db
  waypoint_gradient->assign(pieces - 1, Vector::Zero());
  for (size_t j = 0; j + 1 < pieces; ++j) {
    const auto [left, right] = solver_->waypoint_rows[j];
    (*waypoint_gradient)[j] = (lambda.row(left) + lambda.row(right)).transpose();
  }
  duration_gradient->assign(pieces, 0.0);
  for (size_t r = 0; r < solver_->rows.size(); ++r) {
    for (const ConditionTerm& term : solver_->rows[r]) {
      if (!term.at_end) continue;  // only conditions at t = T_i move with T_i
      const double T = spline_.durations_[term.piece];
      // d/dT of this row's value: the next derivative of the piece at T.
      Vector row_derivative = Vector::Zero();
      for (int k = term.order + 1; k < 6; ++k) {
        row_derivative += monomial_derivative(k, term.order + 1, T) * spline_.coefficients_[term.piece].row(k).transpose();
      }
      (*duration_gradient)[term.piece] -= term.sign * lambda.row(Eigen::Index(r)).dot(row_derivative.transpose());
    }
  }
}

template <int Dim>
QuinticSpline<Dim> QuinticSpline<Dim>::minimum_jerk(const BoundaryState<Dim>& start, const BoundaryState<Dim>& end,
                                                    const std::vector<Vector>& inner_waypoints,
                                                    const std::vector<double>& durations) {
  return MinimumJerkSystem<Dim>(start, end, inner_waypoints, durations).spline();
}

template <int Dim>
QuinticSpline<Dim> QuinticSpline<Dim>::from_pieces(const std::vector<double>& durations,
                                                   const std::vector<Coefficients>& coefficients) {
  if (durations.size() != coefficients.size()) {
    throw std::invalid_argument("quintic spline: " + std::to_string(durations.size()) + " durations but " +
                                std::to_string(coefficients.size()) + " pieces of coefficients");
  }
  for (size_t i = 0; i < durations.size(); ++i) {
    if (!(durations[i] > 0) || !std::isfinite(durations[i])) {
      throw std::invalid_argument("quintic spline: piece " + std::to_string(i) + " lasts " +
                                  std::to_string(durations[i]) + " s (must be > 0)");
    }
    if (!coefficients[i].allFinite()) {
      throw std::invalid_argument("quintic spline: piece " + std::to_string(i) + " has a non-finite coefficient");
    }
  }
  QuinticSpline spline;
  spline.durations_ = durations;
  spline.coefficients_ = coefficients;
  return spline;
}

template <int Dim>
QuinticSpline<Dim> QuinticSpline<Dim>::at_rest(const Vector& position, double duration_s) {
  if (!(duration_s > 0) || !std::isfinite(duration_s)) {
    throw std::invalid_argument("quintic spline: a rest of " + std::to_string(duration_s) + " s must be > 0");
  }
  QuinticSpline spline;
  spline.durations_.push_back(duration_s);
  Coefficients constant = Coefficients::Zero();
  constant.row(0) = position.transpose();
  spline.coefficients_.push_back(constant);
  return spline;
}

template <int Dim>
void QuinticSpline<Dim>::append(const QuinticSpline& next) {
  if (!durations_.empty() && (next.position(0) - position(duration())).norm() > 1e-6) {
    throw std::invalid_argument("quintic spline: the appended curve starts " +
                                std::to_string((next.position(0) - position(duration())).norm()) +
                                " away from where this one ends");
  }
  durations_.insert(durations_.end(), next.durations_.begin(), next.durations_.end());
  coefficients_.insert(coefficients_.end(), next.coefficients_.begin(), next.coefficients_.end());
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
double QuinticSpline<Dim>::jerk_cost(const Vector& weights) const {
  // jerk(t) = 6 c3 + 24 c4 t + 60 c5 t^2: integrate |jerk|^2 in closed form per piece.
  double total = 0;
  for (size_t i = 0; i < durations_.size(); ++i) {
    const double T = durations_[i];
    const auto& c = coefficients_[i];
    for (int d = 0; d < Dim; ++d) {
      const double a = 6 * c(3, d), b = 24 * c(4, d), e = 60 * c(5, d);
      total += weights[d] * (a * a * T + a * b * T * T + (b * b + 2 * a * e) * T * T * T / 3 +
                             b * e * T * T * T * T / 2 + e * e * std::pow(T, 5) / 5);
    }
  }
  return total;
}

template <int Dim>
void QuinticSpline<Dim>::jerk_cost_gradient(std::vector<Coefficients>* coefficient_gradient,
                                           std::vector<double>* duration_gradient, const Vector& weights) const {
  coefficient_gradient->assign(durations_.size(), Coefficients::Zero());
  duration_gradient->assign(durations_.size(), 0.0);
  for (size_t i = 0; i < durations_.size(); ++i) {
    const double T = durations_[i], T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const auto& c = coefficients_[i];
    for (int d = 0; d < Dim; ++d) {
      // With j(t) = 6 c3 + 24 c4 t + 60 c5 t^2: dE/dc_k = 2 int j dj/dc_k.
      const double int_j = 6 * c(3, d) * T + 12 * c(4, d) * T2 + 20 * c(5, d) * T3;
      const double int_jt = 3 * c(3, d) * T2 + 8 * c(4, d) * T3 + 15 * c(5, d) * T4;
      const double int_jt2 = 2 * c(3, d) * T3 + 6 * c(4, d) * T4 + 12 * c(5, d) * T5;
      (*coefficient_gradient)[i](3, d) = weights[d] * 12 * int_j;
      (*coefficient_gradient)[i](4, d) = weights[d] * 48 * int_jt;
      (*coefficient_gradient)[i](5, d) = weights[d] * 120 * int_jt2;
      const double j_end = 6 * c(3, d) + 24 * c(4, d) * T + 60 * c(5, d) * T2;
      (*duration_gradient)[i] += weights[d] * j_end * j_end;  // the integrand at the upper limit
    }
  }
}

template class QuinticSpline<1>;
template class QuinticSpline<2>;
template class QuinticSpline<3>;
template class MinimumJerkSystem<1>;
template class MinimumJerkSystem<2>;
template class MinimumJerkSystem<3>;

}  // namespace rtgnav::planner
