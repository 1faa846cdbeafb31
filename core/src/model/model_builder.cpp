#include "model/model_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/elements.h"

namespace oristudio {

const OptionSpecList<ModelOptions>& ModelOptions::Declared() {
  static const OptionSpecList<ModelOptions> d = [] {
    using M = ModelOptions;
    OptionSpecList<M> o;
    o.choice("panels", &M::panels,
             std::vector<std::pair<std::string, PanelScheme>>{{"N4B5", PanelScheme::N4B5}, {"N5B8", PanelScheme::N5B8}},
             "panel discretisation: N4B5 (shorter diagonal, MERLIN v1) or N5B8 (centre node, MERLIN2)")
        .noun("panel scheme");
    o.choice(
         "centre", &M::centre,
         std::vector<std::pair<std::string, PanelCentre>>{{"crossing", PanelCentre::DiagonalCrossing},
                                                          {"shorter-diagonal", PanelCentre::ShorterDiagonal}},
         "N5B8 centre node: where the diagonals cross, or on the shorter diagonal (MERLIN2: a non-planar quad bends "
         "along it)")
        .noun("panel centre")
        .when([](const M& m) { return m.panels == PanelScheme::N5B8; }, "panels: N5B8");
    o.choice(
         "bend_rest", &M::bend_rest,
         std::vector<std::pair<std::string, BendRest>>{
             {"flat", BendRest::Flat}, {"as-is", BendRest::AsIs}, {"angle", BendRest::Angle}, {"list", BendRest::List}},
         "bending hinges rest flat (theta0 = pi), at their initial angle, at bend_rest_angle, or each at its entry of "
         "bend_rest_angles (MERLIN2's ZeroBend)")
        .noun("bend rest");
    o.real("bend_rest_angle", &M::bend_rest_angle,
           "rest angle of every bending hinge, degrees (MERLIN2's ZeroBend value)")
        .greater_than(0)
        .less_than(360)
        .when([](const M& m) { return m.bend_rest == BendRest::Angle; }, "bend_rest: angle");
    o.real_list("bend_rest_angles", &M::bend_rest_angles,
                "rest angle of each bending hinge, degrees, in the model's order of its bending hinges (MERLIN2's "
                "ZeroBend vector; e.g. the angles another code computed)")
        .greater_than(0)
        .less_than(360)
        .when([](const M& m) { return m.bend_rest == BendRest::List; }, "bend_rest: list");
    o.boolean(
        "bar_areas", [](M& m) -> bool& { return m.bar_areas.enabled; },
        "bar areas calibrated from the sheet (minimum-norm, after Filipov et al.): a mapping {thickness, nu}");
    o.real(
         "bar_areas.thickness", [](M& m) -> double& { return m.bar_areas.thickness; }, "sheet thickness t")
        .greater_than(0)
        .required();
    o.real(
         "bar_areas.nu", [](M& m) -> double& { return m.bar_areas.nu; }, "Poisson's ratio of the sheet")
        .at_least(0)
        .less_than(0.5);
    o.boolean("fold_every_shared_edge", &M::fold_every_shared_edge,
              "every edge two panels share is a fold hinge, 'F' and 'J' edges too (MERLIN2 knows no assignments)");
    o.real("tangent_shift", &M::tangent_shift,
           "added to every diagonal entry of the free-dof tangent Newton factors (MERLIN2: 1e-8); energies, forces and "
           "the adjoint do not see it")
        .at_least(0);
    return o;
  }();
  return d;
}

bool ModelOptions::IsValid(std::string* error) const {
  if (!Declared().check(*this, error)) return false;
  if (!calibrator) return true;
  if (bar_areas.enabled) {
    if (error)
      *error = "bar_areas: a sheet calibrator (" + calibrator->name() +
               ") and bar_areas are two calibrations of the bar areas: choose one";
    return false;
  }
  std::string why;
  if (calibrator->check(*this, &why)) return true;
  if (error) *error = calibrator->name() + ": " + why;
  return false;
}

namespace {

using EdgeKey = std::pair<int, int>;
EdgeKey edge_key(int a, int b) { return a < b ? EdgeKey(a, b) : EdgeKey(b, a); }

// Calibrated bar areas per edge of the triangulation (BarAreaCalibration in model_builder.h).
std::map<EdgeKey, double> calibrated_areas(const Triangulation& tri, const std::vector<std::vector<int>>& faces,
                                           const BarAreaCalibration& cal) {
  std::map<EdgeKey, double> area;
  std::vector<std::vector<int>> face_tris(faces.size());
  for (size_t t = 0; t < tri.triangles.size(); ++t) face_tris[tri.triangle_face[t]].push_back(static_cast<int>(t));
  auto P = [&](int v) { return Eigen::Vector3d(tri.nodes.row(v).transpose()); };
  const double nu = cal.nu, t = cal.thickness;
  for (size_t f = 0; f < faces.size(); ++f) {
    std::vector<EdgeKey> edges;
    double A = 0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (int tid : face_tris[f]) {
      const auto& tr = tri.triangles[tid];
      const Eigen::Vector3d cr = (P(tr[1]) - P(tr[0])).cross(P(tr[2]) - P(tr[0]));
      A += 0.5 * cr.norm();
      normal += cr;
      for (int s = 0; s < 3; ++s) {
        const EdgeKey k = edge_key(tr[s], tr[(s + 1) % 3]);
        if (std::find(edges.begin(), edges.end(), k) == edges.end()) edges.push_back(k);
      }
    }
    if (edges.empty()) continue;
    normal.normalize();
    const std::vector<int>& face = faces[f];
    Eigen::Vector3d e1 = P(face[1]) - P(face[0]);
    e1 = (e1 - e1.dot(normal) * normal).normalized();
    const Eigen::Vector3d e2 = normal.cross(e1);
    // Rows: the (1,1), (2,2), (1,2), (1,3), (2,3) entries of sum_i A_i L_i v_i v_i^T.
    Eigen::MatrixXd G(5, edges.size());
    for (size_t i = 0; i < edges.size(); ++i) {
      const Eigen::Vector3d d = P(edges[i].second) - P(edges[i].first);
      const double L = d.norm(), c = d.dot(e1) / L, s = d.dot(e2) / L;
      G.col(i) << L * c * c * c * c, L * s * s * s * s, L * c * c * s * s, L * c * c * c * s, L * c * s * s * s;
    }
    Eigen::VectorXd rhs(5);
    const double D = t * A / (1 - nu * nu);
    rhs << D, D, nu * D, 0, 0;
    const Eigen::VectorXd a = G.completeOrthogonalDecomposition().solve(rhs);
    for (size_t i = 0; i < edges.size(); ++i) {
      if (!(a[i] > 0))
        throw ModelOptionError("bar_areas", "the calibrated area of bar " + std::to_string(edges[i].first) + "-" +
                                                std::to_string(edges[i].second) + " in face " + std::to_string(f) +
                                                " is " + std::to_string(a[i]) +
                                                " (not positive: the panel is too elongated for nu = " +
                                                std::to_string(nu) + "); lower nu or give the bar law's area instead");
      area[edges[i]] += a[i];
    }
  }
  return area;
}

std::string bucket_for(ElementKind kind, const std::string& family) {
  if (kind == ElementKind::Bar) return "bar";
  if (kind == ElementKind::PlanarSpring) return "spring";
  return family == "bend" ? "bend" : "fold";
}
// An element's factor from a SheetCalibrator: its calibrated value over the family law's own
// (BarLaw::area() or SpringLaw::stiffness(); `what` names it), with its derivatives. Elements the
// calibrator gives no value keep factor 1. Throws when the law has no such value (`use` says
// which laws have).
void calibrated_factor(const std::map<EdgeKey, CalibratedValue>& values, EdgeKey key, const SheetCalibrator& calibrator,
                       const Family& family, const char* what, const char* use, double* factor, FactorGradient* d,
                       double* d_scale) {
  const auto it = values.find(key);
  if (it == values.end()) return;
  const double own = family.kind == ElementKind::Bar ? family.bar_law->area() : family.spring_law->stiffness();
  if (!(own > 0))
    throw std::invalid_argument(calibrator.name() + ": the law '" + family.law_name + "' of family '" + family.name +
                                "' has no " + what + " to calibrate (use " + use + ")");
  *factor = it->second.value / own;
  for (const auto& [dof, v] : it->second.d) d->emplace_back(dof, v / own);
  *d_scale = it->second.d_scale / own;
}

// Where hinge `e` (spec `h`) rests: the pattern's own angle, else for a bending hinge what
// ModelOptions::bend_rest says; from the geometry otherwise. `bends` counts the bending hinges
// met so far under BendRest::List (the index into bend_rest_angles).
void set_rest_angle(const HingeSpec& h, const ModelOptions& options, size_t* bends, Hinge* e) {
  const bool bend = h.family == "bend";
  if (bend && options.bend_rest == BendRest::List) ++*bends;
  double theta0 = h.rest_angle;
  if (std::isnan(theta0) && bend) {
    if (options.bend_rest == BendRest::List && *bends <= options.bend_rest_angles.size())
      theta0 = options.bend_rest_angles[*bends - 1] * M_PI / 180;
    else if (options.bend_rest == BendRest::Angle)
      theta0 = options.bend_rest_angle * M_PI / 180;
    else if (options.bend_rest == BendRest::Flat)
      theta0 = M_PI;
  }
  if (std::isnan(theta0)) return;
  e->theta0 = theta0;
  e->rest_from_geometry = false;
}

}  // namespace

Model build_model(const Pattern& pattern, const std::map<std::string, FamilyLaw>& laws, const ModelOptions& options) {
  Model m;
  m.dim = pattern.dim;
  if (m.dim != 2 && m.dim != 3) throw std::invalid_argument("pattern dimension must be 2 or 3");
  if (pattern.nodes.cols() != m.dim)
    throw std::invalid_argument("pattern nodes have " + std::to_string(pattern.nodes.cols()) +
                                " columns but the pattern is " + std::to_string(m.dim) + "D");
  std::string opt_err;
  if (!options.IsValid(&opt_err)) throw std::invalid_argument(opt_err);
  Eigen::MatrixXd nodes = pattern.nodes;
  std::vector<BarSpec> bars = pattern.bars;
  std::vector<HingeSpec> hinges = pattern.hinges;
  std::map<EdgeKey, double> areas;
  SheetCalibration sheet;
  const SheetCalibrator* calibrator = options.calibrator.get();
  if ((options.bar_areas.enabled || calibrator) && pattern.faces.empty())
    throw std::invalid_argument((calibrator ? calibrator->name() : std::string("bar_areas")) +
                                ": calibrated bar areas need a pattern with faces (panels)");
  if (!pattern.faces.empty()) {
    if (m.dim != 3)
      throw std::invalid_argument("faces (panels) need a 3D pattern; planar patterns list bars and springs");
    Triangulation tri;
    if (options.fold_every_shared_edge) {
      Pattern p = pattern;
      for (auto& e : p.edges)
        if (e.assignment == 'F' || e.assignment == 'J') e.assignment = 'U';
      tri = triangulate(p, options.panels, options.centre);
    } else {
      tri = triangulate(pattern, options.panels, options.centre);
    }
    if (calibrator) {
      sheet = calibrator->calibrate(tri, pattern.faces);
      m.length_scale = sheet.length_scale;
      m.length_scale_dX0 = sheet.length_scale_dX0;
    }
    if (options.bar_areas.enabled) areas = calibrated_areas(tri, pattern.faces, options.bar_areas);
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
      if (!it->second.bar_law)
        throw std::invalid_argument("family '" + name + "' holds bars but its law '" + it->second.law_name +
                                    "' is not a bar law");
      f.bar_law = it->second.bar_law;
    } else {
      if (!it->second.spring_law)
        throw std::invalid_argument("family '" + name + "' holds rotational springs but its law '" +
                                    it->second.law_name + "' is not a spring law");
      f.spring_law = it->second.spring_law;
    }
    m.families.push_back(f);
    return static_cast<int>(m.families.size()) - 1;
  };

