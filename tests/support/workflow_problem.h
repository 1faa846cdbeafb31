#pragma once
// The design problem a workflow states, as studio/run/run.cpp builds it: variables, constraints,
// path and optimizer options, and the objectives made by the loader (with their locations).
#include <memory>

#include "design/design.h"

#include "workflow/workflow.h"

namespace oristudio::studio::test {

inline DesignProblem workflow_problem(const Workflow& w, PluginLoader& loader) {
  DesignProblem P;
  P.variables = w.design;
  P.constraints = w.constraints;
  P.path = w.path;
  P.optimizer = w.optimizer;
  for (size_t k = 0; k < w.objective_names.size(); ++k)
    P.objectives.push_back(
        {w.objective_names[k].first, w.objective_names[k].second,
         std::shared_ptr<const Objective>(loader.make_objective(w.objective_names[k].first, w.objective_params[k])),
         k < w.objective_where.size() ? w.objective_where[k] : ""});
  return P;
}

}  // namespace oristudio::studio::test
