// The workflow's declared options and the generic walker that reads them (workflow_options.h).
#include "workflow/workflow_options.h"

#include <algorithm>
#include <map>
#include <set>

#include "base/text.h"

namespace oristudio::studio {

const OptionSpecList<OutputOptions>& OutputOptions::Declared() {
  static const OptionSpecList<OutputOptions> d = [] {
    using O = OutputOptions;
    OptionSpecList<O> o;
    o.string("dir", &O::dir, "output folder, relative to the current folder (`oristudio run -o DIR` overrides it)");
    o.boolean("csv", &O::csv, "energy profiles, optimization history and stages as CSV");
    o.boolean("vtu", &O::vtu, "one VTU per increment and a PVD series per analysed design (ParaView)");
    o.boolean("png", &O::png, "PNG snapshots of the deformation: true / false, or a mapping of their settings");
    o.integer("png.every", &O::png_every,
              "a snapshot every this many increments (and the last); 0: png.frames spread over the path")
        .at_least(0);
    o.integer("png.frames", &O::png_frames,
              "with png.every 0: at most this many snapshots, spread evenly over the path (first and last included)")
        .at_least(2);
    o.integer("png.width", &O::width, "snapshot width, pixels").at_least(16).at_most(8192);
    o.integer("png.height", &O::height, "snapshot height, pixels").at_least(16).at_most(8192);
    o.choice("png.color_by", &O::png_color_by,
             std::vector<std::pair<std::string, std::string>>{{"none", "none"},
                                                              {"strain_energy_density", "strain_energy_density"},
                                                              {"fold_energy", "fold_energy"},
                                                              {"bar_strain", "bar_strain"},
                                                              {"displacement", "displacement"}},
             "colour the panels by strain energy density (bars + bending, per area) or displacement magnitude, or the "
             "bars by fold energy or strain; one colour range over the sequence, with a colour bar")
        .noun("field");
    o.boolean("png.creases", &O::png_creases,
              "crease colours: mountain red, valley blue, flat and facet grey, boundary black");
    o.boolean("png.ghost", &O::png_ghost, "the undeformed shape as a light outline behind each frame");
    o.boolean("png.profile", &O::png_profile, "each frame side by side with the energy profile, a marker at its state");
    o.choice("png.view", &O::png_view,
             std::vector<std::pair<std::string, std::string>>{
                 {"auto", "auto"}, {"top", "top"}, {"front", "front"}, {"iso", "iso"}, {"angles", "angles"}},
             "camera, fixed over the sequence: auto (top for a flat path, else iso), top, front, iso, or angles "
             "(png.azimuth, png.elevation)")
        .noun("view");
    const auto angles = [](const O& x) { return x.png_view == "angles"; };
    o.real("png.azimuth", &O::png_azimuth, "degrees about z, from the front (-y) towards +x")
        .at_least(-360)
        .at_most(360)
        .when(angles, "png.view: angles");
    o.real("png.elevation", &O::png_elevation, "degrees above the xy plane")
        .at_least(-90)
        .at_most(90)
        .when(angles, "png.view: angles");
    o.boolean("plots", &O::plots, "energy profiles and convergence plots as PNG");
    o.boolean("fold", &O::fold,
              "a FOLD 1.2 file per design: the crease pattern and its folded states as file_frames (FOLD viewer, "
              "Origami Simulator, fold-file)");
    o.integer("fold.every", &O::fold_every, "a folded frame every this many increments (and the last)").at_least(1);
    o.boolean("fold.simulator", &O::fold_simulator,
              "also <tag>_simulator.fold for Origami Simulator (it reads no file_frames): the crease pattern with "
              "the last state's fold angles as the angles to fold to");
    o.boolean("obj", &O::obj, "Wavefront OBJ of the sheet at the output.mesh.states, one group per panel (Blender)");
    o.boolean("stl", &O::stl,
              "binary STL of the sheet at the output.mesh.states (slicers: give output.mesh.thickness)");
    const auto mesh = [](const O& s) { return s.obj || s.stl; };
    o.choice("mesh.states", &O::mesh_states,
             std::vector<std::pair<std::string, std::string>>{{"final", "final"}, {"ends", "ends"}, {"every", "every"}},
             "states exported as OBJ / STL: final, ends (initial and final), every (every mesh.every-th increment "
             "and the last); staged runs also export each stage's optimum")
        .noun("state selection")
        .when(mesh, "obj or stl");
    o.integer("mesh.every", &O::mesh_every, "with states: every, a mesh every this many increments (and the last)")
        .at_least(1)
        .when([](const O& s) { return (s.obj || s.stl) && s.mesh_states == "every"; }, "states: every");
    o.real("mesh.thickness", &O::mesh_thickness,
           "sheet thickness: 0 = the mid-surface; t > 0 = a closed solid for 3D printing, the surface offset by "
           "+-t/2 (every panel t thick) with side walls")
        .at_least(0)
        .when(mesh, "obj or stl");
    o.boolean("animation", &O::animation,
              "an animation of each design's PNG frames (needs png and the ffmpeg program): true / false, or a mapping "
              "of its settings");
    o.choice("animation.format", &O::animation_format,
             std::vector<std::pair<std::string, std::string>>{{"gif", "gif"}, {"mp4", "mp4"}, {"both", "both"}},
             "gif, mp4 (H.264) or both")
        .noun("format");
    o.real("animation.fps", &O::animation_fps, "frames per second").greater_than(0).at_most(120);
    o.integer("animation.width", &O::animation_width,
              "width in pixels (the height keeps the frames' aspect); 0: the frames' width")
        .at_least(0)
        .at_most(8192);
    return o;
  }();
  return d;
}

const std::vector<FidelityPreset>& fidelity_presets() {
  // Values from the measured speed-accuracy table (docs/speed-accuracy.md): beyond ~100
  // increments the end state does not change.
  static const std::vector<FidelityPreset> p = {{"draft",
                                                 {{"analysis.increments", 20L},
                                                  {"analysis.newton.residual_tolerance", 1e-6},
                                                  {"analysis.newton.correction_tolerance", 1e-6},
                                                  {"model.panels", std::string("N4B5")}}},
                                                {"standard",
                                                 {{"analysis.increments", 50L},
                                                  {"analysis.newton.residual_tolerance", 1e-9},
                                                  {"analysis.newton.correction_tolerance", 1e-9},
                                                  {"model.panels", std::string("N4B5")}}},
                                                {"exact",
                                                 {{"analysis.increments", 100L},
                                                  {"analysis.newton.residual_tolerance", 1e-12},
                                                  {"analysis.newton.correction_tolerance", 1e-12},
                                                  {"model.panels", std::string("N5B8")}}}};
  return p;
}

const OptionSpecList<Workflow>& workflow_options() {
  static const OptionSpecList<Workflow> d = [] {
    OptionSpecList<Workflow> o;
    std::vector<std::pair<std::string, std::string>> presets = {{"none", "none"}};
    for (const auto& p : fidelity_presets()) presets.push_back({p.name, p.name});
    o.choice("fidelity", &Workflow::fidelity, presets,
             "a preset of analysis and model settings (below), applied first: explicit keys override it")
        .noun("fidelity preset");
    o.include(
        "model.", [](Workflow& w) -> ModelOptions& { return w.scene.model_options; }, ModelOptions::Declared(),
        [](const Workflow& w) { return w.has_panels; }, "a pattern with panels");
    o.include(
        "model.", &Workflow::calibration, CalibrationPreset::Declared(), [](const Workflow& w) { return w.has_panels; },
        "a pattern with panels");
    o.include("analysis.", &Workflow::path, PathOptions::Declared());
    o.boolean("analysis.merlin2_steps", &Workflow::merlin2_steps,
              "take MERLIN2's step count: n + 1 steps (each of the same size, the target moved by (n + 1)/n) where "
              "MERLIN2's n "
              "steps of 1/n sum below 1")
        .when([](const Workflow& w) { return w.path.control == PathControl::Displacement; }, "control: displacement");
    const auto load = [](const Workflow& w) { return w.path.control == PathControl::Load; };
    o.integer("analysis.load.monitor.node", &Workflow::monitor_node,
              "node whose displacement is reported (-1: the dof of the largest load)")
        .at_least(-1)
        .required()
        .when(load, "control: load");
    o.choice("analysis.load.monitor.component", &Workflow::monitor_component,
             std::vector<std::pair<std::string, int>>{{"x", 0}, {"y", 1}, {"z", 2}}, "... and its component")
        .noun("component")
        .required()
        .when(load, "control: load");
    o.include(
        "optimizer.", &Workflow::optimizer, OptimizerOptions::Declared(), [](const Workflow& w) { return w.optimize; },
        "a design block");
    o.boolean("stages", &Workflow::staged,
              "staged continuation (eq. 26-27; needs a design): a mapping {count, law, schedule}, or false");
    o.include("stages.", &Workflow::stages, StageSchedule::Declared());
    o.boolean("bifurcation", &Workflow::bifurcation,
              "trace the bifurcation diagram of the initial design (small scenes): true, or a mapping of its settings");
    o.include("bifurcation.", &Workflow::bifurcation_options, BifurcationOptions::Declared());
    o.include("output.", &Workflow::output, OutputOptions::Declared());
    o.include("imperfection.", &Workflow::imperfection, ImperfectionOptions::Declared());
    o.include(
        "ensemble.", &Workflow::ensemble, EnsembleOptions::Declared(), [](const Workflow& w) { return w.has_ensemble; },
        "an ensemble block (oristudio sweep)");
    return o;
  }();
  return d;
}

const std::vector<StructuredKey>& structured_keys() {
  static const char* nodes =
      "node selection: a node set of the pattern, [ids], all, boundary, interior, {ids: [...]}, {set: NAME}, "
      "{nearest: [x, y, z]}, {below: V, axis: z}, {above: V, axis: z}";
  static const std::vector<StructuredKey> k = {
      {"name", "string", false, "the workflow's name (default: the file name without its extension)"},
      {"plugin_paths", "list of folders", false, "folders searched for plugins first, relative to the workflow file"},
      {"pattern", "mapping {name, params}", true, "the pattern generator and its parameters"},
      {"pattern.name", "string", true, "a pattern plugin (`oristudio plugins` lists them)"},
      {"pattern.params", "mapping", false, "the pattern's declared parameters (defaults for the others)"},
      {"materials", "mapping FAMILY: {law, parameters...}", false,
       "one law per element family of the pattern (required unless model.calibration binds the laws)"},
      {"materials.FAMILY.law", "string", true, "a bar-law or spring-law plugin; the other keys are its parameters"},
      {"supports", "list of {nodes, fix}", false, "components held fixed"},
      {"supports[].nodes", nodes, true, "the nodes held"},
      {"supports[].fix", "list of x, y, z, or all", true, "the components held (all: every component of the model)"},
      {"displacements", "list of {nodes, value}", false,
       "prescribed displacements at the end of the path (required under displacement control)"},
      {"displacements[].nodes", nodes, true, "the nodes moved"},
      {"displacements[].value", "mapping of x, y, z to reals", true, "their final displacement per component"},
      {"loads", "list of {nodes, force}", false, "reference nodal forces (required under load control)"},
      {"loads[].nodes", nodes, true, "the nodes loaded"},
      {"loads[].force", "mapping of x, y, z to reals", true, "the force on each of them"},
      {"objective", "a name, {name, weight, parameters...}, or a list of those", false,
       "the objective plugin(s) of an optimization; a list is a weighted sum (required with a design)"},
      {"objective.name", "string", true, "an objective plugin"},
      {"objective.weight", "real", false, "its weight in the sum (default 1); the other keys are its parameters"},
      {"design", "list of design variables", false, "without it the workflow is an analysis"},
      {"design[].param", "string", false, "a real pattern parameter (its initial value: pattern.params)"},
      {"design[].node", "integer", false, "... or one node coordinate: the node (with component) ..."},
      {"design[].component", "x, y or z", false, "... and its component"},
      {"design[].coordinates", "list of {node, component, factor}", false,
       "... or linked coordinates driven by one variable: X = factor * value (e.g. mirror symmetry)"},
      {"design[].coordinates[].node", "integer", true, "a node of the pattern"},
      {"design[].coordinates[].component", "x, y or z", true, "its component"},
      {"design[].coordinates[].factor", "real, non-zero", false, "X = factor * value (default 1)"},
      {"design[].nodes", nodes, false,
       "... or one variable per node of a selection (with component; e.g. interior): the node's coordinate"},
      {"design[].mirror", "list of x, y, z", false,
       "nodes: one variable per orbit of the mirrors about the pattern's mid-planes normal to these axes"},
      {"design[].move", "real > 0", false, "nodes: each variable bounded to its coordinate -/+ move (or lower, upper)"},
      {"design[].name", "string", false, "a label for a coordinate variable (default nodeN.c)"},
      {"design[].lower", "real", false, "lower bound (required unless nodes with move)"},
      {"design[].upper", "real", false, "upper bound (greater than lower; required unless nodes with move)"},
      {"design[].initial", "real", false, "initial value (default: the pattern's value)"},
      {"constraints", "list of {kind, ...}", false, "geometric constraints of a design, with analytic gradients"},
      {"constraints[].kind", "developability, kawasaki or reach", true,
       "sector angles sum to 2 pi / alternate sums are pi / eq. (17): the chain reaches the imposed displacement"},
      {"constraints[].vertex", "integer", false, "developability, kawasaki: the interior vertex"},
      {"constraints[].chain", "list of node ids", false, "reach: [support node, ..., moved node]"},
      {"constraints[].margin", "real", false, "reach: slack of the chain (default 0)"},
      {"constraints[].tolerance", "real in (0, 1]", false, "feasible when |h| <= tolerance (default 1e-10)"},
      {"constraints[].band", "real in (0, 1]", false, "developability, kawasaki: |h| <= band, as two inequalities"},
      {"stages.schedule", "list of {key, initial, final, law}", true, "the quantities moved across the stages"},
      {"stages.schedule[].key", "string", true,
       "materials.FAMILY.PARAMETER (a real law parameter), optimizer.xtol_rel, ftol_rel or optimality_tolerance"},
      {"stages.schedule[].initial", "real", true, "value at stage 0"},
      {"stages.schedule[].final", "real", true, "value at stage M"},
      {"stages.schedule[].law", "cubic, linear or geometric", false, "this entry's law (default: stages.law)"},
      {"ensemble.parameters", "list of {key, values} or {key, from, to, count, scale}", false,
       "the swept parameters (oristudio sweep; docs/ensembles.md)"},
      {"ensemble.parameters[].key", "string", true,
       "a key path as --set takes it: pattern.params.NAME, materials.FAMILY.PARAM, analysis.*, optimizer.*, fidelity, "
       "..."},
      {"ensemble.parameters[].values", "list of values", false, "the values, as the key takes them"},
      {"ensemble.parameters[].from", "real", false, "... or a range: its first value ..."},
      {"ensemble.parameters[].to", "real", false, "... its last value ..."},
      {"ensemble.parameters[].count", "integer >= 1", false, "... its number of values (a grid; samples ignore it)"},
      {"ensemble.parameters[].scale", "linear or log", false, "... and its spacing (default linear)"},
  };
  return k;
}

std::vector<std::string> entry_keys(const std::string& parent, bool required_only) {
  std::vector<std::string> names;
  for (const auto& s : structured_keys())
    if (s.key.rfind(parent + ".", 0) == 0 && s.key.find_first_of(".[", parent.size() + 1) == std::string::npos &&
        (s.required || !required_only))
      names.push_back(s.key.substr(parent.size() + 1));
  return names;
}

namespace {

// Keys that moved, with where they are now.
const std::map<std::string, std::string>& moved_keys() {
  static const std::map<std::string, std::string> m = {
      {"analysis.newton.linear_solver", "analysis.linear_solver (both path controls use it)"},
      {"analysis.newton.threads", "analysis.threads (both path controls use them)"}};
  return m;
}

// The first segment of `key` after `prefix` ("analysis." + "newton.max_iterations" -> "newton").
std::string child(const std::string& key, const std::string& prefix) {
  const std::string rest = key.substr(prefix.size());
  return rest.substr(0, std::min(rest.find('.'), rest.find('[')));
}

bool is_structured_root(const std::string& key) {
  for (const auto& s : structured_keys())
    if (s.key != key && (key.rfind(s.key + ".", 0) == 0 || key.rfind(s.key + "[", 0) == 0)) return false;
  return true;
}

class Walker {
 public:
  Walker(Reader& r, Workflow& w) : r_(r), w_(w), d_(workflow_options()) {}

