// The back end's objective minimised by Ipopt (the alternative to liblbfgs behind
// OptimizerConfig::solver): no constraints, no bounds — the same penalised objective and
// analytic gradient — with Ipopt's limited-memory quasi-Newton Hessian.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>

#include "rtgnav_planner/trajectory_optimizer.hpp"

namespace rtgnav::planner {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class PenalisedTrajectoryNlp : public Ipopt::TNLP {
 public:
  PenalisedTrajectoryNlp(const TrajectoryObjective& objective, Eigen::VectorXd x0)
      : objective_(objective), x_(std::move(x0)), best_(x_) {}

  const Eigen::VectorXd& solution() const { return best_; }
  double cost() const { return best_cost_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = Index(x_.size());
    m = nnz_jac_g = nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -2e19;  // beyond nlp_lower_bound_inf: unbounded
      x_u[i] = 2e19;
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    Eigen::Map<Eigen::VectorXd>(x, n) = x_;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool new_x, Number& value) override {
    if (!evaluate(n, x, new_x)) return false;  // Ipopt cuts the step back
    value = value_;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* gradient) override {
    if (!evaluate(n, x, new_x)) return false;
    Eigen::Map<Eigen::VectorXd>(gradient, n) = gradient_;
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override { return true; }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    best_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    best_cost_ = value;
  }

 private:
  // The objective computes value and gradient together: once per new point.
  bool evaluate(Index n, const Number* x, bool new_x) {
    if (!new_x && evaluated_) return valid_;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    evaluated_ = true;
    try {
      value_ = objective_.evaluate(x_, &gradient_);
      valid_ = std::isfinite(value_);
    } catch (const std::exception&) {
      valid_ = false;  // a point the model rejects (a vertical pitch, a degenerate duration)
    }
    return valid_;
  }

  const TrajectoryObjective& objective_;
  Eigen::VectorXd x_, gradient_, best_;
  double value_ = 0, best_cost_ = 0;
  bool evaluated_ = false, valid_ = false;
};

}  // namespace

SolverResult minimize_with_ipopt(const TrajectoryObjective& objective, Eigen::VectorXd x0, int max_iterations) {
  Ipopt::SmartPtr<PenalisedTrajectoryNlp> nlp = new PenalisedTrajectoryNlp(objective, std::move(x0));
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", max_iterations);
  app->Options()->SetNumericValue("tol", 1e-6);
  SolverResult result;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = int(Ipopt::Internal_Error);
    result.x = nlp->solution();
    return result;
  }
  result.status = int(app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp))));
  if (IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  result.x = nlp->solution();
  result.cost = nlp->cost();
  return result;
}

}  // namespace rtgnav::planner
