#pragma once
// The design problem a workflow states: its variables, objectives (made by the plugin loader),
// constraints, path and optimizer options. One place builds it, for the run (run/run_context.h),
// the gradient check (run/check_gradient.h) and the tests.
#include <vector>

#include "design/design.h"

#include "workflow/workflow.h"

namespace oristudio::studio {

/// The objectives of `w`, each made by `loader` from its plugin and parameters, with its weight
/// and its location in the workflow file. Throws PluginError if a plugin cannot make one.
std::vector<WeightedObjective> workflow_objectives(const Workflow& w, PluginLoader& loader);

/// The design problem of `w`: variables, objectives (workflow_objectives), constraints, w.path and
/// w.optimizer.
DesignProblem design_problem(const Workflow& w, PluginLoader& loader);

}  // namespace oristudio::studio
