#pragma once
// The state of one `oristudio run`, shared by its steps (steps.cpp): the workflow, what has been
// computed so far (read by the output writers), the summary being built and the exit code.
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "run/checkpoint.h"
#include "common/log.h"
#include "outputs/outputs.h"
#include "run/run.h"

namespace oristudio::studio {

struct RunContext {
  RunContext(const Workflow& workflow, PluginLoader& loader, Log& log, OutputFiles& out, Writers& writers);

  const Workflow& w;
  Log& log;
  OutputFiles& out;
  Writers& writers;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();

  std::vector<WeightedObjective> objectives;  ///< the workflow's objective plugins, weighted
  SceneBuilder scene;
  PathOptions path;    ///< every solve's path options, with the ticker
  Eigen::VectorXd p0;  ///< the initial design
  RunResults results;
  /// The staged run's checkpoint (checkpoint.h): loaded by --resume, extended after every stage.
  Checkpoint checkpoint;
  size_t resumed_stages = 0;  ///< stages taken from a checkpoint, not optimized again

  nlohmann::json summary;
  std::string status, message;
  int code = kExitOk;
  bool summary_written = false;
  bool interrupted = false;  ///< a signal stopped the computation (interrupt.h)
  bool stopped = false;      ///< the computation stopped early (interrupted, or a non-finite result)
  /// The input proved bad once computed (an objective parameter that does not fit the path):
  /// the run ends with kExitBadInput and writes nothing.
  bool bad_input = false;

  /// Raises the exit code to `c` if it is graver: interrupted (128 + signal) > an output not
  /// written (4) > a solver or optimizer failure (3) > ok.
  void raise_code(int c);
  /// Adds an optimizer iteration to the history. Throws NonFiniteResult (finite.h), naming the
  /// evaluation, if one of its numbers is not finite.
  void record_iteration(int stage, const IterationRecord& r);
  /// A signal stopped step `step`: the summary says so and the exit code is 128 + signal.
  void record_interruption(const std::string& step, int signal);

  /// The design problem of the workflow (variables, objectives, constraints, path, optimizer).
  DesignProblem problem() const;
  /// Runs `what` (writing outputs); a failure becomes a warning and exit code 4.
  template <class F>
  void guarded_output(const std::string& what, F&& f);
};

/// Seconds since `t0`.
double seconds_since(std::chrono::steady_clock::time_point t0);

template <class F>
void RunContext::guarded_output(const std::string& what, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    out.warn("output failed (" + what + "): " + e.what());
    raise_code(kExitOutput);
  }
}

}  // namespace oristudio::studio
