#include "rtgnav_nmpc/nmpc_problem.hpp"

#include <algorithm>
#include <cmath>

#include "rtgnav_nmpc/unicycle_model.hpp"
#include "rtgnav_power/motion_power.hpp"

namespace rtgnav::nmpc {

namespace {
constexpr double kInfinity = 2e19;  // beyond Ipopt's nlp_upper_bound_inf
}

// Step k's power and its derivatives in z = (v_j, v_j', omega_j, omega_j'), j the input
// of step k and j' of step k-1 (-1: the input applied last, a constant), at the step's end
// (speeds U_j) or its start (speeds U_j'): the accelerations change at step boundaries, so
// the start of a step, at the previous speeds, can draw more than its end — a step easing
// off a climb, say, whose start is the faster end. Power rows hold at both ends.
struct NmpcProblem::StepPower {
  double value_w = 0;
  Eigen::Vector4d gradient = Eigen::Vector4d::Zero();
  Eigen::Matrix4d hessian = Eigen::Matrix4d::Zero();
  int ids[4] = {-1, -1, -1, -1};  // variable indices of z (-1: constant)
};

NmpcProblem::NmpcProblem(const NmpcConfig& config, const power::PowerConfig& power)
    : config_(config), power_(power), row_options_(power.options) {
  // The rows bound the power: no credit for a slowing turn's stored energy, which the
  // rover releases on its own schedule (its command ramps), not the step's (measured in a
  // mission: 212 W against a cap of 200 W, the turn's credit -48 W in the rows).
  row_options_.yaw_braking_credit = false;
  if (config.prediction_horizon < 1 || config.control_horizon < 1 ||
      config.control_horizon > config.prediction_horizon || !(config.dt_s > 0)) {
    throw std::invalid_argument("nmpc: need dt_s > 0 and 1 <= control_horizon (" +
                                std::to_string(config.control_horizon) + ") <= prediction_horizon (" +
                                std::to_string(config.prediction_horizon) + ")");
  }
}

int NmpcProblem::constraints() const {
  return 3 * config_.prediction_horizon + 2 * config_.control_horizon + power_rows();
}

int NmpcProblem::power_rows() const {
  // Ends of the Np steps, and starts of the first Nc (later steps hold their input: start = end).
  return config_.power_aware ? config_.prediction_horizon + config_.control_horizon : 0;
}

int NmpcProblem::power_row(int k, bool at_start) const {
  const int first = 3 * config_.prediction_horizon + 2 * config_.control_horizon;
  return at_start ? first + config_.prediction_horizon + k : first + k;
}

template <class Visit>
void NmpcProblem::for_each_power_row(Visit&& visit) const {
  if (!config_.power_aware) return;
  for (int k = 0; k < config_.prediction_horizon; ++k) visit(power_row(k, false), k, false);
  for (int k = 0; k < config_.control_horizon; ++k) visit(power_row(k, true), k, true);
}

void NmpcProblem::set_start(const Eigen::VectorXd& x, const Eigen::VectorXd& z_lower, const Eigen::VectorXd& z_upper,
                            const Eigen::VectorXd& lambda) {
  start_x_ = x;
  start_z_lower_ = z_lower;
  start_z_upper_ = z_upper;
  start_lambda_ = lambda;
}

Eigen::Vector3d NmpcProblem::state(const Number* x, int k) const {
  if (k == 0) return inputs_.state;
  const int i = state_index(k, 0);
  return {x[i], x[i + 1], x[i + 2]};
}

Eigen::Vector2d NmpcProblem::input(const Number* x, int j) const {
  if (j < 0) return inputs_.previous_input;
  const int i = input_index(j, 0);
  return {x[i], x[i + 1]};
}

NmpcProblem::StepPower NmpcProblem::power_of_step(const Number* x, int k, bool at_start, bool with_hessian) const {
  const int j = input_of_step(k), j_before = k == 0 ? -1 : input_of_step(k - 1);
  const Eigen::Vector2d u = input(x, j), u_before = input(x, j_before);
  const double dt = config_.dt_s;
  // y = (v, a, omega, omegadot) = A z
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, at_start ? 1 : 0) = 1;
  A(1, 0) = 1 / dt;
  A(1, 1) = -1 / dt;
  A(2, at_start ? 3 : 2) = 1;
  A(3, 2) = 1 / dt;
  A(3, 3) = -1 / dt;
  const Eigen::Vector4d z(u.x(), u_before.x(), u.y(), u_before.y());
  const Eigen::Vector4d y = A * z;
  auto model = [&](const Eigen::Vector4d& at, Eigen::Vector4d* gradient) {
    power::MotionState s;  // heading-free: along x
    s.xdot_m_s = at[0];
    s.xddot_m_s2 = at[1];
    s.omega_rad_s = at[2];
    s.omegadot_rad_s2 = at[3];
    s.phi_rad = inputs_.pitch_rad[size_t(k)];
    s.xi_rad = inputs_.attitude_rad[size_t(k)];
    const power::PowerTerm p = power::motion_power(power_.rover, s, row_options_).consumed;
    *gradient = {p.gradient.xdot_m_s, p.gradient.xddot_m_s2, p.gradient.omega_rad_s, p.gradient.omegadot_rad_s2};
    return p.value_w;
  };
  StepPower result;
  Eigen::Vector4d gradient_y;
  result.value_w = model(y, &gradient_y);
  result.gradient = A.transpose() * gradient_y;
  result.ids[0] = input_index(j, 0);
  result.ids[1] = input_index(j_before, 0);
  result.ids[2] = input_index(j, 1);
  result.ids[3] = input_index(j_before, 1);
  if (with_hessian) {
    Eigen::Matrix4d hessian_y;
    for (int i = 0; i < 4; ++i) {
      const double h = 1e-5 * std::max(1.0, std::abs(y[i]));
      Eigen::Vector4d plus = y, minus = y, g_plus, g_minus;
      plus[i] += h;
      minus[i] -= h;
      model(plus, &g_plus);
      model(minus, &g_minus);
      hessian_y.col(i) = (g_plus - g_minus) / (2 * h);
    }
    hessian_y = 0.5 * (hessian_y + hessian_y.transpose()).eval();
    result.hessian = A.transpose() * hessian_y * A;
  }
  return result;
}