  void mapping(const YAML::Node& map, const std::string& prefix) {
    const std::string path = prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1);
    std::vector<std::string> allowed, required;
    auto add = [&](const std::string& key, bool req) {
      if (key.rfind(prefix, 0) != 0 || key.size() == prefix.size()) return;
      const std::string c = child(key, prefix);
      if (std::find(allowed.begin(), allowed.end(), c) == allowed.end()) allowed.push_back(c);
      if (req && key == prefix + c && std::find(required.begin(), required.end(), c) == required.end())
        required.push_back(c);
    };
    for (const auto& o : d_.options()) add(o.key(), o.required);
    for (const auto& s : structured_keys())
      if (is_structured_root(s.key)) add(s.key, s.required);
    for (const auto& m : moved_keys()) add(m.first, false);
    const auto names = r_.keys(map, path, allowed, required);
    if (!names) return;
    for (const auto& name : *names) {
      const std::string full = prefix + name;
      const YAML::Node n = map[name];
      if (auto m = moved_keys().find(full); m != moved_keys().end()) {
        r_.error(n, full, "this key moved to " + m->second);
        continue;
      }
      if (done_.count(full) || is_structured(full)) continue;  // read before, or by its parser
      const OptionSpec<Workflow>* o = d_.find(full);
      const bool group = is_group(full);
      if (o && group && n.IsMap()) {  // a switch given as the mapping of its settings
        o->set(w_, ParamValue(true));
        given_.push_back({o, n});
        mapping(n, full + ".");
      } else if (o) {
        leaf(n, full, *o);
      } else if (n.IsMap()) {
        mapping(n, full + ".");
      } else {
        r_.error(n, full, "expected a mapping of: " + Reader::list(children(full + ".")) + ", got " + Reader::shown(n));
      }
    }
  }

