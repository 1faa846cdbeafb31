#pragma once
// Exact design sensitivities by the adjoint method.
//
// For a term J(u_k, X0) evaluated at the equilibrium R_f(u_k, X0) = 0 of path state k (the
// prescribed dofs are fixed numbers, independent of the design):
//   K_ff lambda = dJ/du_f,    dJ/dX0 = dJ/dX0|_u - lambda^T dR_f/dX0.
// This is the general form of the paper's eq. (19)-(25) and (33); dR/dX0 comes from the exact
// element derivatives (Model::mixed_sensitivity_product), not from finite differences.
#include <Eigen/Dense>
#include <memory>

#include "linalg/linear_solver.h"
#include "model/model.h"
#include "oristudio/objective.h"
#include "path/solver.h"

namespace oristudio {

struct AdjointResult {
  Eigen::VectorXd dJ_dX0;  ///< total derivative with respect to the undeformed coordinates
  bool ok = true;
  std::string message;
};

/// What the adjoint solves cost (AdjointSolver::stats()).
struct AdjointStats {
  int solves = 0;            ///< adjoint systems K_ff lambda = dJ/du_f solved
  int factorizations = 0;    ///< numeric factorizations done by the adjoint
  int reused = 0;            ///< systems solved with the path's own last factorization
  int refinement_steps = 0;  ///< iterative-refinement steps of those
};

/// The adjoint systems of one design, for every objective of it: one assembly pattern, one
/// symbolic analysis, the factorization of a state kept for the next term at the same state.
/// With path.factorization (PathOptions::keep_factorization) it starts from the path's
/// pattern, analysis and last factorization: a term at the final state is solved with that
/// factorization, refined against the exact tangent there (iterative refinement, Golub & Van
/// Loan 3.5.3) until the correction is below kRefinementTolerance of lambda; a refinement that
/// does not contract refactorizes the exact tangent instead. The solution is the exact adjoint's
/// to that tolerance either way.
class AdjointSolver {
 public:
  /// The adjoint of `path`, solved on `model`; both must outlive the solver.
  AdjointSolver(const Model& model, const PathResult& path);
  /// Total derivative of `value` (as returned by Objective::evaluate with gradients) with respect
  /// to the model's X0.
  AdjointResult gradient(const ObjectiveValue& value);
  const AdjointStats& stats() const { return stats_; }

  static constexpr double kRefinementTolerance = 1e-12;
  static constexpr int kMaxRefinementSteps = 6;

 private:
  bool solve(int state, const Eigen::VectorXd& b, Eigen::VectorXd* lambda);
  bool refine(const Eigen::VectorXd& b, Eigen::VectorXd* lambda);
  const Model& model_;
  const PathResult& path_;
  std::shared_ptr<PathFactorization> kept_;  // the path's (null: none)
  std::unique_ptr<Assembler> own_;
  SymmetricSolver own_solver_;
  Assembler* A_ = nullptr;
  SymmetricSolver* S_ = nullptr;
  int factored_state_ = -1;          // state whose exact tangent S_ holds (-1: none)
  bool path_factorization_ = false;  // S_ holds the path's last factorization
  AdjointStats stats_;
};

/// Appends the terms of `v`, their partial derivatives times `weight`, to *sum: the objectives of
/// a weighted sum as one value, whose adjoint solves one system per state.
void add_weighted_terms(ObjectiveValue v, double weight, ObjectiveValue* sum);

/// Total derivative of `value` with respect to the model's X0 (one AdjointSolver).
AdjointResult adjoint_gradient(const Model& model, const PathResult& path, const ObjectiveValue& value);

}  // namespace oristudio
