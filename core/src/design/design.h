#pragma once
// Shape optimization (paper eq. 10, 17, 32): design variables (named pattern parameters and/or
// undeformed node coordinates), the nested analysis (build scene -> follow the path ->
// objective -> adjoint gradient), geometric constraints, and NLopt drivers.
#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "design/constraints.h"
#include "oristudio/objective.h"
#include "model/scene.h"
#include "path/solver.h"
#include "base/summary.h"

namespace oristudio {

/// One undeformed coordinate driven by a design variable: X(node, component) = factor * value.
/// Several links on one variable express symmetry (e.g. factor -1 for a mirrored x).
struct CoordinateLink {
  int node = 0;
  int component = 0;
  double factor = 1;
};

struct DesignVariable {
  std::string name;  ///< a real pattern parameter, or a label for a coordinate variable
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double initial = 0;
  /// Non-empty: a node-coordinate variable (name is then only a label).
  std::vector<CoordinateLink> coordinates;
  bool is_coordinate() const { return !coordinates.empty(); }
};

/// A weighted objective term.
struct WeightedObjective {
  std::string name;
  double weight = 1;
  std::shared_ptr<const Objective> objective;
  std::string where;  ///< "file:line:col: key.path" of its declaration, for messages (may be empty)
};

struct DesignEvaluation {
  bool ok = false;
  std::string message;
  /// !ok because an objective cannot be evaluated as configured (ObjectiveStatus::Error), at
  /// any design: the optimizer stops instead of trying another design. An objective that is
  /// undefined at this design (ObjectiveStatus::Undefined) leaves this false: the design is
  /// infeasible and the optimizer steps back.
  bool objective_error = false;
  double objective = 0;
  Eigen::VectorXd gradient;  ///< dJ/dp, size #variables (when requested and ok)
  Eigen::VectorXd dJ_dX0;    ///< dJ/dX0 over the model dofs (when requested and ok)
  PathResult path;
  SceneInstance scene;
  bool numerical_geometry_jacobian = false;
};

/// Splits a design vector into pattern-parameter overrides and coordinate assignments.
void design_to_scene(const std::vector<DesignVariable>& vars, const Eigen::VectorXd& p,
                     std::map<std::string, double>* params, std::vector<CoordinateAssignment>* coords);

/// d(X0)/d(p): #model dofs x #variables. Exact where the pattern gives a Jacobian (and for
/// coordinate variables), else central differences of the generator (*numerical = true).
Eigen::MatrixXd geometry_jacobian(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                  const Eigen::VectorXd& p, bool* numerical);

/// dJ/dp from dJ/dX0 (size #model dofs) at the design p, whose scene is `built`: node-coordinate
/// variables on the pattern's own nodes read dJ/dX0 directly (no #dofs x #variables matrix for
/// hundreds of node coordinates); any other variable goes through geometry_jacobian.
Eigen::VectorXd design_gradient(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                const Eigen::VectorXd& p, const SceneInstance& built, const Eigen::VectorXd& dJdX,
                                bool* numerical);

/// Evaluates the design p (values of `vars` in order): J and, if with_gradient, dJ/dp by the
/// adjoint (adjoint.h) chained with d(X0)/dp.
DesignEvaluation evaluate_design(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                 const std::vector<WeightedObjective>& objectives, const PathOptions& path_options,
                                 const Eigen::VectorXd& p, bool with_gradient);

/// Constraint values at p and (if jac != nullptr) their gradients dc/dp (#constraints x #vars).
/// Throws std::invalid_argument on a constraint that does not apply to the pattern.
Eigen::VectorXd evaluate_constraints(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                     const std::vector<ConstraintSpec>& constraints, const Eigen::VectorXd& p,
                                     Eigen::MatrixXd* jac);

struct OptimizerOptions {
  std::string algorithm = "LD_MMA";  ///< NLopt name without the NLOPT_ prefix
  std::string inner_algorithm;       ///< for AUGLAG*: local optimizer name
  double xtol_rel = 1e-10;           ///< step tolerance (delta_step of eq. 27)
  double ftol_rel = 1e-14;
  double ftol_abs = 0;
  double optimality_tolerance =
      1e-8;  ///< first-order optimality (delta_opt of eq. 27), tested at feasible designs only
  /// How the optimizer sees the problem. "initial": the objective divided by |f(p0)| and the
  /// first-order optimality measured on that objective against p / (upper - lower), so that a
  /// problem with stiffnesses or lengths scaled by 1e-12 stops where the unscaled one does;
  /// "none": NLopt gets the objective as it is and delta_opt is absolute (fmincon's way).
  std::string scaling = "initial";
  int max_evaluations = 200;
  double max_time_seconds = 0;  ///< 0: no limit
  /// The paper's move-limit heuristic, eq. (28): each update of variable i is limited to
  /// |p_i^{k+1} - p_i^0| / (N + k + 1), N = move_limit_iterations; the bound uses the current
  /// iterate (eq. 28 is implicit) and at least move_limit_min * (upper - lower).
  bool move_limit = false;
  int move_limit_iterations = 20;
  double move_limit_min = 0.01;

  static const OptionSpecList<OptimizerOptions>& Declared();
  /// Checks every declared option; false with "key: why".
  bool IsValid(std::string* error) const;
};

/// Everything an optimization needs besides the scene.
struct DesignProblem {
  std::vector<DesignVariable> variables;
  std::vector<WeightedObjective> objectives;
  std::vector<ConstraintSpec> constraints;
  PathOptions path;
  OptimizerOptions optimizer;
};

/// One optimizer iteration (an evaluation that improved the best feasible value).
struct IterationRecord {
  int iteration = 0;
  int evaluation = 0;
  double objective = 0;
  Eigen::VectorXd design;
  /// inf-norm of the projected (Lagrangian) gradient; under OptimizerOptions::scaling
  /// "initial" of the scaled objective f / |f(p0)| against p / (upper - lower) (dimensionless)
  double first_order_optimality = 0;
  double step = 0;  ///< |p_k - p_{k-1}|
  double max_constraint_violation = 0;
};

struct OptimizationSummary {
  Termination termination = Termination::Failed;
  std::string message;
  std::string nlopt_result;  ///< NLopt's code, e.g. "XTOL_REACHED"
  Eigen::VectorXd initial_design, design;
  double initial_objective = 0, objective = 0;
  int iterations = 0, evaluations = 0, rejected = 0;
  std::vector<IterationRecord> history;
  Eigen::VectorXd constraint_residuals;  ///< at the final design
  double seconds = 0;
  bool numerical_geometry_jacobian = false;
};

using IterationCallback = std::function<void(const IterationRecord&)>;

/// Minimizes the weighted objectives over the design variables with NLopt (problem.optimizer).
/// An exception thrown during an evaluation (by `on_iteration`, by problem.path.progress, e.g. to
/// cancel a run at an increment or iteration boundary, or by a plugin) stops NLopt and is
/// rethrown from here; it never unwinds through NLopt's C code.
OptimizationSummary optimize_design(const SceneBuilder& scene, const DesignProblem& problem,
                                    IterationCallback on_iteration = nullptr);

/// Unconstrained convenience form.
OptimizationSummary optimize_design(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                    const std::vector<WeightedObjective>& objectives, const PathOptions& path_options,
                                    const OptimizerOptions& options, IterationCallback on_iteration = nullptr);

}  // namespace oristudio
