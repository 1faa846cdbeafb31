#pragma once
// Equilibrium of a Model under BoundaryConditions: Newton on the free dofs (with line search and
// step cutting), the displacement-controlled and the load-controlled (MGDCM) path, and the
// stability of each converged state. How the parts fit together: docs/solver.md.
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "oristudio/boundary.h"
#include "linalg/linear_solver.h"
#include "model/model.h"
#include "path/path_options.h"
#include "path/path_method.h"
#include "base/summary.h"

namespace oristudio {

/// One converged (or last attempted) equilibrium state along a path.
struct PathState {
  int step = 0;             ///< 0 = undeformed
  double load_factor = 0;   ///< t in [0,1] for displacement control, lambda for load control
  double displacement = 0;  ///< t * |prescribed| (displacement control) or monitored dof
  double reaction = 0;      ///< dE/d(displacement): force along the imposed displacement
  EnergySplit energy;
  int newton_iterations = 0;
  std::vector<double> lowest_eigenvalues;  ///< of the free-dof tangent, ascending (if computed)
  bool stable = true;                      ///< by the stability rule (docs/solver.md), if computed
  /// Inertia labels: the number of negative eigenvalues of the free-dof tangent, from its
  /// factorization (-1: not known, e.g. eigenvalue labels).
  int negative_eigenvalues = -1;
  Eigen::VectorXd u;  ///< full displacement vector
};

/// An event along the path: a branch switch (stable tracking) or a critical point.
struct PathEvent {
  int step = 0;
  std::string kind;  ///< "branch-switch", "critical-point"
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

/// Where the time of a solve went (wall clock, seconds). The parts do not overlap; what is
/// left of total_seconds is bookkeeping (vectors, line-search updates, copies of states).
struct PathTimings {
  double total_seconds = 0;
  double assembly_seconds = 0;        ///< element loops: energies, forces and tangents
  double analysis_seconds = 0;        ///< symbolic analyses of K_ff (once per pattern)
  double factorization_seconds = 0;   ///< numeric factorizations for Newton steps and predictors
  double solve_seconds = 0;           ///< their triangular solves
  double eigen_seconds = 0;           ///< stability labels (inertia checks, eigen-decompositions, shift-invert)
  int newton_iterations = 0;          ///< tangent solves of Newton / MGDCM iterations
  long assemblies = 0;                ///< element loops run (the rest were re-used states)
  long tangent_assemblies = 0;        ///< of which with the tangent stiffness
  int factorizations = 0;             ///< numeric factorizations (incl. LDL' fallbacks, shifts)
  int fallbacks = 0;                  ///< LLT attempts redone as LDL' (indefinite K_ff)
  int indefinite_factorizations = 0;  ///< of the factorizations, those of indefinite matrices
  double indefinite_seconds = 0;      ///< their share of factorization_seconds
  int reused_factorizations = 0;      ///< factorizations not redone: the tangent's was at hand
  /// Floating-point operations of factorizations / of indefinite ones (LinearSolverStats).
  double factorization_flops = 0, indefinite_flops = 0;
  /// Factorizations of shifted tangents for stability labels and shift-invert eigenvalues
  /// (part of eigen_seconds, not of factorizations).
  int label_factorizations = 0;
  int threads = 1;  ///< element-loop threads used
  int free_dofs = 0;
  long tangent_nonzeros = 0;  ///< stored entries of K_ff
  std::string linear_solver;  ///< backend of the last factorization
};

/// What a completed path leaves for the adjoint (design/adjoint.h; PathOptions::keep_factorization): the assembly
/// pattern of K_ff (bound to the path's model), the solver with its symbolic analysis and, if
/// holds_factorization, the last factorization of the path, of the tangent at its last Newton
/// iterate or at the final state (not necessarily at the state an adjoint term refers to).
struct PathFactorization {
  std::unique_ptr<Assembler> assembler;
  SymmetricSolver solver;
  bool holds_factorization = false;
};

struct PathResult {
  std::vector<PathState> states;  ///< states[0] is the undeformed state
  std::vector<PathEvent> events;
  Summary summary;
  std::vector<int> free_dofs;
  PathTimings timings;
  /// With PathOptions::keep_factorization, on a completed path: bound to the model the path was
  /// solved on (valid while that model lives where it was); else null.
  std::shared_ptr<PathFactorization> factorization;
};

/// Solves R_free(u) = 0 by Newton from the initial guess u (prescribed/fixed entries of u are
/// kept as given). On return u holds the last iterate. K_ff is factorized as LinearSolverKind::Auto
/// chooses, the element loops use the automatic number of threads.
Summary solve_equilibrium(const Model& model, const BoundaryConditions& bc, const std::vector<int>& free_dofs,
                          Eigen::VectorXd& u, const NewtonOptions& options);
/// Same, reporting where the time went.
Summary solve_equilibrium(const Model& model, const BoundaryConditions& bc, const std::vector<int>& free_dofs,
                          Eigen::VectorXd& u, const NewtonOptions& options, PathTimings* timings);

/// Follows the displacement-controlled path t = 0 .. 1 in `options.increments` equal steps
/// (cut adaptively on failure). Every accepted state is recorded.
PathResult solve_displacement_path(const Model& model, const BoundaryConditions& bc, const PathOptions& options);

/// Follows the equilibrium path under the load lambda * F (bc.loads) with MGDCM.
/// States record load_factor = lambda, displacement = u[monitored dof], reaction = lambda |F|.
PathResult solve_load_path(const Model& model, const BoundaryConditions& bc, const LoadPathOptions& options);

/// Runs the path method registered under options.control (path_method.h): "displacement" is
/// solve_displacement_path; "load" is solve_load_path with the shared settings of `options`
/// (PathCommonOptions: stability, linear solver, threads, progress) and the MGDCM settings
/// options.load. An unknown name: summary Failed, naming the registered methods.
PathResult solve_path(const Model& model, const BoundaryConditions& bc, const PathOptions& options);

/// Lowest `count` eigenvalues (ascending) and their eigenvectors (columns, free dofs) of the
/// free-dof tangent at u. Dense for small systems, shift-invert Lanczos for large ones.
void lowest_eigenpairs(const Model& model, const std::vector<int>& free_dofs, const Eigen::VectorXd& u, int count,
                       Eigen::VectorXd* values, Eigen::MatrixXd* vectors);

/// Same for a given free-dof tangent Kff (symmetric, both triangles; e.g. Assembler::Kff()):
/// all eigenvalues of the dense matrix up to dense_max_dofs, else shift-invert Lanczos
/// (Spectra) around a shift just below zero, factorized by `solver` (linear_solver.h).
void lowest_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values,
                       Eigen::MatrixXd* vectors, int dense_max_dofs = 400,
                       LinearSolverKind solver = LinearSolverKind::Auto);

/// Free-dof submatrix of a full sparse matrix (rows and columns restricted to `free_dofs`).
Eigen::SparseMatrix<double> restrict_to(const Eigen::SparseMatrix<double>& K, const std::vector<int>& free_dofs);

/// Entries `idx` of a full vector v (size num_dofs) as a vector of size idx.size().
Eigen::VectorXd gather(const Eigen::VectorXd& v, const std::vector<int>& idx);

/// Length scale of a model: the largest extent of its undeformed nodes along a coordinate axis
/// (1 for a structure of no extent). Tolerances on displacements are relative to it.
double structure_size(const Model& m);

}  // namespace oristudio
