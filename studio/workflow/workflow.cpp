// load_workflow: the file, the --set edits, the declared options (a generic walker,
// workflow_options.cpp), the structured sections (scene_sections.cpp, design_sections.cpp), and
// the checks that need the pattern and the model.
#include "workflow/workflow.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "design/constraints.h"
#include "model/model_builder.h"

#include "common/output_folder.h"
#include "workflow/workflow_options.h"
#include "workflow/workflow_sections.h"

namespace oristudio::studio {

WorkflowError::WorkflowError(std::vector<std::string> m)
    : std::runtime_error(m.empty() ? "invalid workflow" : m.front()), messages_(std::move(m)) {}

namespace {

constexpr std::uintmax_t kMaxWorkflowBytes = 16u << 20;

// The YAML of a workflow file: a regular file of at most kMaxWorkflowBytes.
YAML::Node read_yaml(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(file, ec);
  if (!fs::exists(st)) throw WorkflowError({file + ": cannot open the workflow file: it does not exist"});
  if (fs::is_directory(st)) throw WorkflowError({file + ": is a folder, not a workflow file"});
  if (!fs::is_regular_file(st)) throw WorkflowError({file + ": is not a regular file (a workflow is a YAML file)"});
  if (fs::file_size(file, ec) > kMaxWorkflowBytes)
    throw WorkflowError({file + ": is larger than 16 MiB, the limit for a workflow file"});
  std::ifstream in(file);
  if (!in) throw WorkflowError({file + ": cannot open the workflow file"});
  auto at = [&](const YAML::Mark& m) {
    return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  };
  try {
    return YAML::Load(in);
  } catch (const YAML::DeepRecursion& e) {
    throw WorkflowError({at(e.mark) +
                         ": <yaml>: nested too deep: the YAML reader allows at most 2000 levels of nesting "
                         "(brackets, braces and indentation together)"});
  } catch (const YAML::ParserException& e) {
    throw WorkflowError({at(e.mark) + ": <yaml>: malformed YAML: " + e.msg});
  }
}

// What the workflow's path method moves (an unknown analysis.control is already an error).
PathDrive drive(const Workflow& w) {
  const PathMethodEntry* m = find_path_method(w.path.control.name);
  return m ? m->drive : PathDrive::Displacements;
}

// Combinations of sections that cannot go together, and what has no effect (a warning).
void check_combinations(LoadState& s) {
  Workflow& w = s.w;
  Reader& r = s.r;
  const YAML::Node& root = s.root;
  w.optimize = !w.design.empty() || !s.node_designs.empty();
  if (drive(w) == PathDrive::Displacements && root["loads"] && !w.scene.loads.empty())
    w.warnings.push_back(r.where(root["loads"], "loads") +
                         ": loads have no effect under displacement control (analysis.control: load uses them)");
  if (w.optimize && w.scene.model_options.bar_areas.enabled)  // given, or set by a minimum-norm calibration
    r.error(root["model"][w.calibration.enabled() ? "calibration" : "bar_areas"],
            w.calibration.enabled() ? "model.calibration" : "model.bar_areas",
            "calibrated bar areas follow the panel geometry, which a shape design changes, and the design "
            "gradient does not differentiate them: give the bar law's area (e.g. ogden-bar A) for an optimization");
  if (w.optimize && w.objectives.empty() && !root["objective"])
    r.error(root, "objective", "design variables are given but no objective");
  if (w.staged && !w.optimize) r.error(root["stages"], "stages", "stages need design variables (a design block)");
  if (!w.constraints.empty() && !w.optimize)
    r.error(root["constraints"], "constraints", "constraints need design variables (a design block)");
  if (root["output"] && root["output"].IsMap() && root["output"]["dir"]) {  // absent: an invalid node, not a map
    const std::string bad = output_path_problem(w.output.dir);              // "" and "/" (output_folder.h)
    if (!bad.empty()) r.error(root["output"]["dir"], "output.dir", bad);
  }
  std::string err;
  // The schedule's messages start with the entry's location (ScheduleEntry::where).
  if (r.ok() && w.staged && !w.stages.IsValid(&err)) {
    if (err.rfind(w.file, 0) == 0)
      r.raw(err);
    else
      r.error(root["stages"], "stages", err);
  }
}

// The checks that need the pattern and the model: indices, families, design coordinates,
// constraints, the path control's inputs.
void check_scene(LoadState& s) {
  Workflow& w = s.w;
  Reader& r = s.r;
  const YAML::Node& root = s.root;
  try {
    SceneBuilder sb(s.loader, w.scene);
    const Pattern pattern = sb.pattern();
    w.has_panels = !pattern.faces.empty();
    if (w.imperfection.amplitude > 0)
      w.scene.node_offsets = imperfection_offsets(w.imperfection, pattern.num_nodes(), pattern.dim);
    check_indices(s, pattern);
    if (!r.ok()) return;  // nothing below may meet an index that does not exist
    check_displacements(s, pattern);
    const SceneInstance inst = sb.build();
    expand_node_designs(s, inst.pattern);
    if (!r.ok()) return;
    w.pattern_report = inst.pattern.report;  // an importer's summary: validate prints it, run writes it
    for (const auto& m : inst.pattern.report.warnings)
      w.warnings.push_back(r.where(root["pattern"], "pattern") + ": " + m);
    for (const auto& f : pattern_families(inst.pattern)) {
      bool have = false;
      for (const auto& m : w.scene.materials) have |= m.family == f;
      if (!have)
        r.error(root["materials"], "materials." + f,
                "missing material for element family '" + f + "' of pattern '" + w.scene.pattern + "'");
    }
    // Without panels model.panels has no effect at all: warn_options_without_effect says so.
    if (const std::string note = panel_scheme_note(inst.pattern, w.scene.model_options);
        w.has_panels && !note.empty()) {
      const bool in_model = root["model"] && root["model"].IsMap() && root["model"]["panels"];
      w.warnings.push_back(
          r.where(in_model ? root["model"]["panels"] : root["fidelity"], in_model ? "model.panels" : "fidelity") +
          ": " + note);
    }
    for (size_t k = 0; k < w.design.size(); ++k) {
      auto& v = w.design[k];
      const std::string& path = s.design_paths[k];
      for (const auto& l : v.coordinates)
        if (l.component >= inst.pattern.dim)
          r.error(s.design_nodes[k], path,
                  "node " + std::to_string(l.node) + " component " + std::string(1, "xyz"[l.component]) +
                      " does not exist (the pattern's nodes are " + std::to_string(inst.pattern.dim) + "D)");
      if (r.ok() && std::isnan(v.initial) && v.is_coordinate())
        v.initial = inst.pattern.nodes(v.coordinates[0].node, v.coordinates[0].component) / v.coordinates[0].factor;
      if (r.ok() && v.is_coordinate() && (v.initial < v.lower || v.initial > v.upper))
        r.error(
            s.design_nodes[k], path,
            "the initial value " + std::to_string(v.initial) + " (the pattern's coordinate) is outside [lower, upper]");
    }
    for (const auto& c : w.constraints) {
      try {
        evaluate_constraint(c, inst);
      } catch (const std::exception& e) {
        r.raw(e.what());
      }
    }
    if (drive(w) == PathDrive::Displacements) {
      if (!root["displacements"])
        r.error(root, "displacements", "missing required key 'displacements': the prescribed displacement path");
      else if (inst.bc.prescribed.empty())
        r.error(root["displacements"], "displacements", "no degree of freedom is prescribed");
      return;
    }
    if (!root["loads"])
      r.error(root, "loads", "missing required key 'loads': load control (analysis.control: load) needs nodal loads");
    else if (inst.bc.loads.empty())
      r.error(root["loads"], "loads", "the loads are all zero");
    if (w.optimize)
      r.error(root["design"], "design", "optimization under load control is not supported: use displacement control");
    if (w.monitor_node >= 0) {
      if (w.monitor_node >= inst.model.num_nodes() || w.monitor_component >= inst.model.dim)
        r.error(root["analysis"]["load"]["monitor"], "analysis.load.monitor",
                "node " + std::to_string(w.monitor_node) + " component " + std::string(1, "xyz"[w.monitor_component]) +
                    " does not exist in the model (" + std::to_string(inst.model.num_nodes()) + " " +
                    std::to_string(inst.model.dim) + "D nodes)");
      else
        w.path.load.monitored_dof = w.monitor_node * inst.model.dim + w.monitor_component;
    }
  } catch (const ModelOptionError& e) {
    // At the key when the workflow gives it, else at the model block (set by a calibration).
    const YAML::Node model = root["model"];
    const bool given = model.IsMap() && model[e.key()];
    r.error(given ? model[e.key()] : model ? model : root["pattern"], "model." + e.key(), e.detail());
  } catch (const std::exception& e) {
    // Messages from node selections and materials already carry their location.
    const std::string m = e.what();
    if (m.rfind(w.file + ":", 0) == 0)
      r.raw(m);
    else
      r.error(root["pattern"], "pattern", m);
  }
}

}  // namespace

Workflow load_workflow(const std::string& file, const std::vector<std::string>& overrides, PluginLoader& loader) {
  Workflow w;
  w.file = file;
  YAML::Node root = read_yaml(file);
  if (!root || !root.IsMap())
    throw WorkflowError({file + ":1:1: <top>: a workflow is a YAML mapping with keys pattern, materials, ..."});
  Reader r(file);
  for (const auto& o : overrides)
    if (const auto n = apply_override(root, o, file)) r.mark_overridden(*n);

  LoadState s{r, loader, w, root, {}, {}, {}};
  const std::vector<GivenOption> given = read_declared_options(r, root, w);
  if (root["name"])
    if (auto v = r.string(root["name"], "name")) w.name = *v;
  if (w.name.empty()) w.name = std::filesystem::path(file).stem().string();
  read_plugin_paths(s);
  read_pattern(s);
  read_materials(s);
  read_boundary(s);
  read_calibration(s);
  read_merlin2_steps(s);
  read_objective(s);
  read_design(s);
  read_constraints(s);
  read_schedule(s);
  read_ensemble(s);
  check_combinations(s);
  if (!r.ok()) throw WorkflowError(r.errors());
  check_scene(s);
  if (!r.ok()) throw WorkflowError(r.errors());
  warn_options_without_effect(r, given, w);
  return w;
}

}  // namespace oristudio::studio
