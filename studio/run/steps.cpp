// The steps of a run (steps.h), except the staged continuation (staged_step.cpp).
#include "run/steps.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "base/atomic_file.h"
#include <oristudio/version.h>

#include "common/finite.h"
#include "common/interrupt.h"
#include "common/output_folder.h"
#include "common/pattern_report.h"
#include "outputs/summary_json.h"
#include "workflow/design_problem.h"

namespace oristudio::studio {

using json = nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

RunContext::RunContext(const Workflow& workflow, PluginLoader& loader, Log& l, OutputFiles& o, Writers& ws)
    : w(workflow), log(l), out(o), writers(ws), scene(loader, workflow.scene), path(workflow.path) {
  // Objectives are plugins named by the workflow (already loaded by validation).
  objectives = workflow_objectives(w, loader);
  // Every converged increment of every solve is a boundary at which a signal stops the run.
  path.progress = [this](const PathProgress& p) {
    check_interrupt();
    log.increment(p);
  };
  p0.resize(w.design.size());
  for (size_t k = 0; k < w.design.size(); ++k) p0[k] = w.design[k].initial;
  results.workflow = &w;
  summary["oristudio_version"] = ORISTUDIO_VERSION_STRING;
  summary["workflow"] = w.file;
  summary["name"] = w.name;
  if (!w.pattern_report.figures.empty()) summary["import"] = pattern_report_json(w.pattern_report);
}

void RunContext::raise_code(int c) {
  auto rank = [](int x) { return x >= 128 ? 3 : x == kExitOutput ? 2 : x == kExitSolver ? 1 : 0; };
  if (rank(c) > rank(code)) code = c;
}

void RunContext::record_iteration(int stage, const IterationRecord& r) {
  const std::string bad = nonfinite_iteration(r, w.design);
  if (!bad.empty()) throw NonFiniteResult(bad);
  results.history.push_back({stage, r});
}

void RunContext::record_interruption(const std::string& step, int signal) {
  interrupted = stopped = true;
  raise_code(128 + signal);
  status = "interrupted";
  message =
      "interrupted by " + signal_name(signal) + " during the " + step + " step; the outputs of what finished are kept";
  summary["interrupted"] = {{"signal", signal_name(signal)}, {"step", step}};
  log.end_progress();
}

DesignProblem RunContext::problem() const {
  DesignProblem P;
  P.variables = w.design;
  P.objectives = objectives;
  P.constraints = w.constraints;
  P.path = path;
  P.optimizer = w.optimizer;
  return P;
}

void analyse(RunContext& c, const std::string& tag, const Eigen::VectorXd& p, DesignEvaluation& ev) {
  const auto ta = std::chrono::steady_clock::now();
  c.log.info("analysing the " + tag + " design");
  c.log.set_phase("analysing the " + tag + " design:");
  ev = evaluate_design(c.scene, c.w.design, c.objectives, c.path, p, false);
  check_finite(ev, "the " + tag + " design");
  c.log.end_progress();
  c.log.set_phase("");
  c.summary["timings"]["analysis_" + tag + "_s"] = seconds_since(ta);
}

namespace {

// The first bifurcation point with a non-finite number, named; "".
std::string nonfinite_point(const BifurcationDiagram& bd) {
  for (const Branch& b : bd.branches)
    for (size_t k = 0; k < b.points.size(); ++k) {
      const BifurcationPoint& p = b.points[k];
      bool ok = std::isfinite(p.load_factor) && std::isfinite(p.displacement) && std::isfinite(p.energy.total()) &&
                std::isfinite(p.reaction) && std::isfinite(p.min_eigenvalue);
      for (double e : p.lowest_eigenvalues) ok = ok && std::isfinite(e);
      if (!ok)
        return "a number overflowed at branch " + std::to_string(b.id) + ", point " + std::to_string(k) + " (step " +
               std::to_string(p.step) + ")";
    }
  return "";
}

void analyse_initial(RunContext& c) {
  DesignEvaluation& initial = c.results.initial;
  analyse(c, "initial", c.p0, initial);
  if (initial.objective_error) {
    // A parameter that cannot fit the path is bad input, found once the path is known.
    std::cerr << initial.message << "\noristudio: nothing was written\n";
    c.bad_input = true;
    c.code = kExitBadInput;
    return;
  }
  if (initial.scene.model.num_dofs() > 0) {
    std::vector<std::string> motions;
    const int nfree = initial.scene.bc.free_rigid_motions(initial.scene.model.X0, initial.scene.model.dim, &motions);
    if (nfree > 0) {
      std::string list;
      for (const auto& m : motions) list += (list.empty() ? "" : ", ") + m;
      c.out.warn("the supports leave " + std::to_string(nfree) + " rigid-body motion(s) free (" + list +
                 "): equilibria are not unique and stable tracking may record switches that change "
                 "no energy; hold more dofs under supports");
    }
  }
  c.results.axis = DisplacementAxis(c.w, initial.scene, initial.path);
  c.summary["controls"] = c.results.axis.json();
  c.summary["analysis"]["initial"] = path_json(initial.path, initial.scene, c.results.axis);
  if (!c.objectives.empty() && initial.ok) c.summary["objective"]["initial"] = initial.objective;
  c.summary["initial_design"] = design_json(c.w.design, c.p0);
  // The path converged but an objective is undefined there: the design is infeasible.
  c.status = initial.ok                  ? "converged"
             : initial.path.summary.ok() ? to_string(Termination::Infeasible)
                                         : to_string(initial.path.summary.termination);
  c.message = initial.ok ? "analysis completed" : initial.message;
  if (!initial.ok) c.raise_code(kExitSolver);
  // An analysis has a verdict too (an optimization's is that of its optimum): an ensemble maps it.
  if (initial.ok && !c.w.optimize && c.w.path.control != PathControl::Load)
    add_verdict(c.summary, assess_bistability(initial.scene, initial.path), energy_barrier(initial.path));
}

// The bifurcation diagram of the initial design (small scenes).
void bifurcation(RunContext& c) {
  const auto tb = std::chrono::steady_clock::now();
  c.log.info("tracing the bifurcation diagram (" + std::to_string(c.w.bifurcation_options.steps) + " steps)");
  const DesignEvaluation& initial = c.results.initial;
  c.results.bifurcation = trace_bifurcation(initial.scene.model, initial.scene.bc, c.w.bifurcation_options);
  const BifurcationDiagram& bd = *c.results.bifurcation;
  c.summary["timings"]["bifurcation_s"] = seconds_since(tb);
  const std::string bad = nonfinite_point(bd);
  if (!bad.empty()) {
    // Not written: the diagram fails, the rest of the run goes on.
    c.summary["bifurcation"] = {{"status", "failed"}, {"message", bad}};
    c.out.warn("bifurcation diagram: " + bad);
    c.results.bifurcation.reset();
    c.raise_code(kExitSolver);
    return;
  }
  int unstable = 0;
  for (const auto& seg : stability_segments(bd)) unstable += !seg.stable;
  c.summary["bifurcation"] = {{"status", to_string(bd.summary.termination)},
                              {"message", bd.summary.message},
                              {"branches", bd.branches.size()},
                              {"unstable_segments", unstable}};
  if (bd.summary.termination != Termination::Converged) c.out.warn("bifurcation diagram: " + bd.summary.message);
}

// One optimization, then the analysis of its optimum.
void optimise(RunContext& c) {
  const Workflow& w = c.w;
  const auto to = std::chrono::steady_clock::now();
  c.log.info("optimizing " + std::to_string(w.design.size()) + " design variable(s) with " + w.optimizer.algorithm);
  OptimizationSummary os = optimize_design(c.scene, c.problem(), [&](const IterationRecord& r) {
    c.record_iteration(0, r);
    test_signal_point("after-iteration", r.iteration);
    check_interrupt();
    std::ostringstream m;
    m << "iteration " << r.iteration << "  objective " << r.objective << "  optimality " << r.first_order_optimality
      << "  elapsed " << static_cast<int>(seconds_since(to)) << " s";
    c.log.progress(m.str());
    c.log.set_phase(m.str());
  });
  c.log.end_progress();
  json& s = c.summary;
  s["timings"]["optimization_s"] = seconds_since(to);
  s["optimizer"] = {
      {"algorithm", w.optimizer.algorithm}, {"status", to_string(os.termination)},
      {"nlopt_result", os.nlopt_result},    {"message", os.message},
      {"iterations", os.iterations},        {"evaluations", os.evaluations},
      {"rejected_designs", os.rejected},    {"numerical_geometry_jacobian", os.numerical_geometry_jacobian}};
  if (!w.constraints.empty()) s["constraint_residuals"] = residuals_json(w.constraints, os.constraint_residuals);
  if (os.numerical_geometry_jacobian)
    c.out.warn("the pattern provides no exact node Jacobian: d(X0)/d(parameters) by central differences");
  c.status = to_string(os.termination);
  c.message = os.message;
  if (os.termination != Termination::Converged) c.raise_code(kExitSolver);
  s["design"] = design_json(w.design, os.design);
  s["objective"]["optimal"] = os.objective;
  s["iterations"] = os.iterations;
  DesignEvaluation& optimal = c.results.optimal;
  analyse(c, "optimal", os.design, optimal);
  c.results.have_optimal = optimal.ok;
  s["analysis"]["optimal"] = path_json(optimal.path, optimal.scene, c.results.axis);
  if (optimal.ok) {
    add_verdict(s, assess_bistability(optimal.scene, optimal.path), energy_barrier(optimal.path));
  }
}

// Every writer, each on its own: a failing format does not keep the others from being written.
void write_outputs(RunContext& c) {
  const auto tw = std::chrono::steady_clock::now();
  if (!c.w.optimize) c.summary["design"] = design_json(c.w.design, c.p0);
  c.guarded_output("output folder", [&] { make_dirs(c.out.dir()); });
  for (auto& writer : c.writers) {
    // Between two formats is a boundary too: a signal now keeps the formats written so far.
    // (After an interruption of the computation, every format is written: a second signal
    // ends the process at once.)
    if (!c.interrupted && interrupt_signal() != 0) {
      c.record_interruption("write outputs", interrupt_signal());
      break;
    }
    c.guarded_output(writer->name(), [&] { writer->write(c.results, c.out); });
  }
  c.summary["timings"]["output_s"] = seconds_since(tw);
}

// summary.json, written last.
void summarise(RunContext& c) {
  json& s = c.summary;
  // A checkpoint is part of an interrupted run only: a run that ended has nothing to resume.
  if (!c.interrupted) {
    const auto& f = c.out.files();
    if (std::find(f.begin(), f.end(), kCheckpointFile) != f.end()) c.out.remove(kCheckpointFile);
  }
  // The last guard (finite.h): a number that escaped the checks of the results is not written.
  const std::vector<std::string> bad = null_nonfinite(s);
  if (!bad.empty()) {
    std::string keys;
    for (const auto& k : bad) keys += (keys.empty() ? "" : ", ") + k;
    c.out.warn("summary.json: not finite, written as null: " + keys);
    c.raise_code(kExitSolver);
  }
  s["status"] = c.status;
  s["message"] = c.message;
  s["timings"]["total_s"] = seconds_since(c.t0);
  s["warnings"] = c.out.warnings();
  s["exit_code"] = c.code;
  std::vector<std::string> files = c.out.files();
  files.push_back("summary.json");
  s["files"] = files;
  try {
    make_dirs(c.out.dir());
    write_file_atomic(c.out.path("summary.json"), s.dump(2) + "\n");
    c.summary_written = true;
  } catch (const std::exception& e) {
    std::cerr << "oristudio: error: " << e.what() << "\n";
    c.raise_code(kExitOutput);
  }
}

bool always(const RunContext&) { return true; }
bool bifurcation_applies(const RunContext& c) { return c.w.bifurcation && c.results.initial.ok; }
bool optimise_applies(const RunContext& c) { return c.w.optimize && c.results.initial.ok && !c.w.staged; }
bool staged_applies(const RunContext& c) { return c.w.optimize && c.results.initial.ok && c.w.staged; }

}  // namespace

const std::vector<Step>& run_steps() {
  static const std::vector<Step> steps = {
      {"analyse", always, analyse_initial, true},      {"bifurcation", bifurcation_applies, bifurcation, true},
      {"optimise", optimise_applies, optimise, true},  {"staged", staged_applies, run_staged, true},
      {"write outputs", always, write_outputs, false}, {"summarise", always, summarise, false}};
  return steps;
}

void run_pipeline(RunContext& c) {
  for (const Step& step : run_steps()) {
    if (step.computes && c.stopped) continue;
    if (!step.applies(c)) continue;
    if (!step.computes) {
      step.run(c);
      continue;
    }
    try {
      check_interrupt();  // a signal between two steps
      step.run(c);
    } catch (const Interrupted& e) {
      c.record_interruption(step.name, e.signal());
    } catch (const NonFiniteResult& e) {
      c.stopped = true;
      c.status = "failed";
      c.message = e.what();
      c.raise_code(kExitSolver);
    }
    if (c.bad_input) return;
  }
}

}  // namespace oristudio::studio
