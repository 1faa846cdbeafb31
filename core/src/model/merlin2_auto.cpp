// MERLIN2's 'auto' material model (PrepareData.m, MaterCalib = 'auto', MERLIN2 v1.1; Filipov et
// al., IJSS 2017, eq. 2-8 as MERLIN2 applies them), with exact derivatives of every value in
// the undeformed coordinates for shape design. The formulas are in merlin2_auto.h; here each is
// written with its gradient.
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "model/merlin2_auto.h"

namespace oristudio {

namespace {

using EdgeKey = std::pair<int, int>;
EdgeKey edge_key(int a, int b) { return a < b ? EdgeKey(a, b) : EdgeKey(b, a); }
using Vec3 = Eigen::Vector3d;

// A scalar of the panel geometry with its gradient, accumulated as (dof, derivative) pairs.
struct Grad {
  FactorGradient d;
  void add(int node, const Vec3& v, double s) {
    for (int c = 0; c < 3; ++c)
      if (v[c] != 0 && s != 0) d.emplace_back(3 * node + c, s * v[c]);
  }
  void add(const Grad& o, double s) {
    for (const auto& [dof, v] : o.d) d.emplace_back(dof, s * v);
  }
};

// Length |x_b - x_a| and its gradient.
Grad length_grad(const Triangulation& tri, int a, int b, double* L) {
  const Vec3 e = tri.nodes.row(b).transpose() - tri.nodes.row(a).transpose();
  *L = e.norm();
  Grad g;
  g.add(b, e / *L, 1);
  g.add(a, e / *L, -1);
  return g;
}

// Sums duplicate dofs (the contributions of two panels, of two lengths to W or H).
void compact(FactorGradient* d) {
  std::sort(d->begin(), d->end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  FactorGradient out;
  for (const auto& e : *d) {
    if (!out.empty() && out.back().first == e.first)
      out.back().second += e.second;
    else
      out.push_back(e);
  }
  d->swap(out);
}

void accumulate(std::map<EdgeKey, CalibratedValue>& into, EdgeKey k, double value, const Grad& g) {
  CalibratedValue& v = into[k];
  v.value += value;
  v.d.insert(v.d.end(), g.d.begin(), g.d.end());
}

// MERLIN2 (GetMaterial in PrepareData.m) pairs values with elements through MATLAB's
// intersect(..., 'rows'), which returns the common rows sorted: the bending stiffness computed
// for the k-th corner of the panel goes to the spoke of the k-th smallest corner id, and when
// all four edges are folds, the area computed for the k-th edge goes to the edge with the k-th
// smallest (sorted) node pair. `order[k]` is that element for value k.
void merlin2_order(const std::vector<EdgeKey>& keys, bool sorted, int order[4]) {
  for (int k = 0; k < 4; ++k) order[k] = k;
  if (sorted) std::sort(order, order + 4, [&](int a, int b) { return keys[a] < keys[b]; });
}

// Quad [v0 v1 v2 v3] with centre c: edge areas, spoke areas and bending stiffnesses.
void quad_values(const Triangulation& tri, const std::vector<int>& q, int c, const Merlin2AutoOptions& cal,
                 const std::set<EdgeKey>& folds, SheetCalibration* out) {
  const double t = cal.thickness, nu = cal.nu, G = cal.E * t * t * t / (12 * (1 - nu * nu));
  double L[4], Lb[4];
  Grad gL[4], gLb[4];
  std::vector<EdgeKey> edges(4), corners(4);
  bool all_folds = true;
  for (int k = 0; k < 4; ++k) {
    gL[k] = length_grad(tri, q[k], q[(k + 1) % 4], &L[k]);
    gLb[k] = length_grad(tri, c, q[k], &Lb[k]);
    edges[k] = edge_key(q[k], q[(k + 1) % 4]);
    corners[k] = EdgeKey(q[k], 0);
    all_folds = all_folds && folds.count(edges[k]);
  }
  // W = (L1 + L3)/2 and H = (L2 + L4)/2 in MERLIN2's 1-based edge numbers.
  const double W = 0.5 * (L[0] + L[2]), H = 0.5 * (L[1] + L[3]);
  Grad gW, gH;
  gW.add(gL[0], 0.5);
  gW.add(gL[2], 0.5);
  gH.add(gL[1], 0.5);
  gH.add(gL[3], 0.5);
  const double ct = t / (1 - nu * nu);
  // Edges 1, 3: ct |H^2 - nu W^2| / (2H);  edges 2, 4: ct |W^2 - nu H^2| / (2W).
  const double s13 = H * H - nu * W * W >= 0 ? 1 : -1, s24 = W * W - nu * H * H >= 0 ? 1 : -1;
  const double A13 = ct * std::abs(H * H - nu * W * W) / (2 * H);
  const double A24 = ct * std::abs(W * W - nu * H * H) / (2 * W);
  Grad g13, g24;
  g13.add(gH, ct * s13 * (0.5 + nu * W * W / (2 * H * H)));
  g13.add(gW, -ct * s13 * nu * W / H);
  g24.add(gW, ct * s24 * (0.5 + nu * H * H / (2 * W * W)));
  g24.add(gH, -ct * s24 * nu * H / W);
  int order[4];
  merlin2_order(edges, cal.merlin2_order && all_folds, order);
  for (int k = 0; k < 4; ++k)
    accumulate(out->bar_area, edges[order[k]], k % 2 == 0 ? A13 : A24, k % 2 == 0 ? g13 : g24);
  // Spokes: ct nu (H^2 + W^2)^(3/2) / (2 H W).
  const double R = H * H + W * W;
  const double As = ct * nu * std::pow(R, 1.5) / (2 * H * W);
  Grad gs;
  gs.add(gH, As * (3 * H / R - 1 / H));
  gs.add(gW, As * (3 * W / R - 1 / W));
  for (int k = 0; k < 4; ++k) accumulate(out->bar_area, edge_key(c, q[k]), As, gs);
  // Bending hinges: G (D/t)^(1/3) / D = G t^(-1/3) D^(-2/3), D = Lb_k + Lb_{k+2}.
  merlin2_order(corners, cal.merlin2_order, order);
  for (int k = 0; k < 4; ++k) {
    const double D = Lb[k] + Lb[(k + 2) % 4];
    const double kb = G * std::cbrt(D / t) / D;
    Grad g;
    g.add(gLb[k], -2.0 / 3 * kb / D);
    g.add(gLb[(k + 2) % 4], -2.0 / 3 * kb / D);
    accumulate(out->hinge_stiffness, edge_key(c, q[order[k]]), kb, g);
  }
}

// Triangle: each edge 2 t S / (perimeter (1 - nu)).
void triangle_values(const Triangulation& tri, const std::vector<int>& f, double t, double nu, SheetCalibration* out) {
  const Vec3 p0 = tri.nodes.row(f[0]).transpose(), p1 = tri.nodes.row(f[1]).transpose(),
             p2 = tri.nodes.row(f[2]).transpose();
  const Vec3 cr = (p1 - p0).cross(p2 - p0);
  const double S = 0.5 * cr.norm();
  const Vec3 n = cr.normalized();
  const Vec3 p[3] = {p0, p1, p2};
  double P = 0;
  Grad gP, gS;
  for (int k = 0; k < 3; ++k) {
    double L;
    gP.add(length_grad(tri, f[k], f[(k + 1) % 3], &L), 1);
    P += L;
    // dS/dv_k = (v_{k+1} - v_{k+2}) x n / 2.
    gS.add(f[k], (p[(k + 1) % 3] - p[(k + 2) % 3]).cross(n), 0.5);
  }
  const double A = 2 * t * S / (P * (1 - nu));
  Grad g;
  g.add(gS, A / S);
  g.add(gP, -A / P);
  for (int k = 0; k < 3; ++k) accumulate(out->bar_area, edge_key(f[k], f[(k + 1) % 3]), A, g);
}

}  // namespace

bool Merlin2AutoOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(E > 0) || !std::isfinite(E)) return fail("E must be > 0");
  if (!(thickness > 0) || !std::isfinite(thickness)) return fail("thickness must be > 0");
  if (!(nu >= 0 && nu < 0.5)) return fail("nu must be in [0, 0.5)");
  if (!(length_scale >= 0) || !std::isfinite(length_scale))
    return fail("length_scale must be >= 0 (0: MERLIN2's default)");
  return true;
}

