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

#include <oristudio/design.h>

namespace oristudio::studio {

struct Checkpoint {
  /// run_fingerprint() of the run that wrote it.
  std::string fingerprint;
  /// The optimizations of stages 0, 1, ... that finished.
  std::vector<OptimizationSummary> stages;
};

/// What makes two runs the same computation: the program version, the workflow file's bytes
/// and the --set / --unset edits, in order (FNV-1a, 64 bits, as hex).
std::string run_fingerprint(const std::string& workflow_file, const std::vector<std::string>& overrides);

/// The checkpoint as JSON text.
std::string checkpoint_text(const Checkpoint& c);
/// Parses checkpoint_text(); nullopt (and `why`) when it is not a checkpoint.
std::optional<Checkpoint> parse_checkpoint(const std::string& text, std::string* why);

}  // namespace oristudio::studio
