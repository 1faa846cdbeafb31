#pragma once
// The parsers of a workflow's structured sections (the keys of structured_keys() in
// workflow_options.h: plugins, node selections, lists of entries), used by load_workflow. Every
// value goes through the typed reader (yaml_reader.h); indices are checked against what they
// index once the pattern is known.
#include <optional>
#include <string>
#include <vector>

#include "workflow/workflow.h"
#include "workflow/workflow_options.h"
#include "workflow/yaml_reader.h"

namespace oristudio::studio {

/// An index read from a workflow (a node id, a vertex), checked against the pattern's count.
struct IndexRef {
  long value = 0;
  std::string what;  ///< "node" or "vertex"
  YAML::Node node;
  std::string path;
};

/// A design entry over a node selection (design[].nodes), expanded into one coordinate variable
/// per node (or per mirror orbit) once the pattern is known (expand_node_designs).
struct NodeDesignGroup {
  size_t position = 0;  ///< where its variables go in Workflow::design
  NodeSelector nodes;
  int component = 2;
  double lower = 0, upper = 0, move = 0;  ///< move > 0: bounds are the coordinate -/+ move
  std::vector<int> mirror;                ///< axes of the mirror planes
  YAML::Node node;
  std::string path;
};

/// What the section parsers share while one workflow is read.
struct LoadState {
  Reader& r;
  PluginLoader& loader;
  Workflow& w;
  YAML::Node root;
  std::vector<IndexRef> indices;                 ///< to check against the pattern
  std::vector<std::string> pattern_real_params;  ///< real parameters of the pattern plugin
  std::vector<YAML::Node> design_nodes;          ///< the YAML entry of each design variable
  std::vector<std::string> design_paths;         ///< its key path ("design[3]")
  std::vector<NodeDesignGroup> node_designs;     ///< design[].nodes entries, to expand

  /// An index (>= 0, 64-bit), remembered for check_indices(); the value to store in an int
  /// field (a value beyond int is refused by check_indices before anything uses it).
  std::optional<int> index(const YAML::Node& n, const std::string& path, const std::string& what);
  /// The law plugin of a material family (bar or spring law), or nullptr.
  const LoadedPlugin* law(const std::string& name);
};

/// Calls read(entry, "key[k]") for each entry of the list `list` (absent: none) that is a mapping
/// of the keys entry_keys(key + "[]") with the required ones; reports the others.
template <class Read>
void for_entries(LoadState& s, const YAML::Node& list, const std::string& key, Read read) {
  if (!list) return;
  if (!list.IsSequence()) {
    s.r.error(list, key,
              "expected a list of {" + Reader::list(entry_keys(key + "[]")) + "}, got " + Reader::shown(list));
    return;
  }
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string path = key + "[" + std::to_string(k) + "]";
    if (s.r.check_keys(list[k], path, entry_keys(key + "[]"), entry_keys(key + "[]", true))) read(list[k], path);
  }
}

/// A node selection (the `nodes` of supports, loads, displacements, design); nullopt: reported.
std::optional<NodeSelector> read_nodes(LoadState& s, const YAML::Node& n, const std::string& path);

void read_plugin_paths(LoadState& s);
void read_pattern(LoadState& s);
void read_materials(LoadState& s);
/// supports, displacements, loads
void read_boundary(LoadState& s);
/// model.calibration: applied to the scene (model options, the laws of the families the
/// materials do not bind); without it, materials are required and its parameters refused.
void read_calibration(LoadState& s);
/// analysis.merlin2_steps: MERLIN2's step count applied to the path and the displacements.
void read_merlin2_steps(LoadState& s);
void read_objective(LoadState& s);
void read_design(LoadState& s);
/// The design[].nodes entries as coordinate variables of `pattern`, in place in Workflow::design.
void expand_node_designs(LoadState& s, const Pattern& pattern);
void read_constraints(LoadState& s);
/// stages.schedule
void read_schedule(LoadState& s);
/// ensemble.parameters and the checks of the ensemble block (ensemble_options.cpp)
void read_ensemble(LoadState& s);

/// Every index read against the pattern: a node id below its number of nodes.
void check_indices(LoadState& s, const Pattern& pattern);
/// Two prescribed displacements of one dof with different values (named with both locations).
void check_displacements(LoadState& s, const Pattern& pattern);

}  // namespace oristudio::studio
