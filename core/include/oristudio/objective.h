#pragma once
// Objectives: a scalar J of the equilibrium path, with its partial derivatives, so the adjoint
// (adjoint.h) can assemble the exact design gradient.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "oristudio/boundary.h"
#include "oristudio/model.h"
#include "oristudio/solver.h"

namespace oristudio {

/// What an objective sees: the model at the current design and its solved path.
struct ObjectiveContext {
  const Model& model;
  const BoundaryConditions& bc;
  const PathResult& path;
};

/// dJ/du at one state of the path (the adjoint solves one system per such state).
struct StateSensitivity {
  int state = 0;            ///< index into path.states
  Eigen::VectorXd dJ_du;    ///< size num_dofs (only free entries matter to the adjoint)
  /// Additional explicit dJ/dX0 of this state's term (u held fixed), size num_dofs.
  Eigen::VectorXd dJ_dX0;
};

struct ObjectiveValue {
  double value = 0;
  std::vector<StateSensitivity> terms;  ///< J = sum of terms; each term depends on one state
  bool ok = true;
  std::string message;                  ///< when !ok: why J could not be evaluated
};

class Objective {
 public:
  virtual ~Objective() = default;
  /// Evaluates J. If `with_gradient`, also fills the partial derivatives of every term.
  virtual ObjectiveValue evaluate(const ObjectiveContext& ctx, bool with_gradient) const = 0;
};

}  // namespace oristudio
