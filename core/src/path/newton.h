#pragma once
// The Newton iteration with backtracking line search that every equilibrium solve of the core
// runs: solve_equilibrium, the increments of the displacement path, stable tracking, the
// bistability verdict and the bifurcation tracer (plain and deflated). Internal (core/src/).
//
// One iteration at u: evaluate the residual r of the free dofs and the tangent K_ff; stop when
//   |r| <= residual_tolerance * force scale  and  the last correction <= correction_tolerance * L
// (force scale: the reactions at the constrained dofs, or max|K_ii| * size when they vanish; L
// the structure size, or max(size, |u|) with correction_relative_to_state); else a step du
// (NewtonStep::solve), tried at lengths 1, 1/2, 1/4, ... until NewtonStep::accept takes one (on
// its merit: the residual norm, the energy, the deflated residual). When no length is accepted
// the longest finite one is taken (Newton's basin is not monotone in any merit); none: Diverged.
#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "path/solver.h"
#include "path/solve_context.h"

namespace oristudio {
namespace detail {

/// The iterate a step starts from.
struct NewtonIterate {
  double E = 0;
  Eigen::VectorXd g;                                           ///< gradient, all dofs
  Eigen::VectorXd r;                                           ///< residual of the free dofs
  double rn = 0;                                               ///< |r|
  double scale = 0;                                            ///< force scale of the relative residual
  double kdiag = 0;                                            ///< max |K_ii| of the free-dof tangent
  bool converged_residual = false;                             ///< |r| already meets the residual tolerance
  double length = 1;                                           ///< length scale of the correction test
  double last_step = std::numeric_limits<double>::infinity();  ///< |du| of the last two steps taken
  double prev_step = std::numeric_limits<double>::infinity();
};

/// What a kind of Newton iteration decides: its step and which trial steps it accepts.
class NewtonStep {
 public:
  virtual ~NewtonStep() = default;
  /// The correction du of the free dofs at the iterate u; the tangent there is c.A.Kff(). False:
  /// no step (`why` says so).
  virtual bool solve(SolveContext& c, const Eigen::VectorXd& u, const NewtonIterate& at, Eigen::VectorXd& du,
                     std::string* why) = 0;
  /// The merit the line search decreases, at the trial state x (finite energy and forces:
  /// `trial`). A trial of non-finite merit counts as a non-finite state.
  virtual double merit(const Eval& trial, const Eigen::VectorXd& x) = 0;
  /// Whether the line search takes the trial u + alpha du of merit `merit`.
  virtual bool accept(const NewtonIterate& at, double merit, double alpha, const Eigen::VectorXd& du) = 0;
};

struct NewtonSettings {
  int max_iterations = 50;
  double residual_tolerance = 1e-9;
  double correction_tolerance = 1e-9;
  /// Step lengths tried per iteration (1: the full step only).
  int line_search_trials = 31;
  /// Corrections relative to max(size, |u|) instead of the structure size.
  bool correction_relative_to_state = true;
  /// The iteration fails when an iterate is farther than this from the initial guess (free dofs).
  double max_distance = std::numeric_limits<double>::infinity();
  /// NewtonAcceleration::predicted_stop.
  bool predicted_stop = false;
  /// A residual at its round-off floor (residual_floor) converges whatever the last correction.
  bool roundoff_floor = true;
};

/// The correction test of a Newton iteration: the last correction is below `limit`, or (with
/// `predicted`) the next one predicted from the last two, last^2 / prev (the observed
/// contraction applied once more), is, while the corrections contract at least by half.
bool correction_converged(double last, double prev, double limit, bool predicted);

/// Runs the iteration from u (prescribed and fixed entries kept); u holds the last iterate.
Summary newton_iterate(SolveContext& c, Eigen::VectorXd& u, const NewtonSettings& settings, NewtonStep& step);

/// The path's Newton: on the residual norm (any equilibrium) or, with `descent`, a shifted
/// Newton with an energy line search that only goes downhill (only stable equilibria attract;
/// used to leave an unstable equilibrium for a stable one).
Summary newton_solve(SolveContext& c, Eigen::VectorXd& u, const NewtonOptions& opt, bool descent);

/// Same on a context of its own (LinearSolverKind::Auto, automatic threads).
Summary newton(const Model& model, const std::vector<int>& free, Eigen::VectorXd& u, const NewtonOptions& opt,
               bool descent);

}  // namespace detail
}  // namespace oristudio
