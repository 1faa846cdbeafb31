#pragma once
// Bifurcation diagrams of small scenes: every equilibrium branch versus the imposed
// displacement, unstable branches included, by deflated continuation (Farrell, Birkisson &
// Funke, SIAM J. Sci. Comput. 37(4), 2015).
//
// The imposed displacement follows the same parametrisation as solve_displacement_path():
// prescribed dofs are at t * value, t = k / steps, k = 0 .. steps, and the reported
// "displacement" is t * |prescribed|. At every step:
//  1. continuation: each live branch is continued by Newton from its previous point (tangent
//     predictor), deflated against the solutions already claimed at this step, so two branches
//     never collapse onto one; a branch whose Newton fails or jumps ends there (a limit point:
//     natural-parameter continuation does not turn folds);
//  2. search: deflated Newton from several initial guesses (the previous step's solutions, and
//     every solution of this step perturbed along its lowest eigenvectors by +/- each relative
//     amplitude in `perturbations`), deflated against every solution known at this step. A root
//     of the deflated system is a new solution: it starts a new branch, which is also continued
//     backwards (towards smaller t) until it meets a known solution (a bifurcation point: the
//     branch is joined to it) or its Newton fails (a fold).
// Deflation: the residual R(u) of the free dofs is replaced by M(u) R(u) with
//   M(u) = prod_k ( 1 / (|u - u_k| / size)^p + shift ),
// over the known solutions u_k (free dofs, size = the structure's bounding size). The Newton
// step of the deflated system is a scalar multiple of the plain Newton step (Farrell et al.,
// eq. 3.3), so each iteration costs one factorisation of the free-dof tangent.
//
// Stability: the core's one stability rule (docs/solver.md), as for path states.
//
// A Newton run stops when an iterate wanders farther than twice the structure's size from its
// guess. Cost grows with the number of branches times the guesses per step: meant for small
// models (up to a few hundred dofs, whose tangents are factorised densely).
#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "oristudio/boundary.h"
#include "model/model.h"
#include "base/options.h"
#include "base/summary.h"

namespace oristudio {

struct BifurcationOptions {
  /// Number of displacement steps: points at t = k / steps, k = 0 .. steps.
  int steps = 100;
  /// Stop creating branches once this many exist (the diagram then says so in its summary).
  int max_branches = 16;
  /// Newton (plain and deflated) on the free dofs: converged when |R| <= residual_tolerance *
  /// force scale (reactions, or max |K_ii| * size in an unloaded state) and the last correction
  /// is <= correction_tolerance * size.
  int max_iterations = 60;
  double residual_tolerance = 1e-10;
  double correction_tolerance = 1e-8;
  /// Deflation operator exponent p and shift (sigma) of M(u).
  double deflation_power = 2;
  double deflation_shift = 1;
  /// Search guesses: the lowest `eigenvectors` modes of each solution of the step, perturbed by
  /// +/- amplitude * size for each amplitude here (relative to the structure size).
  int eigenvectors = 3;
  std::vector<double> perturbations = {0.01, 0.1};
  /// Search for new solutions every this many steps (1: every step). Continuation runs always.
  int search_every = 1;
  /// Also search at t = 0 for equilibria other than the undeformed state.
  bool search_initial = false;
  /// Continue new branches backwards in t until they meet a known branch or fold.
  bool continue_backwards = true;
  /// The search discards new solutions that store more energy than this (e.g. states with a
  /// spring turned through its wrap, or crossed bars, far above the branches of interest).
  /// Branches already found are continued whatever their energy.
  double max_energy = std::numeric_limits<double>::infinity();
  /// Two solutions of one step are the same when |u_a - u_b| (free dofs) <= this * size.
  double same_solution_tolerance = 1e-6;
  /// A continued point whose free dofs moved more than
  ///   max_jump * (|dp| + |previous free-dof step|) + sqrt(|dp| * size)
  /// (dp: the prescribed displacement step; the square root admits branches growing like
  /// sqrt(t - t_c) out of a pitchfork) jumped to another branch: the branch ends instead.
  double max_jump = 10;
  /// Tolerance of the stability rule (docs/solver.md), relative to max |K_ii|.
  double stability_tolerance = 1e-9;
  /// Number of lowest eigenvalues stored per point (ascending).
  int num_eigenvalues = 3;

