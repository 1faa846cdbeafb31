#pragma once
// Exact design sensitivities by the adjoint method.
//
// For a term J(u_k, X0) evaluated at the equilibrium R_f(u_k, X0) = 0 of path state k (the
// prescribed dofs are fixed numbers, independent of the design):
//   K_ff lambda = dJ/du_f,    dJ/dX0 = dJ/dX0|_u - lambda^T dR_f/dX0.
// This is the general form of the paper's eq. (19)-(25) and (33); dR/dX0 comes from the exact
// element derivatives (Model::reference_sensitivities), not from finite differences.
#include <Eigen/Dense>

#include "oristudio/model.h"
#include "oristudio/objective.h"
#include "oristudio/solver.h"

namespace oristudio {

struct AdjointResult {
  Eigen::VectorXd dJ_dX0;  ///< total derivative with respect to the undeformed coordinates
  bool ok = true;
  std::string message;
};

/// Total derivative of `value` (as returned by Objective::evaluate with gradients, on the
/// ObjectiveContext of `model` and `path`) with respect to the model's X0.
AdjointResult adjoint_gradient(const Model& model, const PathResult& path, const ObjectiveValue& value);

}  // namespace oristudio
