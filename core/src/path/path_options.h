#pragma once
// Options of the path solvers (solver.h): Newton, the displacement-controlled path, MGDCM load
// control, and what both path controls share. Every option is declared once in Declared()
// (options.h), which IsValid(), the workflow loader, the key reference and summary.json use.
#include <cmath>
#include <functional>
#include <string>

#include "linalg/linear_solver.h"
#include "base/options.h"
#include "path/path_method.h"

namespace oristudio {

/// Default size (free dofs) up to which stability labels use dense eigen-decompositions.
constexpr int kDenseEigenMaxDofs = 400;

/// Where a path solve is, reported after every converged increment (for progress displays).
struct PathProgress {
  int step = 0;            ///< increments converged so far
  double load_factor = 0;  ///< t (displacement control) or lambda (load control)
  double fraction = 0;     ///< of the path done, in [0, 1] (load control: the nearest stop limit)
  double seconds = 0;      ///< wall time since the solve started
  /// Seconds left at the pace so far (NaN before the first increment).
  double seconds_left() const { return fraction > 0 ? seconds * (1 - fraction) / fraction : std::nan(""); }
};
using PathProgressCallback = std::function<void(const PathProgress&)>;

/// How stability labels are computed (the rule: docs/solver.md, "Stability").
enum class StabilityLabels {
  Auto,         ///< Eigenvalues up to dense_eigen_max_dofs free dofs, Inertia above
  Eigenvalues,  ///< the lowest num_eigenvalues eigenvalues of every labelled state
  /// The inertia of the tangent's factorization, which the path needs anyway (Sylvester's
  /// law); eigenvalues only where a number or a mode is needed: at the two ends of a critical
  /// point being located, and at an unstable state whose mode stable tracking follows.
  Inertia
};
/// "auto", "eigenvalues", "inertia".
const char* to_string(StabilityLabels labels);
/// Parses the names of to_string. False if unknown.
bool parse_stability_labels(const std::string& name, StabilityLabels* labels);

/// Ways of spending fewer factorizations along a path (docs/solver.md, "Fewer
/// factorizations"). Each falls back to full Newton where it does not pay, and each changes the
/// converged states only within the Newton tolerances; all are off by default, so that the
/// reference workflows (MERLIN, the paper) reproduce their figures bit for bit. Not workflow
/// keys (core only), hence not declared; IsValid() checks reuse_below.
struct NewtonAcceleration {
  /// Stop once the residual has converged and the correction predicted for the next iteration,
  /// |du_k|^2 / |du_(k-1)| (quadratic convergence), is below the correction tolerance: the last
  /// factorization of an increment is not done.
  bool predicted_stop = false;
  /// Re-use the last factorization (chord steps) while |du| < reuse_below * length scale, as
  /// long as each chord step contracts the correction by at least half; 0: off. Range [0, 1).
  double reuse_below = 0;
  /// Start each increment from the secant through the last two converged states (scaled to
  /// the step) instead of the tangent predictor, when its residual is the smaller.
  bool secant_predictor = false;

  static const OptionSpecList<NewtonAcceleration>& Declared();
  bool IsValid(std::string* error) const;
};

/// Newton on the free dofs of one equilibrium (displacement control, released states).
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
  /// Fewer factorizations (off by default: docs/solver.md, "Fewer factorizations").
  NewtonAcceleration acceleration;

  static const OptionSpecList<NewtonOptions>& Declared();
  /// Checks every declared option; false with "key: why".
  bool IsValid(std::string* error) const;
};

/// What both path controls share: stability labels, critical points, the factorization of K_ff,
/// the element-loop threads and the progress callback.
struct PathCommonOptions {
  /// Compute the lowest eigenvalues of the free-dof tangent at every converged state.
  bool stability = true;
  int num_eigenvalues = 3;
  /// Tolerance of the stability rule (docs/solver.md: stable when
  /// lambda_min >= -stability_tolerance * max_i |K_ii|).
  double stability_tolerance = 1e-9;
  /// Locate each critical point inside its increment by re-solving there (displacement control:
  /// false position on the load factor; load control: the load step scaled by s in (0, 1));
  /// off: linear interpolation of the lowest eigenvalue between the increments.
  bool refine_critical_points = true;
  /// Stability labels: all eigenvalues of the dense K_ff up to this many free dofs, shift-invert
  /// Lanczos (Spectra) on the sparse factorization above.
  int dense_eigen_max_dofs = kDenseEigenMaxDofs;
  /// Labels by eigenvalues or by the inertia of the factorization (Auto: by size).
  StabilityLabels labels = StabilityLabels::Auto;
  /// Factorization of K_ff (linear_solver.h); Auto chooses by the number of free dofs.
  LinearSolverKind linear_solver = LinearSolverKind::Auto;
  /// Threads of the element loops: 0 = automatic (a second thread only for large models),
  /// 1 = serial, N = at most N.
  int threads = 0;
  /// Called after every converged increment; may be empty. (Not an option: not declared.)
  PathProgressCallback progress;
  /// A completed path hands its assembly pattern, symbolic analysis and last factorization of
  /// K_ff to PathResult::factorization, for the adjoint (adjoint.h) to start from. (Not an
  /// option: evaluate_design sets it.)
  bool keep_factorization = false;

  static const OptionSpecList<PathCommonOptions>& Declared();
};

/// MGDCM settings of load control (modified generalized displacement control, MERLIN's
/// algorithm): passes limit points and snap-backs of the load-displacement curve.
struct LoadControlOptions {
  int max_increments = 100;
  double initial_load_factor = 0.05;  ///< b_lambda: load factor of the first increment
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
  /// Stop once the load factor or |monitored displacement| reaches these (0: no limit).
  double max_load_factor = 0;
  double max_displacement = 0;
  /// Dof reported as `displacement`; -1: the largest |F| entry. (Not declared: a workflow names
  /// a node and a component, analysis.load.monitor, which the studio turns into this dof.)
  int monitored_dof = -1;
  /// Fewer factorizations (off by default: docs/solver.md, "Fewer factorizations").
  NewtonAcceleration acceleration;

  static const OptionSpecList<LoadControlOptions>& Declared();
};

/// Everything solve_load_path() needs.
struct LoadPathOptions : PathCommonOptions, LoadControlOptions {
  static const OptionSpecList<LoadPathOptions>& Declared();
  bool IsValid(std::string* error) const;
};

/// A path: its control (a registered path method, path_method.h), the settings every method
/// shares (the base), and each built-in method's own.
struct PathOptions : PathCommonOptions {
  PathControl control = PathControl::Displacement;
  LoadControlOptions load;  ///< used when control == Load
  int increments = 20;
  NewtonOptions newton;
  /// Adaptive step cutting: on a failed increment, halve the step, at most this many times.
  int max_cuts = 12;
  /// Stable tracking: when a converged state is unstable, perturb along the unstable
  /// eigenvector and re-converge to the nearby stable equilibrium (a branch switch).
  bool stable_tracking = true;
  double perturbation = 1e-3;  ///< relative size of the perturbation along the eigenvector
  /// Critical points are located (refine_critical_points) until the bracket is below this times
  /// the nominal increment.
  double critical_point_tolerance = 1e-6;

  static const OptionSpecList<PathOptions>& Declared();
  bool IsValid(std::string* error) const;
};

}  // namespace oristudio