  const int nn = static_cast<int>(nodes.rows());
  auto check_node = [&](int v, const std::string& what) {
    if (v < 0 || v >= nn)
      throw std::invalid_argument(what + " refers to node " + std::to_string(v) + ", which does not exist");
  };
  for (size_t k = 0; k < bars.size(); ++k) {
    const auto& b = bars[k];
    check_node(b.a, "bar " + std::to_string(k));
    check_node(b.b, "bar " + std::to_string(k));
    const int f = family_index(b.family, ElementKind::Bar);
    if (f < 0) continue;
    Bar bar{{b.a, b.b}, f, 0.0};
    if (calibrator && !m.families[f].is_null()) {
      double unused = 0;
      calibrated_factor(sheet.bar_area, edge_key(b.a, b.b), *calibrator, m.families[f], "cross-section area",
                        "a law such as ogden-bar", &bar.area_factor, &bar.area_factor_dX0, &unused);
    } else if (options.bar_areas.enabled) {
      auto it = areas.find(edge_key(b.a, b.b));
      if (it != areas.end()) {
        const double law_area = m.families[f].bar_law->area();
        if (!(law_area > 0))
          throw ModelOptionError("bar_areas",
                                 "the law '" + m.families[f].law_name + "' of family '" + m.families[f].name +
                                     "' has no cross-section area to calibrate (use a law such as ogden-bar)");
        bar.area_factor = it->second / law_area;
      }
    }
    m.bars.push_back(bar);
  }
  for (size_t k = 0; k < pattern.springs.size(); ++k) {
    const auto& s = pattern.springs[k];
    for (int v : {s.a, s.b, s.c}) check_node(v, "spring " + std::to_string(k));
    const int f = family_index(s.family, ElementKind::PlanarSpring);
    if (f < 0) continue;
    m.springs.push_back(PlanarSpring{{s.a, s.b, s.c}, f, 0.0});
  }
  size_t bends = 0;  // bending hinges so far: the index into bend_rest_angles
  for (size_t k = 0; k < hinges.size(); ++k) {
    const auto& h = hinges[k];
    for (int v : {h.j, h.k, h.i, h.l}) check_node(v, "hinge " + std::to_string(k));
    const int f = family_index(h.family, ElementKind::Hinge);
    if (f < 0) continue;
    Hinge e{{h.j, h.k, h.i, h.l}, f, M_PI, 0.0, true};
    set_rest_angle(h, options, &bends, &e);
    if (calibrator && !m.families[f].is_null())
      calibrated_factor(sheet.hinge_stiffness, edge_key(h.j, h.k), *calibrator, m.families[f], "stiffness k",
                        "enhanced-linear-spring or superlinear-bend", &e.stiffness_factor, &e.stiffness_factor_dX0,
                        &e.stiffness_factor_dscale);
    m.hinges.push_back(e);
  }
  if (options.bend_rest == BendRest::List && bends != options.bend_rest_angles.size())
    throw ModelOptionError("bend_rest_angles",
                           "lists " + std::to_string(options.bend_rest_angles.size()) + " angles, the model has " +
                               std::to_string(bends) +
                               " bending hinges (one angle per bending hinge, in the model's order)");
  m.tangent_shift = options.tangent_shift;
  m.update_rest_state();
  std::string err;
  if (!m.check(&err)) throw std::invalid_argument("degenerate pattern: " + err);
  return m;
}

}  // namespace oristudio
