#pragma once
// A run is a sequence of steps over one RunContext: analyse the initial design, trace the
// bifurcation diagram, optimise (one optimization, or staged continuation), write the outputs,
// summarise. Each step says whether it applies to the workflow and what has been computed.
#include <vector>

#include "run/run_context.h"

namespace oristudio::studio {

struct Step {
  const char* name;
  bool (*applies)(const RunContext&);
  void (*run)(RunContext&);
  /// A computing step: skipped once a signal has stopped the run (writing and summarising are
  /// not: they keep what finished).
  bool computes;
};

/// The steps of a run, in order.
const std::vector<Step>& run_steps();
/// Runs the steps over `c`. A signal (interrupt.h) noticed inside a computing step ends the
/// computation: the remaining computing steps are skipped, the outputs of what finished and the
/// summary are written.
void run_pipeline(RunContext& c);

/// Analyses design `p` (tagged "initial" / "optimal") into `ev`, timing it in the summary.
void analyse(RunContext& c, const std::string& tag, const Eigen::VectorXd& p, DesignEvaluation& ev);
/// The staged continuation (staged_step.cpp).
void run_staged(RunContext& c);

}  // namespace oristudio::studio