double NmpcProblem::step_power_w(const Number* x, int k, bool at_start) const {
  return power_of_step(x, k, at_start, false).value_w;
}

bool NmpcProblem::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) {
  n = variables();
  m = constraints();
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  nnz_jac_g = 0;
  visit_jacobian(x.data(), [&](int, int, double) { ++nnz_jac_g; });
  hessian_slots_.clear();
  hessian_slot_of_visit_.clear();
  visit_hessian(x.data(), 1.0, Eigen::VectorXd::Ones(m).eval().data(), [&](int row, int col, double) {
    const auto slot = hessian_slots_.emplace(std::make_pair(row, col), int(hessian_slots_.size())).first->second;
    hessian_slot_of_visit_.push_back(slot);  // the visit order does not depend on x
  });
  nnz_h_lag = Index(hessian_slots_.size());
  style = C_STYLE;
  return true;
}

bool NmpcProblem::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  const int Np = config_.prediction_horizon, Nc = config_.control_horizon;
  for (Index i = 0; i < n; ++i) {
    x_l[i] = -kInfinity;
    x_u[i] = kInfinity;
  }
  for (int j = 0; j < Nc; ++j) {
    x_l[input_index(j, 0)] = config_.v_min_m_s;
    x_u[input_index(j, 0)] = inputs_.speed_limit_m_s.empty() ? config_.v_max_m_s : inputs_.speed_limit_m_s[size_t(j)];
    x_l[input_index(j, 1)] = -config_.omega_max_rad_s;
    x_u[input_index(j, 1)] = config_.omega_max_rad_s;
  }
  for (Index r = 0; r < m; ++r) g_l[r] = g_u[r] = 0.0;  // dynamics
  for (int j = 0; j < Nc; ++j) {
    const double rate[2] = {
        config_.dt_s * (inputs_.acceleration_limit_m_s2.empty() ? config_.a_max_m_s2
                                                                : inputs_.acceleration_limit_m_s2[size_t(j)]),
        config_.dt_s * (inputs_.yaw_acceleration_limit_rad_s2.empty() ? config_.omegadot_max_rad_s2
                                                                      : inputs_.yaw_acceleration_limit_rad_s2[size_t(j)])};
    for (int c = 0; c < 2; ++c) {
      // Row: U_j - U_{j-1} for j >= 1, U_0 alone (U_{-1} is a constant) for j = 0.
      const double offset = j == 0 ? inputs_.previous_input[c] : 0.0;
      g_l[3 * Np + 2 * j + c] = offset - rate[c];
      g_u[3 * Np + 2 * j + c] = offset + rate[c];
    }
  }
  for_each_power_row([&](int row, int, bool) {
    g_l[row] = -kInfinity;
    g_u[row] = inputs_.power_limit_w - inputs_.power_bias_w - config_.power_margin_w;
  });
  return true;
}

