#include "workflow.h"

#include "calibration.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <oristudio/constraints.h>
#include <oristudio/linear_solver.h>
#include <oristudio/text.h>

namespace oristudio::studio {

WorkflowError::WorkflowError(std::vector<std::string> m)
    : std::runtime_error(m.empty() ? "invalid workflow" : m.front()), messages_(std::move(m)) {}

namespace {

// Collects errors with their location; stops parsing a branch on the first error in it.
class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  // A relative path written in the workflow, as a path from the current folder.
  std::string relative_to_workflow(const std::string& p) const {
    if (p.empty() || p[0] == '/') return p;
    const auto slash = file_.find_last_of('/');
    return slash == std::string::npos ? p : file_.substr(0, slash) + "/" + p;
  }

  std::string where(const YAML::Node& n, const std::string& path) const {
    std::ostringstream s;
    s << file_;
    const YAML::Mark m = n.Mark();
    bool from_set = m.line < 0;
    for (const auto& o : overridden_) from_set = from_set || n.is(o);
    if (!from_set) s << ":" << m.line + 1 << ":" << m.column + 1;
    else s << ":(--set)";
    s << ": " << (path.empty() ? "<top>" : path);
    return s.str();
  }
  void error(const YAML::Node& n, const std::string& path, const std::string& msg) {
    errors_.push_back(where(n, path) + ": " + msg);
  }
  bool ok() const { return errors_.empty(); }
  void raw(const std::string& msg) { errors_.push_back(msg); }
  /// Nodes that came from --set: their marks refer to the command line, not the file.
  void mark_overridden(const YAML::Node& n) {
    overridden_.push_back(n);
    if (n.IsMap()) for (const auto& kv : n) { overridden_.push_back(kv.first); mark_overridden(kv.second); }
    if (n.IsSequence()) for (const auto& c : n) mark_overridden(c);
  }
  const std::vector<std::string>& errors() const { return errors_; }

