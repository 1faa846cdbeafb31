#include "workflow/calibration.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "model/merlin2_auto.h"
#include <cmath>

namespace oristudio::studio {

namespace {

// Binds `law` with `params` to `family` unless the workflow's materials already do.
std::string bind_law(PluginLoader& loader, SceneDescription* scene, const std::string& family, PluginKind kind,
                     const std::string& law, ParamSet params, const std::string& where) {
  for (const auto& m : scene->materials)
    if (m.family == family) return "";
  try {
    const LoadedPlugin& lp = loader.get(kind, law);
    std::string err;
    if (!params.complete(lp.params, &err)) return "law '" + law + "' of family '" + family + "': " + err;
  } catch (const PluginError& e) {
    return e.what();
  }
  scene->materials.push_back(MaterialSpec{family, law, params, where});
  return "";
}

}  // namespace

const OptionSpecList<CalibrationPreset>& CalibrationPreset::Declared() {
  static const OptionSpecList<CalibrationPreset> d = [] {
    using C = CalibrationPreset;
    OptionSpecList<C> o;
    o.choice("calibration", &C::name,
             std::vector<std::pair<std::string, std::string>>{
                 {"none", "none"}, {"merlin2-auto", "merlin2-auto"}, {"minimum-norm", "minimum-norm"}},
             "a material model calibrated from the sheet, which also binds the laws of bar, fold and bend "
             "(docs/merlin.md): "
             "merlin2-auto (MERLIN2's N5B8 'auto', number for number) or minimum-norm (the studio's bar areas and "
             "calibrated-spring hinges)")
        .noun("calibration");
    const auto on = [](const C& c) { return c.enabled(); };
    o.real("E", &C::E, "Young's modulus of the sheet (MERLIN2's ModElastic; required with a calibration, 0: not given)")
        .at_least(0)
        .when(on, "a calibration");
    o.real("nu", &C::nu, "Poisson's ratio of the sheet (MERLIN2's Poisson)")
        .at_least(0)
        .less_than(0.5)
        .when(on, "a calibration");
    o.real("thickness", &C::thickness, "sheet thickness t (MERLIN2's Thick; required with a calibration, 0: not given)")
        .at_least(0)
        .when(on, "a calibration");
    o.real("length_scale", &C::length_scale,
           "MERLIN2's LScaleFactor, a length (fold stiffness Kl = G / Ls); 0: its default, twice the mean fold length")
        .at_least(0)
        .when(on, "a calibration");
    return o;
  }();
  return d;
}

std::string apply_calibration(const CalibrationPreset& c, const std::function<bool(const std::string&)>& given,
                              PluginLoader& loader, SceneDescription* scene) {
  ModelOptions& o = scene->model_options;
  if (!(c.E > 0)) return "needs model.E, the sheet's Young's modulus (> 0)";
  if (!(c.thickness > 0)) return "needs model.thickness, the sheet's thickness (> 0)";
  if (!given("panels")) o.panels = PanelScheme::N5B8;
  if (!given("bend_rest")) o.bend_rest = BendRest::AsIs;  // MERLIN2's ZeroBend = 'AsIs'
  const std::string where = scene->pattern_where;
  ParamSet bar;
  bar.set("E0", c.E);
  bar.set("A", 1.0);  // the calibrated areas replace it bar by bar
  std::string err = bind_law(loader, scene, "bar", PluginKind::BarLaw, "ogden-bar", bar, where);
  if (c.name == "merlin2-auto") {
    try {
      o.calibrator = std::make_shared<Merlin2Auto>(Merlin2AutoOptions{c.E, c.nu, c.thickness, c.length_scale});
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    if (!given("fold_every_shared_edge")) o.fold_every_shared_edge = true;  // MERLIN2 knows no edge assignments
    if (!given("centre")) o.centre = PanelCentre::ShorterDiagonal;
    if (!given("tangent_shift")) o.tangent_shift = 1e-8;
    ParamSet fold, bend;
    fold.set("k", 1.0);  // the calibrated stiffnesses replace it hinge by hinge
    fold.set("theta1", 45.0);
    fold.set("theta2", 315.0);
    bend.set("k", 1.0);
    if (err.empty())
      err = bind_law(loader, scene, "fold", PluginKind::SpringLaw, "enhanced-linear-spring", fold, where);
    if (err.empty()) err = bind_law(loader, scene, "bend", PluginKind::SpringLaw, "superlinear-bend", bend, where);
  } else {  // minimum-norm (the declaration admits no other name)
    o.bar_areas = BarAreaCalibration{true, c.thickness, c.nu};
    for (const char* role : {"fold", "bend"}) {
      ParamSet p;
      p.set("role", std::string(role));
      p.set("E", c.E);
      p.set("nu", c.nu);
      p.set("thickness", c.thickness);
      if (std::string(role) == "fold") p.set("crease_length_scale", c.length_scale);
      if (err.empty()) err = bind_law(loader, scene, role, PluginKind::SpringLaw, "calibrated-spring", p, where);
    }
  }
  if (!err.empty()) return err;
  if (!o.IsValid(&err)) return err;
  return "";
}

int merlin2_displacement_steps(int n) {
  double moved = 0;
  int steps = 0;
  while (moved <= 1 && steps <= n) {
    ++steps;
    moved += 1.0 / n;
  }
  return steps;
}

void apply_merlin2_steps(SceneDescription* scene, PathOptions* path) {
  const int n = path->increments, m = merlin2_displacement_steps(n);
  if (m == n) return;
  path->increments = m;
  for (auto& d : scene->displacements)
    for (double& v : d.value) v = v * m / n;  // NaN (not imposed) stays NaN
}

}  // namespace oristudio::studio