bool NmpcProblem::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                                     bool init_lambda, Number* lambda) {
  if (init_x) {
    if (start_x_.size() != n) return false;
    Eigen::Map<Eigen::VectorXd>(x, n) = start_x_;
  }
  if (init_z) {
    if (start_z_lower_.size() != n || start_z_upper_.size() != n) return false;
    Eigen::Map<Eigen::VectorXd>(z_L, n) = start_z_lower_;
    Eigen::Map<Eigen::VectorXd>(z_U, n) = start_z_upper_;
  }
  if (init_lambda) {
    if (start_lambda_.size() != m) return false;
    Eigen::Map<Eigen::VectorXd>(lambda, m) = start_lambda_;
  }
  return true;
}

bool NmpcProblem::eval_f(Index, const Number* x, bool, Number& value) {
  const int Np = config_.prediction_horizon, Nc = config_.control_horizon;
  value = 0;
  for (int k = 1; k <= Np; ++k) {
    const Eigen::Vector3d e = state(x, k) - inputs_.state_reference[size_t(k - 1)];
    value += e.dot(config_.weight_state.cwiseProduct(e));
  }
  for (int k = 0; k < Np; ++k) {
    const Eigen::Vector2d e = input(x, input_of_step(k)) - inputs_.input_reference[size_t(k)];
    value += e.dot(config_.weight_input.cwiseProduct(e));
  }
  for (int j = 0; j < Nc; ++j) {
    const Eigen::Vector2d d = input(x, j) - input(x, j - 1);
    value += d.dot(config_.weight_rate.cwiseProduct(d));
  }
  return true;
}

bool NmpcProblem::eval_grad_f(Index n, const Number* x, bool, Number* gradient) {
  const int Np = config_.prediction_horizon, Nc = config_.control_horizon;
  std::fill(gradient, gradient + n, 0.0);
  for (int k = 1; k <= Np; ++k) {
    const Eigen::Vector3d e = state(x, k) - inputs_.state_reference[size_t(k - 1)];
    for (int c = 0; c < 3; ++c) gradient[state_index(k, c)] += 2 * config_.weight_state[c] * e[c];
  }
  for (int k = 0; k < Np; ++k) {
    const int j = input_of_step(k);
    const Eigen::Vector2d e = input(x, j) - inputs_.input_reference[size_t(k)];
    for (int c = 0; c < 2; ++c) gradient[input_index(j, c)] += 2 * config_.weight_input[c] * e[c];
  }
  for (int j = 0; j < Nc; ++j) {
    const Eigen::Vector2d d = input(x, j) - input(x, j - 1);
    for (int c = 0; c < 2; ++c) {
      gradient[input_index(j, c)] += 2 * config_.weight_rate[c] * d[c];
      if (j >= 1) gradient[input_index(j - 1, c)] -= 2 * config_.weight_rate[c] * d[c];
    }
  }
  return true;
}

