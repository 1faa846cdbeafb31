#pragma once
// `model.calibration`: a material model calibrated from the sheet, chosen in one line of a
// workflow (docs/merlin.md). Two presets:
//  * merlin2-auto: MERLIN2's default model, number for number (core/src/model/merlin2_auto.h, a SheetCalibrator): N5B8
//    with MERLIN2's centre nodes, bending hinges at rest as is, 1e-8 I added to the tangent,
//    ogden-bar (E0 = E), enhanced-linear-spring folds (45, 315 degrees) and superlinear-bend
//    bends, every area and stiffness from E, nu, t and Ls;
//  * minimum-norm: the studio's own calibration (ModelOptions::bar_areas, minimum-norm areas
//    matching the plate's direct and Poisson terms on any panel) with calibrated-spring hinges.
#include <functional>
#include <string>

#include "base/options.h"
#include <oristudio/plugin_loader.h>
#include "model/scene.h"
#include "path/solver.h"

namespace oristudio::studio {

/// `model.calibration` and its parameters (model.E, nu, thickness, length_scale), declared in
/// calibration.cpp and mounted under `model.` by workflow_options.cpp.
struct CalibrationPreset {
  std::string name = "none";  ///< "none", "merlin2-auto" or "minimum-norm"
  double E = 0;               ///< Young's modulus of the sheet (0: not given)
  double nu = 0.33;           ///< Poisson's ratio (MERLIN2's default)
  double thickness = 0;       ///< 0: not given
  double length_scale = 0;    ///< MERLIN2's LScaleFactor (a length); 0: its default, 2 mean(L_F)
  bool enabled() const { return name != "none"; }
  static const OptionSpecList<CalibrationPreset>& Declared();
  bool IsValid(std::string* error) const { return Declared().check(*this, error); }
};

/// Applies `preset` to scene->model_options and binds a law to each of the face families bar,
/// fold and bend that scene->materials does not already bind (an explicit material wins). The
/// model settings a preset implies (merlin2-auto: N5B8, bend_rest as-is, centre on the shorter
/// diagonal, every shared edge folds, tangent shift 1e-8) are set unless `given(key)` says the
/// workflow gives that key of ModelOptions::Declared() itself ("panels", "bend_rest", ...): an
/// explicit key wins, and the calibrator's check refuses what it cannot work with.
/// Returns "" or a message saying what is wrong.
std::string apply_calibration(const CalibrationPreset& preset, const std::function<bool(const std::string&)>& given,
                              PluginLoader& loader, SceneDescription* scene);

/// Steps MERLIN2's displacement control takes for DispStep = n (PathAnalysis.m): it adds 1/n to
/// the fraction moved after every step and steps on while that sum is <= 1 (and at most n + 1
/// times). In floating point n additions of 1/n can stay below 1 (n = 80: 0.9999999999999984),
/// and MERLIN2 then takes one step past the target. Returns n or n + 1.
int merlin2_displacement_steps(int n);

/// `analysis.merlin2_steps`: when MERLIN2 would take n + 1 steps, the path takes them too: n + 1
/// increments of the same size, every prescribed displacement (n + 1)/n of its value.
void apply_merlin2_steps(SceneDescription* scene, PathOptions* path);

}  // namespace oristudio::studio
