#pragma once
// The workflow's declared options: the core's declarations (options.h) mounted at their workflow
// keys, the studio's own (output, fidelity, the load-control monitor), the fidelity presets, and
// the keys whose values are structured entries, read by dedicated parsers. From these come the
// generic walker of load_workflow, `oristudio options` (the key reference, docs/workflow-keys.md)
// and summary.json's `settings`.
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "workflow/workflow.h"
#include "workflow/yaml_reader.h"

namespace oristudio::studio {

/// Every declared option of a workflow, keyed by its full path ("analysis.newton.max_iterations").
const OptionSpecList<Workflow>& workflow_options();

/// A fidelity preset: values of declared options, applied before the workflow's own keys.
struct FidelityPreset {
  std::string name;
  std::vector<std::pair<std::string, ParamValue>> values;
};
const std::vector<FidelityPreset>& fidelity_presets();

/// A key whose value a dedicated parser reads (a plugin and its parameters, a list of structured
/// entries, ...). "supports[].fix" is a key of every entry of the list `supports`; a key below
/// another structured key is only documented here, its parser checks it.
struct StructuredKey {
  std::string key;
  std::string form;  ///< what the value is, in words ("list of {nodes, fix}")
  bool required = false;
  std::string doc;
};
const std::vector<StructuredKey>& structured_keys();
/// The keys of one entry or mapping of a structured key: entry_keys("supports[]") = {nodes, fix}.
std::vector<std::string> entry_keys(const std::string& parent, bool required_only = false);

/// A declared option the workflow gives (its YAML node, for locations).
struct GivenOption {
  const OptionSpec<Workflow>* option;
  YAML::Node node;
};

/// Reads every declared option of the workflow `root` into `w` (the fidelity preset first, then
/// the keys given), reporting unknown keys, wrong types and values out of range; structured keys
/// are left to their parsers. Returns the options given, in the order read.
std::vector<GivenOption> read_declared_options(Reader& r, const YAML::Node& root, Workflow& w);

/// Adds to w.warnings one "file:line:col: key: has no effect ..." for each option in `given` that
/// is not in force in the finished `w` (its switch is off or its condition, OptionSpec::when, does
/// not hold: `model.bend_rest_angles` without `bend_rest: list`). Call once everything the
/// conditions read is known (the pattern's panels, the design, the ensemble).
void warn_options_without_effect(const Reader& r, const std::vector<GivenOption>& given, Workflow& w);

/// summary.json's `settings`: every option in force in `w`, full key -> value (`output.dir` is
/// `output_dir` when that is not empty: the folder actually written).
nlohmann::json workflow_settings(const Workflow& w, const std::string& output_dir);

/// The key reference: plain text for the terminal, or Markdown (docs/workflow-keys.md).
std::string options_reference(bool markdown);

}  // namespace oristudio::studio
