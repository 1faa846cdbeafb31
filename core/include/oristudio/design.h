#pragma once
// Shape optimization: design variables (named pattern parameters), the nested analysis
// (build scene -> follow the path -> objective -> adjoint gradient) and NLopt drivers.
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "oristudio/objective.h"
#include "oristudio/scene.h"
#include "oristudio/solver.h"
#include "oristudio/summary.h"

namespace oristudio {

struct DesignVariable {
  std::string name;   ///< a real parameter of the pattern
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double initial = 0;
};

/// A weighted objective term.
struct WeightedObjective {
  std::string name;
  double weight = 1;
  std::shared_ptr<const Objective> objective;
};

struct DesignEvaluation {
  bool ok = false;
  std::string message;
  double objective = 0;
  Eigen::VectorXd gradient;   ///< dJ/dp, size #variables (when requested and ok)
  PathResult path;
  SceneInstance scene;
  bool numerical_geometry_jacobian = false;
};

/// Evaluates the design p (values of `vars` in order): J and, if with_gradient, dJ/dp by the
/// adjoint (adjoint.h) chained with d(X0)/dp.
DesignEvaluation evaluate_design(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                 const std::vector<WeightedObjective>& objectives,
                                 const PathOptions& path_options, const Eigen::VectorXd& p,
                                 bool with_gradient);

struct OptimizerOptions {
  std::string algorithm = "LD_MMA";   ///< NLopt name without the NLOPT_ prefix
  std::string inner_algorithm;        ///< for AUGLAG*: local optimizer name
  double xtol_rel = 1e-10;
  double ftol_rel = 1e-14;
  double ftol_abs = 0;
  double optimality_tolerance = 1e-8; ///< stop when the projected gradient norm is below this
  int max_evaluations = 200;
  double max_time_seconds = 0;        ///< 0: no limit
  bool IsValid(std::string* error) const;
};

/// One optimizer iteration (an accepted evaluation that improved the best value, or every
/// evaluation for derivative-free methods).
struct IterationRecord {
  int iteration = 0;
  int evaluation = 0;
  double objective = 0;
  Eigen::VectorXd design;
  double first_order_optimality = 0;  ///< inf-norm of the projected gradient
  double step = 0;                    ///< |p_k - p_{k-1}|
};

struct OptimizationSummary {
  Termination termination = Termination::Failed;
  std::string message;
  std::string nlopt_result;           ///< NLopt's code, e.g. "XTOL_REACHED"
  Eigen::VectorXd initial_design, design;
  double initial_objective = 0, objective = 0;
  int iterations = 0, evaluations = 0;
  std::vector<IterationRecord> history;
  double seconds = 0;
  bool numerical_geometry_jacobian = false;
};

using IterationCallback = std::function<void(const IterationRecord&)>;

OptimizationSummary optimize_design(const SceneBuilder& scene,
                                    const std::vector<DesignVariable>& vars,
                                    const std::vector<WeightedObjective>& objectives,
                                    const PathOptions& path_options,
                                    const OptimizerOptions& options,
                                    IterationCallback on_iteration = nullptr);

}  // namespace oristudio
