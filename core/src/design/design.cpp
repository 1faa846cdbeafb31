// Nested shape optimization (paper eq. 10, 17, 32), the analysis of one design: every design
// evaluation rebuilds the scene, follows the prescribed path to its end and differentiates the
// objective by the adjoint. The optimizer that drives it is in optimize_design.cpp.
#include "design/design.h"

#include <algorithm>
#include <exception>
#include <cmath>
#include <limits>

#include "design/adjoint.h"

namespace oristudio {

void design_to_scene(const std::vector<DesignVariable>& vars, const Eigen::VectorXd& p,
                     std::map<std::string, double>* params, std::vector<CoordinateAssignment>* coords) {
  for (size_t k = 0; k < vars.size(); ++k) {
    if (vars[k].is_coordinate()) {
      for (const auto& l : vars[k].coordinates) coords->push_back({l.node, l.component, l.factor * p[k]});
    } else {
      (*params)[vars[k].name] = p[k];
    }
  }
}

Eigen::MatrixXd geometry_jacobian(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                  const Eigen::VectorXd& p, bool* numerical) {
  std::map<std::string, double> over;
  std::vector<CoordinateAssignment> coords;
  design_to_scene(vars, p, &over, &coords);
  const SceneInstance base = scene.build(over, coords);
  const int n = base.model.num_dofs(), dim = base.model.dim;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, vars.size());
  if (numerical) *numerical = false;
  std::vector<std::string> names;
  std::vector<int> cols;
  const bool same_nodes = base.model.num_nodes() == base.pattern.num_nodes();
  for (size_t k = 0; k < vars.size(); ++k) {
    if (!vars[k].is_coordinate()) {
      names.push_back(vars[k].name);
      cols.push_back(static_cast<int>(k));
    } else if (same_nodes) {
      for (const auto& l : vars[k].coordinates) J(l.node * dim + l.component, k) += l.factor;
    } else {
      // Appended nodes (N5B8 panel centres) follow the pattern nodes: differentiate the model.
      const double h = 1e-6 * std::max(1.0, std::abs(p[k]));
      auto at = [&](double x) {
        Eigen::VectorXd q = p;
        q[k] = x;
        std::map<std::string, double> o;
        std::vector<CoordinateAssignment> c;
        design_to_scene(vars, q, &o, &c);
        return scene.build(o, c).model.X0;
      };
      J.col(k) = (at(p[k] + h) - at(p[k] - h)) / (2 * h);
      if (numerical) *numerical = true;
    }
  }
  if (!names.empty()) {
    bool num = false;
    Eigen::MatrixXd Jp;
    if (coords.empty()) {
      Jp = scene.node_jacobian(over, names, &num);
    } else {
      // Coordinates overridden by the design do not move with the parameters.
      Jp = Eigen::MatrixXd(n, names.size());
      for (size_t j = 0; j < names.size(); ++j) {
        const double v = over[names[j]], h = 1e-6 * std::max(1.0, std::abs(v));
        auto at = [&](double x) {
          auto o = over;
          o[names[j]] = x;
          return scene.build(o, coords).model.X0;
        };
        Jp.col(j) = (at(v + h) - at(v - h)) / (2 * h);
      }
      num = true;
    }
    if (numerical && num) *numerical = true;
    for (size_t j = 0; j < names.size(); ++j) J.col(cols[j]) = Jp.col(j);
  }
  return J;
}

Eigen::VectorXd design_gradient(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                const Eigen::VectorXd& p, const SceneInstance& built, const Eigen::VectorXd& dJdX,
                                bool* numerical) {
  const bool direct = built.model.num_nodes() == built.pattern.num_nodes() &&
                      std::all_of(vars.begin(), vars.end(), [](const DesignVariable& v) { return v.is_coordinate(); });
  *numerical = false;
  if (!direct) return geometry_jacobian(scene, vars, p, numerical).transpose() * dJdX;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(vars.size());
  const int dim = built.model.dim;
  for (size_t k = 0; k < vars.size(); ++k)
    for (const auto& l : vars[k].coordinates) g[k] += l.factor * dJdX[l.node * dim + l.component];
  return g;
}

