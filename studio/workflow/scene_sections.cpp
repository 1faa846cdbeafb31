// The scene's sections of a workflow: plugin_paths, pattern, materials, supports, displacements,
// loads (node selections), and the checks that need the pattern (indices, contradictions).
#include <climits>
#include <filesystem>
#include <map>

#include "workflow/workflow_options.h"
#include "workflow/workflow_sections.h"

namespace oristudio::studio {

std::optional<int> LoadState::index(const YAML::Node& n, const std::string& path, const std::string& what) {
  const auto v = r.integer(n, path, 0);
  if (!v) return std::nullopt;
  indices.push_back({*v, what, n, path});
  return static_cast<int>(std::min<long>(*v, INT_MAX));
}

const LoadedPlugin* LoadState::law(const std::string& name) {
  for (PluginKind kind : {PluginKind::BarLaw, PluginKind::SpringLaw}) {
    try {
      return &loader.get(kind, name);
    } catch (const PluginError&) {}
  }
  return nullptr;
}

void read_plugin_paths(LoadState& s) {
  const YAML::Node pp = s.root["plugin_paths"];
  if (!pp) return;
  if (!pp.IsSequence()) {
    s.r.error(pp, "plugin_paths", "expected a list of folders, got " + Reader::shown(pp));
    return;
  }
  for (size_t k = 0; k < pp.size(); ++k) {
    const std::string path = "plugin_paths[" + std::to_string(k) + "]";
    auto v = s.r.string(pp[k], path);
    if (!v) continue;
    // Relative folders are relative to the workflow file.
    std::string shown = *v;
    if (shown.empty() || shown[0] != '/') {
      const auto slash = s.r.file().find_last_of('/');
      shown = (slash == std::string::npos ? std::string(".") : s.r.file().substr(0, slash)) + "/" + shown;
    }
    std::error_code ec;
    if (std::filesystem::is_directory(shown, ec))
      s.w.plugin_paths.push_back(shown);
    else if (std::filesystem::exists(shown, ec))
      s.r.error(pp[k], path, "'" + shown + "' is a file, not a folder of plugins");
    else
      s.r.error(pp[k], path, "folder '" + shown + "' does not exist");
  }
  for (auto it = s.w.plugin_paths.rbegin(); it != s.w.plugin_paths.rend(); ++it) s.loader.prepend_path(*it);
}

void read_pattern(LoadState& s) {
  const YAML::Node p = s.root["pattern"];
  if (!p || !s.r.check_keys(p, "pattern", entry_keys("pattern"), entry_keys("pattern", true))) return;
  auto name = s.r.string(p["name"], "pattern.name");
  if (!name) return;
  s.w.scene.pattern = *name;
  s.w.scene.pattern_where = s.r.where(p, "pattern");
  try {
    const LoadedPlugin& lp = s.loader.get(PluginKind::Pattern, *name);
    if (auto ps = s.r.params(p["params"], "pattern.params", lp, {}, p)) s.w.scene.pattern_params = *ps;
    for (const auto& spec : lp.params.specs())
      if (spec.type == ParamType::Real) s.pattern_real_params.push_back(spec.name);
  } catch (const PluginError& e) {
    s.r.error(p["name"], "pattern.name", e.what());
  }
}

void read_materials(LoadState& s) {
  const YAML::Node mats = s.root["materials"];
  if (!mats) return;
  const auto families = s.r.keys(mats, "materials", {});
  if (!families) return;
  for (const auto& fam : *families) {
    const std::string path = "materials." + fam;
    const YAML::Node body = mats[fam];
    if (!body.IsMap() || !body["law"]) {
      s.r.error(body, path, "expected {law: NAME, ...parameters}, got " + Reader::shown(body));
      continue;
    }
    auto law = s.r.string(body["law"], path + ".law");
    if (!law) continue;
    const LoadedPlugin* lp = s.law(*law);
    if (!lp) {
      // Neither kind: say so, not just what the bar-law lookup found.
      std::string m;
      try {
        s.loader.get(PluginKind::BarLaw, *law);
      } catch (const PluginError& e) {
        m = e.what();
      }
      const std::string kind = std::string(to_string(PluginKind::BarLaw)) + " plugin";
      if (const auto at = m.find(kind); at != std::string::npos)
        m.replace(at, kind.size(), "law plugin (bar or spring)");
      s.r.error(body["law"], path + ".law", m);
      continue;
    }
    if (auto ps = s.r.params(body, path, *lp, {"law"})) {
      MaterialSpec ms;
      ms.family = fam;
      ms.law = *law;
      ms.params = *ps;
      ms.where = s.r.where(mats, path);
      s.w.scene.materials.push_back(ms);
    }
  }
}

std::optional<NodeSelector> read_nodes(LoadState& s, const YAML::Node& n, const std::string& path) {
  NodeSelector sel;
  sel.where = s.r.where(n, path);
  if (n.IsSequence()) {
    sel.kind = NodeSelector::Kind::Ids;
    for (size_t k = 0; k < n.size(); ++k) {
      auto v = s.index(n[k], path + "[" + std::to_string(k) + "]", "node");
      if (!v) return std::nullopt;
      sel.ids.push_back(*v);
    }
    return sel;
  }
  if (n.IsScalar()) {
    const std::string v = n.Scalar();
    sel.kind = v == "all"        ? NodeSelector::Kind::All
               : v == "boundary" ? NodeSelector::Kind::Boundary
               : v == "interior" ? NodeSelector::Kind::Interior
                                 : NodeSelector::Kind::Set;
    sel.set = v;  // a named set of the pattern
    return sel;
  }
  if (!n.IsMap()) {
    s.r.error(n, path,
              "expected a node selection (a node set, a list of ids, all, boundary, interior, or a mapping), got " +
                  Reader::shown(n));
    return std::nullopt;
  }
  const auto keys = s.r.keys(n, path, {"ids", "set", "nearest", "below", "above", "axis"});
  if (!keys) return std::nullopt;
  std::vector<std::string> forms;
  for (const auto& k : *keys)
    if (k != "axis") forms.push_back(k);
  if (forms.size() != 1) {
    s.r.error(n, path,
              "a node selection needs exactly one of: ids, set, nearest, below, above (or a list of ids, or "
              "'all' / 'boundary' / 'interior')");
    return std::nullopt;
  }
  const std::string form = forms[0], fpath = path + "." + form;
  if (n["axis"] && form != "below" && form != "above") {
    s.r.error(n["axis"], path + ".axis", "axis goes with below or above");
    return std::nullopt;
  }
  if (form == "ids") {
    if (!n[form].IsSequence()) {
      s.r.error(n[form], fpath, "expected a list of node ids, got " + Reader::shown(n[form]));
      return std::nullopt;
    }
    return read_nodes(s, n[form], fpath);
  }
  if (form == "set") {
    auto v = s.r.string(n[form], fpath);
    if (!v) return std::nullopt;
    sel.kind = NodeSelector::Kind::Set;
    sel.set = *v;
    return sel;
  }
  if (form == "nearest") {
    const YAML::Node p = n[form];
    if (!p.IsSequence() || p.size() < 2 || p.size() > 3) {
      s.r.error(p, fpath, "expected a point [x, y] or [x, y, z], got " + Reader::shown(p));
      return std::nullopt;
    }
    sel.kind = NodeSelector::Kind::Nearest;
    for (size_t k = 0; k < p.size(); ++k) {
      auto v = s.r.real(p[k], fpath + "[" + std::to_string(k) + "]");
      if (!v) return std::nullopt;
      sel.point[k] = *v;
    }
    return sel;
  }
  sel.kind = form == "below" ? NodeSelector::Kind::Below : NodeSelector::Kind::Above;
  auto v = s.r.real(n[form], fpath);
  if (!v) return std::nullopt;
  sel.value = *v;
  if (n["axis"]) {
    auto a = s.r.component(n["axis"], path + ".axis");
    if (!a) return std::nullopt;
    sel.axis = *a;
  }
  return sel;
}

namespace {

// {x: 1, y: 2}: a value per component (NaN where none is given).
std::optional<std::array<double, 3>> read_components(LoadState& s, const YAML::Node& n, const std::string& path,
                                                     double none) {
  const auto keys = s.r.keys(n, path, {"x", "y", "z"});
  if (!keys) return std::nullopt;
  std::array<double, 3> v{{none, none, none}};
  bool good = true;
  for (const auto& c : *keys) {
    auto x = s.r.real(n[c], path + "." + c);
    if (x) v[c[0] - 'x'] = *x;
    good = good && x;
  }
  return good ? std::optional<std::array<double, 3>>(v) : std::nullopt;
}

}  // namespace

void read_boundary(LoadState& s) {
  for_entries(s, s.root["supports"], "supports", [&](const YAML::Node& e, const std::string& path) {
    auto sel = read_nodes(s, e["nodes"], path + ".nodes");
    SupportSpec sp;
    const YAML::Node fix = e["fix"];
    if (fix.IsScalar() && fix.Scalar() == "all") {
      sp.components = {-1};  // every component the model has
    } else if (fix.IsSequence()) {
      for (size_t j = 0; j < fix.size(); ++j)
        if (auto c = s.r.component(fix[j], path + ".fix[" + std::to_string(j) + "]"))
          sp.components.push_back(*c);
        else
          return;
    } else {
      s.r.error(fix, path + ".fix", "expected a list of components, e.g. [x, y], or 'all', got " + Reader::shown(fix));
      return;
    }
    if (sel) {
      sp.nodes = *sel;
      s.w.scene.supports.push_back(sp);
    }
  });
  for_entries(s, s.root["displacements"], "displacements", [&](const YAML::Node& e, const std::string& path) {
    auto sel = read_nodes(s, e["nodes"], path + ".nodes");
    auto v = read_components(s, e["value"], path + ".value", std::numeric_limits<double>::quiet_NaN());
    if (sel && v) s.w.scene.displacements.push_back({*sel, *v});
  });
  for_entries(s, s.root["loads"], "loads", [&](const YAML::Node& e, const std::string& path) {
    auto sel = read_nodes(s, e["nodes"], path + ".nodes");
    auto f = read_components(s, e["force"], path + ".force", 0.0);
    if (sel && f) s.w.scene.loads.push_back({*sel, *f});
  });
}

void read_calibration(LoadState& s) {
  const YAML::Node model = s.root["model"];
  const bool in_model = model && model.IsMap();
  const CalibrationPreset& c = s.w.calibration;
  if (!c.enabled()) {
    // A calibration named but refused above (an unknown name) is not a missing one.
    const YAML::Node named = in_model ? model["calibration"] : YAML::Node();
    if (!s.root["materials"] && !(named && named.IsScalar() && named.Scalar() != "none"))
      s.r.error(s.root, "materials", "missing required key 'materials' (or a model.calibration, which binds the laws)");
    if (in_model && s.r.ok())  // a parameter refused for its value is not reported twice
      for (const char* k : {"E", "nu", "thickness", "length_scale"})
        if (model[k])
          s.r.error(model[k], std::string("model.") + k, "is a parameter of model.calibration, which is not given");
    return;
  }
  if (!s.r.ok()) return;  // the laws it binds need the pattern and the materials as read
  const auto given = [&](const std::string& key) { return in_model && static_cast<bool>(model[key]); };
  const std::string err = apply_calibration(c, given, s.loader, &s.w.scene);
  if (!err.empty()) s.r.error(model["calibration"], "model.calibration", c.name + ": " + err);
}

void read_merlin2_steps(LoadState& s) {
  if (!s.w.merlin2_steps) return;
  if (s.w.path.control != PathControl::Displacement)
    s.r.error(s.root["analysis"]["merlin2_steps"], "analysis.merlin2_steps",
              "MERLIN2's step count is that of displacement control");
  else
    apply_merlin2_steps(&s.w.scene, &s.w.path);
}

void check_indices(LoadState& s, const Pattern& pattern) {
  const long n = pattern.num_nodes();
  for (const auto& i : s.indices)
    if (i.value >= n)
      s.r.error(i.node, i.path,
                i.what + " " + std::to_string(i.value) + " does not exist (pattern '" + s.w.scene.pattern + "' has " +
                    std::to_string(n) + " nodes, 0.." + std::to_string(n - 1) + ")");
}

void check_displacements(LoadState& s, const Pattern& pattern) {
  struct Given {
    double value;
    std::string where;
  };
  std::map<std::pair<int, int>, Given> given;
  for (size_t k = 0; k < s.w.scene.displacements.size(); ++k) {
    const auto& d = s.w.scene.displacements[k];
    std::vector<int> nodes;
    try {
      nodes = select_nodes(pattern, d.nodes);
    } catch (const std::exception& e) {
      continue;  // reported when the scene is built
    }
    for (int node : nodes)
      for (int c = 0; c < 3; ++c) {
        if (std::isnan(d.value[c])) continue;
        const auto it = given.find({node, c});
        if (it == given.end())
          given[{node, c}] = {d.value[c], d.nodes.where};
        else if (it->second.value != d.value[c])
          s.r.raw(d.nodes.where + ": node " + std::to_string(node) + " " + std::string(1, "xyz"[c]) +
                  " is prescribed " + to_string(ParamValue(d.value[c])) + " here and " +
                  to_string(ParamValue(it->second.value)) + " at " + it->second.where +
                  ": a dof has one prescribed displacement");
      }
  }
}

}  // namespace oristudio::studio