  void leaf(const YAML::Node& n, const std::string& key, const OptionSpec<Workflow>& o) {
    const auto v = r_.value(n, key, o);
    if (!v) return;
    o.set(w_, *v);
    given_.push_back({&o, n});
    // A switch turned on by `true` still needs the settings it cannot do without.
    if (o.spec.type != ParamType::Boolean || !std::get<bool>(*v)) return;
    std::vector<std::string> required;
    for (const auto& s : d_.options())
      if (s.required) required.push_back(s.key());
    for (const auto& s : structured_keys())
      if (s.required) required.push_back(s.key);
    for (const auto& k : required)
      if (k.rfind(key + ".", 0) == 0 && k == key + "." + child(k, key + "."))
        r_.error(n, k, "missing required key '" + child(k, key + ".") + "' (give " + key + " as a mapping)");
  }

  void skip(const std::string& key) { done_.insert(key); }
  std::vector<GivenOption> given() const { return given_; }

 private:
  bool is_group(const std::string& full) const {
    for (const auto& o : d_.options())
      if (o.key().rfind(full + ".", 0) == 0) return true;
    return false;
  }
  static bool is_structured(const std::string& full) {
    for (const auto& s : structured_keys())
      if (s.key == full) return true;
    return false;
  }
  std::vector<std::string> children(const std::string& prefix) const {
    std::vector<std::string> c;
    for (const auto& o : d_.options())
      if (o.key().rfind(prefix, 0) == 0 && std::find(c.begin(), c.end(), child(o.key(), prefix)) == c.end())
        c.push_back(child(o.key(), prefix));
    return c;
  }
  Reader& r_;
  Workflow& w_;
  const OptionSpecList<Workflow>& d_;
  std::set<std::string> done_;
  std::vector<GivenOption> given_;
};

}  // namespace

std::vector<GivenOption> read_declared_options(Reader& r, const YAML::Node& root, Workflow& w) {
  Walker walker(r, w);
  // The preset first, so that every key the workflow gives overrides it.
  if (root.IsMap() && root["fidelity"]) {
    const auto& d = workflow_options();
    walker.leaf(root["fidelity"], "fidelity", *d.find("fidelity"));
    for (const auto& p : fidelity_presets())
      if (p.name == w.fidelity)
        for (const auto& kv : p.values) d.find(kv.first)->set(w, kv.second);
    walker.skip("fidelity");
  }
  walker.mapping(root, "");
  return walker.given();
}

void warn_options_without_effect(const Reader& r, const std::vector<GivenOption>& given, Workflow& w) {
  const auto& d = workflow_options();
  for (const auto& g : given) {
    const OptionSpec<Workflow>& o = *g.option;
    if (d.in_force(w, o)) continue;
    const auto* sw = d.off_switch(w, o);
    const std::string needs = sw ? sw->key() + " on" : o.when.empty() ? "other settings" : o.when;
    w.warnings.push_back(r.where(g.node, o.key()) + ": has no effect: it applies only with " + needs +
                         " (remove it, or give what it needs)");
  }
}

}  // namespace oristudio::studio
