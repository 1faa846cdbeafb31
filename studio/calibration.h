#pragma once
// `model.calibration`: a material model calibrated from the sheet, chosen in one line of a
// workflow (docs/merlin.md). Two presets:
//  * merlin2-auto: MERLIN2's default model, number for number (studio/merlin2_auto.h, a SheetCalibrator): N5B8
//    with MERLIN2's centre nodes, bending hinges at rest as is, 1e-8 I added to the tangent,
//    ogden-bar (E0 = E), enhanced-linear-spring folds (45, 315 degrees) and superlinear-bend
//    bends, every area and stiffness from E, nu, t and Ls;
//  * minimum-norm: the studio's own calibration (ModelOptions::bar_areas, minimum-norm areas
//    matching the plate's direct and Poisson terms on any panel) with calibrated-spring hinges.
#include <string>

#include <oristudio/plugin_loader.h>
#include <oristudio/scene.h>
#include <oristudio/solver.h>

namespace oristudio::studio {

struct CalibrationPreset {
  std::string name;           ///< "merlin2-auto" or "minimum-norm"
  double E = 0;               ///< Young's modulus of the sheet
  double nu = 0.33;           ///< Poisson's ratio (MERLIN2's default)
  double thickness = 0;
  double length_scale = 0;    ///< MERLIN2's LScaleFactor (a length); 0: its default, 2 mean(L_F)
  bool panels_given = false;  ///< model.panels was set: keep it (merlin2-auto still needs N5B8)
  bool bend_rest_given = false;
};

/// The preset names, for messages.
inline const char* calibration_names() { return "merlin2-auto or minimum-norm"; }

/// Applies `preset` to scene->model_options and binds a law to each of the face families bar,
/// fold and bend that scene->materials does not already bind (an explicit material wins).
/// Returns "" or a message saying what is wrong.
std::string apply_calibration(const CalibrationPreset& preset, PluginLoader& loader, SceneDescription* scene);

/// Steps MERLIN2's displacement control takes for DispStep = n (PathAnalysis.m): it adds 1/n to
/// the fraction moved after every step and steps on while that sum is <= 1 (and at most n + 1
/// times). In floating point n additions of 1/n can stay below 1 (n = 80: 0.9999999999999984),
/// and MERLIN2 then takes one step past the target. Returns n or n + 1.
int merlin2_displacement_steps(int n);

/// `analysis.merlin2_steps`: when MERLIN2 would take n + 1 steps, the path takes them too: n + 1
/// increments of the same size, every prescribed displacement (n + 1)/n of its value.
void apply_merlin2_steps(SceneDescription* scene, PathOptions* path);

}  // namespace oristudio::studio
