// Lowest eigenpairs of the free-dof tangent (dense, or shift-invert Lanczos on the sparse
// factorization) and the one stability rule (stability.h).
#include "path/stability.h"

#include <Spectra/MatOp/SparseSymShiftSolve.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace oristudio {

namespace {

// (K - sigma I)^-1 for Spectra's shift-invert mode, on the sparse symmetric factorization
// (SymmetricSolver: LDL' where K - sigma I is indefinite).
class ShiftSolve {
 public:
  using Scalar = double;
  ShiftSolve(const Eigen::SparseMatrix<double>& K, SymmetricSolver& S) : K_(K), S_(S) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    Eigen::SparseMatrix<double> I(K_.rows(), K_.cols());
    I.setIdentity();
    const Eigen::SparseMatrix<double> M = K_ - sigma * I;
    if (!S_.factorize(M)) throw std::invalid_argument("shift-invert: factorization failed");
  }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(x_in, K_.rows());
    Eigen::VectorXd y;
    if (!S_.solve(b, y)) throw std::invalid_argument("shift-invert: solve failed");
    Eigen::Map<Eigen::VectorXd>(y_out, K_.rows()) = y;
  }

 private:
  const Eigen::SparseMatrix<double>& K_;
  SymmetricSolver& S_;
};

void dense_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values,
                      Eigen::MatrixXd* vectors) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(Kff),
                                                    vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  if (values) *values = es.eigenvalues().head(count);
  if (vectors) *vectors = es.eigenvectors().leftCols(count);
}

template <class Op>
bool lanczos(Op& op, int n, int count, double sigma, Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  Spectra::SymEigsShiftSolver<Op> eigs(op, count, std::min(n, std::max(2 * count + 1, 20)), sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful) return false;
  if (values) *values = eigs.eigenvalues();
  if (vectors) *vectors = eigs.eigenvectors();
  return true;
}

// Whether lowest_eigenpairs decomposes an n x n tangent densely.
bool dense_decomposition(int n, int count, int dense_max_dofs) {
  return n <= dense_max_dofs || std::min(count, n) >= n - 1;
}

}  // namespace

namespace detail {

void lowest_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values,
                       Eigen::MatrixXd* vectors, int dense_max_dofs, SymmetricSolver& solver) {
  const int n = static_cast<int>(Kff.rows());
  count = std::min(count, n);
  if (n == 0) {
    if (values) values->resize(0);
    if (vectors) vectors->resize(0, 0);
    return;
  }
  if (dense_decomposition(n, count, dense_max_dofs)) {
    dense_eigenpairs(Kff, count, values, vectors);
    return;
  }
  // Large systems: shift-invert Lanczos around a shift just below zero finds the eigenvalues
  // nearest zero, which decide stability.
  double kmax = 0;
  for (int k = 0; k < Kff.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Kff, k); it; ++it)
      if (it.row() == it.col()) kmax = std::max(kmax, std::abs(it.value()));
  const double sigma = -1e-6 * std::max(kmax, 1e-300);
  try {
    ShiftSolve op(Kff, solver);
    if (lanczos(op, n, count, sigma, values, vectors)) return;
  } catch (const std::invalid_argument&) {}
  // The sparse symmetric factorization failed (a zero pivot without pivoting): pivoted LU.
  try {
    Spectra::SparseSymShiftSolve<double> op(Kff);
    if (lanczos(op, n, count, sigma, values, vectors)) return;
  } catch (const std::invalid_argument&) {}
  dense_eigenpairs(Kff, count, values, vectors);
}

}  // namespace detail

void lowest_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values,
                       Eigen::MatrixXd* vectors, int dense_max_dofs, LinearSolverKind solver) {
  SymmetricSolver S(solver);
  detail::lowest_eigenpairs(Kff, count, values, vectors, dense_max_dofs, S);
}

void lowest_eigenpairs(const Model& model, const std::vector<int>& free, const Eigen::VectorXd& u, int count,
                       Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  Assembler A(model, free, 0);
  A.evaluate(u, nullptr, true);
  lowest_eigenpairs(A.Kff(), count, values, vectors, kDenseEigenMaxDofs, LinearSolverKind::Auto);
}

