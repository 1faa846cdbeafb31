#pragma once
// A staged run's resume checkpoint (docs/reliability.md, "Resume"). After every finished stage
// the run writes checkpoint.json into its folder: the run's fingerprint and the optimization of
// each finished stage (every number bitwise, as a hexadecimal float). `oristudio run FILE
// --resume` takes the checkpoint of the last interrupted or killed run into the same output
// folder, if its fingerprint matches, and run_stages continues after its stages, re-analysing
// them (bitwise as the first time) instead of optimizing them again.
#include <optional>
#include <string>
#include <vector>

#include "design/design.h"
#include <oristudio/plugin_loader.h>

#include "workflow/workflow.h"

namespace oristudio::studio {

struct Checkpoint {
  /// run_fingerprint() of the run that wrote it.
  std::string fingerprint;
  /// The optimizations of stages 0, 1, ... that finished.
  std::vector<OptimizationSummary> stages;
};

/// The files whose bytes decide a run's results: the running program, the workflow file, the
/// library of every plugin the workflow names (pattern, laws, objectives) and every file a
/// plugin parameter names (declared a path, e.g. fold-file's `file`). Plugins are loaded
/// already (the workflow was validated).
std::vector<std::string> run_inputs(const Workflow& w, PluginLoader& loader);

/// What makes two runs the same computation: the program version, the bytes of `inputs`
/// (run_inputs()), in order, and the --set / --unset edits, in order (FNV-1a, 64 bits, as hex).
/// A file that cannot be read counts as empty.
std::string run_fingerprint(const std::vector<std::string>& inputs, const std::vector<std::string>& overrides);

/// The checkpoint as JSON text.
std::string checkpoint_text(const Checkpoint& c);
/// Parses checkpoint_text(); nullopt (and `why`) when it is not a checkpoint.
std::optional<Checkpoint> parse_checkpoint(const std::string& text, std::string* why);

}  // namespace oristudio::studio
