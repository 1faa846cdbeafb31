#include "workflow/design_problem.h"

#include <memory>

namespace oristudio::studio {

std::vector<WeightedObjective> workflow_objectives(const Workflow& w, PluginLoader& loader) {
  std::vector<WeightedObjective> objectives;
  for (const ObjectiveSpec& o : w.objectives)
    objectives.push_back(
        {o.plugin, o.weight, std::shared_ptr<const Objective>(loader.make_objective(o.plugin, o.params)), o.where});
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
