#pragma once
// MUMPS (sequential) multifrontal LDL' of a symmetric, possibly indefinite matrix, with the
// inertia MUMPS reports (INFOG(12): negative pivots, 2x2 pivots counted by Sylvester's law).
// Internal to the core (core/src/), used by SymmetricSolver when the core is built with MUMPS
// (ORISTUDIO_HAVE_MUMPS); the symbolic analysis (ordering, assembly tree) is done once per
// pattern, each factorization is numeric only, on BLAS-3 frontal kernels.
#include <Eigen/Sparse>
#include <memory>
#include <string>

namespace oristudio {
namespace detail {

class MumpsLdlt {
 public:
  MumpsLdlt();
  ~MumpsLdlt();
  MumpsLdlt(const MumpsLdlt&) = delete;
  MumpsLdlt& operator=(const MumpsLdlt&) = delete;

  /// Symbolic analysis of the lower triangle of A (compressed, both triangles stored). False
  /// when MUMPS refuses (the message in error()).
  bool analyze(const Eigen::SparseMatrix<double>& A);
  /// Numeric LDL' of A (same pattern as the analysis). False when A is numerically singular
  /// or MUMPS fails (memory is enlarged and the factorization retried once).
  bool factorize(const Eigen::SparseMatrix<double>& A);
  /// Negative pivots of the last factorization (INFOG(12)): the number of negative
  /// eigenvalues of A.
  int negative_pivots() const { return negative_; }
  /// Floating-point operations of the last factorization's elimination (RINFOG(3)).
  double flops() const { return flops_; }
  /// x = A^-1 b with the last factorization.
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  const std::string& error() const { return error_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int negative_ = -1;
  double flops_ = 0;
  std::string error_;
};

}  // namespace detail
}  // namespace oristudio
