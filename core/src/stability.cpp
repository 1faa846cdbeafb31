// Lowest eigenpairs of the free-dof tangent (dense, or shift-invert Lanczos on the sparse
// factorization) and the one stability rule (stability.h).
#include "stability.h"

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
  ShiftSolve(const Eigen::SparseMatrix<double>& K, LinearSolverKind kind) : K_(K), S_(kind) {}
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
  mutable SymmetricSolver S_;
};

void dense_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(Kff), vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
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

void lowest_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values, Eigen::MatrixXd* vectors,
                       int dense_max_dofs, LinearSolverKind solver) {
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
  } catch (const std::invalid_argument&) {
  }
  // The sparse symmetric factorization failed (a zero pivot without pivoting): pivoted LU.
  try {
    Spectra::SparseSymShiftSolve<double> op(Kff);
    if (lanczos(op, n, count, sigma, values, vectors)) return;
  } catch (const std::invalid_argument&) {
  }
  dense_eigenpairs(Kff, count, values, vectors);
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
  lowest_eigenpairs(Kff, count, values, later ? nullptr : vecs, c.dense_eigen_max, c.kind);
  const bool stable = is_stable(*values, c.A.max_abs_diagonal(), tolerance);
  if (later && vecs) {
    if (stable) vecs->resize(n, 0);
    else lowest_eigenpairs(Kff, count, nullptr, vecs, c.dense_eigen_max, c.kind);
  }
  c.eigen_seconds += seconds_since(t0) - assembly;
  return stable;
}

void label(SolveContext& c, int num_eigenvalues, double stability_tolerance, PathState& st, Eigen::MatrixXd* vecs) {
  Eigen::VectorXd vals;
  st.stable = label_state(c, st.u, num_eigenvalues, stability_tolerance, vecs ? Modes::IfUnstable : Modes::None,
                          &vals, vecs);
  st.lowest_eigenvalues.assign(vals.data(), vals.data() + vals.size());
}

}  // namespace detail
}  // namespace oristudio
