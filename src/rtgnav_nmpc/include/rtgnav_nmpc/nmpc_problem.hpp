// One NMPC solve as an Ipopt TNLP (multiple shooting, paper IV):
//   variables  X_1..X_Np (x, y, psi), U_0..U_{Nc-1} (v, omega); U_k = U_{Nc-1} for k >= Nc
//   minimise   sum_{k=1..Np} |X_k - Xref_k|^2_Q + sum_{k=0..Np-1} |U_k - Uref_k|^2_R
//              + sum_{j=0..Nc-1} |U_j - U_{j-1}|^2_Rd            (U_{-1}: the input applied last)
//   subject to X_{k+1} = F(X_k, U_k)  (exact unicycle step, unicycle_model.hpp), X_0 measured
//              v_min <= v <= v_max, |omega| <= omega_max         (variable bounds)
//              |U_j - U_{j-1}| <= (a_max, omegadot_max) dt       (linear rows)
//   power-aware mode, one row per step: P_cons(v_k, a_k, omega_k, omegadot_k; phi_k, xi_k)
//              + bias <= P_limit - margin, with a_k = (v_k - v_{k-1}) / dt and the terrain angles
//              under the reference pose (rtgnav_power's model; bias: measured - model).
// Derivatives: objective, dynamics and rate rows exact (closed forms); the power rows'
// gradient is rtgnav_power's analytic one, their second derivatives central differences
// of it (the power model has no Hessian). Sparse Jacobian and lower-triangle Hessian
// structures are declared once; warm starts take primal and dual values.
#pragma once

#include <IpTNLP.hpp>

#include <Eigen/Core>
#include <chrono>
#include <map>
#include <vector>

#include "rtgnav_power/power_config.hpp"

namespace rtgnav::nmpc {

struct NmpcConfig {
  double dt_s = 0.05;                           // control period
  int prediction_horizon = 20;                  // N_p
  int control_horizon = 10;                     // N_c <= N_p
  Eigen::Vector3d weight_state{40.0, 40.0, 4.0};  // Q: x, y [1/m^2], psi [1/rad^2]
  Eigen::Vector2d weight_input{4.0, 1.0};       // R: v [s^2/m^2], omega [s^2/rad^2]
  Eigen::Vector2d weight_rate{10.0, 2.0};       // Rd on the change per step
  double v_min_m_s = 0.0, v_max_m_s = 1.0;      // speed (v_max: of the body, v_B = v / cos(phi))
  double omega_max_rad_s = 0.8;
  double a_max_m_s2 = 0.5, omegadot_max_rad_s2 = 1.0;
  bool power_aware = false;                     // the power rows (beyond the paper)
  // The power rows aim this far under the cap: the bias is a lagging mean and the rover
  // does not follow the piecewise-constant inputs exactly (1 W: measured in the tests).
  double power_margin_w = 1.0;
};

// The data of one solve.
struct NmpcInputs {
  Eigen::Vector3d state = Eigen::Vector3d::Zero();           // X_0
  Eigen::Vector2d previous_input = Eigen::Vector2d::Zero();  // U_{-1}
  std::vector<Eigen::Vector3d> state_reference;              // Xref_1..Np
  std::vector<Eigen::Vector2d> input_reference;              // Uref_0..Np-1
  // Upper bound of v per input U_j (j < N_c); empty: NmpcConfig::v_max_m_s. The body speed
  // limit projected on the slope: v_max cos(phi).
  std::vector<double> speed_limit_m_s;
  // Per input U_j: the projected acceleration and yaw-acceleration limits, the body's
  // a_max cos(phi) and omegadot_max cos(xi) (the wheels are what is rate limited; a
  // projected limit let the body exceed them on slopes, the rover lag its commands, and
  // the power rows count on a yaw deceleration the rover did not make). Empty: the config's.
  std::vector<double> acceleration_limit_m_s2, yaw_acceleration_limit_rad_s2;
  // Power-aware mode: terrain under each step's reference pose, the cap and the bias.
  std::vector<double> pitch_rad, attitude_rad;               // per step k = 0..Np-1
  double power_limit_w = 0, power_bias_w = 0;
};

class NmpcProblem : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  // `power` is used in power-aware mode only (and must outlive the problem).
  NmpcProblem(const NmpcConfig& config, const power::PowerConfig& power);

