#pragma once
// Equilibrium of a Model under BoundaryConditions: Newton on the free dofs (with line search and
// step cutting), the displacement-controlled and the load-controlled (MGDCM) path, and the
// stability of each converged state. How the parts fit together: docs/solver.md.
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "oristudio/boundary.h"
#include "oristudio/linear_solver.h"
#include "oristudio/model.h"
#include "oristudio/path_method.h"
#include "oristudio/summary.h"

namespace oristudio {

/// Default size (free dofs) up to which stability labels use dense eigen-decompositions.
constexpr int kDenseEigenMaxDofs = 400;

struct NewtonOptions {
  int max_iterations = 50;
  /// Converged when |R_free| <= residual_tolerance * force scale (the reactions at the held
  /// dofs, or max|K_ii| * size when they vanish) and the last correction
  /// |du| <= correction_tolerance * max(size, |u|) (size: structure_size()).
  double residual_tolerance = 1e-9;
  double correction_tolerance = 1e-9;
  /// Backtracking line search on the energy (Armijo) when a full step increases it.
  bool line_search = true;
  int max_line_search = 30;
  bool IsValid(std::string* error) const;
  /// Factorization of K_ff (linear_solver.h); Auto chooses by the number of free dofs.
  LinearSolverKind linear_solver = LinearSolverKind::Auto;
  /// Threads of the element loops: 0 = automatic (a second thread only for large models),
  /// 1 = serial, N = at most N.
  int threads = 0;
};

/// One converged (or last attempted) equilibrium state along a path.
struct PathState {
  int step = 0;              ///< 0 = undeformed
  double load_factor = 0;    ///< t in [0,1] for displacement control, lambda for load control
  double displacement = 0;   ///< t * |prescribed| (displacement control) or monitored dof
  double reaction = 0;       ///< dE/d(displacement): force along the imposed displacement
  EnergySplit energy;
  int newton_iterations = 0;
  std::vector<double> lowest_eigenvalues;  ///< of the free-dof tangent, ascending (if computed)
  bool stable = true;                      ///< by the stability rule (docs/solver.md), if computed
  Eigen::VectorXd u;                       ///< full displacement vector
};

/// An event along the path: a branch switch (stable tracking) or a critical point.
struct PathEvent {
  int step = 0;
  std::string kind;          ///< "branch-switch", "critical-point"
  double displacement = 0;
  double energy_before = 0, energy_after = 0;
  std::string message;
  /// Critical points: where the lowest eigenvalue of K_ff crosses zero. `load_factor` and
  /// `displacement` are interpolated between the two increments, or, when `refined`, located by
  /// re-solving inside the bracket (PathOptions::refine_critical_points); `energy_at` and
  /// `eigenvalue_at` are those of the nearest re-solved state (0 if not refined).
  double load_factor = 0;
  bool refined = false;
  double energy_at = 0, eigenvalue_at = 0;
};

/// Where a path solve is, reported after every converged increment (for progress displays).
struct PathProgress {
  int step = 0;              ///< increments converged so far
  double load_factor = 0;    ///< t (displacement control) or lambda (load control)
  double fraction = 0;       ///< of the path done, in [0, 1] (load control: the nearest stop limit)
  double seconds = 0;        ///< wall time since the solve started
  /// Seconds left at the pace so far (NaN before the first increment).
  double seconds_left() const { return fraction > 0 ? seconds * (1 - fraction) / fraction : std::nan(""); }
};
using PathProgressCallback = std::function<void(const PathProgress&)>;

/// Load control with MGDCM path following (modified generalized displacement control, MERLIN's
/// algorithm): passes limit points and snap-backs of the load-displacement curve.
struct LoadPathOptions {
  int max_increments = 100;
  double initial_load_factor = 0.05;   ///< b_lambda: load factor of the first increment
  /// Converged when |du| <= correction_tolerance * size and |R| <= residual_tolerance * load scale.
  double correction_tolerance = 1e-9;
  double residual_tolerance = 1e-8;
  int max_iterations = 50;
  /// MERLIN's adaptive step: more than `slow_iterations` halves b_lambda and redoes the
  /// increment, fewer than `fast_iterations` grows it by `growth`.
  int slow_iterations = 15;
  int fast_iterations = 3;
  double growth = 1.5;
  int max_cuts = 20;
  /// Stop once the load factor or |monitored displacement| reaches these (<= 0: no limit).
  double max_load_factor = 0;
  double max_displacement = 0;
  int monitored_dof = -1;              ///< dof reported as `displacement`; -1: largest |F| entry
  bool stability = true;
  int num_eigenvalues = 3;
  double stability_tolerance = 1e-9;
  /// Locate each critical point inside its increment: the increment is redone with its load
  /// step scaled by s in (0, 1) (false position / bisection on s, to 1e-6); off: linear
  /// interpolation of the lowest eigenvalue between the increments.
  bool refine_critical_points = true;
  bool IsValid(std::string* error) const;
  /// Factorization of K_ff and element-loop threads, as in NewtonOptions.
  LinearSolverKind linear_solver = LinearSolverKind::Auto;
  int threads = 0;
  /// Stability labels: all eigenvalues of the dense K_ff up to this many free dofs,
  /// shift-invert Lanczos (Spectra) on the sparse factorization above.
  int dense_eigen_max_dofs = kDenseEigenMaxDofs;
  /// Called after every converged increment; may be empty.
  PathProgressCallback progress;
};

struct PathOptions {
  PathControl control = PathControl::Displacement;
  LoadPathOptions load;  ///< used when control == Load
  int increments = 20;
  NewtonOptions newton;
  /// Adaptive step cutting: on a failed increment, halve the step, at most this many times.
  int max_cuts = 12;
  /// Compute the lowest eigenvalues of the free-dof tangent at every converged state.
  bool stability = true;
  int num_eigenvalues = 3;
  /// Tolerance of the stability rule (docs/solver.md: stable when
  /// lambda_min >= -stability_tolerance * max_i |K_ii|).
  double stability_tolerance = 1e-9;
  /// Stable tracking: when a converged state is unstable, perturb along the unstable
  /// eigenvector and re-converge to the nearby stable equilibrium (a branch switch).
  bool stable_tracking = true;
  double perturbation = 1e-3;  ///< relative size of the perturbation along the eigenvector
  /// Locate each critical point between increments by re-solving inside the bracket (false
  /// position on the load factor) until the bracket is below critical_point_tolerance times the
  /// nominal increment; off: linear interpolation of the lowest eigenvalue.
  bool refine_critical_points = true;
  double critical_point_tolerance = 1e-6;
  bool IsValid(std::string* error) const;
  /// Stability labels: dense eigenvalues up to this many free dofs, shift-invert Lanczos above.
  /// (The linear solver and the threads are newton.linear_solver and newton.threads.)
  int dense_eigen_max_dofs = kDenseEigenMaxDofs;
  /// Called after every converged increment; may be empty (load control uses this one too).
  PathProgressCallback progress;
};

/// Where the time of a solve went (wall clock, seconds). The parts do not overlap; what is
/// left of total_seconds is bookkeeping (vectors, line-search updates, copies of states).
struct PathTimings {
  double total_seconds = 0;
  double assembly_seconds = 0;       ///< element loops: energies, forces and tangents
  double analysis_seconds = 0;       ///< symbolic analyses of K_ff (once per pattern)
  double factorization_seconds = 0;  ///< numeric factorizations for Newton steps and predictors
  double solve_seconds = 0;          ///< their triangular solves
  double eigen_seconds = 0;          ///< stability labels (eigen-decompositions, shift-invert)
  int newton_iterations = 0;         ///< tangent solves of Newton / MGDCM iterations
  long assemblies = 0;               ///< element loops run (the rest were re-used states)
  long tangent_assemblies = 0;       ///< of which with the tangent stiffness
  int factorizations = 0;            ///< numeric factorizations (incl. LDL' fallbacks, shifts)
  int fallbacks = 0;                 ///< LLT attempts redone as LDL' (indefinite K_ff)
  int threads = 1;                   ///< element-loop threads used
  int free_dofs = 0;
  long tangent_nonzeros = 0;         ///< stored entries of K_ff
  std::string linear_solver;         ///< backend of the last factorization
};

struct PathResult {
  std::vector<PathState> states;  ///< states[0] is the undeformed state
  std::vector<PathEvent> events;
  Summary summary;
  std::vector<int> free_dofs;
  PathTimings timings;
};

/// Solves R_free(u) = 0 by Newton from the initial guess u (prescribed/fixed entries of u are
/// kept as given). On return u holds the last iterate.
Summary solve_equilibrium(const Model& model, const BoundaryConditions& bc,
                          const std::vector<int>& free_dofs, Eigen::VectorXd& u,
                          const NewtonOptions& options);
/// Same, reporting where the time went.
Summary solve_equilibrium(const Model& model, const BoundaryConditions& bc,
                          const std::vector<int>& free_dofs, Eigen::VectorXd& u,
                          const NewtonOptions& options, PathTimings* timings);

/// Follows the displacement-controlled path t = 0 .. 1 in `options.increments` equal steps
/// (cut adaptively on failure). Every accepted state is recorded.
PathResult solve_displacement_path(const Model& model, const BoundaryConditions& bc,
                                   const PathOptions& options);

/// Follows the equilibrium path under the load lambda * F (bc.loads) with MGDCM.
/// States record load_factor = lambda, displacement = u[monitored dof], reaction = lambda |F|.
PathResult solve_load_path(const Model& model, const BoundaryConditions& bc, const LoadPathOptions& options);

/// Runs the path method registered under options.control (path_method.h): "displacement" is
/// solve_displacement_path; "load" is solve_load_path with options.load, whose stability
/// settings, linear solver, threads and progress callback follow the path's. An unknown name:
/// summary Failed, naming the registered methods.
PathResult solve_path(const Model& model, const BoundaryConditions& bc, const PathOptions& options);

/// Lowest `count` eigenvalues (ascending) and their eigenvectors (columns, free dofs) of the
/// free-dof tangent at u. Dense for small systems, shift-invert Lanczos for large ones.
void lowest_eigenpairs(const Model& model, const std::vector<int>& free_dofs,
                       const Eigen::VectorXd& u, int count, Eigen::VectorXd* values,
                       Eigen::MatrixXd* vectors);

/// Same for a given free-dof tangent Kff (symmetric, both triangles; e.g. Assembler::Kff()):
/// all eigenvalues of the dense matrix up to dense_max_dofs, else shift-invert Lanczos
/// (Spectra) around a shift just below zero, factorized by `solver` (linear_solver.h).
void lowest_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values,
                       Eigen::MatrixXd* vectors, int dense_max_dofs = 400,
                       LinearSolverKind solver = LinearSolverKind::Auto);

/// Free-dof submatrix of a full sparse matrix (rows and columns restricted to `free_dofs`).
Eigen::SparseMatrix<double> restrict_to(const Eigen::SparseMatrix<double>& K,
                                        const std::vector<int>& free_dofs);

/// Entries `idx` of a full vector v (size num_dofs) as a vector of size idx.size().
Eigen::VectorXd gather(const Eigen::VectorXd& v, const std::vector<int>& idx);

/// Length scale of a model: the largest extent of its undeformed nodes along a coordinate axis
/// (1 for a structure of no extent). Tolerances on displacements are relative to it.
double structure_size(const Model& m);

}  // namespace oristudio