  static const OptionSpecList<BifurcationOptions>& Declared();
  /// Checks every declared option; false with "key: why".
  bool IsValid(std::string* error) const;
};

/// One equilibrium on a branch.
struct BifurcationPoint {
  int step = 0;                            ///< k: t = k / steps
  double load_factor = 0;                  ///< t in [0, 1]
  double displacement = 0;                 ///< t * |prescribed| (plot abscissa)
  EnergySplit energy;                      ///< stored energy by bucket; energy.total() is the plot ordinate
  double reaction = 0;                     ///< dE/d(displacement): force along the imposed displacement
  double min_eigenvalue = 0;               ///< lowest eigenvalue of the free-dof tangent
  std::vector<double> lowest_eigenvalues;  ///< ascending, up to num_eigenvalues
  bool stable = true;                      ///< see the stability rule in the header comment
  int newton_iterations = 0;
  Eigen::VectorXd u;  ///< full displacement vector (size num_dofs)
};

/// A branch: points at consecutive steps, ascending in t.
struct Branch {
  int id = 0;  ///< index in BifurcationDiagram::branches
  /// Branch whose solution this one was found from (-1 for the branch of the undeformed state
  /// and for solutions found from scratch); with `joined`, the branch it meets at its start.
  int parent = -1;
  /// True when the backward continuation reached a known solution of `parent`: points.front()
  /// is then that solution (shared with the parent), the bifurcation point within one step.
  bool joined = false;
  int found_at_step = 0;  ///< step at which the search found the branch
  std::vector<BifurcationPoint> points;
  /// How the branch ends: "end" (reached t = 1), "lost" (Newton failed or jumped: a limit point
  /// or the end of the branch's existence), "merged" (converged onto a solution already claimed
  /// by branch merged_into; points.back() is a copy of that solution, so plotted lines join).
  std::string end = "end";
  /// With end == "merged": the branch whose solution points.back() is (a copy of it).
  int merged_into = -1;
  int num_stable() const;
  int num_unstable() const;
};

/// A piece of one branch with constant stability, for plotting (stable: solid line,
/// unstable: dashed). Consecutive segments of a branch share their boundary point.
struct DiagramSegment {
  int branch = 0;
  bool stable = true;
  std::vector<double> x;  ///< displacement
  std::vector<double> y;  ///< total energy (or reaction, see stability_segments)
};

struct BifurcationDiagram {
  std::vector<Branch> branches;  ///< branches[0]: the branch of the undeformed state
  std::vector<int> free_dofs;
  int steps = 0;
  double size = 1;        ///< structure size used for the relative tolerances
  Summary summary;        ///< Converged when the whole range was traced
  int newton_solves = 0;  ///< plain + deflated Newton runs
};

/// Traces the bifurcation diagram of `model` under `bc` (displacement control: bc.prescribed
/// must not be empty; bc.loads is ignored).
/// Inputs: a checked model, boundary conditions, options (IsValid()).
/// Output: branches of points; summary.termination is Converged when every step was processed
/// (branches may end earlier: see Branch::end), Failed on bad input or when the branch of the
/// undeformed state cannot be started, Infeasible for a degenerate model.
BifurcationDiagram trace_bifurcation(const Model& model, const BoundaryConditions& bc,
                                     const BifurcationOptions& options);

/// Plain-text table of every point, one line per point, comma-separated, header line first:
///   branch,parent,point,step,load_factor,displacement,energy,E_bar,E_spring,E_fold,E_bend,
///   reaction,min_eigenvalue,stable
/// (energy = total; stable = 1 or 0). With include_state, the full displacement vector follows
/// as columns u0 .. u{n-1}.
std::string to_csv(const BifurcationDiagram& diagram, bool include_state = false);

/// Splits every branch into runs of equal stability. `quantity`: "energy" (y = total energy) or
/// "reaction" (y = reaction). Throws std::invalid_argument for another quantity.
std::vector<DiagramSegment> stability_segments(const BifurcationDiagram& diagram,
                                               const std::string& quantity = "energy");

/// Points of all branches at one step (same displacement), as (branch, index in points).
std::vector<std::pair<int, int>> points_at_step(const BifurcationDiagram& diagram, int step);

}  // namespace oristudio
