#pragma once
// A run is a sequence of steps over one RunContext: analyse the initial design, trace the
// bifurcation diagram, optimise (one optimization, or staged continuation), write the outputs,
// summarise. Each step says whether it applies to the workflow and what has been computed.
#include <vector>

#include "run_context.h"

namespace oristudio::studio {

struct Step {
  const char* name;
  bool (*applies)(const RunContext&);
  void (*run)(RunContext&);
};

/// The steps of a run, in order.
const std::vector<Step>& run_steps();

/// Analyses design `p` (tagged "initial" / "optimal") into `ev`, timing it in the summary.
void analyse(RunContext& c, const std::string& tag, const Eigen::VectorXd& p, DesignEvaluation& ev);
/// The staged continuation (staged_step.cpp).
void run_staged(RunContext& c);

}  // namespace oristudio::studio
