#pragma once
// Factorization of the symmetric free-dof tangent K_ff, with the backend chosen by size.
//
// The tangent's sparsity pattern does not change along a path, so the symbolic analysis
// (fill-reducing ordering, elimination tree, supernodes) is done once and every Newton
// iteration only refactorizes numerically. Backends:
//   DenseLDLT       dense Cholesky (blocked LLT); pivoted LDLT when K is not positive definite.
//   SimplicialLDLT  Eigen's SimplicialLDLT with AMD ordering (no external dependency).
//   Cholmod         SuiteSparse CHOLMOD: supernodal LLT with CHOLMOD's ordering (AMD/METIS);
//                   K_ff is indefinite at unstable states, where LLT fails: the same matrix is
//                   then factorized by CHOLMOD's simplicial LDL' on the same ordering.
//                   Under Auto, the LDL' is MUMPS' instead from LinearSolverPolicy::mumps_min_dofs
//                   (when built with MUMPS).
//   Mumps           MUMPS (sequential): multifrontal LDL' with 1x1 and 2x2 pivots (BLAS-3
//                   fronts) for every matrix, definite or not.
//   Auto            SimplicialLDLT, CHOLMOD from cholmod_min_dofs (when built with CHOLMOD;
//                   indefinite matrices by MUMPS from mumps_min_dofs, when built with MUMPS);
//                   dense up to LinearSolverPolicy::dense_max_dofs (0 by default).
// Every factorization gives the inertia of the matrix (Sylvester's law): negative_pivots() is
// 0 after a successful LLT, the number of negative pivots of D after an LDL' (MUMPS counts a
// 2x2 pivot block by its eigenvalues); indefinite() is true when a pivot is <= 0.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <string>

namespace oristudio {

enum class LinearSolverKind { Auto, DenseLDLT, SimplicialLDLT, Cholmod, Mumps };

/// "auto", "dense", "simplicial", "cholmod", "mumps".
const char* to_string(LinearSolverKind kind);
/// Parses the names of to_string (also "dense-ldlt", "simplicial-ldlt", "eigen"). False if unknown.
bool parse_linear_solver(const std::string& name, LinearSolverKind* kind);
/// True when the core was built with SuiteSparse CHOLMOD.
bool cholmod_available();
/// True when the core was built with MUMPS (sequential).
bool mumps_available();

/// Sizes at which Auto switches backends (free dofs). Measured on 2 cores (docs/performance.md).
/// Dense LLT beats SimplicialLDLT only below about 60 dofs, where either takes microseconds,
/// so Auto does not use it by default (small models then reproduce earlier results bit for bit).
struct LinearSolverPolicy {
  int dense_max_dofs = 0;       ///< Auto: dense at or below this size
  int cholmod_min_dofs = 6000;  ///< Auto: CHOLMOD at or above this size (if available)
  /// Auto's CHOLMOD: indefinite matrices by MUMPS at or above this size (if available), else
  /// by CHOLMOD's simplicial LDL'.
  int mumps_min_dofs = 6000;
};

/// The backend Auto (or an explicit choice) resolves to for an n x n system. An explicit
/// Cholmod or Mumps not in the build resolves to SimplicialLDLT.
LinearSolverKind resolve_linear_solver(LinearSolverKind kind, int n, const LinearSolverPolicy& policy = {});

/// Accumulated cost of a solver's work (seconds of wall time).
struct LinearSolverStats {
  int analyses = 0;        ///< symbolic analyses (once per pattern)
  int factorizations = 0;  ///< numeric factorizations (every attempt, including LDL' fallbacks)
  int fallbacks = 0;       ///< LLT attempts that failed (not positive definite) and were redone as LDL'
  /// factorize() calls on indefinite matrices (a failed LLT and its LDL' count as one) and
  /// their share of factorization_seconds.
  int indefinite_factorizations = 0;
  double indefinite_seconds = 0;
  int solves = 0;
  double analysis_seconds = 0;
  double factorization_seconds = 0;
  double solve_seconds = 0;
  /// Floating-point operations of the successful numeric factorizations, as the backend counts
  /// them: CHOLMOD's Common::fl of the factor's analysis (exact column counts, no supernodal
  /// padding), MUMPS' RINFOG(3) (elimination), n^3/3 (dense LLT/LDLT); Eigen's simplicial LDLT
  /// is not counted (0). indefinite_flops: the share of indefinite matrices (their LDL').
  double factorization_flops = 0;
  double indefinite_flops = 0;
};

/// A factorization of a symmetric matrix whose pattern is analysed once and reused.
class SymmetricSolver {
 public:
  explicit SymmetricSolver(LinearSolverKind kind = LinearSolverKind::Auto, LinearSolverPolicy policy = {});
  ~SymmetricSolver();
  SymmetricSolver(SymmetricSolver&&) noexcept;
  SymmetricSolver& operator=(SymmetricSolver&&) noexcept;
  SymmetricSolver(const SymmetricSolver&) = delete;
  SymmetricSolver& operator=(const SymmetricSolver&) = delete;

  /// Factorizes A (square, symmetric, both triangles stored; the lower one is read). The
  /// symbolic analysis is redone only when the pattern (size, column pointers, row indices)
  /// differs from the previous call's.
  /// definite_only: the caller only needs a factorization when A is positive definite (a
  /// descent step); an LLT that fails then reports indefinite() without the LDL' fallback.
  /// Returns false when no usable factorization was obtained (singular, non-finite, or
  /// indefinite with definite_only).
  bool factorize(const Eigen::SparseMatrix<double>& A, bool definite_only = false);
  /// x = A^-1 b with the last successful factorization. False when x is not finite.
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  /// Some pivot of the last factorization is <= 0 (A is not positive definite).
  bool indefinite() const;
  /// The number of negative eigenvalues of the last factorized matrix, from its pivots
  /// (Sylvester's law of inertia): 0 after a successful LLT; -1 when unknown (a failed LLT
  /// with definite_only, a failed factorization).
  int negative_pivots() const;

  /// Requested kind (possibly Auto) and the backend used by the last factorize().
  LinearSolverKind requested() const;
  LinearSolverKind kind() const;
  /// Name of the last factorization: "dense-llt", "dense-ldlt", "simplicial-ldlt",
  /// "cholmod-supernodal-llt", "cholmod-simplicial-ldl", "mumps-ldlt" (empty before the first call).
  const std::string& backend() const;
  const LinearSolverStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace oristudio
