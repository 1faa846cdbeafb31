#include "model/scene.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "base/text.h"

namespace oristudio {

namespace {
std::string prefix(const std::string& where) { return where.empty() ? "" : where + ": "; }

// Nodes on the boundary: endpoints of edges used by exactly one face (or all nodes of a
// planar truss' supports when there are no faces: the nodes of degree 1).
std::vector<int> boundary_nodes(const Pattern& p) {
  std::set<int> out;
  if (!p.faces.empty()) {
    std::map<std::pair<int, int>, int> count;
    for (const auto& f : p.faces)
      for (size_t k = 0; k < f.size(); ++k) {
        int a = f[k], b = f[(k + 1) % f.size()];
        count[{std::min(a, b), std::max(a, b)}]++;
      }
    for (const auto& kv : count)
      if (kv.second == 1) {
        out.insert(kv.first.first);
        out.insert(kv.first.second);
      }
  } else {
    std::map<int, int> deg;
    for (const auto& b : p.bars) {
      deg[b.a]++;
      deg[b.b]++;
    }
    for (const auto& kv : deg)
      if (kv.second == 1) out.insert(kv.first);
  }
  return {out.begin(), out.end()};
}
}  // namespace

std::vector<int> select_nodes(const Pattern& p, const NodeSelector& s) {
  const int nn = p.num_nodes();
  std::vector<int> out;
  auto coord = [&](int n, int c) { return c < p.nodes.cols() ? p.nodes(n, c) : 0.0; };
  switch (s.kind) {
    case NodeSelector::Kind::Ids:
      for (int id : s.ids) {
        if (id < 0 || id >= nn)
          throw std::invalid_argument(prefix(s.where) + "node id " + std::to_string(id) +
                                      " is out of range (the pattern has " + std::to_string(nn) + " nodes, ids 0.." +
                                      std::to_string(nn - 1) + ")");
        out.push_back(id);
      }
      break;
    case NodeSelector::Kind::Set: {
      auto it = p.node_sets.find(s.set);
      if (it == p.node_sets.end()) {
        std::vector<std::string> names;
        for (const auto& kv : p.node_sets) names.push_back(kv.first);
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        throw std::invalid_argument(prefix(s.where) + "unknown node set '" + s.set + "'" + did_you_mean(s.set, names) +
                                    "; this pattern defines: " + (list.empty() ? "none" : list));
      }
      out = it->second;
      break;
    }
    case NodeSelector::Kind::All:
      for (int n = 0; n < nn; ++n) out.push_back(n);
      break;
    case NodeSelector::Kind::Boundary:
      out = boundary_nodes(p);
      break;
    case NodeSelector::Kind::Interior: {
      const std::vector<int> b = boundary_nodes(p);
      for (int n = 0; n < nn; ++n)
        if (!std::binary_search(b.begin(), b.end(), n)) out.push_back(n);
      break;
    }
    case NodeSelector::Kind::Nearest: {
      int best = -1;
      double bd = 0;
      for (int n = 0; n < nn; ++n) {
        double d = 0;
        for (int c = 0; c < 3; ++c) d += std::pow(coord(n, c) - s.point[c], 2);
        if (best < 0 || d < bd) {
          best = n;
          bd = d;
        }
      }
      if (best >= 0) out.push_back(best);
      break;
    }
    case NodeSelector::Kind::Below:
    case NodeSelector::Kind::Above: {
      double lo = 0, hi = 0;
      for (int n = 0; n < nn; ++n) {
        lo = std::min(lo, coord(n, s.axis));
        hi = std::max(hi, coord(n, s.axis));
      }
      const double slack = 1e-9 * std::max(1.0, hi - lo);
      for (int n = 0; n < nn; ++n) {
        const double v = coord(n, s.axis);
        if (s.kind == NodeSelector::Kind::Below ? v <= s.value + slack : v >= s.value - slack) out.push_back(n);
      }
      break;
    }
  }
  if (out.empty()) throw std::invalid_argument(prefix(s.where) + "the node selection is empty");
  return out;
}

SceneBuilder::SceneBuilder(PluginLoader& loader, SceneDescription d) : loader_(loader), desc_(std::move(d)) {
  make_laws();
}

void SceneBuilder::make_laws() {
  laws_.clear();
  for (const auto& m : desc_.materials) {
    const LoadedPlugin& lp = [&]() -> const LoadedPlugin& {
      // A law may be a bar law or a spring law: ask the loader which.
      try {
        return loader_.get(PluginKind::BarLaw, m.law);
      } catch (const PluginError&) {
        return loader_.get(PluginKind::SpringLaw, m.law);
      }
    }();
    FamilyLaw fl;
    fl.law_name = m.law;
    try {
      if (lp.entry.kind == PluginKind::BarLaw)
        fl.bar_law = loader_.make_bar_law(m.law, m.params);
      else
        fl.spring_law = loader_.make_spring_law(m.law, m.params);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(prefix(m.where) + e.what());
    } catch (const PluginError& e) {
      throw std::invalid_argument(prefix(m.where) + e.what());
    }
    laws_[m.family] = fl;
  }
}

void SceneBuilder::set_material_param(const std::string& family, const std::string& name, double value) {
  for (auto& m : desc_.materials)
    if (m.family == family) {
      m.params.set(name, value);
      make_laws();
      return;
    }
  throw std::invalid_argument("no material family '" + family + "' in the scene");
}

Pattern SceneBuilder::generate(const std::map<std::string, double>& overrides) const {
  ParamSet p = desc_.pattern_params;
  for (const auto& kv : overrides) p.set(kv.first, kv.second);
  std::unique_ptr<PatternGenerator> gen;
  try {
    gen = loader_.make_pattern(desc_.pattern, p);
  } catch (const PluginError& e) {
    throw std::invalid_argument(prefix(desc_.pattern_where) + e.what());
  }
  Pattern pat;
  try {
    pat = gen->generate();
  } catch (const std::exception& e) {
    throw std::invalid_argument(prefix(desc_.pattern_where) + "pattern '" + desc_.pattern + "': " + e.what());
  }
  if (desc_.node_offsets.size() == 0) return pat;
  if (desc_.node_offsets.rows() != pat.nodes.rows() || desc_.node_offsets.cols() != pat.nodes.cols())
    throw std::invalid_argument(prefix(desc_.pattern_where) + "the imperfection has " +
                                std::to_string(desc_.node_offsets.rows()) + " node offsets, the pattern " +
                                std::to_string(pat.nodes.rows()) + " nodes of dimension " + std::to_string(pat.dim));
  pat.nodes += desc_.node_offsets;
  return pat;
}

Pattern SceneBuilder::pattern(const std::map<std::string, double>& overrides,
                              const std::vector<CoordinateAssignment>& coordinates) const {
  Pattern p = generate(overrides);
  for (const auto& c : coordinates) {
    if (c.node < 0 || c.node >= p.num_nodes() || c.component < 0 || c.component >= p.dim)
      throw std::invalid_argument("design coordinate: node " + std::to_string(c.node) + " component " +
                                  std::to_string(c.component) + " does not exist in pattern '" + desc_.pattern + "'");
    p.nodes(c.node, c.component) = c.value;
  }
  return p;
}

double SceneBuilder::material_param(const std::string& family, const std::string& name) const {
  for (const auto& m : desc_.materials)
    if (m.family == family) {
      const LoadedPlugin& lp = [&]() -> const LoadedPlugin& {
        try {
          return loader_.get(PluginKind::BarLaw, m.law);
        } catch (const PluginError&) {
          return loader_.get(PluginKind::SpringLaw, m.law);
        }
      }();
      ParamSet q = m.params;
      std::string err;
      q.complete(lp.params, &err);
      return q.real(name);
    }
  throw std::invalid_argument("no material family '" + family + "' in the scene");
}

SceneInstance SceneBuilder::build(const std::map<std::string, double>& overrides,
                                  const std::vector<CoordinateAssignment>& coordinates) const {
  SceneInstance s;
  s.pattern = pattern(overrides, coordinates);
  const auto fams = pattern_families(s.pattern);
  for (const auto& m : desc_.materials)
    if (std::find(fams.begin(), fams.end(), m.family) == fams.end())
      throw std::invalid_argument(prefix(m.where) + "pattern '" + desc_.pattern + "' has no element family '" +
                                  m.family + "'" +
                                  (m.family == "bend" && !s.pattern.faces.empty()
                                       ? " (its panels are triangles with no 'F' or 'J' edge between two of them: no "
                                         "bending hinges; remove this material)"
                                       : did_you_mean(m.family, fams)));
  s.model = build_model(s.pattern, laws_, desc_.model_options);
  const int dim = s.model.dim;
  auto comp_ok = [&](int c, const std::string& where) {
    if (c < 0 || c >= dim)
      throw std::invalid_argument(prefix(where) + "component " + std::string(1, "xyz"[std::min(c, 2)]) +
                                  " does not exist in a " + std::to_string(dim) + "D model");
  };
  std::set<int> fixed;
  for (const auto& sp : desc_.supports) {
    for (int n : select_nodes(s.pattern, sp.nodes))
      for (int c : sp.components) {
        if (c == -1) {  // every component of the model
          for (int k = 0; k < dim; ++k) fixed.insert(n * dim + k);
          continue;
        }
        comp_ok(c, sp.nodes.where);
        fixed.insert(n * dim + c);
      }
  }
  std::map<int, double> pres;
  for (const auto& d : desc_.displacements) {
    for (int n : select_nodes(s.pattern, d.nodes))
      for (int c = 0; c < 3; ++c) {
        if (std::isnan(d.value[c])) continue;
        comp_ok(c, d.nodes.where);
        const int dof = n * dim + c;
        if (fixed.count(dof))
          throw std::invalid_argument(prefix(d.nodes.where) + "node " + std::to_string(n) + " component " + "xyz"[c] +
                                      " is both supported and prescribed");
        pres[dof] = d.value[c];
      }
  }
  for (const auto& l : desc_.loads)
    for (int n : select_nodes(s.pattern, l.nodes))
      for (int c = 0; c < dim; ++c)
        if (l.force[c] != 0) s.bc.loads.push_back(NodalLoad{n * dim + c, l.force[c]});
  s.bc.fixed.assign(fixed.begin(), fixed.end());
  for (const auto& kv : pres) s.bc.prescribed.push_back(PrescribedDof{kv.first, kv.second});
  std::string err;
  if (!s.bc.check(s.model.num_dofs(), &err)) throw std::invalid_argument(err);
  return s;
}

Eigen::MatrixXd SceneBuilder::node_jacobian(const std::map<std::string, double>& overrides,
                                            const std::vector<std::string>& params, bool* numerical) const {
  ParamSet p = desc_.pattern_params;
  for (const auto& kv : overrides) p.set(kv.first, kv.second);
  auto gen = loader_.make_pattern(desc_.pattern, p);
  const Pattern base = gen->generate();
  // Nodes appended by the triangulation (N5B8 centres) follow from the pattern nodes; build the
  // models to differentiate X0 itself.
  const Model m0 = build_model(base, laws_, desc_.model_options);
  Eigen::MatrixXd J(m0.num_dofs(), params.size());
  PatternJacobian pj;
  const bool exact = m0.num_nodes() == base.num_nodes() && gen->jacobian(params, &pj);
  if (numerical) *numerical = !exact;
  if (exact) {
    for (size_t k = 0; k < params.size(); ++k) {
      const Eigen::MatrixXd& d = pj.at(params[k]);
      for (int i = 0; i < d.rows(); ++i)
        for (int c = 0; c < d.cols(); ++c) J(i * m0.dim + c, k) = d(i, c);
    }
    return J;
  }
  for (size_t k = 0; k < params.size(); ++k) {
    const double v = p.real(params[k]);
    const double h = 1e-6 * std::max(1.0, std::abs(v));
    auto at = [&](double x) {
      auto o = overrides;
      o[params[k]] = x;
      return build_model(generate(o), laws_, desc_.model_options).X0;
    };
    J.col(k) = (at(v + h) - at(v - h)) / (2 * h);
  }
  return J;
}

}  // namespace oristudio
