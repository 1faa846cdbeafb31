// model.calibration through the workflow loader: the keys are declared (workflow-keys.md), the
// preset sets MERLIN2's model unless a key is given, materials may be left out, and what cannot
// work is refused naming the key (exit 2 in the CLI).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "workflow/workflow.h"
#include "workflow/workflow_options.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

const std::string kUnitCell = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/merlin2-unitcell-auto.yaml";
const std::string kOneCrease3d = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/one-crease-3d.yaml";

// The loader's messages for `file` with `sets`, or none when it accepts them.
std::vector<std::string> refusals(const std::string& file, const std::vector<std::string>& sets) {
  PluginLoader loader;
  try {
    load_workflow(file, sets, loader);
  } catch (const WorkflowError& e) {
    return e.messages();
  }
  return {};
}

}  // namespace

TEST_CASE("calibration: merlin2-auto in one line sets MERLIN2's model and binds the laws, materials left out",
          "[calibration][loader]") {
  PluginLoader loader;
  const Workflow w = load_workflow(kUnitCell, {}, loader);
  const ModelOptions& o = w.scene.model_options;
  CHECK(o.panels == PanelScheme::N5B8);
  CHECK(o.centre == PanelCentre::ShorterDiagonal);
  CHECK(o.bend_rest == BendRest::AsIs);
  CHECK(o.fold_every_shared_edge);
  CHECK(o.tangent_shift == 1e-8);
  REQUIRE(o.calibrator);
  CHECK(o.calibrator->name() == "merlin2-auto");
  std::map<std::string, std::string> laws;
  for (const auto& m : w.scene.materials) laws[m.family] = m.law;
  CHECK(laws == std::map<std::string, std::string>{
                    {"bar", "ogden-bar"}, {"fold", "enhanced-linear-spring"}, {"bend", "superlinear-bend"}});
  // summary.json's settings come from the declarations: the preset's values are those in force.
  const auto s = workflow_settings(w, "");
  CHECK(s.at("model.calibration") == "merlin2-auto");
  CHECK(s.at("model.E") == 1e3);
  CHECK(s.at("model.nu") == 0.3);
  CHECK(s.at("model.length_scale") == 2.0);
  CHECK(s.at("model.centre") == "shorter-diagonal");
  CHECK(s.at("model.tangent_shift") == 1e-8);
  CHECK(s.at("model.bend_rest") == "as-is");
  CHECK_FALSE(s.contains("model.bend_rest_angle"));  // only with bend_rest: angle
  CHECK(s.at("analysis.merlin2_steps") == false);
}

TEST_CASE("calibration: an explicit model key wins over the preset's", "[calibration][loader]") {
  PluginLoader loader;
  const Workflow w =
      load_workflow(kUnitCell, {"model.tangent_shift=0", "model.bend_rest=angle", "model.bend_rest_angle=170"}, loader);
  CHECK(w.scene.model_options.tangent_shift == 0);
  CHECK(w.scene.model_options.bend_rest == BendRest::Angle);
  const SceneInstance inst = SceneBuilder(loader, w.scene).build();
  int bends = 0;
  for (const auto& h : inst.model.hinges)
    if (inst.model.families[h.family].name == "bend") {
      CHECK(h.theta0 == Approx(170 * M_PI / 180).epsilon(1e-15));
      ++bends;
    }
  CHECK(bends == 16);
  // ... and the calibrator refuses what it cannot work with.
  const auto m = refusals(kUnitCell, {"model.panels=N4B5"});
  REQUIRE(m.size() == 1);
  CHECK_THAT(m[0], Catch::Contains(": model.calibration: merlin2-auto: ") && Catch::Contains("needs panels N5B8"));
  const auto c = refusals(kUnitCell, {"model.centre=crossing"});
  REQUIRE(c.size() == 1);
  CHECK_THAT(c[0], Catch::Contains("model.calibration") && Catch::Contains("centre"));
}

TEST_CASE("calibration: bend rest angles one per bending hinge (model.bend_rest: list)", "[calibration][loader]") {
  std::string list = "model.bend_rest_angles=[";
  for (int k = 0; k < 16; ++k) list += (k ? "," : "") + std::to_string(170 + k);
  PluginLoader loader;
  const Workflow w = load_workflow(kUnitCell, {"model.bend_rest=list", list + "]"}, loader);
  const SceneInstance inst = SceneBuilder(loader, w.scene).build();
  int bends = 0;
  for (const auto& h : inst.model.hinges)
    if (inst.model.families[h.family].name == "bend") {
      CHECK(h.theta0 == Approx((170 + bends) * M_PI / 180).epsilon(1e-15));
      CHECK_FALSE(h.rest_from_geometry);
      ++bends;
    }
  CHECK(bends == 16);
  // A list that does not fit the model is refused naming the key and both counts.
  const auto m = refusals(kUnitCell, {"model.bend_rest=list", "model.bend_rest_angles=[180,180]"});
  REQUIRE(m.size() == 1);
  CHECK_THAT(m[0], Catch::Contains(": model.bend_rest_angles: lists 2 angles, the model has 16 bending hinges"));
  // Each angle is a dihedral angle in (0, 360) degrees.
  const auto r = refusals(kUnitCell, {"model.bend_rest=list", "model.bend_rest_angles=[180,360]"});
  REQUIRE(r.size() == 1);
  CHECK_THAT(r[0], Catch::Contains("model.bend_rest_angles"));
}