namespace {

// The rest of evaluate_design once the path is solved: J, dJ/dX0 by the adjoint (one
// AdjointSolver for all objectives, from the path's factorization), dJ/dp. False with ev.message.
bool objective_and_gradient(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                            const std::vector<WeightedObjective>& objectives, const Eigen::VectorXd& p,
                            bool with_gradient, DesignEvaluation& ev) {
  if (!ev.path.summary.ok()) {
    ev.message = "analysis failed: " + ev.path.summary.message;
    return false;
  }
  ObjectiveContext ctx{ev.scene.model, ev.scene.bc, ev.path};
  // All objectives' terms in one adjoint (weighted): one system per state, whichever objective
  // its terms come from.
  ObjectiveValue all;
  std::string names;
  ev.objective = 0;
  for (const auto& wo : objectives) {
    ObjectiveValue v = wo.objective->evaluate(ctx, with_gradient);
    if (!v.ok()) {
      ev.objective_error = v.status == ObjectiveStatus::Error;
      ev.message = (ev.objective_error && !wo.where.empty() ? wo.where + ": " : std::string()) + "objective '" +
                   wo.name + (ev.objective_error ? "': " : "' is undefined at this design: ") + v.message;
      return false;
    }
    ev.objective += wo.weight * v.value;
    add_weighted_terms(std::move(v), wo.weight, &all);
    names += (names.empty() ? "'" : ", '") + wo.name + "'";
  }
  if (with_gradient) {
    AdjointSolver adjoint(ev.scene.model, ev.path);
    const AdjointResult a = adjoint.gradient(all);
    if (!a.ok) {
      ev.message = (objectives.size() == 1 ? "objective " : "objectives ") + names + ": " + a.message;
      return false;
    }
    const Eigen::VectorXd& dJdX = a.dJ_dX0;
    bool numerical = false;
    ev.gradient = design_gradient(scene, vars, p, ev.scene, dJdX, &numerical);
    ev.numerical_geometry_jacobian = numerical;
    ev.dJ_dX0 = dJdX;
  }
  if (!std::isfinite(ev.objective)) {
    ev.message = "objective is not finite";
    return false;
  }
  // A gradient that overflowed would reach NLopt and the history as NaN: a failed evaluation.
  if (with_gradient && !ev.gradient.allFinite()) {
    ev.message = "the objective's design gradient is not finite";
    return false;
  }
  return true;
}

}  // namespace

DesignEvaluation evaluate_design(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                 const std::vector<WeightedObjective>& objectives, const PathOptions& path_options,
                                 const Eigen::VectorXd& p, bool with_gradient) {
  DesignEvaluation ev;
  std::map<std::string, double> over;
  std::vector<CoordinateAssignment> coords;
  design_to_scene(vars, p, &over, &coords);
  try {
    ev.scene = scene.build(over, coords);
  } catch (const std::exception& e) {
    ev.ok = false;
    ev.message = std::string("infeasible design: ") + e.what();
    return ev;
  }
  PathOptions po = path_options;
  po.keep_factorization = with_gradient;  // the adjoint starts from the path's factorization
  ev.path = solve_path(ev.scene.model, ev.scene.bc, po);
  ev.ok = objective_and_gradient(scene, vars, objectives, p, with_gradient, ev);
  // The kept factorization refers to ev.scene.model where it is now: not past this function.
  ev.path.factorization.reset();
  return ev;
}

Eigen::VectorXd evaluate_constraints(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                     const std::vector<ConstraintSpec>& constraints, const Eigen::VectorXd& p,
                                     Eigen::MatrixXd* jac) {
  Eigen::VectorXd c(constraints.size());
  if (constraints.empty()) {
    if (jac) jac->resize(0, vars.size());
    return c;
  }
  std::map<std::string, double> over;
  std::vector<CoordinateAssignment> coords;
  design_to_scene(vars, p, &over, &coords);
  const SceneInstance s = scene.build(over, coords);
  Eigen::MatrixXd dX(s.model.num_dofs(), constraints.size());
  for (size_t k = 0; k < constraints.size(); ++k) {
    const ConstraintValue v = evaluate_constraint(constraints[k], s);
    c[k] = v.value;
    dX.col(k) = v.dX0;
  }
  if (jac) *jac = dX.transpose() * geometry_jacobian(scene, vars, p, nullptr);
  return c;
}

}  // namespace oristudio
