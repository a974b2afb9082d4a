// Eigen's LDL^T behind MA27's four routines, called as Ipopt 3.11's Ma27TSolverInterface
// calls them (analysis, then workspaces of the sizes it asks for, factorisation, solves),
// against dense references: the solution of Eigen's full-pivoting LU and the inertia of
// the symmetric eigen decomposition.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rtgnav_nmpc/eigen_ldlt_as_ma27.hpp"

using namespace rtgnav::nmpc;

namespace {

// A symmetric matrix as MA27 takes it: 1-based triplets of one triangle (here the lower
// one unless `upper`), every nonzero once.
struct Triplets {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
};

Triplets triplets_of(const Eigen::MatrixXd& m, bool upper = false) {
  Triplets t;
  t.n = int(m.rows());
  for (int j = 0; j < t.n; ++j) {
    for (int i = j; i < t.n; ++i) {
      if (m(i, j) == 0.0) continue;
      t.rows.push_back((upper ? j : i) + 1);
      t.cols.push_back((upper ? i : j) + 1);
      t.values.push_back(m(i, j));
    }
  }
  return t;
}

// An interior-point KKT system [H + wI, J^T; J, -cI] of n primal and m dual rows: H
// symmetric (indefinite when `indefinite`), J dense-ish with a given sparsity.
Eigen::MatrixXd kkt(int n, int m, bool indefinite, unsigned seed, double dual_regularisation = 1e-8) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    h(i, i) = indefinite && i % 3 == 0 ? -2.0 - uniform(random) : 3.0 + uniform(random);
    if (i + 1 < n) h(i, i + 1) = h(i + 1, i) = 0.5 * uniform(random);
  }
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(m, n);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < n; ++c) {
      if ((r * 7 + c * 3) % 5 < 2) j(r, c) = uniform(random);
    }
    j(r, (2 * r) % n) += 2.0;  // full row rank
  }
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + m, n + m);
  k.topLeftCorner(n, n) = h;
  k.bottomLeftCorner(m, n) = j;
  k.topRightCorner(n, m) = j.transpose();
  k.bottomRightCorner(m, m) = -dual_regularisation * Eigen::MatrixXd::Identity(m, m);
  return k;
}

int negative_eigenvalues(const Eigen::MatrixXd& m) {
  return int((Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().array() < 0.0).count());
}

// MA27 as Ipopt drives it: MA27ID, MA27AD into a scratch IW, then A and IW of the sizes
// MA27AD recommended (Ipopt's la_init_factor/liw_init_factor times them) for MA27BD and MA27CD.
class Ma27 {
 public:
  // `constraint_rows`: the last rows of the system, as Ipopt's augmented systems have them.
  explicit Ma27(const Triplets& t, int constraint_rows, double workspace_factor = 1.0) : t_(t) {
    set_eigen_ldlt_constraint_rows(constraint_rows);
    rtgnav_ma27id(icntl_, cntl_);
    int n = t.n, nz = int(t.values.size()), liw = 2 * (2 * nz + 3 * n + 1), iflag = 0;
    std::vector<int> iw(static_cast<size_t>(liw)), iw1(static_cast<size_t>(2 * n));
    ikeep_.resize(size_t(3 * n));
    double ops;
    rtgnav_ma27ad(&n, &nz, t.rows.data(), t.cols.data(), iw.data(), &liw, ikeep_.data(), iw1.data(), &nsteps_,
                  &iflag, icntl_, cntl_, info_, &ops);
    analysis_flag_ = info_[0];
    la_ = std::max(nz, int(workspace_factor * info_[4]));
    liw_ = int(workspace_factor * info_[5]);
  }

  int analysis_flag() const { return analysis_flag_; }
  // The elimination order MA27AD chose (in IKEEP): each row's position.
  std::vector<int> order() const { return std::vector<int>(ikeep_.begin(), ikeep_.begin() + t_.n); }

  // MA27BD's INFO(1); negative_pivots() its INFO(15).
  int factorise() {
    int n = t_.n, nz = int(t_.values.size());
    a_.assign(size_t(la_), 0.0);
    std::copy(t_.values.begin(), t_.values.end(), a_.begin());
    iw_.assign(size_t(liw_), 0);
    std::vector<int> iw1(static_cast<size_t>(2 * n));
    rtgnav_ma27bd(&n, &nz, t_.rows.data(), t_.cols.data(), a_.data(), &la_, iw_.data(), &liw_, ikeep_.data(),
                  &nsteps_, &maxfrt_, iw1.data(), icntl_, cntl_, info_);
    return info_[0];
  }
  int negative_pivots() const { return info_[14]; }
  int needed() const { return info_[1]; }

  Eigen::VectorXd solve(const Eigen::VectorXd& b) {
    Eigen::VectorXd x = b;
    int n = t_.n;
    std::vector<double> w(static_cast<size_t>(std::max(maxfrt_, 1)));
    std::vector<int> iw1(static_cast<size_t>(std::max(nsteps_, 1)));
    rtgnav_ma27cd(&n, a_.data(), &la_, iw_.data(), &liw_, w.data(), &maxfrt_, x.data(), iw1.data(), &nsteps_, icntl_,
                  cntl_);
    return x;
  }

 private:
  Triplets t_;
  int icntl_[30];
  double cntl_[5];
  int info_[20] = {};
  std::vector<int> ikeep_, iw_;
  std::vector<double> a_;
  int la_ = 0, liw_ = 0, nsteps_ = 0, maxfrt_ = 0, analysis_flag_ = 0;
};

