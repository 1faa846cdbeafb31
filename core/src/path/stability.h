#pragma once
// Stability labels of equilibrium states (internal; lowest_eigenpairs is public, solver.h).
//
// The one stability rule of the core, used by the path methods and the bifurcation tracer:
// a state is stable when the lowest eigenvalue of its free-dof tangent K_ff satisfies
//   lambda_min >= -tolerance * max(max_i |K_ii|, 1e-300)
// (tolerance: PathOptions::stability_tolerance, LoadPathOptions::stability_tolerance or
// BifurcationOptions::stability_tolerance; a state without free dofs is stable).
#include <Eigen/Dense>

#include "path/solve_context.h"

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

/// The rule above by the inertia of the tangent at u (Sylvester's law), at the cost of its
/// factorization, which the context keeps for the next Newton step or predictor
/// (SolveContext::factorize_tangent): no negative pivot: stable. Negative pivots: unstable when a
/// direction v with v'Kv < -tolerance max|K_ii| |v|^2 is found (the last unstable state's,
/// refined by three inverse iterations on the factorization at hand), else decided by one LLT
/// of K_ff + tolerance max|K_ii| I (positive definite: every negative eigenvalue lies in the
/// tolerance band, stable). So the inertia label and the eigenvalue rule agree on every state,
/// up to the round-off of a factorization. *negative: the tangent's negative eigenvalues
/// (-1 when no factorization was possible: the label is then the eigenvalues').
bool inertia_label(SolveContext& c, const Eigen::VectorXd& u, double tolerance, int* negative);

/// lowest_eigenpairs (solver.h) with shift-invert on `solver` (its symbolic analysis is kept
/// from call to call).
void lowest_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values,
                       Eigen::MatrixXd* vectors, int dense_max_dofs, SymmetricSolver& solver);

/// Labels a path state: st.stable, st.negative_eigenvalues (inertia labels) and
/// st.lowest_eigenvalues from the tangent at st.u. The context's labels decide what is computed
/// (SolveContext::inertia_labels): eigenvalues at every state, or the inertia with eigenvalues
/// only where they are needed: `values` (a critical point being located) or the unstable
/// mode `vecs` of an unstable state (stable tracking).
void label(SolveContext& c, int num_eigenvalues, double stability_tolerance, PathState& st, Eigen::MatrixXd* vecs,
           bool values = false);

/// Whether labels of an n-dof tangent use the inertia: StabilityLabels::Inertia, or Auto above
/// dense_eigen_max_dofs.
bool use_inertia_labels(StabilityLabels labels, int n, int dense_eigen_max_dofs);

}  // namespace detail
}  // namespace oristudio
