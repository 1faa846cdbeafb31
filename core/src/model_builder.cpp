#include "oristudio/model_builder.h"

#include <cmath>
#include <stdexcept>

#include "oristudio/elements.h"

namespace oristudio {

bool ModelOptions::IsValid(std::string* error) const {
  (void)error;
  return true;
}

namespace {
std::string bucket_for(ElementKind kind, const std::string& family) {
  if (kind == ElementKind::Bar) return "bar";
  if (kind == ElementKind::PlanarSpring) return "spring";
  return family == "bend" ? "bend" : "fold";
}
}  // namespace

Model build_model(const Pattern& pattern, const std::map<std::string, FamilyLaw>& laws,
                  const ModelOptions& options) {
  Model m;
  m.dim = pattern.dim;
  if (m.dim != 2 && m.dim != 3) throw std::invalid_argument("pattern dimension must be 2 or 3");
  if (pattern.nodes.cols() != m.dim)
    throw std::invalid_argument("pattern nodes have " + std::to_string(pattern.nodes.cols()) +
                                " columns but the pattern is " + std::to_string(m.dim) + "D");
  Eigen::MatrixXd nodes = pattern.nodes;
  std::vector<BarSpec> bars = pattern.bars;
  std::vector<HingeSpec> hinges = pattern.hinges;
  if (!pattern.faces.empty()) {
    if (m.dim != 3) throw std::invalid_argument("faces (panels) need a 3D pattern; planar patterns list bars and springs");
    Triangulation tri = triangulate(pattern, options.panels);
    nodes = tri.nodes;
    bars.insert(bars.end(), tri.bars.begin(), tri.bars.end());
    hinges.insert(hinges.end(), tri.hinges.begin(), tri.hinges.end());
  }
  if (!pattern.springs.empty() && m.dim != 2)
    throw std::invalid_argument("planar angle springs need a planar (2D) pattern; use hinges in 3D");

  m.X0.resize(nodes.rows() * m.dim);
  for (int i = 0; i < nodes.rows(); ++i)
    for (int c = 0; c < m.dim; ++c) m.X0[i * m.dim + c] = nodes(i, c);

  // One family per (name, kind); elements whose family has no law are left out.
  auto family_index = [&](const std::string& name, ElementKind kind) -> int {
    for (size_t k = 0; k < m.families.size(); ++k)
      if (m.families[k].name == name) {
        if (m.families[k].kind != kind && !(kind != ElementKind::Bar && m.families[k].kind != ElementKind::Bar))
          throw std::invalid_argument("material family '" + name + "' is used by both bars and springs");
        return static_cast<int>(k);
      }
    auto it = laws.find(name);
    if (it == laws.end()) return -1;
    Family f;
    f.name = name;
    f.kind = kind;
    f.law_name = it->second.law_name;
    f.bucket = bucket_for(kind, name);
    if (kind == ElementKind::Bar) {
      if (!it->second.bar_law) throw std::invalid_argument("family '" + name + "' holds bars but its law '" + it->second.law_name + "' is not a bar law");
      f.bar_law = it->second.bar_law;
    } else {
      if (!it->second.spring_law)
        throw std::invalid_argument("family '" + name + "' holds rotational springs but its law '" + it->second.law_name +
                                    "' is not a spring law");
      f.spring_law = it->second.spring_law;
    }
    m.families.push_back(f);
    return static_cast<int>(m.families.size()) - 1;
  };

  const int nn = static_cast<int>(nodes.rows());
  auto check_node = [&](int v, const std::string& what) {
    if (v < 0 || v >= nn) throw std::invalid_argument(what + " refers to node " + std::to_string(v) + ", which does not exist");
  };
  for (size_t k = 0; k < bars.size(); ++k) {
    const auto& b = bars[k];
    check_node(b.a, "bar " + std::to_string(k));
    check_node(b.b, "bar " + std::to_string(k));
    const int f = family_index(b.family, ElementKind::Bar);
    if (f < 0) continue;
    m.bars.push_back(Bar{{b.a, b.b}, f, 0.0});
  }
  for (size_t k = 0; k < pattern.springs.size(); ++k) {
    const auto& s = pattern.springs[k];
    for (int v : {s.a, s.b, s.c}) check_node(v, "spring " + std::to_string(k));
    const int f = family_index(s.family, ElementKind::PlanarSpring);
    if (f < 0) continue;
    m.springs.push_back(PlanarSpring{{s.a, s.b, s.c}, f, 0.0});
  }
  for (size_t k = 0; k < hinges.size(); ++k) {
    const auto& h = hinges[k];
    for (int v : {h.j, h.k, h.i, h.l}) check_node(v, "hinge " + std::to_string(k));
    const int f = family_index(h.family, ElementKind::Hinge);
    if (f < 0) continue;
    Hinge e{{h.j, h.k, h.i, h.l}, f, M_PI, 0.0, true};
    if (!std::isnan(h.rest_angle)) {
      e.theta0 = h.rest_angle;
      e.rest_from_geometry = false;
    } else if (h.family == "bend" && options.bend_rest_flat) {
      e.theta0 = M_PI;
      e.rest_from_geometry = false;
    }
    m.hinges.push_back(e);
  }
  m.update_rest_state();
  std::string err;
  if (!m.check(&err)) throw std::invalid_argument("degenerate pattern: " + err);
  return m;
}

}  // namespace oristudio
