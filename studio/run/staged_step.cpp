// The staged continuation step (paper Section 3.3): run_stages with every finished stage written
// at once, then the staged run's summary.
#include <cstdio>
#include <sstream>

#include "common/finite.h"
#include "common/interrupt.h"
#include "common/output_folder.h"
#include "run/steps.h"
#include "outputs/summary_json.h"

namespace oristudio::studio {

using json = nlohmann::json;

namespace {

// A finished stage: the unoptimized design under its parameters, its summary entry, its files.
void stage_finished(RunContext& c, const StageResult& r, std::chrono::steady_clock::time_point to) {
  const Workflow& w = c.w;
  char tag[32];
  std::snprintf(tag, sizeof(tag), "stage_%02d", r.stage);
  StageRecord rec{tag, r, evaluate_design(c.scene, w.design, c.objectives, c.path, c.p0, false)};
  for (const DesignEvaluation* ev : {&rec.result.evaluation, &rec.unoptimized}) {
    const std::string bad = first_nonfinite_state(ev->scene, ev->path, nullptr);
    if (!bad.empty())
      throw NonFiniteResult("stage " + std::to_string(r.stage) + ", the " +
                            (ev == &rec.unoptimized ? "unoptimized" : "optimized") + " design: " + bad);
  }
  if (static_cast<size_t>(r.stage) < c.resumed_stages)  // its iterations were not seen in this run
    for (const IterationRecord& it : r.optimization.history) c.record_iteration(r.stage, it);
  c.summary["stages"].push_back(stage_json(w, rec, c.results.axis));
  c.results.stages.push_back(std::move(rec));
  for (auto& writer : c.writers)
    c.guarded_output(writer->name(), [&] { writer->write_stage(c.results, c.results.stages.back(), c.out); });
  // The checkpoint, after the stage's files: what --resume continues from (checkpoint.h).
  if (c.checkpoint.stages.size() == static_cast<size_t>(r.stage)) {
    c.checkpoint.stages.push_back(r.optimization);
    c.guarded_output("checkpoint", [&] { c.out.write(kCheckpointFile, checkpoint_text(c.checkpoint)); });
  }
  std::ostringstream m;
  m << "stage " << r.stage << "/" << w.stages.M << " done: objective " << r.optimization.objective
    << (r.bistability.bistable ? " (bistable)" : "") << ", elapsed " << static_cast<int>(seconds_since(to)) << " s";
  c.log.info(m.str());
  test_signal_point("after-stage", r.stage);
  check_interrupt();
}

void stage_iteration(RunContext& c, int stage, const IterationRecord& r, std::chrono::steady_clock::time_point to) {
  c.record_iteration(stage, r);
  const int M = c.w.stages.M;
  const double el = seconds_since(to);
  std::ostringstream m;
  m << "stage " << stage << "/" << M << "  iteration " << r.iteration << "  objective " << r.objective << "  elapsed "
    << static_cast<int>(el) << " s";
  if (stage > 0) m << "  time left ~" << static_cast<int>(el / stage * (M + 1 - stage)) << " s";
  c.log.progress(m.str());
  c.log.set_phase(m.str());
  test_signal_point("in-stage", stage);
  check_interrupt();
}

// The staged run's verdict in the summary, and its final design as the run's optimum.
void staged_summary(RunContext& c, const StagedSummary& ss) {
  const Workflow& w = c.w;
  json& s = c.summary;
  if (!s.contains("stages")) s["stages"] = json::array();
  s["stages_status"] = to_string(ss.termination);
  s["stages_message"] = ss.message;
  if (ss.failed_stage >= 0) s["failed_stage"] = ss.failed_stage;
  if (ss.failed_stage >= 0 && !ss.stages.empty() && ss.stages.back().stage == ss.failed_stage) {
    // The failed stage has no folder and no stages.csv row; its optimizer's verdict is here
    // (for an infeasible stage: where it stopped and by how much each constraint is off).
    const OptimizationSummary& f = ss.stages.back().optimization;
    s["failed_stage_optimization"] = {{"status", to_string(f.termination)},
                                      {"nlopt_result", f.nlopt_result},
                                      {"message", f.message},
                                      {"design", design_json(w.design, f.design)},
                                      {"constraint_residuals", residuals_json(w.constraints, f.constraint_residuals)},
                                      {"iterations", f.iterations},
                                      {"evaluations", f.evaluations}};
  }
  c.status = to_string(ss.termination);
  c.message = ss.message;
  if (ss.termination != Termination::Converged) c.raise_code(kExitSolver);
  s["optimizer"] = {
      {"algorithm", w.optimizer.algorithm}, {"status", to_string(ss.termination)}, {"message", ss.message}};
  if (!ss.stages.empty() && ss.failed_stage != static_cast<int>(ss.stages.size()) - 1) {
    const StageResult& last = ss.stages.back();
    s["design"] = design_json(w.design, last.optimization.design);
    s["objective"]["optimal"] = last.optimization.objective;
    add_verdict(s, last.bistability, last.energy_barrier);
    if (!w.constraints.empty())
      s["constraint_residuals"] = residuals_json(w.constraints, last.optimization.constraint_residuals);
    c.results.optimal = last.evaluation;
    c.results.have_optimal = last.evaluation.ok;
    s["analysis"]["optimal"] = path_json(last.evaluation.path, last.evaluation.scene, c.results.axis);
  } else if (ss.stages.size() >= 2) {
    const StageResult& last = ss.stages[ss.stages.size() - 2];
    s["design"] = design_json(w.design, last.optimization.design);
    s["objective"]["optimal"] = last.optimization.objective;
  }
}

}  // namespace

void run_staged(RunContext& c) {
  const Workflow& w = c.w;
  const auto to = std::chrono::steady_clock::now();
  c.log.info("staged optimization: " + std::to_string(w.stages.M + 1) + " stages, " + std::to_string(w.design.size()) +
             " design variable(s), " + w.optimizer.algorithm);
  StagedSummary ss;
  try {
    const std::vector<OptimizationSummary> finished = c.checkpoint.stages;  // a copy: the checkpoint grows
    ss = run_stages(
        c.scene, c.problem(), w.stages, [&](const StageResult& r) { stage_finished(c, r, to); },
        [&](int stage, const IterationRecord& r) { stage_iteration(c, stage, r, to); }, finished);
  } catch (const std::exception& e) {
    // Interrupted, or a non-finite result: the finished stages are in the summary already; the
    // last one's design is the run's so far.
    const bool interrupted = dynamic_cast<const Interrupted*>(&e) != nullptr;
    json& s = c.summary;
    if (!s.contains("stages")) s["stages"] = json::array();
    s["stages_status"] = interrupted ? "interrupted" : "failed";
    s["stages_message"] = std::to_string(c.results.stages.size()) + " of " + std::to_string(w.stages.M + 1) +
                          " stages finished before the run " +
                          (interrupted ? std::string("was interrupted") : "failed: " + std::string(e.what()));
    if (!c.results.stages.empty()) {
      const StageResult& last = c.results.stages.back().result;
      s["design"] = design_json(w.design, last.optimization.design);
      s["objective"]["optimal"] = last.optimization.objective;
    }
    s["timings"]["optimization_s"] = seconds_since(to);
    throw;
  }
  c.log.end_progress();
  c.summary["timings"]["optimization_s"] = seconds_since(to);
  staged_summary(c, ss);
}

}  // namespace oristudio::studio
