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
#include "oristudio/linear_solver.h"
#include "oristudio/model.h"
#include "oristudio/solver.h"

namespace oristudio {
namespace detail {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct SolveContext {
  Assembler A;
  SymmetricSolver S;
  double size;           ///< structure_size() of the model: the length scale of tolerances
  int dense_eigen_max;   ///< stability labels: dense eigen-decompositions up to this many free dofs
  LinearSolverKind kind;
  double eigen_seconds = 0;
  Clock::time_point start = Clock::now();
  SolveContext(const Model& m, const std::vector<int>& free, LinearSolverKind k, int threads, int dense_eigen)
      : A(m, free, threads), S(k), size(structure_size(m)), dense_eigen_max(dense_eigen), kind(k) {}
  const std::vector<int>& free() const { return A.free_dofs(); }
  /// Where the time went so far (everything but newton_iterations).
  void report(PathTimings& t) const;
  /// Ends a path: its summary (termination, message, iterations) and timings.
  void finish(PathResult& res, Termination termination, const std::string& message, int iterations) const {
    res.summary.termination = termination;
    res.summary.message = message;
    res.summary.iterations = iterations;
    report(res.timings);
    res.timings.newton_iterations = iterations;
  }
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

/// Solves K x = b with the context's factorization; false if the factorization fails.
/// definite_only: a factorization is only wanted when K is positive definite.
bool factor_solve(SymmetricSolver& S, const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b,
                  Eigen::VectorXd& x, bool* indefinite = nullptr, bool definite_only = false);

/// u with the prescribed dofs of bc at load factor t (value * t); the other entries kept.
void prescribe(const BoundaryConditions& bc, double t, Eigen::VectorXd& u);

/// Right-hand side -K_fp du_p of the tangent predictor K_ff du_f = -K_fp du_p from the converged
/// state `from` at load factor t0 to t1 (assembles the tangent at `from`, which stays in c.A).
Eigen::VectorXd predictor_rhs(SolveContext& c, const BoundaryConditions& bc, const Eigen::VectorXd& from,
                              double t0, double t1);

/// dE/d(displacement): the force along the prescribed displacement vector (0 without one), from
/// the gradient g (all dofs).
double prescribed_reaction(const BoundaryConditions& bc, const Eigen::VectorXd& g);

/// A displacement-controlled state at st.u and st.load_factor: its energy, reaction and
/// displacement (load factor * |prescribed|).
void fill_displacement_state(SolveContext& c, const BoundaryConditions& bc, PathState& st);

/// Adds the free-dof vector x (c.free() order) times `scale` to the full vector u.
void add_free(const std::vector<int>& free, const Eigen::VectorXd& x, double scale, Eigen::VectorXd& u);

}  // namespace detail
}  // namespace oristudio
