#pragma once
// What one solve shares across its Newton iterations, increments and stability labels: the
// assembly pattern (Assembler), the symbolic analysis of K_ff (SymmetricSolver) and the clock.
// Internal to the core (core/src/): the path methods, the Newton iteration and the bifurcation
// tracer build on it.
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "oristudio/boundary.h"
#include "linalg/linear_solver.h"
#include "model/model.h"
#include "path/solver.h"

namespace oristudio {
namespace detail {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct SolveContext {
  Assembler A;
  SymmetricSolver S;        ///< the tangent's factorization (Newton steps, predictors, labels)
  SymmetricSolver S_shift;  ///< shifted tangents of labels and shift-invert eigenvalues (own analysis)
  double size;              ///< structure_size() of the model: the length scale of tolerances
  int dense_eigen_max;      ///< stability labels: dense eigen-decompositions up to this many free dofs
  LinearSolverKind kind;
  double eigen_seconds = 0;
  /// Stability labels from the inertia of the factorization (stability.h, label()) instead of
  /// the eigenvalues of every state.
  bool inertia_labels = false;
  /// Inertia labels: a free-dof direction of negative curvature of the last unstable state (its
  /// Rayleigh quotient certifies the next state unstable without a factorization; empty: none).
  Eigen::VectorXd negative_direction;
  Clock::time_point start = Clock::now();
  SolveContext(const Model& m, const std::vector<int>& free, LinearSolverKind k, int threads, int dense_eigen)
      : A(m, free, threads), S(k), S_shift(k), size(structure_size(m)), dense_eigen_max(dense_eigen), kind(k) {}
  const std::vector<int>& free() const { return A.free_dofs(); }
  /// Factorizes the tangent of the last assembly with a Hessian (A.Kff()) into S, unless S
  /// already holds the factorization of that very tangent (then nothing is computed: the
  /// converged state's factorization serves its label and the next increment's predictor).
  /// Returns as SymmetricSolver::factorize.
  bool factorize_tangent(bool definite_only = false);
  /// S now holds the factorization of some other matrix (a shifted tangent).
  void tangent_factorization_lost() { factorized_ = -1; }
  /// Factorizations skipped by factorize_tangent because S held them already.
  int reused_factorizations() const { return reused_; }
  /// S holds the factorization of a tangent (possibly of an earlier iterate): chord steps.
  bool holds_tangent() const { return factorized_ >= 0 && factorized_ok_; }
  /// Where the time went so far (everything but newton_iterations).
  void report(PathTimings& t) const;
  /// Ends a path: its summary (termination, message, iterations) and timings.
  /// A completed path with `keep` hands A and S over to res.factorization (this context is done).
  void finish(PathResult& res, Termination termination, const std::string& message, int iterations, bool keep = false);

 private:
  long factorized_ = -1;  // A.hessian_evaluations() of the tangent S holds (-1: none)
  bool factorized_ok_ = false, factorized_definite_only_ = false;
  int reused_ = 0;
};

/// The checks every path method starts with: its options and the boundary conditions (Failed),
/// then the model (Infeasible). False with res->summary saying why.
template <class Options>
bool check_path_inputs(const Model& model, const BoundaryConditions& bc, const Options& opt, PathResult* res) {
  std::string err;
  if (!opt.IsValid(&err) || !bc.check(model.num_dofs(), &err)) {
    res->summary.termination = Termination::Failed;
    res->summary.message = err;
    return false;
  }
  if (!model.check(&err)) {
    res->summary.termination = Termination::Infeasible;
    res->summary.message = err;
    return false;
  }
  return true;
}

/// Energy, gradient (full) and residual (free dofs) at one state.
struct Eval {
  double E = 0;
  Eigen::VectorXd g;
  Eigen::VectorXd r;
  bool finite = true;
};

/// `hessian`: also assemble the tangent (speculatively: a full Newton step is usually accepted
/// and the next iteration then finds it ready).
Eval evaluate(SolveContext& c, const Eigen::VectorXd& u, bool hessian);

/// Solves K x = b with the context's factorization S of the matrix K (a shifted tangent: S then
/// no longer holds the tangent's); false if the factorization fails.
/// definite_only: a factorization is only wanted when K is positive definite.
bool factor_solve(SolveContext& c, const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  bool* indefinite = nullptr, bool definite_only = false);
/// Same with the tangent of the last assembly, A.Kff() (factorized once: factorize_tangent).
bool tangent_solve(SolveContext& c, const Eigen::VectorXd& b, Eigen::VectorXd& x, bool* indefinite = nullptr,
                   bool definite_only = false);

/// u with the prescribed dofs of bc at load factor t (value * t); the other entries kept.
void prescribe(const BoundaryConditions& bc, double t, Eigen::VectorXd& u);

/// Right-hand side -K_fp du_p of the tangent predictor K_ff du_f = -K_fp du_p from the converged
/// state `from` at load factor t0 to t1 (assembles the tangent at `from`, which stays in c.A).
Eigen::VectorXd predictor_rhs(SolveContext& c, const BoundaryConditions& bc, const Eigen::VectorXd& from, double t0,
                              double t1);

/// dE/d(displacement): the force along the prescribed displacement vector (0 without one), from
/// the gradient g (all dofs).
double prescribed_reaction(const BoundaryConditions& bc, const Eigen::VectorXd& g);

/// A displacement-controlled state at st.u and st.load_factor: its energy, reaction and
/// displacement (load factor * |prescribed|).
void fill_displacement_state(SolveContext& c, const BoundaryConditions& bc, PathState& st);

/// Round-off floor of the residual norm at u: kRoundoffFloor * eps * max|K_ii| * max|X0 + u| *
/// sqrt(free dofs). A bar's force is its stiffness times a length difference of coordinates of
/// size |X|, known to eps |X|; summed over the free dofs this is where |r| stagnates, however
/// many iterations (measured on the Miura sheets 5x5..40x40, docs/solver.md). A residual below
/// it is zero to round-off: the state is converged whatever its last correction.
double residual_floor(const SolveContext& c, const Eigen::VectorXd& u, double kmax);
constexpr double kRoundoffFloor = 4;

/// Adds the free-dof vector x (c.free() order) times `scale` to the full vector u.
void add_free(const std::vector<int>& free, const Eigen::VectorXd& x, double scale, Eigen::VectorXd& u);

}  // namespace detail
}  // namespace oristudio
