// The design's sections of a workflow: objective, design variables, constraints and the stage
// schedule.
#include <algorithm>
#include <map>
#include <set>

#include "base/text.h"

#include "workflow/workflow_options.h"
#include "workflow/workflow_sections.h"

namespace oristudio::studio {

void read_objective(LoadState& s) {
  const YAML::Node o = s.root["objective"];
  if (!o) return;
  std::vector<std::pair<YAML::Node, std::string>> items;
  if (o.IsSequence()) {
    if (o.size() == 0)
      s.r.error(o, "objective", "an empty list names no objective: give at least one (e.g. stored-energy)");
    for (size_t k = 0; k < o.size(); ++k) items.push_back({o[k], "objective[" + std::to_string(k) + "]"});
  } else {
    items.push_back({o, "objective"});
  }
  for (auto& [n, path] : items) {
    if (!n.IsScalar() && !(n.IsMap() && n["name"])) {
      s.r.error(n, path,
                "expected an objective name or {name: NAME, weight: W, parameters...}, got " + Reader::shown(n));
      continue;
    }
    const YAML::Node at = n.IsMap() ? n["name"] : n;
    const std::string name_path = n.IsMap() ? path + ".name" : path;
    auto name = s.r.string(at, name_path);
    std::optional<double> weight = 1.0;
    if (n.IsMap() && n["weight"]) weight = s.r.real(n["weight"], path + ".weight");
    if (!name || !weight) continue;
    try {
      const LoadedPlugin& lp = s.loader.get(PluginKind::Objective, *name);
      auto ps = s.r.params(n.IsMap() ? n : YAML::Node(), path, lp, entry_keys("objective"), n);
      if (!ps) continue;
      s.w.objectives.push_back({*name, *weight, *ps, s.r.where(n, path)});
    } catch (const PluginError& e) {
      s.r.error(at, name_path, e.what());
    }
  }
}

namespace {

// The coordinate links of a node-coordinate variable (the node form or the coordinates form).
std::optional<std::vector<CoordinateLink>> read_links(LoadState& s, const YAML::Node& e, const std::string& path) {
  std::vector<std::pair<YAML::Node, std::string>> links;
  if (e["node"]) {
    if (!e["component"]) {
      s.r.error(e, path + ".component", "missing required key 'component' (x, y or z)");
      return std::nullopt;
    }
    links.push_back({e, path});
  } else {
    const YAML::Node c = e["coordinates"];
    if (!c.IsSequence() || c.size() == 0) {
      s.r.error(c, path + ".coordinates",
                "expected a list of {node: N, component: x|y|z, factor: F}, got " + Reader::shown(c));
      return std::nullopt;
    }
    for (size_t j = 0; j < c.size(); ++j) {
      const std::string lp = path + ".coordinates[" + std::to_string(j) + "]";
      if (!s.r.check_keys(c[j], lp, entry_keys("design[].coordinates[]"), entry_keys("design[].coordinates[]", true)))
        return std::nullopt;
      links.push_back({c[j], lp});
    }
  }
  std::vector<CoordinateLink> out;
  for (auto& [n, lp] : links) {
    auto node = s.index(n["node"], lp + ".node", "node");
    auto comp = s.r.component(n["component"], lp + ".component");
    std::optional<double> factor = 1.0;
    if (n["factor"] && e["coordinates"]) factor = s.r.real(n["factor"], lp + ".factor");
    if (!node || !comp || !factor) return std::nullopt;
    if (*factor == 0) {
      s.r.error(n["factor"], lp + ".factor", "factor must be non-zero");
      return std::nullopt;
    }
    out.push_back({*node, *comp, *factor});
  }
  return out;
}

// lower and upper of a design entry, lower < upper; false: reported.
bool read_bounds(LoadState& s, const YAML::Node& e, const std::string& path, double* lower, double* upper) {
  auto lo = s.r.real(e["lower"], path + ".lower");
  auto hi = s.r.real(e["upper"], path + ".upper");
  if (!lo || !hi) return false;
  if (!(*lo < *hi)) {
    s.r.error(e, path, "lower must be smaller than upper");
    return false;
  }
  *lower = *lo;
  *upper = *hi;
  return true;
}

// A design[].nodes entry: the selection, its component, the bounds (move, or lower and upper) and
// the mirrors, kept for expand_node_designs.
void read_node_group(LoadState& s, const YAML::Node& e, const std::string& path) {
  NodeDesignGroup g;
  g.position = s.w.design.size();
  g.node = e;
  g.path = path;
  for (const char* key : {"initial", "name"})
    if (e[key]) {
      s.r.error(e[key], path + "." + key,
                std::string(key) +
                    " does not go with nodes: each variable starts at its node's coordinate and is "
                    "named nodeN.c");
      return;
    }
  if (!e["component"]) {
    s.r.error(e, path + ".component", "missing required key 'component' (x, y or z)");
    return;
  }
  auto sel = read_nodes(s, e["nodes"], path + ".nodes");
  auto comp = s.r.component(e["component"], path + ".component");
  if (!sel || !comp) return;
  g.nodes = *sel;
  g.component = *comp;
  if (static_cast<bool>(e["move"]) == (e["lower"] || e["upper"])) {
    s.r.error(e, path, "bound the variables of nodes by move (each coordinate -/+ move) or by lower and upper");
    return;
  }
  if (e["move"]) {
    auto m = s.r.real(e["move"], path + ".move");
    if (!m) return;
    if (!(*m > 0)) {
      s.r.error(e["move"], path + ".move", "move must be positive");
      return;
    }
    g.move = *m;
  } else if (!read_bounds(s, e, path, &g.lower, &g.upper)) {
    return;
  }
  if (const YAML::Node m = e["mirror"]) {
    if (!m.IsSequence() || m.size() == 0) {
      s.r.error(m, path + ".mirror", "expected a list of axes (x, y or z), got " + Reader::shown(m));
      return;
    }
    for (size_t j = 0; j < m.size(); ++j) {
      auto a = s.r.component(m[j], path + ".mirror[" + std::to_string(j) + "]");
      if (!a) return;
      if (*a == g.component) {
        s.r.error(m[j], path + ".mirror[" + std::to_string(j) + "]",
                  "a mirror normal to the designed component maps X to 2c - X, which one variable times a factor "
                  "cannot express: mirror about the other axes");
        return;
      }
      if (std::find(g.mirror.begin(), g.mirror.end(), *a) == g.mirror.end()) g.mirror.push_back(*a);
    }
  }
  s.node_designs.push_back(g);
}

// What a variable drives, for "listed twice": "h0", or "node 4 z" per coordinate.
std::vector<std::string> driven(const DesignVariable& v, const std::vector<IndexRef>& indices, size_t first_index) {
  if (!v.is_coordinate()) return {"parameter " + v.name};
  std::vector<std::string> d;
  for (size_t k = 0; k < v.coordinates.size(); ++k) {
    // The node id as written (64-bit), from the index read for this link.
    const long node = first_index + k < indices.size() ? indices[first_index + k].value : v.coordinates[k].node;
    d.push_back("node " + std::to_string(node) + " " + std::string(1, "xyz"[v.coordinates[k].component]));
  }
  return d;
}

}  // namespace

void read_design(LoadState& s) {
  std::map<std::string, std::string> owner;  // what a variable drives -> where it was given
  for_entries(s, s.root["design"], "design", [&](const YAML::Node& e, const std::string& path) {
    DesignVariable v;
    const int forms = (e["param"] ? 1 : 0) + (e["node"] ? 1 : 0) + (e["coordinates"] ? 1 : 0) + (e["nodes"] ? 1 : 0);
    if (forms != 1) {
      s.r.error(e, path,
                "give exactly one of: param (a pattern parameter), node + component (one coordinate), "
                "coordinates (linked coordinates), nodes + component (a coordinate of every node of a selection)");
      return;
    }
    if (e["nodes"]) {
      read_node_group(s, e, path);
      return;
    }
    if (e["component"] && !e["node"]) {
      s.r.error(e["component"], path + ".component", "component goes with node or nodes");
      return;
    }
    for (const char* key : {"move", "mirror"})
      if (e[key]) {
        s.r.error(e[key], path + "." + key, std::string(key) + " goes with nodes");
        return;
      }
    for (const char* key : {"lower", "upper"})
      if (!e[key]) {
        s.r.error(e, path + "." + key, std::string("missing required key '") + key + "'");
        return;
      }
    const size_t first_index = s.indices.size();
    if (e["param"]) {
      auto name = s.r.string(e["param"], path + ".param");
      if (!name) return;
      const auto& reals = s.pattern_real_params;
      if (std::find(reals.begin(), reals.end(), *name) == reals.end()) {
        if (!s.w.scene.pattern.empty() && !reals.empty())
          s.r.error(e["param"], path + ".param",
                    "'" + *name + "' is not a real parameter of pattern '" + s.w.scene.pattern + "'" +
                        did_you_mean(*name, reals) + "; design parameters: " + Reader::list(reals));
        return;
      }
      v.name = *name;
    } else {
      auto links = read_links(s, e, path);
      if (!links) return;
      v.coordinates = *links;
      std::optional<std::string> label =
          "node" + std::to_string(v.coordinates[0].node) + "." + std::string(1, "xyz"[v.coordinates[0].component]);
      if (e["name"]) label = s.r.string(e["name"], path + ".name");
      if (!label) return;
      v.name = *label;
    }
    if (!read_bounds(s, e, path, &v.lower, &v.upper)) return;
    v.initial = std::nan("");
    if (!v.is_coordinate() && s.w.scene.pattern_params.has(v.name)) v.initial = s.w.scene.pattern_params.real(v.name);
    if (e["initial"])
      if (auto x = s.r.real(e["initial"], path + ".initial", v.lower, v.upper)) v.initial = *x;
    if (!std::isnan(v.initial) && (v.initial < v.lower || v.initial > v.upper))
      s.r.error(e, path,
                "the initial value " + std::to_string(v.initial) + " (from pattern.params) is outside [lower, upper]");
    bool twice = false;
    for (const auto& what : driven(v, s.indices, first_index)) {
      const auto [it, fresh] = owner.insert({what, s.r.where(e, path)});
      if (!fresh) {
        s.r.error(e, path, what + " is already a design variable at " + it->second + ": list each once");
        twice = true;
      }
    }
    if (twice) return;
    s.w.design.push_back(v);
    s.design_nodes.push_back(e);
    s.design_paths.push_back(path);
  });
}

namespace {

// The orbit of `node` under the mirrors of g among the selected nodes (first: node itself); empty
// with *why when a mirror image is not a selected node.
std::vector<int> mirror_orbit(const NodeDesignGroup& g, const Pattern& p, const std::vector<int>& selected, int node,
                              double tol, std::string* why) {
  std::vector<int> orbit = {node};
  for (int axis : g.mirror) {
    const double lo = p.nodes.col(axis).minCoeff(), hi = p.nodes.col(axis).maxCoeff(), c = 0.5 * (lo + hi);
    const size_t members = orbit.size();
    for (size_t k = 0; k < members; ++k) {
      Eigen::RowVectorXd image = p.nodes.row(orbit[k]);
      image[axis] = 2 * c - image[axis];
      int found = -1;
      for (int q : selected)
        if ((p.nodes.row(q) - image).lpNorm<Eigen::Infinity>() <= tol) found = q;
      if (found < 0) {
        *why = "node " + std::to_string(orbit[k]) + " has no mirror image among the selected nodes about the plane " +
               std::string(1, "xyz"[axis]) + " = " + std::to_string(c) + " (the pattern's mid-plane)";
        return {};
      }
      if (std::find(orbit.begin(), orbit.end(), found) == orbit.end()) orbit.push_back(found);
    }
  }
  return orbit;
}

}  // namespace

void expand_node_designs(LoadState& s, const Pattern& pattern) {
  std::set<std::pair<int, int>> driven_coords;
  for (const auto& v : s.w.design)
    for (const auto& l : v.coordinates) driven_coords.insert({l.node, l.component});
  const double tol =
      1e-9 * std::max(1.0, (pattern.nodes.colwise().maxCoeff() - pattern.nodes.colwise().minCoeff()).norm());
  // From the last group: the positions of the earlier ones stay valid.
  for (auto g = s.node_designs.rbegin(); g != s.node_designs.rend(); ++g) {
    std::vector<int> selected;
    try {
      selected = select_nodes(pattern, g->nodes);
    } catch (const std::exception& e) {
      s.r.raw(e.what());
      continue;
    }
    if (g->component >= pattern.dim) {
      s.r.error(g->node["component"], g->path + ".component",
                "the pattern's nodes are " + std::to_string(pattern.dim) + "D: no component " +
                    std::string(1, "xyz"[g->component]));
      continue;
    }
    std::vector<DesignVariable> vars;
    std::set<int> done;
    for (int node : selected) {
      if (done.count(node)) continue;
      std::string why;
      const std::vector<int> orbit = mirror_orbit(*g, pattern, selected, node, tol, &why);
      const double x = pattern.nodes(node, g->component);
      for (int q : orbit)
        if (why.empty() && std::abs(pattern.nodes(q, g->component) - x) > tol)
          why = "nodes " + std::to_string(node) + " and " + std::to_string(q) + " are mirror images but their " +
                std::string(1, "xyz"[g->component]) + " differ: the pattern is not symmetric";
      for (int q : orbit)
        if (why.empty() && !driven_coords.insert({q, g->component}).second)
          why = "node " + std::to_string(q) + " " + std::string(1, "xyz"[g->component]) +
                " is already a design variable: list each once";
      if (!why.empty()) {
        s.r.error(g->node, g->path, why);
        break;
      }
      DesignVariable v;
      v.name = "node" + std::to_string(node) + "." + std::string(1, "xyz"[g->component]);
      for (int q : orbit) v.coordinates.push_back({q, g->component, 1.0});
      done.insert(orbit.begin(), orbit.end());
      v.initial = x;
      v.lower = g->move > 0 ? x - g->move : g->lower;
      v.upper = g->move > 0 ? x + g->move : g->upper;
      vars.push_back(v);
    }
    s.w.design.insert(s.w.design.begin() + g->position, vars.begin(), vars.end());
    s.design_nodes.insert(s.design_nodes.begin() + g->position, vars.size(), g->node);
    s.design_paths.insert(s.design_paths.begin() + g->position, vars.size(), g->path);
  }
  s.node_designs.clear();
}

void read_constraints(LoadState& s) {
  for_entries(s, s.root["constraints"], "constraints", [&](const YAML::Node& e, const std::string& path) {
    auto kind = s.r.choice(e["kind"], path + ".kind", {"developability", "kawasaki", "reach"}, "constraint");
    if (!kind) return;
    ConstraintSpec cs;
    cs.where = s.r.where(e, path);
    cs.kind = *kind == "developability" ? ConstraintKind::Developability
              : *kind == "kawasaki"     ? ConstraintKind::Kawasaki
                                        : ConstraintKind::Reach;
    const bool reach = cs.kind == ConstraintKind::Reach;
    bool good = true;
    for (const char* key : {"vertex", "band", "chain", "margin"})
      if (e[key] && reach == (std::string(key) == "vertex" || std::string(key) == "band")) {
        s.r.error(e[key], path + "." + key, std::string(key) + " does not apply to a " + *kind + " constraint");
        good = false;
      }
    if (!good) return;
    if (reach) {
      const YAML::Node ch = e["chain"];
      if (!ch || !ch.IsSequence() || ch.size() < 2) {
        s.r.error(ch ? ch : e, path + ".chain", "reach needs chain: [support node, ..., moved node]");
        return;
      }
      for (size_t j = 0; j < ch.size(); ++j)
        if (auto v = s.index(ch[j], path + ".chain[" + std::to_string(j) + "]", "node")) cs.chain.push_back(*v);
      if (e["margin"])
        if (auto v = s.r.real(e["margin"], path + ".margin")) cs.margin = *v;
    } else {
      if (!e["vertex"]) {
        s.r.error(e, path + ".vertex", "missing required key 'vertex'");
        return;
      }
      if (auto v = s.index(e["vertex"], path + ".vertex", "vertex")) cs.vertex = *v;
    }
    if (e["tolerance"])
      if (auto v = s.r.real(e["tolerance"], path + ".tolerance", 0, 1, true)) cs.tolerance = *v;
    if (e["band"]) {
      auto v = s.r.real(e["band"], path + ".band", 0, 1, true);
      if (!v) return;
      cs.band = *v;
      // |h| <= band: both sides, as two inequalities.
      ConstraintSpec lower = cs;
      cs.side = 1;
      lower.side = -1;
      s.w.constraints.push_back(cs);
      s.w.constraints.push_back(lower);
      return;
    }
    s.w.constraints.push_back(cs);
  });
}

namespace {

// A materials.FAMILY.PARAMETER key must name a declared real parameter of the family's law, and
// the initial and final values must be admitted by that parameter's range.
bool check_material_key(LoadState& s, const YAML::Node& e, const std::string& path, const ScheduleEntry& entry) {
  const std::string rest = entry.key.substr(10);
  const auto dot = rest.find('.');
  const std::string fam = rest.substr(0, dot), par = dot == std::string::npos ? "" : rest.substr(dot + 1);
  const MaterialSpec* ms = nullptr;
  std::vector<std::string> fams;
  for (const auto& m : s.w.scene.materials) {
    fams.push_back(m.family);
    if (m.family == fam) ms = &m;
  }
  if (!ms) {
    s.r.error(e["key"], path + ".key", "no material family '" + fam + "'" + did_you_mean(fam, fams));
    return false;
  }
  const LoadedPlugin* lp = s.law(ms->law);
  const ParamSpec* spec = lp ? lp->params.find(par) : nullptr;
  if (!spec || spec->type != ParamType::Real) {
    std::vector<std::string> reals;
    if (lp)
      for (const auto& p : lp->params.specs())
        if (p.type == ParamType::Real) reals.push_back(p.name);
    s.r.error(e["key"], path + ".key",
              "'" + par + "' is not a real parameter of law '" + ms->law + "'" + did_you_mean(par, reals));
    return false;
  }
  OptionInfo o;
  o.spec = *spec;
  return s.r.value(e["initial"], path + ".initial", o) && s.r.value(e["final"], path + ".final", o);
}

}  // namespace

void read_schedule(LoadState& s) {
  const YAML::Node st = s.root["stages"];
  if (!st || !st.IsMap() || !st["schedule"]) return;
  const auto& laws = StageSchedule::Declared().find("law")->spec.choices;
  for_entries(s, st["schedule"], "stages.schedule", [&](const YAML::Node& e, const std::string& path) {
    ScheduleEntry entry;
    entry.law = s.w.stages.law;
    entry.where = s.r.where(e, path);
    auto key = s.r.string(e["key"], path + ".key");
    auto a = s.r.real(e["initial"], path + ".initial");
    auto b = s.r.real(e["final"], path + ".final");
    std::optional<std::string> law;
    if (e["law"]) {
      law = s.r.choice(e["law"], path + ".law", laws, "schedule law");
      if (!law) return;
      StageSchedule named;  // the name to the law, as stages.law declares it
      StageSchedule::Declared().find("law")->set(named, ParamValue(*law));
      entry.law = named.law;
    }
    if (!key || !a || !b) return;
    entry.key = *key;
    entry.initial = *a;
    entry.final = *b;
    if (entry.key.rfind("materials.", 0) == 0 && !check_material_key(s, e, path, entry)) return;
    s.w.stages.entries.push_back(entry);
  });
}

}  // namespace oristudio::studio
