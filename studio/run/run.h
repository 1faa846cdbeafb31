#pragma once
// Runs a validated workflow: analysis of the initial design, optional optimization, analysis of
// the optimum, and every output (summary.json, CSV, VTU/PVD, PNG snapshots and plots), written
// into a fresh folder that replaces the output folder when the run ends (output_folder.h).
#include <string>

#include "workflow/workflow.h"

namespace oristudio::studio {

/// Exit codes of `oristudio` (documented in docs/cli.md).
enum ExitCode {
  kExitOk = 0,
  kExitInternal = 1,  ///< a bug or an unexpected exception
  kExitBadInput = 2,  ///< malformed workflow, unknown key, plugin problems, degenerate pattern
  kExitSolver = 3,    ///< the analysis or the optimization did not converge
  kExitOutput = 4,    ///< an output could not be written, or the output folder cannot be used
  kExitSigint = 130,  ///< interrupted by SIGINT (128 + 2): the summary says `interrupted`
  kExitSigterm = 143  ///< interrupted by SIGTERM (128 + 15)
};

struct RunOptions {
  std::string output_dir;  ///< overrides the workflow's output.dir when not empty
  bool quiet = false;
  /// No warnings on stderr either (they are in summary.json): the cases of an ensemble.
  bool silent = false;
  /// The --set / --unset edits applied to the workflow, in order (they identify the run for
  /// --resume: checkpoint.h).
  std::vector<std::string> overrides;
  /// --resume: a staged run continues after the stages an interrupted or killed run into the
  /// same output folder finished (checkpoint.h).
  bool resume = false;
};

/// Runs `w` and returns the exit code. Messages go to stderr. SIGINT and SIGTERM stop the run at
/// the next increment or iteration (interrupt.h): exit code 130 or 143.
int run_workflow(const Workflow& w, PluginLoader& loader, const RunOptions& options);

}  // namespace oristudio::studio
