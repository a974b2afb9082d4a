#include "rtgnav_nmpc/eigen_ldlt_as_ma27.hpp"

#include <HSLLoader.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

namespace rtgnav::nmpc {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// MA27's INFO(1) values Ipopt tells apart (1-based in MA27's documentation); any other
// nonzero one stops Ipopt's solve with a fatal error (kFailed: an exception here, such as
// std::bad_alloc, which must not cross the C boundary).
constexpr int kOk = 0, kIndexOutOfRange = 1, kIwTooSmall = -3, kATooSmall = -4, kSingular = -5, kFailed = -1;

// A pivot this small against the largest entry of its row is taken as zero: as "singular",
// Ipopt perturbs the system instead of taking a step of huge multipliers.
constexpr double kRelativePivotTolerance = 1e-14;

// IW after a factorisation: a header, the ordering, then L's compressed columns (strictly
// lower; its values in A after the matrix's own nz and D's n). MA27CD is given neither NZ
// nor IKEEP, so everything the solve needs is here.
constexpr int kMagic = 0x27e1d1;
struct IwHeader {
  static constexpr int kMagicAt = 0, kNzAt = 1, kNnzLAt = 2, kSize = 3;
};
int iw_needed(int n, int nnz_l) { return IwHeader::kSize + n + (n + 1) + nnz_l; }
int a_needed(int n, int nz, int nnz_l) { return nz + n + nnz_l; }

// The lower triangle of the n x n matrix of MA27's triplets (either triangle given,
// duplicates summed), its rows and columns renumbered by `order` (old index -> new) when
// one is given. False if an index is out of 1..n.
bool lower_matrix(int n, int nz, const int* irn, const int* icn, const double* values, const int* order,
                  SparseMatrix& out) {
  thread_local std::vector<Eigen::Triplet<double, int>> triplets;  // reused: a call per Ipopt iteration
  triplets.clear();
  triplets.reserve(size_t(nz));
  for (int k = 0; k < nz; ++k) {
    if (irn[k] < 1 || irn[k] > n || icn[k] < 1 || icn[k] > n) return false;
    int i = irn[k] - 1, j = icn[k] - 1;
    if (order != nullptr) i = order[i], j = order[j];
    triplets.emplace_back(std::max(i, j), std::min(i, j), values != nullptr ? values[k] : (i == j ? 1.0 + n : 1.0));
  }
  out.resize(n, n);
  out.setFromTriplets(triplets.begin(), triplets.end());
  return true;
}

// Whether every pivot is finite and, against the largest entry of its row of the matrix,
// above rounding: a smaller one is a zero pivot that rounding missed (the matrix singular).
// Per row, as the rows' scales differ by up to 1e26 once Ipopt's inertia correction adds
// its 1e20 to the primal diagonal.
bool pivots_are_nonzero(const SparseMatrix& lower, const Eigen::VectorXd& d) {
  thread_local Eigen::VectorXd row_largest;
  row_largest.setZero(d.size());
  for (int j = 0; j < lower.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(lower, j); it; ++it) {
      row_largest[it.row()] = std::max(row_largest[it.row()], std::abs(it.value()));
      row_largest[j] = std::max(row_largest[j], std::abs(it.value()));
    }
  }
  for (Eigen::Index k = 0; k < d.size(); ++k) {
    if (!std::isfinite(d[k]) || std::abs(d[k]) <= kRelativePivotTolerance * row_largest[k]) return false;
  }
  return true;
}

thread_local int constraint_rows = 0;

// AMD's order, each of the last `duals` rows (constraint rows) moved after the last of its
// primal neighbours (to just after it, where AMD had the row earlier): its pivot is then
// -delta_c less J H^-1 J^T over them, never delta_c alone (eliminated first, such a row
// made pivots of 1/delta_c in its neighbours).
Eigen::VectorXi elimination_order(const SparseMatrix& lower, int duals) {
  const int n = int(lower.rows());
  const SparseMatrix full = SparseMatrix(lower.selfadjointView<Eigen::Lower>());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
  Eigen::AMDOrdering<int>()(full, inverse);  // inverse.indices()[position] = row
  const int first_dual = (duals > 0 && duals < n) ? n - duals : n;
  std::vector<int> pending(size_t(n), 0);
  for (int j = first_dual; j < n; ++j) {
    for (SparseMatrix::InnerIterator it(full, j); it; ++it) pending[size_t(j)] += it.row() < first_dual ? 1 : 0;
  }
  std::vector<bool> reached(size_t(n), false);
  Eigen::VectorXi order(n);
  int position = 0;
  auto place = [&](int row) { order[row] = position++; };
  for (int k = 0; k < n; ++k) {
    const int row = inverse.indices()[k];
    if (row >= first_dual) {
      reached[size_t(row)] = true;
      if (pending[size_t(row)] == 0) place(row);
      continue;
    }
    place(row);
    for (SparseMatrix::InnerIterator it(full, row); it; ++it) {
      const int dual = int(it.row());
      if (dual < first_dual) continue;
      if (--pending[size_t(dual)] == 0 && reached[size_t(dual)]) place(dual);
    }
  }
  return order;
}

}  // namespace

void set_eigen_ldlt_constraint_rows(int rows) { constraint_rows = rows; }