  // Every key of `map` must be one of `allowed`; every key of `required` must be present.
  bool keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed,
            const std::vector<std::string>& required = {}) {
    if (!map.IsMap()) {
      error(map, path, "expected a mapping (key: value lines)");
      return false;
    }
    bool good = true;
    std::vector<std::string> seen;
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      // YAML forbids repeated keys but yaml-cpp keeps the first silently: the second would be lost.
      if (std::find(seen.begin(), seen.end(), k) != seen.end()) {
        error(kv.first, join(path, k), "duplicate key '" + k + "' (it appears earlier in the same mapping)");
        good = false;
        continue;
      }
      seen.push_back(k);
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        error(kv.first, join(path, k), "unknown key '" + k + "'" + did_you_mean(k, allowed) + "; allowed: " + list(allowed));
        good = false;
      }
    }
    for (const auto& r : required)
      if (!map[r]) {
        error(map, join(path, r), "missing required key '" + r + "'");
        good = false;
      }
    return good;
  }

  std::optional<double> real(const YAML::Node& n, const std::string& path, double lo = -INFINITY, double hi = INFINITY,
                             bool lo_open = false) {
    if (!n.IsScalar()) { error(n, path, "expected a number"); return std::nullopt; }
    double v;
    try {
      v = n.as<double>();
    } catch (...) {
      error(n, path, "expected a number, got '" + n.Scalar() + "'");
      return std::nullopt;
    }
    if (!std::isfinite(v) || (lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi)) {
      std::ostringstream s;
      s << "value " << n.Scalar() << " is out of range " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
      error(n, path, s.str());
      return std::nullopt;
    }
    return v;
  }
  std::optional<long> integer(const YAML::Node& n, const std::string& path, long lo = LONG_MIN, long hi = LONG_MAX) {
    if (!n.IsScalar()) { error(n, path, "expected an integer"); return std::nullopt; }
    long v;
    try {
      v = n.as<long>();
    } catch (...) {
      error(n, path, "expected an integer, got '" + n.Scalar() + "'");
      return std::nullopt;
    }
    if (v < lo || v > hi) {
      error(n, path, "value " + n.Scalar() + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return std::nullopt;
    }
    return v;
  }
  std::optional<bool> boolean(const YAML::Node& n, const std::string& path) {
    if (n.IsScalar()) {
      const std::string s = n.Scalar();
      if (s == "true" || s == "yes" || s == "on") return true;
      if (s == "false" || s == "no" || s == "off") return false;
    }
    error(n, path, "expected true or false");
    return std::nullopt;
  }
  std::optional<std::string> string(const YAML::Node& n, const std::string& path) {
    if (!n.IsScalar()) { error(n, path, "expected a string"); return std::nullopt; }
    return n.Scalar();
  }

  // A plugin parameter block: keys are validated against the plugin's declaration.
  // `at`: where to point when `map` is absent (the enclosing block).
  std::optional<ParamSet> params(const YAML::Node& map, const std::string& path, const LoadedPlugin& lp,
                                 const std::vector<std::string>& extra_keys = {}, const YAML::Node& at = YAML::Node()) {
    ParamSet ps;
    if (map && !map.IsNull() && !map.IsMap()) { error(map, path, "expected a mapping of parameters"); return std::nullopt; }
    std::vector<std::string> names;
    for (const auto& s : lp.params.specs()) names.push_back(s.name);
    bool good = true;
    std::vector<std::string> present;
    if (map && map.IsMap())
      for (const auto& kv : map) {
        const std::string k = kv.first.as<std::string>();
        const std::string p = join(path, k);
        if (std::find(present.begin(), present.end(), k) != present.end()) {
          error(kv.first, p, "duplicate key '" + k + "' (it appears earlier in the same mapping)");
          good = false;
          continue;
        }
        if (std::find(extra_keys.begin(), extra_keys.end(), k) != extra_keys.end()) { present.push_back(k); continue; }
        const ParamSpec* spec = lp.params.find(k);
        present.push_back(k);
        if (!spec) {
          std::vector<std::string> all = names;
          all.insert(all.end(), extra_keys.begin(), extra_keys.end());
          error(kv.first, p, "unknown parameter '" + k + "' for " + to_string(lp.entry.kind) + " '" + lp.entry.name + "'" +
                                 did_you_mean(k, all) + "; it accepts: " + (names.empty() ? "no parameters" : list(names)));
          good = false;
          continue;
        }
        std::optional<ParamValue> v = value(kv.second, p, *spec);
        if (!v) { good = false; continue; }
        std::string why;
        if (!spec->admits(*v, &why)) { error(kv.second, p, why); good = false; continue; }
        if (spec->is_path) *v = relative_to_workflow(std::get<std::string>(*v));
        ps.set(k, *v);
      }
    for (const auto& s : lp.params.specs())
      if (s.required() && !ps.has(s.name) && std::find(present.begin(), present.end(), s.name) == present.end()) {
        error(map && map.IsDefined() && map.Mark().line >= 0 ? map : at, join(path, s.name),
              "missing required parameter '" + s.name + "' of " + to_string(lp.entry.kind) + " '" + lp.entry.name + "' (" +
                  s.doc + ")");
        good = false;
      }
    if (!good) return std::nullopt;
    std::string err;
    if (!ps.complete(lp.params, &err)) { error(map, path, err); return std::nullopt; }
    return ps;
  }

  std::optional<ParamValue> value(const YAML::Node& n, const std::string& path, const ParamSpec& spec) {
    switch (spec.type) {
      case ParamType::Real: {
        if (!n.IsScalar()) { error(n, path, "expected a real number"); return std::nullopt; }
        try { return ParamValue(n.as<double>()); } catch (...) {}
        error(n, path, "expected a real number, got '" + n.Scalar() + "'");
        return std::nullopt;
      }
      case ParamType::Integer: {
        if (n.IsScalar()) {
          try { return ParamValue(n.as<long>()); } catch (...) {}
        }
        error(n, path, "expected an integer, got '" + (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
        return std::nullopt;
      }
      case ParamType::Boolean: {
        auto b = boolean(n, path);
        if (!b) return std::nullopt;
        return ParamValue(*b);
      }
      case ParamType::String: {
        auto s = string(n, path);
        if (!s) return std::nullopt;
        return ParamValue(*s);
      }
      case ParamType::RealList: {
        if (!n.IsSequence()) { error(n, path, "expected a list of real numbers, e.g. [1, 2, 3]"); return std::nullopt; }
        std::vector<double> v;
        for (size_t k = 0; k < n.size(); ++k) {
          try { v.push_back(n[k].as<double>()); } catch (...) {
            error(n[k], path + "[" + std::to_string(k) + "]", "expected a real number");
            return std::nullopt;
          }
        }
        return ParamValue(v);
      }
    }
    return std::nullopt;
  }

  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
  static std::string list(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

 private:
  std::string file_;
  std::vector<std::string> errors_;
  std::vector<YAML::Node> overridden_;
};

bool is_index(const std::string& key) {
  return !key.empty() && key.size() < 10 && key.find_first_not_of("0123456789") == std::string::npos;
}

// --set key.path=value: walks (and creates) the path; numeric segments index sequences. A value
// of ~ or null removes the key instead (--unset key.path is passed as key.path=~): no key takes
// null, so nothing is lost. Returns the node set, or nothing for a removal. Every problem,
// malformed YAML in the value included, is bad input reported as `file:(--set): path: ...`.
std::optional<YAML::Node> apply_override(YAML::Node root, const std::string& spec, const std::string& file) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw WorkflowError({file + ":(--set): " + spec + ": expected key.path=value"});
  const std::string path = spec.substr(0, eq), value = spec.substr(eq + 1);
  auto bad = [&](const std::string& msg) { return WorkflowError({file + ":(--set): " + path + ": " + msg}); };
  YAML::Node v;
  try {
    v = YAML::Load(value);
  } catch (const YAML::ParserException& e) {
    throw bad("malformed YAML in '--set " + spec + "' (column " + std::to_string(e.mark.column + 1) +
              " of the value): " + e.msg + (value.find(':') != std::string::npos ? " (a mapping needs a space after each colon: {a: 1})" : ""));
  }
  const bool remove = !value.empty() && v.IsNull();
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string p;
  while (std::getline(ss, p, '.')) parts.push_back(p);
  if (parts.empty() || path.back() == '.' || std::find(parts.begin(), parts.end(), "") != parts.end())
    throw bad("empty key in the path");
  // Keys of a mapping, for "did you mean" when a key to remove is not there.
  auto keys_of = [](const YAML::Node& map) {
    std::vector<std::string> k;
    for (const auto& kv : map) k.push_back(kv.first.as<std::string>());
    return k;
  };
  try {
    YAML::Node cur = root;
    std::string walked;  // the path up to cur
    // The last segment: set or remove cur[key] (key: a list index or a mapping key).
    auto finish = [&](const auto& key) -> std::optional<YAML::Node> {
      if (remove) {
        cur.remove(key);
        return std::nullopt;
      }
      cur[key] = v;
      return cur[key];
    };
    for (size_t k = 0; k < parts.size(); ++k) {
      const std::string& key = parts[k];
      const bool last = k + 1 == parts.size();
      if (cur.IsScalar()) throw bad("'" + walked + "' is a value, not a mapping or a list");
      if (cur.IsSequence()) {
        if (!is_index(key))
          throw bad("'" + walked + "' is a list: index it by number" +
                    (cur.size() ? " (0.." + std::to_string(cur.size() - 1) + ")" : std::string(" (it is empty)")));
        const size_t i = std::stoul(key);
        if (i >= cur.size()) throw bad("index " + key + " is out of range");
        if (last) return finish(i);
        cur.reset(YAML::Node(cur[i]));
      } else {
        if (remove && (!cur.IsMap() || !static_cast<const YAML::Node&>(cur)[key]))
          throw bad("no key '" + key + "' to remove" + (cur.IsMap() ? did_you_mean(key, keys_of(cur)) : std::string()));
        if (last) return finish(key);
        cur.reset(YAML::Node(cur[key]));
      }
      walked += (walked.empty() ? "" : ".") + key;
    }
  } catch (const YAML::Exception& e) {
    throw bad(e.msg);
  }
  return std::nullopt;  // not reached: the loop returns at the last part
}

int component_index(const std::string& c) {
  if (c == "x") return 0;
  if (c == "y") return 1;
  if (c == "z") return 2;
  return -1;
}

std::optional<NodeSelector> parse_nodes(Checker& ck, const YAML::Node& n, const std::string& path) {
  NodeSelector s;
  s.where = ck.where(n, path);
  if (n.IsSequence()) {
    s.kind = NodeSelector::Kind::Ids;
    for (size_t k = 0; k < n.size(); ++k) {
      auto v = ck.integer(n[k], path + "[" + std::to_string(k) + "]", 0);
      if (!v) return std::nullopt;
      s.ids.push_back(static_cast<int>(*v));
    }
    return s;
  }
  if (n.IsScalar()) {
    const std::string v = n.Scalar();
    if (v == "all") { s.kind = NodeSelector::Kind::All; return s; }
    if (v == "boundary") { s.kind = NodeSelector::Kind::Boundary; return s; }
    s.kind = NodeSelector::Kind::Set;  // a named set of the pattern
    s.set = v;
    return s;
  }
  if (!ck.keys(n, path, {"ids", "set", "nearest", "below", "above", "axis"})) return std::nullopt;
  if (n["ids"]) return parse_nodes(ck, n["ids"], path + ".ids");
  if (n["set"]) {
    auto v = ck.string(n["set"], path + ".set");
    if (!v) return std::nullopt;
    s.kind = NodeSelector::Kind::Set;
    s.set = *v;
    return s;
  }
  if (n["nearest"]) {
    const YAML::Node p = n["nearest"];
    if (!p.IsSequence() || p.size() < 2 || p.size() > 3) { ck.error(p, path + ".nearest", "expected a point [x, y] or [x, y, z]"); return std::nullopt; }
    s.kind = NodeSelector::Kind::Nearest;
    for (size_t k = 0; k < p.size(); ++k) {
      auto v = ck.real(p[k], path + ".nearest");
      if (!v) return std::nullopt;
      s.point[k] = *v;
    }
    return s;
  }
  for (const char* key : {"below", "above"}) {
    if (!n[key]) continue;
    s.kind = std::string(key) == "below" ? NodeSelector::Kind::Below : NodeSelector::Kind::Above;
    auto v = ck.real(n[key], path + "." + key);
    if (!v) return std::nullopt;
    s.value = *v;
    s.axis = 2;
    if (n["axis"]) {
      auto a = ck.string(n["axis"], path + ".axis");
      if (!a || component_index(*a) < 0) { ck.error(n["axis"], path + ".axis", "expected x, y or z"); return std::nullopt; }
      s.axis = component_index(*a);
    }
    return s;
  }
  ck.error(n, path, "a node selection needs one of: ids, set, nearest, below, above (or a list of ids, or 'all' / 'boundary')");
  return std::nullopt;
}

}  // namespace

Workflow load_workflow(const std::string& file, const std::vector<std::string>& overrides, PluginLoader& loader) {
  Workflow w;
  w.file = file;
  YAML::Node root;
  {
    std::ifstream in(file);
    if (!in) throw WorkflowError({file + ": cannot open the workflow file"});
    try {
      root = YAML::Load(in);
    } catch (const YAML::ParserException& e) {
      throw WorkflowError({file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                           ": <yaml>: malformed YAML: " + e.msg});
    }
  }
  if (!root || !root.IsMap()) throw WorkflowError({file + ":1:1: <top>: a workflow is a YAML mapping with keys pattern, materials, ..."});
  Checker ck(file);
  for (const auto& o : overrides)
    if (const auto n = apply_override(root, o, file)) ck.mark_overridden(*n);

  const std::vector<std::string> top = {"name", "plugin_paths", "pattern", "model", "materials", "supports",
                                        "displacements", "loads", "analysis", "objective", "design", "constraints", "optimizer", "stages",
                                        "output", "fidelity", "bifurcation"};
  ck.keys(root, "", top, {"pattern"});
  if (!root["materials"] && !(root["model"] && root["model"]["calibration"]))
    ck.error(root, "materials", "missing required key 'materials' (or a model.calibration, which binds the laws)");
  if (root["name"]) if (auto v = ck.string(root["name"], "name")) w.name = *v;
  if (root["plugin_paths"]) {
    const YAML::Node pp = root["plugin_paths"];
    if (!pp.IsSequence()) ck.error(pp, "plugin_paths", "expected a list of folders");
    else
      for (size_t k = 0; k < pp.size(); ++k)
        if (auto v = ck.string(pp[k], "plugin_paths[" + std::to_string(k) + "]")) {
          std::string d = *v;
          // Relative folders are relative to the workflow file.
          if (!d.empty() && d[0] != '/') {
            const auto slash = file.find_last_of('/');
            d = (slash == std::string::npos ? std::string(".") : file.substr(0, slash)) + "/" + d;
          }
          std::error_code ec;
          if (!std::filesystem::is_directory(d, ec)) {
            ck.error(pp[k], "plugin_paths[" + std::to_string(k) + "]", "folder '" + d + "' does not exist");
            continue;
          }
          w.plugin_paths.push_back(d);
        }
    for (auto it = w.plugin_paths.rbegin(); it != w.plugin_paths.rend(); ++it) loader.prepend_path(*it);
  }
  if (w.name.empty()) {
    auto s = file.find_last_of('/');
    std::string b = s == std::string::npos ? file : file.substr(s + 1);
    w.name = b.substr(0, b.find_last_of('.'));
  }

  auto plugin = [&](PluginKind kind, const YAML::Node& at, const std::string& path, const std::string& name) -> const LoadedPlugin* {
    try {
      return &loader.get(kind, name);
    } catch (const PluginError& e) {
      ck.error(at, path, e.what());
      return nullptr;
    }
  };

  // fidelity preset: applied first, so every explicit setting below overrides it
  // (values from the measured speed-accuracy table, docs/speed-accuracy.md).
  if (const YAML::Node f = root["fidelity"]) {
    if (auto v = ck.string(f, "fidelity")) {
      w.fidelity = *v;
      if (*v == "draft") {
        w.path.increments = 20;
        w.path.newton.residual_tolerance = 1e-6;
        w.path.newton.correction_tolerance = 1e-6;
        w.scene.model_options.panels = PanelScheme::N4B5;
      } else if (*v == "standard") {
        w.path.increments = 50;
        w.path.newton.residual_tolerance = 1e-9;
        w.path.newton.correction_tolerance = 1e-9;
        w.scene.model_options.panels = PanelScheme::N4B5;
      } else if (*v == "exact") {
        // Measured: beyond ~100 increments the end state does not change (docs/speed-accuracy.md).
        w.path.increments = 100;
        w.path.newton.residual_tolerance = 1e-12;
        w.path.newton.correction_tolerance = 1e-12;
        w.scene.model_options.panels = PanelScheme::N5B8;
      } else {
        ck.error(f, "fidelity", "expected draft, standard or exact" + did_you_mean(*v, {"draft", "standard", "exact"}));
      }
    }
  }
  // pattern
  std::vector<std::string> pattern_real_params;
  if (const YAML::Node p = root["pattern"]) {
    if (ck.keys(p, "pattern", {"name", "params"}, {"name"})) {
      if (auto name = ck.string(p["name"], "pattern.name")) {
        w.scene.pattern = *name;
        w.scene.pattern_where = ck.where(p, "pattern");
        if (const LoadedPlugin* lp = plugin(PluginKind::Pattern, p["name"], "pattern.name", *name)) {
          if (auto ps = ck.params(p["params"], "pattern.params", *lp, {}, p)) w.scene.pattern_params = *ps;
          for (const auto& s : lp->params.specs()) if (s.type == ParamType::Real) pattern_real_params.push_back(s.name);
        }
      }
    }
  }

  // model
  CalibrationPreset calibration;
  if (const YAML::Node m = root["model"]) {
    if (ck.keys(m, "model", {"panels", "bend_rest", "bar_areas", "calibration", "E", "nu", "thickness", "length_scale", "centre", "tangent_shift"})) {
      if (m["calibration"]) if (auto v = ck.string(m["calibration"], "model.calibration")) calibration.name = *v;
      for (const char* k : {"E", "thickness", "length_scale", "nu"})
        if (m[k] && calibration.name.empty()) ck.error(m[k], std::string("model.") + k, "is a parameter of model.calibration, which is not given");
      if (m["E"]) if (auto v = ck.real(m["E"], "model.E", 0, INFINITY, true)) calibration.E = *v;
      if (m["thickness"]) if (auto v = ck.real(m["thickness"], "model.thickness", 0, INFINITY, true)) calibration.thickness = *v;
      if (m["length_scale"]) if (auto v = ck.real(m["length_scale"], "model.length_scale", 0)) calibration.length_scale = *v;
      if (m["nu"]) if (auto v = ck.real(m["nu"], "model.nu", 0, 0.5)) calibration.nu = *v;
      if (m["centre"]) if (auto v = ck.string(m["centre"], "model.centre")) {
        if (*v == "crossing") w.scene.model_options.centre = PanelCentre::DiagonalCrossing;
        else if (*v == "shorter-diagonal") w.scene.model_options.centre = PanelCentre::ShorterDiagonal;
        else ck.error(m["centre"], "model.centre", "expected crossing or shorter-diagonal" + did_you_mean(*v, {"crossing", "shorter-diagonal"}));
      }
      if (m["tangent_shift"]) if (auto v = ck.real(m["tangent_shift"], "model.tangent_shift", 0)) w.scene.model_options.tangent_shift = *v;
      calibration.panels_given = static_cast<bool>(m["panels"]);
      calibration.bend_rest_given = static_cast<bool>(m["bend_rest"]);
      if (m["panels"]) if (auto v = ck.string(m["panels"], "model.panels")) {
        if (*v == "N4B5") w.scene.model_options.panels = PanelScheme::N4B5;
        else if (*v == "N5B8") w.scene.model_options.panels = PanelScheme::N5B8;
        else ck.error(m["panels"], "model.panels", "expected N4B5 or N5B8" + did_you_mean(*v, {"N4B5", "N5B8"}));
      }
      double rest_deg = 0;
      if (m["bend_rest"] && m["bend_rest"].IsScalar() && YAML::convert<double>::decode(m["bend_rest"], rest_deg)) {
        if (auto v = ck.real(m["bend_rest"], "model.bend_rest", 0, 360, true)) w.scene.model_options.bend_rest_angle = *v * M_PI / 180;
      } else if (m["bend_rest"]) if (auto v = ck.string(m["bend_rest"], "model.bend_rest")) {
        if (*v == "flat") w.scene.model_options.bend_rest_flat = true;
        else if (*v == "as-is") w.scene.model_options.bend_rest_flat = false;
        else ck.error(m["bend_rest"], "model.bend_rest", "expected flat, as-is or an angle in degrees" + did_you_mean(*v, {"flat", "as-is"}));
      }
      if (const YAML::Node ba = m["bar_areas"]) {
        if (ck.keys(ba, "model.bar_areas", {"thickness", "nu"}, {"thickness"})) {
          auto& cal = w.scene.model_options.bar_areas;
          cal.enabled = true;
          if (auto v = ck.real(ba["thickness"], "model.bar_areas.thickness", 0, INFINITY, true)) cal.thickness = *v;
          if (ba["nu"]) if (auto v = ck.real(ba["nu"], "model.bar_areas.nu", 0, 0.5)) {
            if (*v >= 0.5) ck.error(ba["nu"], "model.bar_areas.nu", "Poisson's ratio must be below 0.5");
            else cal.nu = *v;
          }
        }
      }
    }
  }

  // materials: family -> {law, params...}
  if (const YAML::Node mats = root["materials"]) {
    if (!mats.IsMap()) ck.error(mats, "materials", "expected a mapping: family: {law: NAME, parameters...}");
    else
      for (const auto& kv : mats) {
        const std::string fam = kv.first.as<std::string>();
        const std::string path = "materials." + fam;
        if (std::count_if(mats.begin(), mats.end(), [&](const auto& o) { return o.first.template as<std::string>() == fam; }) > 1 &&
            std::find_if(w.scene.materials.begin(), w.scene.materials.end(), [&](const MaterialSpec& m) { return m.family == fam; }) !=
                w.scene.materials.end()) {
          ck.error(kv.first, path, "duplicate key '" + fam + "' (it appears earlier in materials)");
          continue;
        }
        const YAML::Node body = kv.second;
        if (!body.IsMap() || !body["law"]) { ck.error(body, path, "expected {law: NAME, ...parameters}"); continue; }
        auto law = ck.string(body["law"], path + ".law");
        if (!law) continue;
        const LoadedPlugin* lp = nullptr;
        try {
          lp = &loader.get(PluginKind::BarLaw, *law);
        } catch (const PluginError& e) {
          try {
            lp = &loader.get(PluginKind::SpringLaw, *law);
          } catch (const PluginError&) {
            // Neither kind: say so, not just what the bar-law lookup found.
            std::string m = e.what();
            const std::string kind = std::string(to_string(PluginKind::BarLaw)) + " plugin";
            if (const auto at = m.find(kind); at != std::string::npos) m.replace(at, kind.size(), "law plugin (bar or spring)");
            ck.error(body["law"], path + ".law", m);
            continue;
          }
        }
        if (auto ps = ck.params(body, path, *lp, {"law"})) {
          MaterialSpec ms;
          ms.family = fam;
          ms.law = *law;
          ms.params = *ps;
          ms.where = ck.where(kv.first, path);
          w.scene.materials.push_back(ms);
        }
      }
  }

  if (!calibration.name.empty() && ck.ok()) {
    const std::string err = apply_calibration(calibration, loader, &w.scene);
    if (!err.empty()) ck.error(root["model"], "model.calibration", err);
  }

  // supports
  if (const YAML::Node s = root["supports"]) {
    if (!s.IsSequence()) ck.error(s, "supports", "expected a list of {nodes: ..., fix: [x, y, z]}");
    else
      for (size_t k = 0; k < s.size(); ++k) {
        const std::string path = "supports[" + std::to_string(k) + "]";
        if (!ck.keys(s[k], path, {"nodes", "fix"}, {"nodes", "fix"})) continue;
        auto sel = parse_nodes(ck, s[k]["nodes"], path + ".nodes");
        SupportSpec sp;
        const YAML::Node fix = s[k]["fix"];
        std::vector<std::string> comps;
        if (fix.IsScalar() && fix.Scalar() == "all") comps = {"x", "y", "z"};
        else if (fix.IsSequence()) for (const auto& c : fix) comps.push_back(c.as<std::string>());
        else { ck.error(fix, path + ".fix", "expected a list of components, e.g. [x, y], or 'all'"); continue; }
        for (const auto& c : comps) {
          if (component_index(c) < 0) { ck.error(fix, path + ".fix", "unknown component '" + c + "': expected x, y or z"); continue; }
          sp.components.push_back(component_index(c));
        }
        if (fix.IsScalar()) sp.components = {-1};  // 'all': every component the model has
        if (sel) { sp.nodes = *sel; w.scene.supports.push_back(sp); }
      }
  }

  // displacements
  if (const YAML::Node d = root["displacements"]) {
    if (!d.IsSequence()) ck.error(d, "displacements", "expected a list of {nodes: ..., value: {y: -1.5}}");
    else
      for (size_t k = 0; k < d.size(); ++k) {
        const std::string path = "displacements[" + std::to_string(k) + "]";
        if (!ck.keys(d[k], path, {"nodes", "value"}, {"nodes", "value"})) continue;
        auto sel = parse_nodes(ck, d[k]["nodes"], path + ".nodes");
        DisplacementSpec ds;
        const YAML::Node v = d[k]["value"];
        if (!ck.keys(v, path + ".value", {"x", "y", "z"})) continue;
        for (const auto& kv : v) {
          const std::string c = kv.first.as<std::string>();
          if (auto x = ck.real(kv.second, path + ".value." + c)) ds.value[component_index(c)] = *x;
        }
        if (sel) { ds.nodes = *sel; w.scene.displacements.push_back(ds); }
      }
  }
  // loads (load control)
  if (const YAML::Node l = root["loads"]) {
    if (!l.IsSequence()) ck.error(l, "loads", "expected a list of {nodes: ..., force: {z: -1}}");
    else
      for (size_t k = 0; k < l.size(); ++k) {
        const std::string path = "loads[" + std::to_string(k) + "]";
        if (!ck.keys(l[k], path, {"nodes", "force"}, {"nodes", "force"})) continue;
        auto sel = parse_nodes(ck, l[k]["nodes"], path + ".nodes");
        LoadSpec ls;
        const YAML::Node f = l[k]["force"];
        if (!ck.keys(f, path + ".force", {"x", "y", "z"})) continue;
        for (const auto& kv : f) {
          const std::string c = kv.first.as<std::string>();
          if (auto x = ck.real(kv.second, path + ".force." + c)) ls.force[component_index(c)] = *x;
        }
        if (sel) { ls.nodes = *sel; w.scene.loads.push_back(ls); }
      }
  }

  std::vector<YAML::Node> design_nodes;
  // analysis
  int monitor_node = -1, monitor_comp = -1;
  bool merlin2_steps = false;
  if (const YAML::Node a = root["analysis"]) {
    if (ck.keys(a, "analysis", {"control", "increments", "max_cuts", "stability", "stable_tracking", "eigenvalues", "refine_critical_points", "newton", "load", "merlin2_steps"})) {
      if (a["merlin2_steps"]) if (auto v = ck.boolean(a["merlin2_steps"], "analysis.merlin2_steps")) merlin2_steps = *v;
      if (a["control"]) if (auto v = ck.string(a["control"], "analysis.control")) {
        if (find_path_method(*v)) w.path.control = PathControl{*v};
        else ck.error(a["control"], "analysis.control", "expected a path method: " + Checker::list(path_method_names()) + did_you_mean(*v, path_method_names()));
      }
      if (const YAML::Node l = a["load"]) {
        if (ck.keys(l, "analysis.load", {"initial_load_factor", "increments", "max_load_factor", "max_displacement", "monitor",
                                         "correction_tolerance", "residual_tolerance", "max_iterations"})) {
          auto& lo = w.path.load;
          if (l["initial_load_factor"]) if (auto v = ck.real(l["initial_load_factor"], "analysis.load.initial_load_factor")) lo.initial_load_factor = *v;
          if (l["increments"]) if (auto v = ck.integer(l["increments"], "analysis.load.increments", 1, 10000000)) lo.max_increments = static_cast<int>(*v);
          if (l["max_load_factor"]) if (auto v = ck.real(l["max_load_factor"], "analysis.load.max_load_factor", 0)) lo.max_load_factor = *v;
          if (l["max_displacement"]) if (auto v = ck.real(l["max_displacement"], "analysis.load.max_displacement", 0)) lo.max_displacement = *v;
          if (l["correction_tolerance"]) if (auto v = ck.real(l["correction_tolerance"], "analysis.load.correction_tolerance", 0, 1, true)) lo.correction_tolerance = *v;
          if (l["residual_tolerance"]) if (auto v = ck.real(l["residual_tolerance"], "analysis.load.residual_tolerance", 0, 1, true)) lo.residual_tolerance = *v;
          if (l["max_iterations"]) if (auto v = ck.integer(l["max_iterations"], "analysis.load.max_iterations", 2, 100000)) lo.max_iterations = static_cast<int>(*v);
          if (const YAML::Node m = l["monitor"]) {
            if (ck.keys(m, "analysis.load.monitor", {"node", "component"}, {"node", "component"})) {
              auto node = ck.integer(m["node"], "analysis.load.monitor.node", 0);
              auto comp = ck.string(m["component"], "analysis.load.monitor.component");
              if (node && comp) {
                if (component_index(*comp) < 0) ck.error(m["component"], "analysis.load.monitor.component", "expected x, y or z");
                else monitor_node = static_cast<int>(*node), monitor_comp = component_index(*comp);
              }
            }
          }
        }
      }
      if (a["increments"]) if (auto v = ck.integer(a["increments"], "analysis.increments", 1, 1000000)) w.path.increments = static_cast<int>(*v);
      if (a["max_cuts"]) if (auto v = ck.integer(a["max_cuts"], "analysis.max_cuts", 0, 60)) w.path.max_cuts = static_cast<int>(*v);
      if (a["stability"]) if (auto v = ck.boolean(a["stability"], "analysis.stability")) w.path.stability = *v;
      if (a["stable_tracking"]) if (auto v = ck.boolean(a["stable_tracking"], "analysis.stable_tracking")) w.path.stable_tracking = *v;
      if (a["eigenvalues"]) if (auto v = ck.integer(a["eigenvalues"], "analysis.eigenvalues", 1, 100)) w.path.num_eigenvalues = static_cast<int>(*v);
      if (a["refine_critical_points"])
        if (auto v = ck.boolean(a["refine_critical_points"], "analysis.refine_critical_points")) w.path.refine_critical_points = *v;
      if (const YAML::Node n = a["newton"]) {
        if (ck.keys(n, "analysis.newton", {"max_iterations", "residual_tolerance", "correction_tolerance", "line_search",
                                           "linear_solver", "threads"})) {
          if (n["linear_solver"]) if (auto v = ck.string(n["linear_solver"], "analysis.newton.linear_solver")) {
            LinearSolverKind kind;
            if (parse_linear_solver(*v, &kind)) {
              w.path.newton.linear_solver = kind;
              w.path.load.linear_solver = kind;
            } else {
              ck.error(n["linear_solver"], "analysis.newton.linear_solver", "unknown linear solver '" + *v + "'" +
                                                                          did_you_mean(*v, {"auto", "dense", "simplicial", "cholmod"}) +
                                                                          "; use auto, dense, simplicial or cholmod");
            }
          }
          if (n["threads"]) if (auto v = ck.integer(n["threads"], "analysis.newton.threads", 0, 64)) {
            w.path.newton.threads = static_cast<int>(*v);
            w.path.load.threads = static_cast<int>(*v);
          }
          if (n["max_iterations"]) if (auto v = ck.integer(n["max_iterations"], "analysis.newton.max_iterations", 1, 100000)) w.path.newton.max_iterations = static_cast<int>(*v);
          if (n["residual_tolerance"]) if (auto v = ck.real(n["residual_tolerance"], "analysis.newton.residual_tolerance", 0, 1, true)) w.path.newton.residual_tolerance = *v;
          if (n["correction_tolerance"]) if (auto v = ck.real(n["correction_tolerance"], "analysis.newton.correction_tolerance", 0, 1, true)) w.path.newton.correction_tolerance = *v;
          if (n["line_search"]) if (auto v = ck.boolean(n["line_search"], "analysis.newton.line_search")) w.path.newton.line_search = *v;
        }
      }
    }
  }

  if (merlin2_steps) {
    if (w.path.control != PathControl::Displacement) ck.error(root["analysis"]["merlin2_steps"], "analysis.merlin2_steps", "MERLIN2's step count is that of displacement control");
    else apply_merlin2_steps(&w.scene, &w.path);
  }

  // objective: a name, {name, weight, params...}, or a list of those (weighted sum)
  if (const YAML::Node o = root["objective"]) {
    std::vector<std::pair<YAML::Node, std::string>> items;
    if (o.IsSequence()) for (size_t k = 0; k < o.size(); ++k) items.push_back({o[k], "objective[" + std::to_string(k) + "]"});
    else items.push_back({o, "objective"});
    for (auto& it : items) {
      const YAML::Node n = it.first;
      std::string name;
      double weight = 1;
      if (n.IsScalar()) name = n.Scalar();
      else if (n.IsMap() && n["name"]) {
        if (auto v = ck.string(n["name"], it.second + ".name")) name = *v;
        if (n["weight"]) if (auto v = ck.real(n["weight"], it.second + ".weight")) weight = *v;
      } else {
        ck.error(n, it.second, "expected an objective name or {name: NAME, weight: W, parameters...}");
        continue;
      }
      if (name.empty()) continue;
      const LoadedPlugin* lp = plugin(PluginKind::Objective, n.IsMap() ? n["name"] : n, it.second + (n.IsMap() ? ".name" : ""), name);
      if (!lp) continue;
      auto ps = ck.params(n.IsMap() ? n : YAML::Node(), it.second, *lp, {"name", "weight"}, n);
      if (!ps) continue;
      w.objective_names.push_back({name, weight});
      w.objective_params.push_back(*ps);
    }
  }

  // design variables: pattern parameters or node coordinates (with links)
  if (const YAML::Node d = root["design"]) {
    if (!d.IsSequence()) ck.error(d, "design", "expected a list of {param: NAME, lower: L, upper: U} or {node: N, component: z, lower, upper}");
    else
      for (size_t k = 0; k < d.size(); ++k) {
        const std::string path = "design[" + std::to_string(k) + "]";
        if (!ck.keys(d[k], path, {"param", "node", "component", "name", "coordinates", "lower", "upper", "initial"}, {"lower", "upper"})) continue;
        DesignVariable v;
        const int forms = (d[k]["param"] ? 1 : 0) + (d[k]["node"] ? 1 : 0) + (d[k]["coordinates"] ? 1 : 0);
        if (forms != 1) {
          ck.error(d[k], path, "give exactly one of: param (a pattern parameter), node + component (one coordinate), coordinates (linked coordinates)");
          continue;
        }
        if (d[k]["param"]) {
          auto name = ck.string(d[k]["param"], path + ".param");
          if (!name) continue;
          if (std::find(pattern_real_params.begin(), pattern_real_params.end(), *name) == pattern_real_params.end()) {
            if (!w.scene.pattern.empty() && !pattern_real_params.empty())
              ck.error(d[k]["param"], path + ".param", "'" + *name + "' is not a real parameter of pattern '" + w.scene.pattern + "'" +
                                                           did_you_mean(*name, pattern_real_params) + "; design parameters: " +
                                                           Checker::list(pattern_real_params));
            continue;
          }
          v.name = *name;
        } else {
          std::vector<std::pair<YAML::Node, std::string>> links;
          if (d[k]["node"]) {
            if (!d[k]["component"]) { ck.error(d[k], path + ".component", "missing required key 'component' (x, y or z)"); continue; }
            links.push_back({d[k], path});
          } else {
            const YAML::Node c = d[k]["coordinates"];
            if (!c.IsSequence() || c.size() == 0) { ck.error(c, path + ".coordinates", "expected a list of {node: N, component: x|y|z, factor: F}"); continue; }
            for (size_t j = 0; j < c.size(); ++j) links.push_back({c[j], path + ".coordinates[" + std::to_string(j) + "]"});
          }
          bool good = true;
          for (auto& l : links) {
            const YAML::Node n = l.first;
            if (&l != &links.front() || !d[k]["node"])
              if (!ck.keys(n, l.second, {"node", "component", "factor"}, {"node", "component"})) { good = false; continue; }
            auto node = ck.integer(n["node"], l.second + ".node", 0);
            auto comp = ck.string(n["component"], l.second + ".component");
            double factor = 1;
            if (n["factor"] && d[k]["coordinates"]) if (auto f = ck.real(n["factor"], l.second + ".factor")) factor = *f;
            if (!node || !comp) { good = false; continue; }
            if (component_index(*comp) < 0) { ck.error(n["component"], l.second + ".component", "expected x, y or z"); good = false; continue; }
            if (factor == 0) { ck.error(n["factor"], l.second + ".factor", "factor must be non-zero"); good = false; continue; }
            v.coordinates.push_back({static_cast<int>(*node), component_index(*comp), factor});
          }
          if (!good) continue;
          v.name = d[k]["name"] ? d[k]["name"].as<std::string>()
                                : "node" + std::to_string(v.coordinates[0].node) + "." + std::string(1, "xyz"[v.coordinates[0].component]);
        }
        auto lo = ck.real(d[k]["lower"], path + ".lower");
        auto hi = ck.real(d[k]["upper"], path + ".upper");
        if (!lo || !hi) continue;
        if (!(*lo < *hi)) { ck.error(d[k], path, "lower must be smaller than upper"); continue; }
        v.lower = *lo;
        v.upper = *hi;
        v.initial = std::nan("");
        if (!v.is_coordinate() && w.scene.pattern_params.has(v.name)) v.initial = w.scene.pattern_params.real(v.name);
        if (d[k]["initial"]) if (auto x = ck.real(d[k]["initial"], path + ".initial", *lo, *hi)) v.initial = *x;
        if (!std::isnan(v.initial) && (v.initial < v.lower || v.initial > v.upper))
          ck.error(d[k], path, "the initial value " + std::to_string(v.initial) + " (from pattern.params) is outside [lower, upper]");
        w.design.push_back(v);
        design_nodes.push_back(d[k]);
      }
  }

  // constraints
  if (const YAML::Node c = root["constraints"]) {
    if (!c.IsSequence()) ck.error(c, "constraints", "expected a list of {kind: developability|kawasaki|reach, ...}");
    else
      for (size_t k = 0; k < c.size(); ++k) {
        const std::string path = "constraints[" + std::to_string(k) + "]";
        if (!ck.keys(c[k], path, {"kind", "vertex", "chain", "margin", "tolerance", "band"}, {"kind"})) continue;
        auto kind = ck.string(c[k]["kind"], path + ".kind");
        if (!kind) continue;
        ConstraintSpec cs;
        cs.where = ck.where(c[k], path);
        if (*kind == "developability") cs.kind = ConstraintKind::Developability;
        else if (*kind == "kawasaki") cs.kind = ConstraintKind::Kawasaki;
        else if (*kind == "reach") cs.kind = ConstraintKind::Reach;
        else { ck.error(c[k]["kind"], path + ".kind", "unknown constraint '" + *kind + "'" + did_you_mean(*kind, {"developability", "kawasaki", "reach"}) + "; use developability, kawasaki or reach"); continue; }
        if (cs.kind == ConstraintKind::Reach) {
          const YAML::Node ch = c[k]["chain"];
          if (!ch || !ch.IsSequence() || ch.size() < 2) { ck.error(ch ? ch : c[k], path + ".chain", "reach needs chain: [support node, ..., moved node]"); continue; }
          for (size_t j = 0; j < ch.size(); ++j) if (auto v = ck.integer(ch[j], path + ".chain", 0)) cs.chain.push_back(static_cast<int>(*v));
          if (c[k]["margin"]) if (auto v = ck.real(c[k]["margin"], path + ".margin")) cs.margin = *v;
        } else {
          if (!c[k]["vertex"]) { ck.error(c[k], path + ".vertex", "missing required key 'vertex'"); continue; }
          if (auto v = ck.integer(c[k]["vertex"], path + ".vertex", 0)) cs.vertex = static_cast<int>(*v);
        }
        if (c[k]["tolerance"]) if (auto v = ck.real(c[k]["tolerance"], path + ".tolerance", 0, 1, true)) cs.tolerance = *v;
        if (c[k]["band"]) {
          if (cs.kind == ConstraintKind::Reach) { ck.error(c[k]["band"], path + ".band", "reach is already an inequality; band is for developability and kawasaki"); continue; }
          if (auto v = ck.real(c[k]["band"], path + ".band", 0, 1, true)) cs.band = *v;
          else continue;
          // |h| <= band: both sides, as two inequalities.
          ConstraintSpec lower = cs;
          cs.side = 1;
          lower.side = -1;
          w.constraints.push_back(cs);
          w.constraints.push_back(lower);
          continue;
        }
        w.constraints.push_back(cs);
      }
  }

  // bifurcation diagram (small scenes)
  if (const YAML::Node b = root["bifurcation"]) {
    if (b.IsScalar()) {
      if (auto v = ck.boolean(b, "bifurcation")) w.bifurcation = *v;
    } else if (ck.keys(b, "bifurcation", {"steps", "max_branches", "max_energy", "eigenvectors", "perturbations",
                                           "search_every", "search_initial", "continue_backwards", "max_jump",
                                           "same_solution_tolerance", "stability_tolerance", "eigenvalues"})) {
      w.bifurcation = true;
      auto& o = w.bifurcation_options;
      if (b["steps"]) if (auto v = ck.integer(b["steps"], "bifurcation.steps", 1, 100000)) o.steps = static_cast<int>(*v);
      if (b["max_branches"]) if (auto v = ck.integer(b["max_branches"], "bifurcation.max_branches", 1, 1000)) o.max_branches = static_cast<int>(*v);
      if (b["max_energy"]) if (auto v = ck.real(b["max_energy"], "bifurcation.max_energy", 0)) o.max_energy = *v;
      if (b["eigenvectors"]) if (auto v = ck.integer(b["eigenvectors"], "bifurcation.eigenvectors", 0, 100)) o.eigenvectors = static_cast<int>(*v);
      if (b["search_every"]) if (auto v = ck.integer(b["search_every"], "bifurcation.search_every", 1, 100000)) o.search_every = static_cast<int>(*v);
      if (b["search_initial"]) if (auto v = ck.boolean(b["search_initial"], "bifurcation.search_initial")) o.search_initial = *v;
      if (b["continue_backwards"]) if (auto v = ck.boolean(b["continue_backwards"], "bifurcation.continue_backwards")) o.continue_backwards = *v;
      if (b["max_jump"]) if (auto v = ck.real(b["max_jump"], "bifurcation.max_jump", 0, INFINITY, true)) o.max_jump = *v;
      if (b["same_solution_tolerance"]) if (auto v = ck.real(b["same_solution_tolerance"], "bifurcation.same_solution_tolerance", 0, 1, true)) o.same_solution_tolerance = *v;
      if (b["stability_tolerance"]) if (auto v = ck.real(b["stability_tolerance"], "bifurcation.stability_tolerance", 0)) o.stability_tolerance = *v;
      if (b["eigenvalues"]) if (auto v = ck.integer(b["eigenvalues"], "bifurcation.eigenvalues", 1, 100)) o.num_eigenvalues = static_cast<int>(*v);
      if (const YAML::Node pp = b["perturbations"]) {
        if (!pp.IsSequence()) ck.error(pp, "bifurcation.perturbations", "expected a list of relative sizes, e.g. [0.01, 0.1]");
        else {
          o.perturbations.clear();
          for (size_t k = 0; k < pp.size(); ++k) if (auto v = ck.real(pp[k], "bifurcation.perturbations", 0, INFINITY, true)) o.perturbations.push_back(*v);
        }
      }
      std::string err;
      if (ck.ok() && !o.IsValid(&err)) ck.error(b, "bifurcation", err);
    }
  }

  // stages (continuation)
  if (const YAML::Node st = root["stages"]) {
    if (ck.keys(st, "stages", {"count", "law", "schedule"}, {"count", "schedule"})) {
      w.staged = true;
      if (auto v = ck.integer(st["count"], "stages.count", 0, 1000)) w.stages.M = static_cast<int>(*v);
      ScheduleLaw law = ScheduleLaw::Cubic;
      auto parse_law = [&](const YAML::Node& n, const std::string& path, ScheduleLaw* out) {
        auto v = ck.string(n, path);
        if (!v) return;
        if (*v == "cubic") *out = ScheduleLaw::Cubic;
        else if (*v == "linear") *out = ScheduleLaw::Linear;
        else if (*v == "geometric") *out = ScheduleLaw::Geometric;
        else ck.error(n, path, "expected cubic, linear or geometric" + did_you_mean(*v, {"cubic", "linear", "geometric"}));
      };
      if (st["law"]) parse_law(st["law"], "stages.law", &law);
      const YAML::Node sc = st["schedule"];
      if (!sc.IsSequence()) ck.error(sc, "stages.schedule", "expected a list of {key: materials.FAMILY.PARAM, initial: A, final: B}");
      else
        for (size_t k = 0; k < sc.size(); ++k) {
          const std::string path = "stages.schedule[" + std::to_string(k) + "]";
          if (!ck.keys(sc[k], path, {"key", "initial", "final", "law"}, {"key", "initial", "final"})) continue;
          ScheduleEntry e;
          e.law = law;
          e.where = ck.where(sc[k], path);
          auto key = ck.string(sc[k]["key"], path + ".key");
          auto a = ck.real(sc[k]["initial"], path + ".initial");
          auto b = ck.real(sc[k]["final"], path + ".final");
          if (sc[k]["law"]) parse_law(sc[k]["law"], path + ".law", &e.law);
          if (!key || !a || !b) continue;
          e.key = *key;
          e.initial = *a;
          e.final = *b;
          // The key must name a declared real parameter of a family's law, or a tolerance.
          if (e.key.rfind("materials.", 0) == 0) {
            const std::string rest = e.key.substr(10);
            const auto dot = rest.find('.');
            const std::string fam = rest.substr(0, dot), par = dot == std::string::npos ? "" : rest.substr(dot + 1);
            const MaterialSpec* ms = nullptr;
            std::vector<std::string> fams;
            for (const auto& m : w.scene.materials) { fams.push_back(m.family); if (m.family == fam) ms = &m; }
            if (!ms) { ck.error(sc[k]["key"], path + ".key", "no material family '" + fam + "'" + did_you_mean(fam, fams)); continue; }
            const LoadedPlugin* lp = nullptr;
            try { lp = &loader.get(PluginKind::BarLaw, ms->law); } catch (const PluginError&) { lp = &loader.get(PluginKind::SpringLaw, ms->law); }
            const ParamSpec* spec = lp->params.find(par);
            if (!spec || spec->type != ParamType::Real) {
              std::vector<std::string> reals;
              for (const auto& s2 : lp->params.specs()) if (s2.type == ParamType::Real) reals.push_back(s2.name);
              ck.error(sc[k]["key"], path + ".key", "'" + par + "' is not a real parameter of law '" + ms->law + "'" + did_you_mean(par, reals));
              continue;
            }
            std::string why;
            if (!spec->admits(e.initial, &why)) { ck.error(sc[k]["initial"], path + ".initial", why); continue; }
            if (!spec->admits(e.final, &why)) { ck.error(sc[k]["final"], path + ".final", why); continue; }
          }
          w.stages.entries.push_back(e);
        }
      std::string err;
      // The schedule's messages already start with the entry's location (ScheduleEntry::where).
      if (ck.ok() && !w.stages.IsValid(&err)) {
        if (err.rfind(w.file, 0) == 0) ck.raw(err);
        else ck.error(st, "stages", err);
      }
    }
  }
  w.optimize = !w.design.empty();
  if (find_path_method(w.path.control.name)->drive == PathDrive::Displacements && root["loads"] && !w.scene.loads.empty())
    w.warnings.push_back(ck.where(root["loads"], "loads") +
                         ": loads have no effect under displacement control (analysis.control: load uses them)");
  if (w.optimize && w.scene.model_options.bar_areas.enabled)
    ck.error(root["model"]["bar_areas"], "model.bar_areas",
             "calibrated bar areas follow the panel geometry, which a shape design changes, and the design "
             "gradient does not differentiate them: give the bar law's area (e.g. ogden-bar A) for an optimization");
  if (w.optimize && w.objective_names.empty() && !root["objective"]) ck.error(root, "objective", "design variables are given but no objective");
  if (w.staged && !w.optimize) ck.error(root["stages"], "stages", "stages need design variables (a design block)");
  if (!w.constraints.empty() && !w.optimize) ck.error(root["constraints"], "constraints", "constraints need design variables (a design block)");

  // optimizer
  if (const YAML::Node o = root["optimizer"]) {
    if (ck.keys(o, "optimizer", {"algorithm", "inner_algorithm", "xtol_rel", "ftol_rel", "ftol_abs", "optimality_tolerance",
                                 "max_evaluations", "max_time", "move_limit"})) {
      if (o["algorithm"]) if (auto v = ck.string(o["algorithm"], "optimizer.algorithm")) w.optimizer.algorithm = *v;
      if (o["inner_algorithm"]) if (auto v = ck.string(o["inner_algorithm"], "optimizer.inner_algorithm")) w.optimizer.inner_algorithm = *v;
      if (o["xtol_rel"]) if (auto v = ck.real(o["xtol_rel"], "optimizer.xtol_rel", 0)) w.optimizer.xtol_rel = *v;
      if (o["ftol_rel"]) if (auto v = ck.real(o["ftol_rel"], "optimizer.ftol_rel", 0)) w.optimizer.ftol_rel = *v;
      if (o["ftol_abs"]) if (auto v = ck.real(o["ftol_abs"], "optimizer.ftol_abs", 0)) w.optimizer.ftol_abs = *v;
      if (o["optimality_tolerance"]) if (auto v = ck.real(o["optimality_tolerance"], "optimizer.optimality_tolerance", 0)) w.optimizer.optimality_tolerance = *v;
      if (o["max_evaluations"]) if (auto v = ck.integer(o["max_evaluations"], "optimizer.max_evaluations", 1)) w.optimizer.max_evaluations = static_cast<int>(*v);
      if (o["max_time"]) if (auto v = ck.real(o["max_time"], "optimizer.max_time", 0)) w.optimizer.max_time_seconds = *v;
      if (const YAML::Node ml = o["move_limit"]) {
        if (ml.IsScalar()) {
          if (auto v = ck.boolean(ml, "optimizer.move_limit")) w.optimizer.move_limit = *v;
        } else if (ck.keys(ml, "optimizer.move_limit", {"iterations", "min"})) {
          w.optimizer.move_limit = true;
          if (ml["iterations"]) if (auto v = ck.integer(ml["iterations"], "optimizer.move_limit.iterations", 0)) w.optimizer.move_limit_iterations = static_cast<int>(*v);
          if (ml["min"]) if (auto v = ck.real(ml["min"], "optimizer.move_limit.min", 0, 1)) w.optimizer.move_limit_min = *v;
        }
      }
      std::string err;
      if (!w.optimizer.IsValid(&err)) ck.error(o["algorithm"] ? o["algorithm"] : o, "optimizer.algorithm", err);
    }
  }

  // output
  if (const YAML::Node o = root["output"]) {
    if (ck.keys(o, "output", {"dir", "vtu", "png", "plots", "csv"})) {
      if (o["dir"]) if (auto v = ck.string(o["dir"], "output.dir")) w.output.dir = *v;
      if (o["vtu"]) if (auto v = ck.boolean(o["vtu"], "output.vtu")) w.output.vtu = *v;
      if (o["plots"]) if (auto v = ck.boolean(o["plots"], "output.plots")) w.output.plots = *v;
      if (o["csv"]) if (auto v = ck.boolean(o["csv"], "output.csv")) w.output.csv = *v;
      if (const YAML::Node p = o["png"]) {
        if (p.IsScalar()) {
          if (auto v = ck.boolean(p, "output.png")) w.output.png = *v;
        } else if (ck.keys(p, "output.png", {"every", "width", "height"})) {
          w.output.png = true;
          if (p["every"]) if (auto v = ck.integer(p["every"], "output.png.every", 1)) w.output.png_every = static_cast<int>(*v);
          if (p["width"]) if (auto v = ck.integer(p["width"], "output.png.width", 16, 8192)) w.output.width = static_cast<int>(*v);
          if (p["height"]) if (auto v = ck.integer(p["height"], "output.png.height", 16, 8192)) w.output.height = static_cast<int>(*v);
        }
      }
    }
  }

  if (!ck.ok()) throw WorkflowError(ck.errors());

  // Semantic checks that need the pattern itself: families and node selections.
  try {
    SceneBuilder sb(loader, w.scene);
    SceneInstance inst = sb.build();
    w.pattern_report = inst.pattern.report;  // an importer's summary: validate prints it, run writes it
    for (const auto& m : inst.pattern.report.warnings) w.warnings.push_back(ck.where(root["pattern"], "pattern") + ": " + m);
    const auto fams = pattern_families(inst.pattern);
    for (const auto& f : fams) {
      bool have = false;
      for (const auto& m : w.scene.materials) have |= m.family == f;
      if (!have) ck.error(root["materials"], "materials." + f, "missing material for element family '" + f + "' of pattern '" + w.scene.pattern + "'");
    }
    for (size_t k = 0; k < w.design.size(); ++k) {
      auto& v = w.design[k];
      const std::string path = "design[" + std::to_string(k) + "]";
      for (const auto& l : v.coordinates)
        if (l.node >= inst.pattern.num_nodes() || l.component >= inst.pattern.dim)
          ck.error(design_nodes[k], path, "node " + std::to_string(l.node) + " component " + std::string(1, "xyz"[l.component]) +
                                              " does not exist (the pattern has " + std::to_string(inst.pattern.num_nodes()) + " " +
                                              std::to_string(inst.pattern.dim) + "D nodes)");
      if (ck.ok() && std::isnan(v.initial) && v.is_coordinate())
        v.initial = inst.pattern.nodes(v.coordinates[0].node, v.coordinates[0].component) / v.coordinates[0].factor;
      if (ck.ok() && v.is_coordinate() && (v.initial < v.lower || v.initial > v.upper))
        ck.error(design_nodes[k], path, "the initial value " + std::to_string(v.initial) + " (the pattern's coordinate) is outside [lower, upper]");
    }
    for (const auto& c : w.constraints) {
      try {
        evaluate_constraint(c, inst);
      } catch (const std::exception& e) {
        ck.raw(e.what());
      }
    }
    if (find_path_method(w.path.control.name)->drive == PathDrive::Displacements) {
      if (!root["displacements"]) ck.error(root, "displacements", "missing required key 'displacements': the prescribed displacement path");
      else if (inst.bc.prescribed.empty()) ck.error(root["displacements"], "displacements", "no degree of freedom is prescribed");
    } else {
      if (!root["loads"]) ck.error(root, "loads", "missing required key 'loads': load control (analysis.control: load) needs nodal loads");
      else if (inst.bc.loads.empty()) ck.error(root["loads"], "loads", "the loads are all zero");
      if (w.optimize) ck.error(root["design"], "design", "optimization under load control is not supported: use displacement control");
    }
    if (monitor_node >= 0) {
      if (monitor_node >= inst.model.num_nodes() || monitor_comp >= inst.model.dim)
        ck.error(root["analysis"]["load"]["monitor"], "analysis.load.monitor", "node " + std::to_string(monitor_node) + " component does not exist in the model");
      else w.path.load.monitored_dof = monitor_node * inst.model.dim + monitor_comp;
    }
  } catch (const std::exception& e) {
    const std::string m = e.what();
    // Messages from node selections and materials already carry their location.
    if (m.rfind(file + ":", 0) == 0) ck.raw(m);
    else ck.error(root["pattern"], "pattern", m);
  }
  if (!ck.ok()) throw WorkflowError(ck.errors());
  return w;
}

}  // namespace oristudio::studio