TEST_CASE("calibration: what is missing or has no effect is refused naming its key", "[calibration][loader]") {
  SECTION("a calibration without E or thickness") {
    const auto m = refusals(kUnitCell, {"model.E=~"});
    REQUIRE(m.size() == 1);
    CHECK_THAT(m[0],
               Catch::EndsWith(": model.calibration: merlin2-auto: needs model.E, the sheet's Young's modulus (> 0)"));
    const auto t = refusals(kUnitCell, {"model.thickness=~"});
    REQUIRE(t.size() == 1);
    CHECK_THAT(t[0], Catch::Contains("needs model.thickness"));
  }
  SECTION("a parameter without a calibration") {
    const auto m = refusals(kOneCrease3d, {"model.E=1000"});
    REQUIRE(m.size() == 1);
    CHECK_THAT(m[0], Catch::EndsWith(":(--set): model.E: is a parameter of model.calibration, which is not given"));
  }
  SECTION("no materials and no calibration") {
    const auto m = refusals(kUnitCell, {"model.calibration=~"});
    REQUIRE_FALSE(m.empty());
    CHECK_THAT(m[0], Catch::Contains(": materials: missing required key 'materials' (or a model.calibration"));
  }
  SECTION("an unknown preset, with its choices") {
    const auto m = refusals(kUnitCell, {"model.calibration=merlin2"});
    REQUIRE(m.size() == 1);
    CHECK_THAT(m[0], Catch::Contains("model.calibration") && Catch::Contains("merlin2-auto") &&
                         Catch::Contains("minimum-norm"));
  }
  SECTION("MERLIN2's step count under load control") {
    const auto m = refusals(
        kUnitCell, {"analysis.merlin2_steps=true", "analysis.control=load", "loads=[{nodes: centre, force: {z: -1}}]"});
    REQUIRE_FALSE(m.empty());
    CHECK_THAT(m[0], Catch::Contains("analysis.merlin2_steps: MERLIN2's step count is that of displacement control"));
  }
}

TEST_CASE("calibration: analysis.merlin2_steps takes MERLIN2's n + 1 steps where its sum stays below 1",
          "[calibration][loader]") {
  CHECK(merlin2_displacement_steps(150) == 150);
  CHECK(merlin2_displacement_steps(80) == 81);
  PluginLoader loader;
  const Workflow w = load_workflow(kUnitCell, {"analysis.increments=80", "analysis.merlin2_steps=true"}, loader);
  CHECK(w.path.increments == 81);
  REQUIRE(w.scene.displacements.size() == 1);
  CHECK(w.scene.displacements[0].value[2] == -0.75 * 81 / 80);
}

TEST_CASE("calibration: the shortest MERLIN2 workflow (pattern, model, displacements; no materials, no output) loads",
          "[calibration][loader]") {
  const auto file = std::filesystem::temp_directory_path() / "oristudio-calibration-shortest.yaml";
  std::ofstream(file) << "pattern: {name: miura-unit, params: {theta: 60, a: 2, b: 2, gamma: 30}}\n"
                         "model: {calibration: merlin2-auto, E: 1.0e3, nu: 0.3, thickness: 0.25}\n"
                         "supports: [{nodes: [0], fix: [x, y, z]}]\n"
                         "displacements: [{nodes: centre, value: {z: -0.75}}]\n";
  PluginLoader loader;
  const Workflow w = load_workflow(file.string(), {}, loader);
  CHECK(w.scene.materials.size() == 3);
  CHECK(w.output.dir == "out");
  std::filesystem::remove(file);
}

TEST_CASE("loader: a key given where it has no effect is a warning naming the key and its condition",
          "[calibration][loader]") {
  PluginLoader loader;
  // bend_rest_angles without bend_rest: list (the model's rest angles stay as they were).
  const Workflow w = load_workflow(kUnitCell, {"model.bend_rest_angles=[180]"}, loader);
  REQUIRE(w.warnings.size() == 1);
  CHECK_THAT(w.warnings[0], Catch::EndsWith(":(--set): model.bend_rest_angles: has no effect: it applies only with a "
                                            "pattern with panels, bend_rest: list (remove it, or give what it needs)"));
  // In force, the same key is no warning.
  std::string list = "model.bend_rest_angles=[";
  for (int k = 0; k < 16; ++k) list += (k ? ",180" : "180");
  CHECK(load_workflow(kUnitCell, {"model.bend_rest=list", list + "]"}, loader).warnings.empty());
  // A model key on a pattern without panels (bars and hinges only).
  const std::string bars = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/three-crease-3d.yaml";
  const Workflow b = load_workflow(bars, {"model.panels=N5B8"}, loader);
  REQUIRE(b.warnings.size() == 1);
  CHECK_THAT(b.warnings[0], Catch::Contains("model.panels: has no effect: it applies only with a pattern with panels"));
}

TEST_CASE("loader: a model option the model builder refuses is reported at its key", "[calibration][loader]") {
  // bar_areas on bars whose law has no cross-section area (linear-bar): ModelOptionError.
  const auto m = refusals(kOneCrease3d, {"design=~", "objective=~", "model.bar_areas.thickness=0.1"});
  REQUIRE(m.size() == 1);
  CHECK_THAT(m[0], Catch::Contains(":(--set): model.bar_areas: the law 'linear-bar' of family 'bar' has no "
                                   "cross-section area to calibrate"));
}