extern "C" {

void rtgnav_ma27id(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;  // MA27's default pivot tolerance: read by no one here
}

// Analysis: the elimination order (into IKEEP, which Ipopt keeps for MA27BD) and the sizes
// the factors will take.
void rtgnav_ma27ad(int* n, int* nz, const int* irn, const int* icn, int*, int*, int* ikeep, int*, int* nsteps,
                   int*, int*, double*, int* info, double* ops) {
  std::fill(info, info + 20, 0);
  *nsteps = 1;
  *ops = 0.0;
  try {
    SparseMatrix lower;
    if (!lower_matrix(*n, *nz, irn, icn, nullptr, nullptr, lower)) {
      info[0] = kIndexOutOfRange;
      return;
    }
    const Eigen::VectorXi order = elimination_order(lower, constraint_rows);
    // Factorised once with strictly diagonally dominant values (lower_matrix without
    // values): the factorisation exists, and L's size is its pattern's, whatever the values.
    SparseMatrix reordered;
    lower_matrix(*n, *nz, irn, icn, nullptr, order.data(), reordered);
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> analysis(reordered);
    std::copy(order.data(), order.data() + *n, ikeep);
    const int nnz_l = int(analysis.matrixL().nestedExpression().nonZeros());
    info[4] = a_needed(*n, *nz, nnz_l);
    info[5] = iw_needed(*n, nnz_l);
  } catch (...) {
    info[0] = kFailed;
  }
}

// Factorisation: LDL^T of the reordered matrix, copied into A and IW; INFO(15) the number
// of negative pivots.
void rtgnav_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw,
                   int* ikeep, int*, int* maxfrt, int*, int*, double*, int* info) {
  std::fill(info, info + 20, 0);
  *maxfrt = 1;
  try {
    thread_local SparseMatrix lower;
    thread_local Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt;
    if (!lower_matrix(*n, *nz, irn, icn, a, ikeep, lower)) {
      info[0] = kIndexOutOfRange;
      return;
    }
    ldlt.compute(lower);
    if (ldlt.info() != Eigen::Success) {
      info[0] = kSingular;
      return;
    }
    const Eigen::VectorXd& d = ldlt.vectorD();
    if (!pivots_are_nonzero(lower, d)) {
      info[0] = kSingular;
      return;
    }
    const SparseMatrix& l = ldlt.matrixL().nestedExpression();
    const int nnz_l = int(l.nonZeros());
    if (*la < a_needed(*n, *nz, nnz_l)) {
      info[0] = kATooSmall;
      info[1] = a_needed(*n, *nz, nnz_l);
      return;
    }
    if (*liw < iw_needed(*n, nnz_l)) {
      info[0] = kIwTooSmall;
      info[1] = iw_needed(*n, nnz_l);
      return;
    }
    iw[IwHeader::kMagicAt] = kMagic;
    iw[IwHeader::kNzAt] = *nz;
    iw[IwHeader::kNnzLAt] = nnz_l;
    int* order = iw + IwHeader::kSize;
    std::copy(ikeep, ikeep + *n, order);
    int* outer = order + *n;
    std::copy(l.outerIndexPtr(), l.outerIndexPtr() + *n + 1, outer);
    std::copy(l.innerIndexPtr(), l.innerIndexPtr() + nnz_l, outer + *n + 1);
    std::copy(d.data(), d.data() + *n, a + *nz);
    std::copy(l.valuePtr(), l.valuePtr() + nnz_l, a + *nz + *n);
    info[14] = int((d.array() < 0.0).count());
    info[0] = kOk;
  } catch (...) {  // not "too small": Ipopt would grow A and call again
    info[0] = kFailed;
  }
}

// Solve in place: x = P^T L^-T D^-1 L^-1 P b, from what MA27BD left in A and IW.
void rtgnav_ma27cd(int* n, double* a, int*, int* iw, int*, double*, int*, double* rhs, int*, int*, int*, double*) {
  if (iw[IwHeader::kMagicAt] != kMagic) {  // no factorisation: a result Ipopt's residual check refuses
    std::fill(rhs, rhs + *n, std::nan(""));
    return;
  }
  try {
    const int nz = iw[IwHeader::kNzAt], nnz_l = iw[IwHeader::kNnzLAt];
    const int* order = iw + IwHeader::kSize;
    int* outer = iw + IwHeader::kSize + *n;
    const Eigen::Map<const Eigen::VectorXd> d(a + nz, *n);
    const Eigen::Map<const SparseMatrix> l(*n, *n, nnz_l, outer, outer + *n + 1, a + nz + *n);
    thread_local Eigen::VectorXd y;
    y.resize(*n);
    for (int i = 0; i < *n; ++i) y[order[i]] = rhs[i];
    l.triangularView<Eigen::UnitLower>().solveInPlace(y);
    y.array() /= d.array();
    l.transpose().triangularView<Eigen::UnitUpper>().solveInPlace(y);
    for (int i = 0; i < *n; ++i) rhs[i] = y[order[i]];
  } catch (...) {  // MA27CD reports nothing: a result the residual check refuses
    std::fill(rhs, rhs + *n, std::nan(""));
  }
}

}  // extern "C"

void install_eigen_ldlt_as_ma27() {
  static std::once_flag installed;
  std::call_once(installed, [] { LSL_setMA27(rtgnav_ma27ad, rtgnav_ma27bd, rtgnav_ma27cd, rtgnav_ma27id); });
}

}  // namespace rtgnav::nmpc
