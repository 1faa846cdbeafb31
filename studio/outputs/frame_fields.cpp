// What a frame shows besides the shape: the fields it can be coloured by (per panel, per crease,
// per bar, per node) and the crease assignment of every bar. Compiled with the render layer.
#include <algorithm>
#include <cmath>
#include <map>

#include "model/element_energies.h"

#include "outputs/render_writers.h"

namespace oristudio::studio {

const std::vector<FrameField>& frame_fields() {
  // The model has no unit system of its own: lengths and energies are in the units the
  // workflow's numbers are given in.
  static const std::vector<FrameField> f = {
      {"strain_energy_density", "strain energy density\n(bars + bending)\nenergy / length^2"},
      {"fold_energy", "fold energy\nper crease\nenergy"},
      {"bar_strain", "bar strain\nl / L0 - 1"},
      {"displacement", "displacement\nlength"},
  };
  return f;
}

namespace {

using Key = std::pair<int, int>;
Key key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The polygons holding both nodes a and b (a panel edge: one or two; a panel diagonal: the
// triangles of its panel).
std::vector<int> polygons_with(const std::vector<std::vector<int>>& at, int a, int b) {
  std::vector<int> out;
  if (a >= static_cast<int>(at.size()) || b >= static_cast<int>(at.size())) return out;
  for (int p : at[a])
    if (std::find(at[b].begin(), at[b].end(), p) != at[b].end()) out.push_back(p);
  return out;
}

double polygon_area(const Eigen::VectorXd& X, int dim, const std::vector<int>& poly) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), p0 = Eigen::Vector3d::Zero();
  auto P = [&](int n) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int c = 0; c < dim; ++c) v[c] = X[n * dim + c];
    return v;
  };
  p0 = P(poly[0]);
  for (size_t k = 1; k + 1 < poly.size(); ++k) a += (P(poly[k]) - p0).cross(P(poly[k + 1]) - p0);
  return 0.5 * a.norm();
}

}  // namespace

FrameFieldMaps::FrameFieldMaps(const Model& m, const std::vector<std::vector<int>>& polygons) {
  std::vector<std::vector<int>> at(static_cast<size_t>(m.num_nodes()));
  for (size_t p = 0; p < polygons.size(); ++p)
    for (int v : polygons[p])
      if (v >= 0 && v < m.num_nodes()) at[v].push_back(static_cast<int>(p));
  area.resize(polygons.size());
  for (size_t p = 0; p < polygons.size(); ++p) area[p] = polygon_area(m.X0, m.dim, polygons[p]);
  bar_polygons.resize(m.bars.size());
  std::map<Key, int> bar_of;
  for (size_t b = 0; b < m.bars.size(); ++b) {
    bar_polygons[b] = polygons_with(at, m.bars[b].n[0], m.bars[b].n[1]);
    bar_of.emplace(key(m.bars[b].n[0], m.bars[b].n[1]), static_cast<int>(b));
  }
  hinge_polygons.resize(m.hinges.size());
  hinge_bar.assign(m.hinges.size(), -1);
  for (size_t h = 0; h < m.hinges.size(); ++h) {
    const Hinge& hg = m.hinges[h];
    if (m.families[hg.family].bucket == "fold") {
      const auto it = bar_of.find(key(hg.n[0], hg.n[1]));
      if (it != bar_of.end()) hinge_bar[h] = it->second;
    } else {
      hinge_polygons[h] = polygons_with(at, hg.n[0], hg.n[1]);
    }
  }
}

void add_energy_fields(const FrameFieldMaps& maps, const Model& m, const Eigen::VectorXd& u, render::Frame& f) {
  const ElementEnergies e = element_energies(m, u);
  // Panels: the energy of the bars and bending hinges inside or on them, an element shared by
  // k panels counting 1/k to each, per unit undeformed area.
  Eigen::VectorXd panel = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(maps.area.size()));
  auto spread = [&](const std::vector<int>& polys, double energy) {
    for (int p : polys) panel[p] += energy / static_cast<double>(polys.size());
  };
  for (size_t b = 0; b < m.bars.size(); ++b) spread(maps.bar_polygons[b], e.bar[b]);
  Eigen::VectorXd fold = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.bars.size()));
  for (size_t h = 0; h < m.hinges.size(); ++h) {
    if (maps.hinge_bar[h] >= 0)
      fold[maps.hinge_bar[h]] += e.hinge[h];
    else
      spread(maps.hinge_polygons[h], e.hinge[h]);
  }
  for (Eigen::Index p = 0; p < panel.size(); ++p) panel[p] = maps.area[p] > 0 ? panel[p] / maps.area[p] : 0;
  if (panel.size() > 0) f.polygon_data["strain_energy_density"] = panel;
  if (!m.hinges.empty()) f.line_data["fold_energy"] = fold;
}

std::vector<render::LineKind> line_kinds(const SceneInstance& sc) {
  const Pattern& p = sc.pattern;
  const Model& m = sc.model;
  std::vector<render::LineKind> kinds(m.bars.size(), render::LineKind::Plain);
  if (p.faces.empty() && p.edges.empty()) return kinds;
  std::map<Key, char> assigned;
  for (const auto& e : p.edges) assigned[key(e.a, e.b)] = e.assignment;
  std::map<Key, int> face_uses;
  for (const auto& face : p.faces)
    for (size_t k = 0; k < face.size(); ++k) ++face_uses[key(face[k], face[(k + 1) % face.size()])];
  for (size_t b = 0; b < m.bars.size(); ++b) {
    const Key k = key(m.bars[b].n[0], m.bars[b].n[1]);
    const auto a = assigned.find(k);
    const auto uses = face_uses.find(k);
    const char c = a != assigned.end() ? a->second : (uses != face_uses.end() && uses->second == 1 ? 'B' : 'F');
    kinds[b] = c == 'M'   ? render::LineKind::Mountain
               : c == 'V' ? render::LineKind::Valley
               : c == 'B' ? render::LineKind::Boundary
                          : render::LineKind::Flat;
  }
  return kinds;
}

}  // namespace oristudio::studio
