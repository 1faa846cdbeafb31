#include "workflow/design_problem.h"

#include <memory>

namespace oristudio::studio {

std::vector<WeightedObjective> workflow_objectives(const Workflow& w, PluginLoader& loader) {
  std::vector<WeightedObjective> objectives;
  for (size_t k = 0; k < w.objective_names.size(); ++k) {
    WeightedObjective wo;
    wo.name = w.objective_names[k].first;
    wo.weight = w.objective_names[k].second;
    wo.objective = std::shared_ptr<const Objective>(loader.make_objective(wo.name, w.objective_params[k]));
    if (k < w.objective_where.size()) wo.where = w.objective_where[k];
    objectives.push_back(wo);
  }
  return objectives;
}

DesignProblem design_problem(const Workflow& w, PluginLoader& loader) {
  DesignProblem P;
  P.variables = w.design;
  P.objectives = workflow_objectives(w, loader);
  P.constraints = w.constraints;
  P.path = w.path;
  P.optimizer = w.optimizer;
  return P;
}

}  // namespace oristudio::studio