TEST(EigenLdltAsMa27, SolvesAQuasiDefiniteKktSystemAsADenseLuDoes) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::MatrixXd k = kkt(30, 12, false, seed);
    Ma27 ma27(triplets_of(k), 12);
    ASSERT_EQ(ma27.analysis_flag(), 0);
    ASSERT_EQ(ma27.factorise(), 0);
    EXPECT_EQ(ma27.negative_pivots(), 12) << "the inertia of [H, J^T; J, -cI] with H positive definite: 12 negative";
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(42, -1.0, 2.0);
    const Eigen::VectorXd expected = k.fullPivLu().solve(b);
    const Eigen::VectorXd x = ma27.solve(b);
    EXPECT_LT((x - expected).norm(), 1e-9 * expected.norm()) << "seed " << seed;
    EXPECT_LT((k * x - b).norm(), 1e-10 * b.norm());
    const Eigen::VectorXd second = ma27.solve(2.0 * b);  // solves reuse the factors
    EXPECT_LT((second - 2.0 * expected).norm(), 1e-9 * expected.norm());
  }
}

// With delta_c = 1e-10, a constraint row eliminated before its primal rows has the pivot
// -1e-10 and makes its neighbours' 1e10: the order puts each after all the primal rows it
// touches, and the solve stays accurate.
TEST(EigenLdltAsMa27, TakesEachConstraintRowAfterThePrimalRowsItTouches) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const int n = 40, m = 16;
    const Eigen::MatrixXd k = kkt(n, m, false, seed, 1e-10);
    Ma27 ma27(triplets_of(k), m);
    ASSERT_EQ(ma27.analysis_flag(), 0);
    const std::vector<int> order = ma27.order();
    std::vector<int> positions = order;
    std::sort(positions.begin(), positions.end());
    for (int i = 0; i < n + m; ++i) ASSERT_EQ(positions[size_t(i)], i) << "not a permutation";
    for (int dual = n; dual < n + m; ++dual) {
      for (int primal = 0; primal < n; ++primal) {
        if (k(dual, primal) != 0.0) EXPECT_GT(order[size_t(dual)], order[size_t(primal)]) << dual << " before " << primal;
      }
    }
    ASSERT_EQ(ma27.factorise(), 0);
    EXPECT_EQ(ma27.negative_pivots(), m);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n + m, -2.0, 1.0);
    EXPECT_LT((k * ma27.solve(b) - b).norm(), 1e-10 * b.norm()) << "seed " << seed;
  }
}

TEST(EigenLdltAsMa27, CountsTheNegativeEigenvaluesOfAnIndefiniteSystem) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::MatrixXd k = kkt(24, 8, true, seed, 1e-3);
    Ma27 ma27(triplets_of(k), 8);
    ASSERT_EQ(ma27.factorise(), 0);
    const int expected = negative_eigenvalues(k);
    EXPECT_GT(expected, 8) << "the test's H is meant to be indefinite";
    EXPECT_EQ(ma27.negative_pivots(), expected) << "seed " << seed;
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(32);
    EXPECT_LT((k * ma27.solve(b) - b).norm(), 1e-9 * b.norm());
  }
}

TEST(EigenLdltAsMa27, TakesEitherTriangleAndSumsDuplicateEntries) {
  const Eigen::MatrixXd k = kkt(10, 4, false, 7);
  Triplets t = triplets_of(k, true);  // upper triangle
  // The first diagonal entry split in two halves, as a sum of contributions.
  for (size_t e = 0; e < t.values.size(); ++e) {
    if (t.rows[e] == 1 && t.cols[e] == 1) {
      t.values[e] *= 0.5;
      t.rows.push_back(1), t.cols.push_back(1), t.values.push_back(t.values[e]);
      break;
    }
  }
  Ma27 ma27(t, 4);
  ASSERT_EQ(ma27.factorise(), 0);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(14, 1.0, 3.0);
  EXPECT_LT((k * ma27.solve(b) - b).norm(), 1e-10 * b.norm());
}

TEST(EigenLdltAsMa27, ReportsASingularSystemAsMa27Does) {
  Eigen::MatrixXd k = kkt(10, 4, false, 3, 0.0);  // no dual regularisation ...
  k.row(11).setZero();                             // ... and a constraint row of zeros
  k.col(11).setZero();
  Ma27 ma27(triplets_of(k), 4);
  EXPECT_EQ(ma27.factorise(), -5) << "MA27's 'singular' (Ipopt then perturbs the system)";
}

// [[3, 1], [1, c]] with c one rounding step above 1/3: in either order the second pivot is
// a rounding step (about 6e-17 against entries of 1-3), not the exact zero Eigen itself
// reports: the row-relative test must call it singular.
TEST(EigenLdltAsMa27, ReportsAPivotOfRoundingSizeAsSingular) {
  Eigen::MatrixXd k(2, 2);
  k << 3.0, 1.0, 1.0, std::nextafter(1.0 / 3.0, 1.0);
  Ma27 ma27(triplets_of(k), 0);
  EXPECT_EQ(ma27.factorise(), -5);
  k(1, 1) = 0.5;  // well away from singular
  Ma27 regular(triplets_of(k), 0);
  EXPECT_EQ(regular.factorise(), 0);
}

TEST(EigenLdltAsMa27, RefusesIndicesOutOfRangeAndWorkspacesTooSmall) {
  const Eigen::MatrixXd k = kkt(10, 4, false, 5);
  Triplets bad = triplets_of(k);
  bad.rows[3] = 15;  // n is 14
  EXPECT_EQ(Ma27(bad, 4).analysis_flag(), 1);

  Ma27 small(triplets_of(k), 4, 0.5);  // half the workspace MA27AD asked for
  ASSERT_EQ(small.analysis_flag(), 0);
  const int flag = small.factorise();
  EXPECT_TRUE(flag == -3 || flag == -4) << flag;
  Ma27 enough(triplets_of(k), 4);
  ASSERT_EQ(enough.factorise(), 0);
}

}  // namespace
