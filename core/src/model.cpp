// Assembly of the bar-and-hinge energy, internal force, tangent stiffness and the shape
// sensitivities (paper Section 4.2, eq. 33-36, in their exact general form).
#include "oristudio/model.h"

#include <cmath>
#include <sstream>

#include "oristudio/elements.h"

namespace oristudio {

bool Family::is_null() const {
  if (kind == ElementKind::Bar) return !bar_law || bar_law->is_null();
  return !spring_law || spring_law->is_null();
}

int Model::find_family(const std::string& name) const {
  for (size_t k = 0; k < families.size(); ++k)
    if (families[k].name == name) return static_cast<int>(k);
  return -1;
}

namespace {

// Element-local quantities: dofs, energy, gradient/Hessian in x, and X0 sensitivities.
struct Local {
  int ndof = 0;
  int dofs[12];
  double U = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> g, gX;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12> K, KuX;
};

enum Want { kEnergy = 1, kGrad = 2, kHess = 4, kRefGrad = 8, kMixed = 16 };

void set_dofs(Local& L, const int* nodes, int nn, int dim) {
  L.ndof = nn * dim;
  for (int a = 0; a < nn; ++a)
    for (int c = 0; c < dim; ++c) L.dofs[a * dim + c] = nodes[a] * dim + c;
}

void bar_local(const Model& m, const Bar& b, const Eigen::VectorXd& x, int want, Local& L) {
  const int dim = m.dim;
  set_dofs(L, b.n, 2, dim);
  const BarLaw& law = *m.families[b.family].bar_law;
  Eigen::VectorXd gl;
  Eigen::MatrixXd Hl;
  const bool need_h = want & (kHess | kMixed);
  const double l = bar_length(&x[b.n[0] * dim], &x[b.n[1] * dim], dim, &gl, need_h ? &Hl : nullptr);
  const BarLawEval e = law.evaluate(l, b.L0);
  L.U = e.U;
  if (want & (kGrad | kRefGrad)) L.g = e.U_l * gl;
  if (want & (kHess | kMixed)) L.K = e.U_ll * gl * gl.transpose() + e.U_l * Hl;
  if (want & (kRefGrad | kMixed)) {
    Eigen::VectorXd gL;
    bar_length(&m.X0[b.n[0] * dim], &m.X0[b.n[1] * dim], dim, &gL, nullptr);
    if (want & kRefGrad) L.gX = L.g + e.U_L * gL;
    if (want & kMixed) L.KuX = L.K + e.U_lL * gl * gL.transpose();
  }
}

void spring_local(const Model& m, const PlanarSpring& s, const Eigen::VectorXd& x, int want, Local& L) {
  set_dofs(L, s.n, 3, 2);
  const SpringLaw& law = *m.families[s.family].spring_law;
  Eigen::Matrix<double, 6, 1> gp;
  Eigen::Matrix<double, 6, 6> Hp;
  auto P = [&](const Eigen::VectorXd& v, int n) { return Eigen::Vector2d(v[2 * n], v[2 * n + 1]); };
  const bool need_h = want & (kHess | kMixed);
  const double phi = planar_angle(P(x, s.n[0]), P(x, s.n[1]), P(x, s.n[2]), s.theta0, &gp,
                                  need_h ? &Hp : nullptr);
  // Planar springs carry their stiffness directly: length scale 1.
  const SpringLawEval e = law.evaluate(phi, s.theta0, 1.0);
  L.U = e.U;
  if (want & (kGrad | kRefGrad)) L.g = e.U_t * gp;
  if (want & (kHess | kMixed)) L.K = e.U_tt * gp * gp.transpose() + e.U_t * Hp;
  if (want & (kRefGrad | kMixed)) {
    Eigen::Matrix<double, 6, 1> g0;
    planar_angle(P(m.X0, s.n[0]), P(m.X0, s.n[1]), P(m.X0, s.n[2]), s.theta0, &g0, nullptr);
    if (want & kRefGrad) L.gX = L.g + e.U_r * g0;
    if (want & kMixed) L.KuX = L.K + e.U_tr * gp * g0.transpose();
  }
}

void hinge_local(const Model& m, const Hinge& h, const Eigen::VectorXd& x, int want, Local& L) {
  set_dofs(L, h.n, 4, 3);
  const SpringLaw& law = *m.families[h.family].spring_law;
  Eigen::Matrix<double, 12, 1> gt;
  Eigen::Matrix<double, 12, 12> Ht;
  auto P = [&](const Eigen::VectorXd& v, int n) { return Eigen::Vector3d(v[3 * n], v[3 * n + 1], v[3 * n + 2]); };
  const bool need_h = want & (kHess | kMixed);
  const double th = dihedral_angle(P(x, h.n[0]), P(x, h.n[1]), P(x, h.n[2]), P(x, h.n[3]), &gt,
                                   need_h ? &Ht : nullptr);
  const SpringLawEval e = law.evaluate(th, h.theta0, h.L0);
  L.U = e.U;
  if (want & (kGrad | kRefGrad)) L.g = e.U_t * gt;
  if (want & (kHess | kMixed)) L.K = e.U_tt * gt * gt.transpose() + e.U_t * Ht;
  if (want & (kRefGrad | kMixed)) {
    // The rest angle (folds) and the axis length depend on X0.
    Eigen::Matrix<double, 12, 1> g0 = Eigen::Matrix<double, 12, 1>::Zero();
    if (h.rest_from_geometry)
      dihedral_angle(P(m.X0, h.n[0]), P(m.X0, h.n[1]), P(m.X0, h.n[2]), P(m.X0, h.n[3]), &g0, nullptr);
    Eigen::VectorXd gL;
    bar_length(&m.X0[h.n[0] * 3], &m.X0[h.n[1] * 3], 3, &gL, nullptr);
    Eigen::Matrix<double, 12, 1> gL12 = Eigen::Matrix<double, 12, 1>::Zero();
    gL12.head<6>() = gL;
    if (want & kRefGrad) L.gX = L.g + e.U_r * g0 + e.U_L * gL12;
    if (want & kMixed) L.KuX = L.K + gt * (e.U_tr * g0 + e.U_tL * gL12).transpose();
  }
}

template <class F>
void for_each_element(const Model& m, const Eigen::VectorXd& x, int want, F&& f) {
  Local L;
  for (const auto& b : m.bars) {
    if (m.families[b.family].is_null()) continue;
    bar_local(m, b, x, want, L);
    f(L, m.families[b.family]);
  }
  for (const auto& s : m.springs) {
    if (m.families[s.family].is_null()) continue;
    spring_local(m, s, x, want, L);
    f(L, m.families[s.family]);
  }
  for (const auto& h : m.hinges) {
    if (m.families[h.family].is_null()) continue;
    hinge_local(m, h, x, want, L);
    f(L, m.families[h.family]);
  }
}

void add_bucket(EnergySplit& e, const std::string& bucket, double U) {
  if (bucket == "spring") e.spring += U;
  else if (bucket == "fold") e.fold += U;
  else if (bucket == "bend") e.bend += U;
  else e.bar += U;
}

}  // namespace

void Model::update_rest_state() {
  for (auto& b : bars) b.L0 = bar_length(&X0[b.n[0] * dim], &X0[b.n[1] * dim], dim, nullptr, nullptr);
  if (dim == 2) {
    for (auto& s : springs) {
      auto P = [&](int n) { return Eigen::Vector2d(X0[2 * n], X0[2 * n + 1]); };
      // Rest angles of planar springs lie in (0, 2pi): the principal branch around pi.
      s.theta0 = planar_angle(P(s.n[0]), P(s.n[1]), P(s.n[2]), M_PI, nullptr, nullptr);
    }
  }
  if (dim == 3) {
    for (auto& h : hinges) {
      auto P = [&](int n) { return Eigen::Vector3d(X0[3 * n], X0[3 * n + 1], X0[3 * n + 2]); };
      h.L0 = (P(h.n[1]) - P(h.n[0])).norm();
      if (h.rest_from_geometry) h.theta0 = dihedral_angle(P(h.n[0]), P(h.n[1]), P(h.n[2]), P(h.n[3]), nullptr, nullptr);
    }
  }
}

EnergySplit Model::energy(const Eigen::VectorXd& u) const {
  const Eigen::VectorXd x = X0 + u;
  EnergySplit e;
  for_each_element(*this, x, kEnergy, [&](const Local& L, const Family& f) { add_bucket(e, f.bucket, L.U); });
  return e;
}

double Model::energy_gradient_hessian(const Eigen::VectorXd& u, Eigen::VectorXd* g,
                                      Eigen::SparseMatrix<double>* K) const {
  const Eigen::VectorXd x = X0 + u;
  const int n = num_dofs();
  int want = kEnergy;
  if (g) { want |= kGrad; g->setZero(n); }
  std::vector<Eigen::Triplet<double>> trip;
  if (K) { want |= kHess; trip.reserve(bars.size() * 16 + springs.size() * 36 + hinges.size() * 144); }
  double E = 0;
  for_each_element(*this, x, want, [&](const Local& L, const Family&) {
    E += L.U;
    if (g) for (int a = 0; a < L.ndof; ++a) (*g)[L.dofs[a]] += L.g[a];
    if (K)
      for (int a = 0; a < L.ndof; ++a)
        for (int b = 0; b < L.ndof; ++b) trip.emplace_back(L.dofs[a], L.dofs[b], L.K(a, b));
  });
  if (K) {
    K->resize(n, n);
    K->setFromTriplets(trip.begin(), trip.end());
  }
  return E;
}

void Model::reference_sensitivities(const Eigen::VectorXd& u, Eigen::VectorXd* gX,
                                    Eigen::SparseMatrix<double>* KuX) const {
  const Eigen::VectorXd x = X0 + u;
  const int n = num_dofs();
  int want = 0;
  if (gX) { want |= kRefGrad; gX->setZero(n); }
  std::vector<Eigen::Triplet<double>> trip;
  if (KuX) want |= kMixed;
  for_each_element(*this, x, want, [&](const Local& L, const Family&) {
    if (gX) for (int a = 0; a < L.ndof; ++a) (*gX)[L.dofs[a]] += L.gX[a];
    if (KuX)
      for (int a = 0; a < L.ndof; ++a)
        for (int b = 0; b < L.ndof; ++b) trip.emplace_back(L.dofs[a], L.dofs[b], L.KuX(a, b));
  });
  if (KuX) {
    KuX->resize(n, n);
    KuX->setFromTriplets(trip.begin(), trip.end());
  }
}

std::vector<Eigen::Triplet<double>> Model::stiffness_pattern() const {
  std::vector<Eigen::Triplet<double>> t;
  auto add = [&](const int* nodes, int nn) {
    for (int a = 0; a < nn; ++a)
      for (int b = 0; b < nn; ++b)
        for (int c = 0; c < dim; ++c)
          for (int d = 0; d < dim; ++d) t.emplace_back(nodes[a] * dim + c, nodes[b] * dim + d, 0.0);
  };
  for (const auto& b : bars) if (!families[b.family].is_null()) add(b.n, 2);
  for (const auto& s : springs) if (!families[s.family].is_null()) add(s.n, 3);
  for (const auto& h : hinges) if (!families[h.family].is_null()) add(h.n, 4);
  return t;
}

bool Model::check(std::string* error) const {
  auto fail = [&](const std::string& m) { if (error) *error = m; return false; };
  if (dim != 2 && dim != 3) return fail("model dimension must be 2 or 3");
  const int nn = num_nodes();
  if (!X0.allFinite()) return fail("undeformed coordinates contain NaN or infinity");
  // Scale for "zero" lengths: the size of the structure.
  double size = 0;
  for (int c = 0; c < dim && nn > 0; ++c) {
    Eigen::VectorXd col(nn);
    for (int k = 0; k < nn; ++k) col[k] = X0[k * dim + c];
    size = std::max(size, col.maxCoeff() - col.minCoeff());
  }
  const double tiny = 1e-12 * std::max(size, 1e-300);
  auto node_ok = [&](int v) { return v >= 0 && v < nn; };
  for (size_t k = 0; k < bars.size(); ++k) {
    const auto& b = bars[k];
    if (!node_ok(b.n[0]) || !node_ok(b.n[1])) return fail("bar " + std::to_string(k) + " refers to a node that does not exist");
    if (b.n[0] == b.n[1] || !(b.L0 > tiny))
      return fail("bar " + std::to_string(k) + " (nodes " + std::to_string(b.n[0]) + ", " + std::to_string(b.n[1]) +
                  ") has zero length");
  }
  for (size_t k = 0; k < springs.size(); ++k) {
    const auto& s = springs[k];
    if (dim != 2) return fail("planar spring " + std::to_string(k) + " in a 3D model");
    for (int a = 0; a < 3; ++a) if (!node_ok(s.n[a])) return fail("spring " + std::to_string(k) + " refers to a node that does not exist");
    for (int a : {0, 2}) {
      double d = std::hypot(X0[2 * s.n[a]] - X0[2 * s.n[1]], X0[2 * s.n[a] + 1] - X0[2 * s.n[1] + 1]);
      if (!(d > tiny)) return fail("spring " + std::to_string(k) + " at node " + std::to_string(s.n[1]) + " has a zero-length arm");
    }
  }
  for (size_t k = 0; k < hinges.size(); ++k) {
    const auto& h = hinges[k];
    if (dim != 3) return fail("dihedral hinge " + std::to_string(k) + " in a planar model");
    for (int a = 0; a < 4; ++a) if (!node_ok(h.n[a])) return fail("hinge " + std::to_string(k) + " refers to a node that does not exist");
    auto P = [&](int n) { return Eigen::Vector3d(X0[3 * n], X0[3 * n + 1], X0[3 * n + 2]); };
    const Eigen::Vector3d rkj = P(h.n[1]) - P(h.n[0]);
    const double m = (P(h.n[2]) - P(h.n[0])).cross(rkj).norm();
    const double nn2 = rkj.cross(P(h.n[1]) - P(h.n[3])).norm();
    const double area_tol = 1e-10 * std::max(size * size, 1e-300);
    if (!(rkj.norm() > tiny)) return fail("hinge " + std::to_string(k) + " has a zero-length axis");
    if (!(m > area_tol) || !(nn2 > area_tol))
      return fail("hinge " + std::to_string(k) + " (axis " + std::to_string(h.n[0]) + "-" + std::to_string(h.n[1]) +
                  ") has a zero-area wing: its dihedral angle is undefined");
  }
  return true;
}

}  // namespace oristudio
