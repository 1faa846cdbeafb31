// The design's sections of a workflow: objective, design variables, constraints and the stage
// schedule.
#include <algorithm>
#include <map>

#include <oristudio/text.h>

#include "workflow_options.h"
#include "workflow_sections.h"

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
      s.w.objective_names.push_back({*name, *weight});
      s.w.objective_params.push_back(*ps);
      s.w.objective_where.push_back(s.r.where(n, path));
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
    const int forms = (e["param"] ? 1 : 0) + (e["node"] ? 1 : 0) + (e["coordinates"] ? 1 : 0);
    if (forms != 1) {
      s.r.error(e, path,
                "give exactly one of: param (a pattern parameter), node + component (one coordinate), "
                "coordinates (linked coordinates)");
      return;
    }
    if (e["component"] && !e["node"]) {
      s.r.error(e["component"], path + ".component", "component goes with node");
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
    auto lo = s.r.real(e["lower"], path + ".lower");
    auto hi = s.r.real(e["upper"], path + ".upper");
    if (!lo || !hi) return;
    if (!(*lo < *hi)) {
      s.r.error(e, path, "lower must be smaller than upper");
      return;
    }
    v.lower = *lo;
    v.upper = *hi;
    v.initial = std::nan("");
    if (!v.is_coordinate() && s.w.scene.pattern_params.has(v.name)) v.initial = s.w.scene.pattern_params.real(v.name);
    if (e["initial"])
      if (auto x = s.r.real(e["initial"], path + ".initial", *lo, *hi)) v.initial = *x;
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
  });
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
