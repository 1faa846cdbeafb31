#pragma once
// Branch switches of the displacement path (internal): stable tracking (leaving an unstable
// equilibrium along its unstable mode for the nearby stable one), energy descent from an ended
// branch, and telling a jump to another branch from a continuous step.
#include <string>

#include "path/solver.h"
#include "path/solve_context.h"

namespace oristudio {
namespace detail {

/// An energy-descent solve from `from` with the prescribed dofs at load factor t: the lowest
/// equilibrium reachable downhill from where the path was. `down` receives the state.
Summary descend(SolveContext& c, const BoundaryConditions& bc, const NewtonOptions& newton, const Eigen::VectorXd& from,
                double t, Eigen::VectorXd& down);

/// Stable tracking: perturbs the unstable state st by +/- opt.perturbation * size along its
/// unstable mode (vecs.col(0)) and descends from both sides; true with the lower stable state in
/// *best when that lowers the energy by more than round-off (a "switch" that lowers no energy is a
/// free rigid-body motion or mechanism of the supports, no branch switch).
bool leave_unstable(SolveContext& c, const BoundaryConditions& bc, const PathOptions& opt, const PathState& st,
                    const Eigen::MatrixXd& vecs, PathState* best);

/// A converged state x at load factor t1 the path cannot have reached continuously from `prev`:
/// the energy rose by more than the work of the reaction over the step (Newton escaped to a
/// distant, higher equilibrium); `why` says by how much. Drops are legitimate snaps.
bool jumped_up(SolveContext& c, const BoundaryConditions& bc, const PathState& prev, double t1,
               const Eigen::VectorXd& x, std::string* why);

/// The branch-switch event of an accepted step from prev to st at `step` (load factor t) that
/// was no continuous step: a jump up (jump_up: jumped_up's reason) or a drop whose energy change
/// disagrees with the reaction's work (Newton converged beyond a fold). False: a continuous step.
bool jump_event(const PathState& prev, const PathState& st, int step, const std::string& jump_up, PathEvent* ev);

/// A branch-switch event.
PathEvent switch_event(int step, double displacement, double before, double after, const std::string& message);

}  // namespace detail
}  // namespace oristudio
