// Piecewise-quintic trajectories, MINCO-style: for given inner waypoints q_1..q_{N-1} and
// piece durations T_1..T_N, the minimum-jerk curve through them with the given start and
// end states (position, velocity, acceleration) is the piecewise quintic whose pieces meet
// the waypoints and are continuous up to the 4th derivative at every joint. Its 6N
// coefficients per dimension solve one banded linear system:
//   start: p_1(0) = p0, p_1'(0) = v0, p_1''(0) = a0
//   joint j: p_j(T_j) = q_j, p_{j+1}(0) = q_j, p_j^(k)(T_j) = p_{j+1}^(k)(0), k = 1..4
//   end:   p_N(T_N) = pf, p_N'(T_N) = vf, p_N''(T_N) = af
// Piece i holds p_i(t) = sum_k c_{i,k} t^k, t in [0, T_i], coefficients lowest order first
// (rtgnav_msgs/SplineTrajectory's layout).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace rtgnav::planner {

template <int Dim>
struct BoundaryState {
  Eigen::Matrix<double, Dim, 1> position = Eigen::Matrix<double, Dim, 1>::Zero();
  Eigen::Matrix<double, Dim, 1> velocity = Eigen::Matrix<double, Dim, 1>::Zero();
  Eigen::Matrix<double, Dim, 1> acceleration = Eigen::Matrix<double, Dim, 1>::Zero();
};

template <int Dim>
class QuinticSpline {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;
  using Coefficients = Eigen::Matrix<double, 6, Dim>;  // row k: t^k

  // Throws std::invalid_argument for a duration <= 0 or waypoints.size() != durations.size() - 1.
  static QuinticSpline minimum_jerk(const BoundaryState<Dim>& start, const BoundaryState<Dim>& end,
                                    const std::vector<Vector>& inner_waypoints, const std::vector<double>& durations);

  // From its pieces (a received rtgnav_msgs/SplineTrajectory): throws std::invalid_argument
  // naming the piece with a duration <= 0 or a non-finite coefficient, or a size mismatch.
  static QuinticSpline from_pieces(const std::vector<double>& durations, const std::vector<Coefficients>& coefficients);
  // Resting at `position` for duration_s: one constant piece (a recharging wait).
  static QuinticSpline at_rest(const Vector& position, double duration_s);
  // Appends `next`'s pieces; throws std::invalid_argument unless it starts where this one
  // ends (within 1e-6) — a wait and the drive after it, say.
  void append(const QuinticSpline& next);

  size_t pieces() const { return durations_.size(); }
  double duration() const;
  const std::vector<double>& durations() const { return durations_; }
  const Coefficients& coefficients(size_t piece) const { return coefficients_[piece]; }

  // The k-th derivative (0..5) at time t from the start (clamped to [0, duration]).
  Vector derivative(double t, int order) const;
  Vector position(double t) const { return derivative(t, 0); }
  Vector velocity(double t) const { return derivative(t, 1); }
  Vector acceleration(double t) const { return derivative(t, 2); }
  Vector jerk(double t) const { return derivative(t, 3); }
  // Integral of |jerk|^2 over the whole curve, exactly (jerk is quadratic per piece), and
  // its gradient: with respect to each piece's coefficients, and explicitly (coefficients
  // held) to each duration.
  // Each dimension may be weighted (e.g. yaw less than position).
  double jerk_cost(const Vector& weights = Vector::Ones()) const;
  void jerk_cost_gradient(std::vector<Coefficients>* coefficient_gradient, std::vector<double>* duration_gradient,
                          const Vector& weights = Vector::Ones()) const;

 private:
  template <int> friend class MinimumJerkSystem;
  std::vector<double> durations_;
  std::vector<Coefficients> coefficients_;
};

// The banded system behind minimum_jerk, kept so a cost of the coefficients can be
// differentiated with respect to the waypoints and durations (MINCO's adjoint):
// M(T) c = b(q)  =>  dJ/db = M^-T dJ/dc,  dJ/dq from b's waypoint rows,
// dJ/dT_i = -(M^-T dJ/dc)^T (dM/dT_i) c.
template <int Dim>
class MinimumJerkSystem {
 public:
  using Vector = typename QuinticSpline<Dim>::Vector;
  using Coefficients = typename QuinticSpline<Dim>::Coefficients;

  MinimumJerkSystem(const BoundaryState<Dim>& start, const BoundaryState<Dim>& end,
                    const std::vector<Vector>& inner_waypoints, const std::vector<double>& durations);
  ~MinimumJerkSystem();
  MinimumJerkSystem(MinimumJerkSystem&&) noexcept;

  const QuinticSpline<Dim>& spline() const { return spline_; }
  // dJ/dc of every piece in, dJ/dq of every inner waypoint and dJ/dT of every piece out.
  void backpropagate(const std::vector<Coefficients>& cost_gradient, std::vector<Vector>* waypoint_gradient,
                     std::vector<double>* duration_gradient) const;

 private:
  struct Solver;
  std::unique_ptr<Solver> solver_;
  QuinticSpline<Dim> spline_;
};

}  // namespace rtgnav::planner