namespace detail {

bool is_stable(const Eigen::VectorXd& lowest, double max_abs_diagonal, double tolerance) {
  return lowest.size() == 0 || lowest[0] >= -tolerance * std::max(max_abs_diagonal, 1e-300);
}

bool label_state(SolveContext& c, const Eigen::VectorXd& u, int count, double tolerance, Modes modes,
                 Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  const auto t0 = Clock::now();
  const double a0 = c.A.seconds();
  c.A.evaluate(u, nullptr, true);
  const double assembly = c.A.seconds() - a0;
  const Eigen::SparseMatrix<double>& Kff = c.A.Kff();
  const int n = static_cast<int>(Kff.rows());
  Eigen::MatrixXd* vecs = modes == Modes::None ? nullptr : vectors;
  // The dense eigenvectors cost five times the eigenvalues and are only used to leave an
  // unstable state: with IfUnstable, compute them when the state turns out unstable (the
  // eigenvalues of the two modes are bitwise the same).
  const bool later = modes == Modes::IfUnstable && dense_decomposition(n, count, c.dense_eigen_max);
  lowest_eigenpairs(Kff, count, values, later ? nullptr : vecs, c.dense_eigen_max, c.S_shift);
  const bool stable = is_stable(*values, c.A.max_abs_diagonal(), tolerance);
  if (later && vecs) {
    if (stable)
      vecs->resize(n, 0);
    else
      lowest_eigenpairs(Kff, count, nullptr, vecs, c.dense_eigen_max, c.S_shift);
  }
  c.eigen_seconds += seconds_since(t0) - assembly;
  return stable;
}

namespace {

// v'Kv / v'v < threshold: v proves an eigenvalue of K below the threshold (Rayleigh quotient).
bool below(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& v, double threshold) {
  const double vv = v.squaredNorm();
  return vv > 0 && v.dot(K * v) < threshold * vv;
}

// A fixed start vector for inverse iteration (deterministic, no structure of the sheet).
Eigen::VectorXd start_vector(int n) {
  Eigen::VectorXd v(n);
  unsigned long x = 12345;
  for (int i = 0; i < n; ++i) {
    x = x * 6364136223846793005UL + 1442695040888963407UL;
    v[i] = static_cast<double>(x >> 11) / 9007199254740992.0 - 0.5;
  }
  return v;
}

// Has the factorized tangent an eigenvalue below `threshold` (< 0)? The last unstable state's
// direction, then three inverse iterations on the factorization at hand: a direction found is
// kept for the next state. None found: one LLT of K - threshold I decides (band of the rule).
bool has_eigenvalue_below(SolveContext& c, double threshold) {
  const Eigen::SparseMatrix<double>& K = c.A.Kff();
  const int n = static_cast<int>(K.rows());
  Eigen::VectorXd v = c.negative_direction.size() == n ? c.negative_direction : start_vector(n);
  if (below(K, v, threshold)) return true;
  for (int it = 0; it < 3; ++it) {
    Eigen::VectorXd w;
    if (!c.S.solve(v, w) || w.norm() == 0) break;
    v = w.normalized();
    if (below(K, v, threshold)) {
      c.negative_direction = v;
      return true;
    }
  }
  return !c.S_shift.factorize(c.A.shifted_Kff(-threshold), true);
}

}  // namespace

bool use_inertia_labels(StabilityLabels labels, int n, int dense_eigen_max_dofs) {
  return labels == StabilityLabels::Inertia || (labels == StabilityLabels::Auto && n > dense_eigen_max_dofs);
}

bool inertia_label(SolveContext& c, const Eigen::VectorXd& u, double tolerance, int* negative) {
  c.A.evaluate(u, nullptr, true);
  *negative = -1;
  if (c.free().empty()) return *negative = 0, true;
  if (!c.factorize_tangent()) return false;
  *negative = c.S.negative_pivots();
  if (*negative == 0) return true;
  if (*negative < 0) return false;
  return !has_eigenvalue_below(c, -tolerance * std::max(c.A.max_abs_diagonal(), 1e-300));
}

void label(SolveContext& c, int num_eigenvalues, double stability_tolerance, PathState& st, Eigen::MatrixXd* vecs,
           bool values) {
  Eigen::VectorXd vals;
  st.lowest_eigenvalues.clear();
  st.negative_eigenvalues = -1;
  bool by_inertia = false;
  if (c.inertia_labels) {
    const auto t0 = Clock::now();
    const double a0 = c.A.seconds(), f0 = c.S.stats().factorization_seconds;
    st.stable = inertia_label(c, st.u, stability_tolerance, &st.negative_eigenvalues);
    // The tangent's factorization is the path's (kept for its next step): not the label's time.
    c.eigen_seconds += seconds_since(t0) - (c.A.seconds() - a0) - (c.S.stats().factorization_seconds - f0);
    // Eigenvalues only where a number or a mode is needed.
    by_inertia = st.negative_eigenvalues >= 0 && !values && !(vecs && !st.stable);
    if (by_inertia && vecs) vecs->resize(st.u.size() ? static_cast<int>(c.free().size()) : 0, 0);
  }
  if (!by_inertia) {
    const bool stable =
        label_state(c, st.u, num_eigenvalues, stability_tolerance, vecs ? Modes::IfUnstable : Modes::None, &vals, vecs);
    st.stable = stable;
    st.lowest_eigenvalues.assign(vals.data(), vals.data() + vals.size());
    if (c.inertia_labels && st.negative_eigenvalues < 0)
      st.negative_eigenvalues = static_cast<int>((vals.array() < 0).count());
  }
}

}  // namespace detail
}  // namespace oristudio
