#pragma once
// The element kernels of model.cpp: one bar, planar spring or hinge's energy, gradient and
// Hessian in x and its sensitivities in X0, written into a Local. An internal header of
// model.cpp only (internal linkage, as before the split).
#include <Eigen/Core>

#include <cmath>

#include "model/elements.h"
#include "model/model.h"

namespace oristudio {
namespace {

// Element-local quantities: dofs, energy, gradient/Hessian in x, and X0 sensitivities.
struct Local {
  int ndof = 0;
  int dofs[12];
  double U = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> g, gX;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12> K, KuX;
  // kUnit: energy and gradient per unit element factor (area_factor, stiffness_factor).
  double U1 = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> g1;
  // Scratch of the bar kernel, reused from element to element (no allocation per bar).
  Eigen::VectorXd bar_g, bar_gL;
  Eigen::MatrixXd bar_H;
};

enum Want { kEnergy = 1, kGrad = 2, kHess = 4, kRefGrad = 8, kMixed = 16, kUnit = 32 };

void set_dofs(Local& L, const int* nodes, int nn, int dim) {
  L.ndof = nn * dim;
  for (int a = 0; a < nn; ++a)
    for (int c = 0; c < dim; ++c) L.dofs[a * dim + c] = nodes[a] * dim + c;
}

void bar_local(const Model& m, const Bar& b, const Eigen::VectorXd& x, int want, Local& L) {
  const int dim = m.dim;
  set_dofs(L, b.n, 2, dim);
  const BarLaw& law = *m.families[b.family].bar_law;
  Eigen::VectorXd& gl = L.bar_g;
  Eigen::MatrixXd& Hl = L.bar_H;
  const bool need_h = want & (kHess | kMixed);
  const double l = bar_length(&x[b.n[0] * dim], &x[b.n[1] * dim], dim, &gl, need_h ? &Hl : nullptr);
  BarLawEval e = law.evaluate(l, b.L0);
  if (want & kUnit) {  // per unit area factor, for d(area_factor)/dX0
    L.U1 = e.U;
    L.g1 = e.U_l * gl;
  }
  if (b.area_factor != 1.0) {
    e.U *= b.area_factor;
    e.U_l *= b.area_factor;
    e.U_ll *= b.area_factor;
    e.U_L *= b.area_factor;
    e.U_lL *= b.area_factor;
  }
  L.U = e.U;
  if (want & (kGrad | kRefGrad)) L.g = e.U_l * gl;
  if (want & (kHess | kMixed)) L.K = e.U_ll * gl * gl.transpose() + e.U_l * Hl;
  if (want & (kRefGrad | kMixed)) {
    Eigen::VectorXd& gL = L.bar_gL;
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
  const double phi = planar_angle(P(x, s.n[0]), P(x, s.n[1]), P(x, s.n[2]), s.theta0, &gp, need_h ? &Hp : nullptr);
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
  const double th = dihedral_angle(P(x, h.n[0]), P(x, h.n[1]), P(x, h.n[2]), P(x, h.n[3]), &gt, need_h ? &Ht : nullptr);
  SpringLawEval e = law.evaluate(th, h.theta0, h.L0);
  if (want & kUnit) {  // per unit stiffness factor, for d(stiffness_factor)/dX0
    L.U1 = e.U;
    L.g1 = e.U_t * gt;
  }
  if (h.stiffness_factor != 1.0) {
    const double f = h.stiffness_factor;
    e.U *= f;
    e.U_t *= f;
    e.U_tt *= f;
    e.U_r *= f;
    e.U_tr *= f;
    e.U_L *= f;
    e.U_tL *= f;
  }
  L.U = e.U;
  if (want & (kGrad | kRefGrad)) L.g = e.U_t * gt;
  if (want & (kHess | kMixed)) L.K = e.U_tt * gt * gt.transpose() + e.U_t * Ht;
  if (want & (kRefGrad | kMixed)) {
    // The rest angle (folds) and the axis length depend on X0.
    Eigen::Matrix<double, 12, 1> g0 = Eigen::Matrix<double, 12, 1>::Zero();
    if (h.rest_from_geometry)
      dihedral_angle(P(m.X0, h.n[0]), P(m.X0, h.n[1]), P(m.X0, h.n[2]), P(m.X0, h.n[3]), &g0, nullptr);
    Eigen::VectorXd& gL = L.bar_gL;
    bar_length(&m.X0[h.n[0] * 3], &m.X0[h.n[1] * 3], 3, &gL, nullptr);
    Eigen::Matrix<double, 12, 1> gL12 = Eigen::Matrix<double, 12, 1>::Zero();
    gL12.head<6>() = gL;
    if (want & kRefGrad) L.gX = L.g + e.U_r * g0 + e.U_L * gL12;
    if (want & kMixed) L.KuX = L.K + gt * (e.U_tr * g0 + e.U_tL * gL12).transpose();
  }
}

}  // namespace
}  // namespace oristudio