bool NmpcProblem::eval_g(Index, const Number* x, bool, Index, Number* g) {
  const int Np = config_.prediction_horizon, Nc = config_.control_horizon;
  for (int k = 0; k < Np; ++k) {
    const Eigen::Vector2d u = input(x, input_of_step(k));
    const Eigen::Vector3d next = unicycle_step(state(x, k), u.x(), u.y(), config_.dt_s, false).next;
    const Eigen::Vector3d defect = next - state(x, k + 1);
    for (int c = 0; c < 3; ++c) g[3 * k + c] = defect[c];
  }
  for (int j = 0; j < Nc; ++j) {
    const Eigen::Vector2d d = j == 0 ? input(x, 0) : Eigen::Vector2d(input(x, j) - input(x, j - 1));
    g[3 * Np + 2 * j] = d.x();
    g[3 * Np + 2 * j + 1] = d.y();
  }
  for_each_power_row([&](int row, int k, bool at_start) { g[row] = step_power_w(x, k, at_start); });
  return true;
}

template <class Emit>
void NmpcProblem::visit_jacobian(const Number* x, Emit&& emit) const {
  const int Np = config_.prediction_horizon, Nc = config_.control_horizon;
  for (int k = 0; k < Np; ++k) {
    const int j = input_of_step(k);
    const Eigen::Vector2d u = input(x, j);
    const UnicycleStep step = unicycle_step(state(x, k), u.x(), u.y(), config_.dt_s);
    for (int c = 0; c < 2; ++c) {  // x and y rows: X_k + D(psi_k, U_j) - X_{k+1}
      const int row = 3 * k + c;
      if (k >= 1) {
        emit(row, state_index(k, c), 1.0);
        emit(row, state_index(k, 2), step.jacobian(c, 0));
      }
      emit(row, input_index(j, 0), step.jacobian(c, 1));
      emit(row, input_index(j, 1), step.jacobian(c, 2));
      emit(row, state_index(k + 1, c), -1.0);
    }
    const int row = 3 * k + 2;  // psi row: psi_k + omega_j dt - psi_{k+1}
    if (k >= 1) emit(row, state_index(k, 2), 1.0);
    emit(row, input_index(j, 1), config_.dt_s);
    emit(row, state_index(k + 1, 2), -1.0);
  }
  for (int j = 0; j < Nc; ++j) {
    for (int c = 0; c < 2; ++c) {
      emit(3 * Np + 2 * j + c, input_index(j, c), 1.0);
      if (j >= 1) emit(3 * Np + 2 * j + c, input_index(j - 1, c), -1.0);
    }
  }
  for_each_power_row([&](int row, int k, bool at_start) {
    const StepPower p = power_of_step(x, k, at_start, false);
    // z's entries may name one variable twice (k >= Nc: the same input): emit each
    // variable once, in z's order, with its summed derivative (no allocation per row).
    for (int i = 0; i < 4; ++i) {
      bool first = p.ids[i] >= 0;
      for (int before = 0; before < i && first; ++before) first = p.ids[before] != p.ids[i];
      if (!first) continue;
      double derivative = 0;
      for (int same = i; same < 4; ++same) {
        if (p.ids[same] == p.ids[i]) derivative += p.gradient[same];
      }
      emit(row, p.ids[i], derivative);
    }
  });
}