  void set_inputs(const NmpcInputs& inputs) { inputs_ = inputs; }
  // Starting point for the next solve: primal x, bound multipliers, constraint multipliers.
  void set_start(const Eigen::VectorXd& x, const Eigen::VectorXd& z_lower, const Eigen::VectorXd& z_upper,
                 const Eigen::VectorXd& lambda);
  // Ipopt stops (User_Requested_Stop) at the first iteration past this wall-clock time.
  // (Its own max_cpu_time counts from the first solve when re-optimising in 3.11.)
  void set_deadline(std::chrono::steady_clock::time_point deadline) { deadline_ = deadline; }
  const Eigen::VectorXd& solution() const { return solution_; }
  const Eigen::VectorXd& solution_z_lower() const { return z_lower_; }
  const Eigen::VectorXd& solution_z_upper() const { return z_upper_; }
  const Eigen::VectorXd& solution_lambda() const { return lambda_; }

  int variables() const { return 3 * config_.prediction_horizon + 2 * config_.control_horizon; }
  int constraints() const;
  // The power-aware rows: step k's end (k < Np) and start (k < Nc); none in paper mode.
  int power_rows() const;
  int power_row(int k, bool at_start) const;
  int state_index(int k, int c) const { return k == 0 ? -1 : 3 * (k - 1) + c; }  // X_k, k >= 1
  int input_index(int j, int c) const { return j < 0 ? -1 : 3 * config_.prediction_horizon + 2 * j + c; }
  int input_of_step(int k) const { return std::min(k, config_.control_horizon - 1); }
  // P_cons of step k at the packed variables x (power-aware rows, without the bias), at the
  // step's end (its input's speeds) or its start (the previous input's speeds).
  double step_power_w(const Number* x, int k, bool at_start = false) const;

  // Ipopt::TNLP
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override;
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override;
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override;
  bool eval_f(Index n, const Number* x, bool new_x, Number& value) override;
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* gradient) override;
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* rows, Index* cols,
                  Number* values) override;
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda, bool new_lambda,
              Index nele_hess, Index* rows, Index* cols, Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr, Number inf_du,
                             Number mu, Number d_norm, Number regularization_size, Number alpha_du, Number alpha_pr,
                             Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number* g, const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  struct StepPower;
  Eigen::Vector3d state(const Number* x, int k) const;
  Eigen::Vector2d input(const Number* x, int j) const;
  StepPower power_of_step(const Number* x, int k, bool at_start, bool with_hessian) const;
  template <class Visit> void for_each_power_row(Visit&& visit) const;  // visit(row, k, at_start)
  // Calls emit(row, col, value) for every Jacobian entry in a fixed order.
  template <class Emit> void visit_jacobian(const Number* x, Emit&& emit) const;
  // Calls emit(row, col, value) for every Hessian contribution (row >= col; repeats add up).
  template <class Emit> void visit_hessian(const Number* x, Number obj_factor, const Number* lambda, Emit&& emit) const;

  NmpcConfig config_;
  const power::PowerConfig& power_;
  power::MotionPowerOptions row_options_;  // the power rows' model: power_'s, without yaw braking credit
  NmpcInputs inputs_;
  Eigen::VectorXd start_x_, start_z_lower_, start_z_upper_, start_lambda_;
  Eigen::VectorXd solution_, z_lower_, z_upper_, lambda_;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  std::map<std::pair<int, int>, int> hessian_slots_;  // (row, col) -> index into values
  std::vector<int> hessian_slot_of_visit_;            // visit_hessian's n-th contribution -> its slot
};

}  // namespace rtgnav::nmpc