Merlin2Auto::Merlin2Auto(const Merlin2AutoOptions& options) : o_(options) {
  std::string err;
  if (!o_.IsValid(&err)) throw std::invalid_argument("merlin2-auto: " + err);
}

bool Merlin2Auto::check(const ModelOptions& options, std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (options.panels != PanelScheme::N5B8) return fail("merlin2-auto is MERLIN2's N5B8 model: it needs panels N5B8");
  if (options.centre != PanelCentre::ShorterDiagonal)
    return fail("merlin2-auto needs MERLIN2's centre nodes (PanelCentre::ShorterDiagonal)");
  return true;
}

SheetCalibration Merlin2Auto::calibrate(const Triangulation& tri, const std::vector<std::vector<int>>& faces) const {
  const Merlin2AutoOptions& cal = o_;
  std::vector<HingeSpec> fold_hinges;
  for (const auto& h : tri.hinges)
    if (h.family == "fold") fold_hinges.push_back(h);
  const double t = cal.thickness, nu = cal.nu;
  const double G = cal.E * t * t * t / (12 * (1 - nu * nu));
  SheetCalibration out;
  std::set<EdgeKey> folds;
  for (const auto& h : fold_hinges) folds.insert(edge_key(h.j, h.k));
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto& face = faces[f];
    if (face.size() == 3) {
      triangle_values(tri, face, t, nu, &out);
    } else if (face.size() == 4 && tri.face_centre[f] >= 0) {
      quad_values(tri, face, tri.face_centre[f], cal, folds, &out);
    } else {
      throw std::invalid_argument(
          "merlin2-auto: face " + std::to_string(f) + " has " + std::to_string(face.size()) +
          " vertices: MERLIN2's 'auto' model places the centre of a larger polygon by an optimisation "
          "(FindOptCenter) that the studio does not reproduce; split the face into quads and triangles");
    }
  }
  // Folds: [1 / (1/Kl + 1/Km)] / L_F with Kl = G / Ls, Km = 0.55 G (L_F/t)^(1/3).
  std::vector<double> Lf(fold_hinges.size());
  std::vector<Grad> gLf(fold_hinges.size());
  double sum = 0;
  for (size_t k = 0; k < fold_hinges.size(); ++k) {
    gLf[k] = length_grad(tri, fold_hinges[k].j, fold_hinges[k].k, &Lf[k]);
    sum += Lf[k];
  }
  const bool default_scale = !(cal.length_scale > 0);
  const double Ls = default_scale ? (fold_hinges.empty() ? 1.0 : 2 * sum / fold_hinges.size()) : cal.length_scale;
  out.length_scale = Ls;
  if (default_scale && !fold_hinges.empty()) {
    Grad g;
    for (const auto& gl : gLf) g.add(gl, 2.0 / fold_hinges.size());
    out.length_scale_dX0 = g.d;
    compact(&out.length_scale_dX0);
  }
  const double Kl = G / Ls;
  for (size_t k = 0; k < fold_hinges.size(); ++k) {
    const double L = Lf[k], Km = 0.55 * G * std::cbrt(L / t);
    const double KF = 1 / (1 / Kl + 1 / Km), s = (Kl + Km) * (Kl + Km);
    const double kf = KF / L;
    Grad g;
    g.add(gLf[k], (Kl * Kl / s) * (Km / (3 * L)) / L - KF / (L * L));
    CalibratedValue& v = out.hinge_stiffness[edge_key(fold_hinges[k].j, fold_hinges[k].k)];
    v.value = kf;
    v.d = g.d;
    v.d_scale = default_scale ? (Km * Km / s) * (-Kl / Ls) / L : 0;
  }
  for (auto& kv : out.bar_area) compact(&kv.second.d);
  for (auto& kv : out.hinge_stiffness) compact(&kv.second.d);
  return out;
}

}  // namespace oristudio