template <class Emit>
void NmpcProblem::visit_hessian(const Number* x, Number obj_factor, const Number* lambda, Emit&& emit) const {
  const int Np = config_.prediction_horizon, Nc = config_.control_horizon;
  // A symmetric block H over variables ids (-1: constant), lower triangle only; two
  // entries of the block on one variable add up on its diagonal.
  auto emit_block = [&](const int* ids, const auto& H, int size, double scale) {
    for (int a = 0; a < size; ++a) {
      for (int b = 0; b <= a; ++b) {
        if (ids[a] < 0 || ids[b] < 0) continue;
        const double value = scale * H(a, b) * (a != b && ids[a] == ids[b] ? 2.0 : 1.0);
        emit(std::max(ids[a], ids[b]), std::min(ids[a], ids[b]), value);
      }
    }
  };
  for (int k = 1; k <= Np; ++k) {
    for (int c = 0; c < 3; ++c) emit(state_index(k, c), state_index(k, c), obj_factor * 2 * config_.weight_state[c]);
  }
  for (int k = 0; k < Np; ++k) {
    const int j = input_of_step(k);
    for (int c = 0; c < 2; ++c) emit(input_index(j, c), input_index(j, c), obj_factor * 2 * config_.weight_input[c]);
  }
  for (int j = 0; j < Nc; ++j) {
    for (int c = 0; c < 2; ++c) {
      const double w = obj_factor * 2 * config_.weight_rate[c];
      emit(input_index(j, c), input_index(j, c), w);
      if (j >= 1) {
        emit(input_index(j - 1, c), input_index(j - 1, c), w);
        emit(input_index(j, c), input_index(j - 1, c), -w);
      }
    }
  }
  for (int k = 0; k < Np; ++k) {  // dynamics: lambda_x d2x' + lambda_y d2y' over (psi_k, v_j, omega_j)
    const int j = input_of_step(k);
    const Eigen::Vector2d u = input(x, j);
    const UnicycleStep step = unicycle_step(state(x, k), u.x(), u.y(), config_.dt_s);
    const Eigen::Matrix3d H = lambda[3 * k] * step.hessian[0] + lambda[3 * k + 1] * step.hessian[1];
    const int ids[3] = {state_index(k, 2), input_index(j, 0), input_index(j, 1)};
    emit_block(ids, H, 3, 1.0);
  }
  for_each_power_row([&](int row, int k, bool at_start) {
    const StepPower p = power_of_step(x, k, at_start, true);
    emit_block(p.ids, p.hessian, 4, lambda[row]);
  });
}

bool NmpcProblem::eval_jac_g(Index, const Number* x, bool, Index, Index nele_jac, Index* rows, Index* cols,
                             Number* values) {
  Index i = 0;
  if (values == nullptr) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(variables());
    visit_jacobian(zero.data(), [&](int row, int col, double) {
      rows[i] = row;
      cols[i] = col;
      ++i;
    });
  } else {
    visit_jacobian(x, [&](int, int, double value) { values[i++] = value; });
  }
  return i == nele_jac;
}

bool NmpcProblem::eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
                         Index nele_hess, Index* rows, Index* cols, Number* values) {
  if (values == nullptr) {
    for (const auto& [key, slot] : hessian_slots_) {
      rows[slot] = key.first;
      cols[slot] = key.second;
    }
    return Index(hessian_slots_.size()) == nele_hess;
  }
  std::fill(values, values + nele_hess, 0.0);
  size_t visit = 0;
  visit_hessian(x, obj_factor, lambda, [&](int, int, double value) {
    if (visit < hessian_slot_of_visit_.size()) values[hessian_slot_of_visit_[visit]] += value;
    ++visit;
  });
  return visit == hessian_slot_of_visit_.size();
}

bool NmpcProblem::intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number,
                                        Number, Number, Index, const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
  return std::chrono::steady_clock::now() < deadline_;
}

void NmpcProblem::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                                    const Number* z_U, Index m, const Number*, const Number* lambda, Number,
                                    const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  z_lower_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
  z_upper_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
  lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
}

}  // namespace rtgnav::nmpc
