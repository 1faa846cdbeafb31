#pragma once
// Stability labels of equilibrium states (internal; lowest_eigenpairs is public, solver.h).
//
// The one stability rule of the core, used by the path methods and the bifurcation tracer:
// a state is stable when the lowest eigenvalue of its free-dof tangent K_ff satisfies
//   lambda_min >= -tolerance * max(max_i |K_ii|, 1e-300)
// (tolerance: PathOptions::stability_tolerance, LoadPathOptions::stability_tolerance or
// BifurcationOptions::stability_tolerance; a state without free dofs is stable).
#include <Eigen/Dense>

#include "solve_context.h"

namespace oristudio {
namespace detail {

/// The rule above: `lowest` ascending eigenvalues of K_ff, `max_abs_diagonal` max_i |K_ii|.
bool is_stable(const Eigen::VectorXd& lowest, double max_abs_diagonal, double tolerance);

/// Which eigenvectors a label computes.
enum class Modes {
  None,        ///< eigenvalues only
  IfUnstable,  ///< the vectors only of an unstable state (dense: they cost five times the values)
  Always
};

/// Lowest `count` eigenvalues of the tangent at u (re-used when it is the last one assembled) and
/// the rule's verdict; `vectors` (columns, free dofs) as `modes` asks (a stable state's are empty
/// with IfUnstable). Adds the eigen-decomposition's time to c.eigen_seconds.
bool label_state(SolveContext& c, const Eigen::VectorXd& u, int count, double tolerance, Modes modes,
                 Eigen::VectorXd* values, Eigen::MatrixXd* vectors);

/// Labels a path state: st.lowest_eigenvalues and st.stable from the tangent at st.u.
void label(SolveContext& c, int num_eigenvalues, double stability_tolerance, PathState& st, Eigen::MatrixXd* vecs);

}  // namespace detail
}  // namespace oristudio
