// The NMPC's derivatives through the real TNLP (what Ipopt calls): gradient, constraint
// Jacobian and Lagrangian Hessian against central differences, in both modes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rtgnav_nmpc/nmpc_problem.hpp"
#include "rtgnav_power/motion_power.hpp"

using namespace rtgnav;
using nmpc::NmpcProblem;

namespace {

struct Dense {
  Eigen::VectorXd gradient;
  Eigen::MatrixXd jacobian, hessian;
  double f;
  Eigen::VectorXd g;
};

Dense evaluate(NmpcProblem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda, double obj_factor) {
  using Index = Ipopt::Index;
  Index n, m, nnz_jac, nnz_h;
  NmpcProblem::IndexStyleEnum style;
  problem.get_nlp_info(n, m, nnz_jac, nnz_h, style);
  Dense d;
  problem.eval_f(n, x.data(), true, d.f);
  d.gradient.resize(n);
  problem.eval_grad_f(n, x.data(), false, d.gradient.data());
  d.g.resize(m);
  problem.eval_g(n, x.data(), false, m, d.g.data());
  std::vector<Index> rows(static_cast<size_t>(nnz_jac)), cols(static_cast<size_t>(nnz_jac));
  std::vector<double> values(static_cast<size_t>(nnz_jac));
  EXPECT_TRUE(problem.eval_jac_g(n, nullptr, true, m, nnz_jac, rows.data(), cols.data(), nullptr));
  EXPECT_TRUE(problem.eval_jac_g(n, x.data(), false, m, nnz_jac, nullptr, nullptr, values.data()));
  d.jacobian = Eigen::MatrixXd::Zero(m, n);
  for (size_t i = 0; i < values.size(); ++i) d.jacobian(rows[i], cols[i]) += values[i];
  std::vector<Index> hrows(static_cast<size_t>(nnz_h)), hcols(static_cast<size_t>(nnz_h));
  std::vector<double> hvalues(static_cast<size_t>(nnz_h));
  EXPECT_TRUE(problem.eval_h(n, nullptr, true, obj_factor, m, nullptr, true, nnz_h, hrows.data(), hcols.data(), nullptr));
  EXPECT_TRUE(problem.eval_h(n, x.data(), false, obj_factor, m, lambda.data(), true, nnz_h, nullptr, nullptr,
                             hvalues.data()));
  d.hessian = Eigen::MatrixXd::Zero(n, n);
  for (size_t i = 0; i < hvalues.size(); ++i) {
    EXPECT_GE(hrows[i], hcols[i]) << "lower triangle only";
    d.hessian(hrows[i], hcols[i]) += hvalues[i];
    if (hrows[i] != hcols[i]) d.hessian(hcols[i], hrows[i]) += hvalues[i];
  }
  return d;
}

void check_derivatives(bool power_aware) {
  nmpc::NmpcConfig config;
  config.prediction_horizon = 8;
  config.control_horizon = 5;
  config.power_aware = power_aware;
  const power::PowerConfig power;
  NmpcProblem problem(config, power);
  std::mt19937 random(power_aware ? 3 : 4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  nmpc::NmpcInputs inputs;
  inputs.state = {1.0, -0.5, 0.4};
  inputs.previous_input = {0.5, 0.1};
  for (int k = 0; k < config.prediction_horizon; ++k) {
    inputs.state_reference.emplace_back(1 + 0.05 * k, -0.5 + 0.02 * k, 0.4 + 0.01 * k);
    inputs.input_reference.emplace_back(0.6, 0.2);
    inputs.pitch_rad.push_back(0.15 + 0.01 * k);  // uphill: motion draws power (no regeneration kink)
    inputs.attitude_rad.push_back(0.17 + 0.01 * k);
  }
  inputs.power_limit_w = 200;
  inputs.power_bias_w = 3;
  problem.set_inputs(inputs);
  const int n = problem.variables(), m = problem.constraints();
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x(n);
    for (int k = 1; k <= config.prediction_horizon; ++k) {
      x.segment<3>(problem.state_index(k, 0)) = inputs.state_reference[size_t(k - 1)] + 0.1 * Eigen::Vector3d(unit(random), unit(random), unit(random));
    }
    for (int j = 0; j < config.control_horizon; ++j) {
      x.segment<2>(problem.input_index(j, 0)) = Eigen::Vector2d(0.6 + 0.3 * unit(random), 0.5 * unit(random));
    }
    Eigen::VectorXd lambda(m);
    for (int r = 0; r < m; ++r) lambda[r] = unit(random);
    const double obj_factor = 0.7;
    const Dense d = evaluate(problem, x, lambda, obj_factor);
    const double h = 1e-6;
    Eigen::MatrixXd lagrangian_fd(n, n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd plus = x, minus = x;
      plus[i] += h;
      minus[i] -= h;
      const Dense p = evaluate(problem, plus, lambda, obj_factor), q = evaluate(problem, minus, lambda, obj_factor);
      EXPECT_NEAR(d.gradient[i], (p.f - q.f) / (2 * h), 1e-5 * std::max(1.0, std::abs(d.gradient[i]))) << "df/dx" << i;
      const Eigen::VectorXd dg = (p.g - q.g) / (2 * h);
      for (int r = 0; r < m; ++r) {
        EXPECT_NEAR(d.jacobian(r, i), dg[r], 1e-5 * std::max(1.0, std::abs(dg[r]))) << "dg" << r << "/dx" << i;
      }
      const Eigen::VectorXd grad_plus = obj_factor * p.gradient + p.jacobian.transpose() * lambda;
      const Eigen::VectorXd grad_minus = obj_factor * q.gradient + q.jacobian.transpose() * lambda;
      lagrangian_fd.col(i) = (grad_plus - grad_minus) / (2 * h);
    }
    const double scale = std::max(1.0, lagrangian_fd.cwiseAbs().maxCoeff());
    EXPECT_LT((d.hessian - lagrangian_fd).cwiseAbs().maxCoeff(), 2e-4 * scale)
        << "Lagrangian Hessian, largest entry " << scale;
  }
}

TEST(NmpcProblem, DerivativesMatchCentralDifferencesThroughTheTnlp) { check_derivatives(false); }
TEST(NmpcProblem, PowerAwareDerivativesMatchCentralDifferencesThroughTheTnlp) { check_derivatives(true); }

TEST(NmpcProblem, PowerRowsHoldAtBothEndsOfAStep) {
  // The rows are the model (without yaw braking credit) at each end of a step: the end at
  // the step's speeds, the start at the previous step's, both with the step's accelerations.
  nmpc::NmpcConfig config;
  config.prediction_horizon = 4;
  config.control_horizon = 2;
  config.dt_s = 0.05;
  config.power_aware = true;
  const power::PowerConfig power;
  NmpcProblem problem(config, power);
  nmpc::NmpcInputs inputs;
  inputs.previous_input = {0.83, 0.80};
  for (int k = 0; k < config.prediction_horizon; ++k) {
    inputs.state_reference.emplace_back(0.05 * k, 0, 0);
    inputs.input_reference.emplace_back(0.85, 0.75);
    inputs.pitch_rad.push_back(0.167);
    inputs.attitude_rad.push_back(0.169);
  }
  problem.set_inputs(inputs);
  EXPECT_EQ(problem.power_rows(), 4 + 2);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.variables());
  x.segment<2>(problem.input_index(0, 0)) = Eigen::Vector2d(0.85, 0.75);
  x.segment<2>(problem.input_index(1, 0)) = Eigen::Vector2d(0.845, 0.70);  // easing off the climb
  auto model = [&](double v, double a, double omega, double omegadot) {
    power::MotionState s;
    s.xdot_m_s = v;
    s.xddot_m_s2 = a;
    s.omega_rad_s = omega;
    s.omegadot_rad_s2 = omegadot;
    s.phi_rad = 0.167;
    s.xi_rad = 0.169;
    power::MotionPowerOptions bound = power.options;
    bound.yaw_braking_credit = false;
    return power::motion_power(power.rover, s, bound).consumed.value_w;
  };
  const double a0 = (0.85 - 0.83) / 0.05, wd0 = (0.75 - 0.80) / 0.05, a1 = (0.845 - 0.85) / 0.05, wd1 = (0.70 - 0.75) / 0.05;
  EXPECT_NEAR(problem.step_power_w(x.data(), 0, false), model(0.85, a0, 0.75, wd0), 1e-9);
  EXPECT_NEAR(problem.step_power_w(x.data(), 0, true), model(0.83, a0, 0.80, wd0), 1e-9);
  EXPECT_NEAR(problem.step_power_w(x.data(), 1, false), model(0.845, a1, 0.70, wd1), 1e-9);
  EXPECT_NEAR(problem.step_power_w(x.data(), 1, true), model(0.85, a1, 0.75, wd1), 1e-9);
  EXPECT_NEAR(problem.step_power_w(x.data(), 3, false), model(0.845, 0, 0.70, 0), 1e-9) << "held input: no acceleration";
  // Slowing a little on a climb: the start, faster, draws more than the end.
  EXPECT_GT(problem.step_power_w(x.data(), 1, true), problem.step_power_w(x.data(), 1, false));
  // Both kinds of row are in g, in the rows power_row() names.
  std::vector<double> g(size_t(problem.constraints()));
  ASSERT_TRUE(problem.eval_g(problem.variables(), x.data(), true, problem.constraints(), g.data()));
  EXPECT_NEAR(g[size_t(problem.power_row(1, true))], model(0.85, a1, 0.75, wd1), 1e-9);
  EXPECT_NEAR(g[size_t(problem.power_row(3, false))], model(0.845, 0, 0.70, 0), 1e-9);
}

TEST(NmpcProblem, BadHorizonsAreErrors) {
  nmpc::NmpcConfig config;
  config.control_horizon = 30;  // > prediction_horizon 20
  EXPECT_THROW(NmpcProblem(config, power::PowerConfig{}), std::invalid_argument);
}

}  // namespace
