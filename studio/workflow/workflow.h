#pragma once
// Workflow files: YAML -> a validated Workflow, with every problem reported as
// `file:line:column: key.path: message`. Validation uses the plugins' own parameter
// declarations, so what `oristudio plugins` documents is exactly what a workflow accepts.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "path/bifurcation.h"
#include "design/design.h"
#include <oristudio/plugin_loader.h>
#include "model/scene.h"
#include "path/solver.h"
#include "design/stages.h"

#include "workflow/calibration.h"
#include "workflow/ensemble_options.h"

namespace oristudio::studio {

/// Bad input: carries every message found (each already `file:line:col: key: message`).
class WorkflowError : public std::runtime_error {
 public:
  explicit WorkflowError(std::vector<std::string> messages);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

struct OutputOptions {
  std::string dir = "out";
  bool vtu = true;
  bool png = true;
  int png_every = 0;  ///< 0: png_frames spread over the path
  int png_frames = 30;
  int width = 800, height = 600;
  std::string png_color_by = "none";
  bool png_creases = true;
  bool png_ghost = false;
  bool png_profile = false;
  std::string png_view = "auto";
  double png_azimuth = 40, png_elevation = 35;
  bool animation = false;
  std::string animation_format = "gif";
  double animation_fps = 10;
  int animation_width = 0;  ///< 0: the frames' width
  bool plots = true;
  bool csv = true;
  /// Exports (docs/outputs.md, "Exports"): FOLD with frames, OBJ and binary STL of chosen states.
  bool fold = false;
  int fold_every = 1;
  bool fold_simulator = false;  ///< also <tag>_simulator.fold (fold_simulator_document)
  bool obj = false;
  bool stl = false;
  std::string mesh_states = "final";  ///< final | ends | every
  int mesh_every = 10;
  double mesh_thickness = 0;
  /// Declared in studio/workflow/workflow_options.cpp, with the same machinery as the core's options.
  static const OptionSpecList<OutputOptions>& Declared();
  bool IsValid(std::string* error) const { return Declared().check(*this, error); }
};

/// One `objective` entry: the plugin, its weight and parameters, and where it was written.
struct ObjectiveSpec {
  std::string plugin;
  double weight = 1;
  ParamSet params;
  std::string where;  ///< "file:line:col: key.path", for messages
};

struct Workflow {
  std::string file;
  std::string name;
  std::string fidelity = "none";  ///< none | draft | standard | exact (workflow_options.h)
  std::vector<std::string> plugin_paths;
  /// Things validation accepted but a person should know (a key that has no effect here),
  /// each "file:line:col: key: message"; `run` logs them and lists them in summary.json.
  std::vector<std::string> warnings;
  /// How the pattern plugin made the pattern (an importer's summary; empty for generators).
  PatternReport pattern_report;
  SceneDescription scene;
  /// model.calibration and its parameters: applied to scene (its model options and the laws it
  /// binds) once the workflow is read.
  CalibrationPreset calibration;
  bool has_panels = false;  ///< the pattern has faces: the model options apply
  PathOptions path;
  /// analysis.merlin2_steps: MERLIN2's step count (apply_merlin2_steps, calibration.h), applied
  /// to path and the prescribed displacements once the workflow is read.
  bool merlin2_steps = false;
  /// analysis.load.monitor: the node and component (0, 1, 2) reported under load control
  /// (path.load.monitored_dof is set from them); node -1: the dof of the largest load.
  int monitor_node = -1;
  int monitor_component = 2;
  std::vector<ObjectiveSpec> objectives;  ///< the `objective` entries, in order
  std::vector<DesignVariable> design;
  std::vector<ConstraintSpec> constraints;
  // A block's switch and its settings are kept side by side (optimize + optimizer, staged +
  // stages, bifurcation + bifurcation_options, has_ensemble + ensemble), not as std::optional:
  // `stages` and `bifurcation` are declared keys of their own (`stages: false`, `bifurcation:
  // true`; a mapping turns them on), optimize and has_ensemble say whether a design or ensemble
  // block is given, and the settings under each keep their declared defaults, which `settings`
  // in summary.json and `oristudio options` report whether or not the block is on.
  bool optimize = false;
  OptimizerOptions optimizer;
  bool staged = false;
  StageSchedule stages;
  bool bifurcation = false;  ///< trace the bifurcation diagram of the initial design
  BifurcationOptions bifurcation_options;
  OutputOptions output;
  /// imperfection: node coordinates perturbed (seeded); scene.node_offsets holds the offsets.
  ImperfectionOptions imperfection;
  /// The `ensemble:` block (oristudio sweep); `run` analyses the base workflow and warns.
  bool has_ensemble = false;
  EnsembleOptions ensemble;
};

/// Parses and validates `file`, applying `overrides` ("key.path=value") first.
/// Loads exactly the plugins the workflow names. Throws WorkflowError on bad input.
Workflow load_workflow(const std::string& file, const std::vector<std::string>& overrides, PluginLoader& loader);

}  // namespace oristudio::studio
