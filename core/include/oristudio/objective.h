#pragma once
// Objectives: a scalar J of the equilibrium path, with its partial derivatives, so the core's
// adjoint (docs/adjoint.md) can assemble the exact design gradient.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "oristudio/objective_context.h"

namespace oristudio {

/// dJ/du at one state of the path (the adjoint solves one system per such state).
struct StateSensitivity {
  int state = 0;          ///< index of the path state (ObjectiveContext::u(state))
  Eigen::VectorXd dJ_du;  ///< size num_dofs (only free entries matter to the adjoint)
  /// Additional explicit dJ/dX0 of this state's term (u held fixed), size num_dofs.
  Eigen::VectorXd dJ_dX0;
};

/// Whether J could be evaluated, and if not, whose problem it is.
enum class ObjectiveStatus {
  Ok,
  /// J does not exist at this design (e.g. the path has no energy barrier): the optimizer
  /// treats the design as infeasible and steps back; an analysis reports why.
  Undefined,
  /// J cannot be evaluated as configured, whatever the design (a parameter that does not fit
  /// the path, a control the objective needs): the run stops with the message.
  Error
};

struct ObjectiveValue {
  double value = 0;
  std::vector<StateSensitivity> terms;  ///< J = sum of terms; each term depends on one state
  ObjectiveStatus status = ObjectiveStatus::Ok;
  std::string message;  ///< when !ok(): why J could not be evaluated
  bool ok() const { return status == ObjectiveStatus::Ok; }
};

/// The energy barrier of a path (docs/adjoint.md, "The energy barrier"): the largest drop
/// E_peak - E_valley from a state `peak` >= first to a later state `valley` that is a local
/// minimum of the energy along the path: E_valley < E_{valley-1} and either E_valley <=
/// E_{valley+1} or, at the last state, a reaction >= 0 there (the energy has stopped falling:
/// the zero of the reaction lies in the last increment). The last state of a profile that
/// still falls is no valley, so a monotone profile has no barrier.
struct EnergyBarrier {
  bool exists = false;
  double value = 0;            ///< E_peak - E_valley (0 when !exists)
  int peak = -1, valley = -1;  ///< state indices (-1 when !exists)
  std::string message;         ///< when !exists: why there is none
};

/// Inputs: energy[k] and reaction[k] (dE/d(displacement)) of the path states k = 0..n-1 (the
/// same length), `first` the first state that may be a peak. Drops below round-off (1e-12 of
/// the largest |energy|) are not barriers.
EnergyBarrier find_energy_barrier(const std::vector<double>& energy, const std::vector<double>& reaction, int first);

class Objective {
 public:
  virtual ~Objective() = default;
  /// Evaluates J. If `with_gradient`, also fills the partial derivatives of every term.
  virtual ObjectiveValue evaluate(const ObjectiveContext& ctx, bool with_gradient) const = 0;
};

}  // namespace oristudio
