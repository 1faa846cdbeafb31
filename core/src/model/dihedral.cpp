// Dihedral angle of a 4-node hinge with its exact gradient and Hessian
// (bar-and-hinge.md, "Dihedral angle of a 4-node hinge"; Liu & Paulino, PRSA 2017, Sec. 3 and
// Appendix).
//
// Notation (node order [j, k, i, l], axis j->k, wing tips i and l):
//   e = x_k - x_j (axis, MERLIN's r_kj), u = x_i - x_j (r_ij), w = x_k - x_l (r_kl),
//   m = u x e, n = e x w.
// MERLIN defines theta = s * arccos(m.n / |m||n|) with s = sign(n.u), shifted into [0, 2pi).
// Because m x n = e (n.u) (both m and n are orthogonal to e), the same angle is
//   theta = atan2(|e| (n.u), m.n)  (+ 2pi when negative),
// and atan2 keeps full relative precision where arccos does not (theta near 0, pi, 2pi).
// The one deliberate difference: MERLIN forces s = +1 when |n.u| < 1e-8, which mirrors the
// angle about pi in a 1e-8-wide band; atan2 is continuous there (and exact at theta = pi).
//
// The derivatives are those of MERLIN's formula (gradient) and of differentiating that gradient
// analytically (Hessian): with g_i = dtheta/dx_i = |e| m / |m|^2, g_l = -|e| n / |n|^2,
// a = u.e/|e|^2, b = w.e/|e|^2:
//   g_j = (a - 1) g_i - b g_l,   g_k = (b - 1) g_l - a g_i,
// and for f(v) = c v / |v|^2:  df = (c/|v|^2)(I - 2 v v^T/|v|^2) dv + (v/|v|^2) dc.
// The wrap of theta at 0/2pi is a jump of the value only: J and H are continuous there.
#include <cmath>

#include "model/elements.h"

namespace oristudio {

namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using Block3x12 = Eigen::Matrix<double, 3, 12>;
using Row12 = Eigen::Matrix<double, 1, 12>;

// Matrix [v]_x with [v]_x y = v x y.
Mat3 cross_matrix(const Vec3& v) {
  Mat3 c;
  c << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return c;
}

// Node blocks of the 12 coordinates, order [j, k, i, l].
constexpr int J = 0, K = 3, I = 6, L = 9;

}  // namespace

double dihedral_angle(const Eigen::Vector3d& xj, const Eigen::Vector3d& xk, const Eigen::Vector3d& xi,
                      const Eigen::Vector3d& xl, Eigen::Matrix<double, 12, 1>* grad,
                      Eigen::Matrix<double, 12, 12>* hess) {
  const Vec3 e = xk - xj;
  const Vec3 u = xi - xj;
  const Vec3 w = xk - xl;
  const Vec3 m = u.cross(e);
  const Vec3 n = e.cross(w);
  const double e_len = e.norm();

  double theta = std::atan2(e_len * n.dot(u), m.dot(n));
  if (theta < 0) theta += 2 * M_PI;
  // atan2 may round a tiny negative angle up to exactly 2pi; keep the documented [0, 2pi).
  if (theta >= 2 * M_PI) theta = 0;

  if (!grad && !hess) return theta;

  const double mm = m.squaredNorm();
  const double nn = n.squaredNorm();
  const double ee = e.squaredNorm();
  const double a = u.dot(e) / ee;
  const double b = w.dot(e) / ee;
  const Vec3 gi = (e_len / mm) * m;
  const Vec3 gl = -(e_len / nn) * n;
  const Vec3 gj = (a - 1) * gi - b * gl;
  const Vec3 gk = (b - 1) * gl - a * gi;

  if (grad) {
    grad->segment<3>(J) = gj;
    grad->segment<3>(K) = gk;
    grad->segment<3>(I) = gi;
    grad->segment<3>(L) = gl;
  }
  if (!hess) return theta;

  // d(primitive vectors)/dx, each 3x12 over [j, k, i, l].
  const Mat3 Id = Mat3::Identity();
  const Mat3 Ce = cross_matrix(e), Cu = cross_matrix(u), Cw = cross_matrix(w);
  Block3x12 dm = Block3x12::Zero();  // m = u x e = -[e]_x u = [u]_x e
  dm.block<3, 3>(0, J) = Ce - Cu;
  dm.block<3, 3>(0, K) = Cu;
  dm.block<3, 3>(0, I) = -Ce;
  Block3x12 dn = Block3x12::Zero();  // n = e x w = [e]_x w = -[w]_x e
  dn.block<3, 3>(0, J) = Cw;
  dn.block<3, 3>(0, K) = Ce - Cw;
  dn.block<3, 3>(0, L) = -Ce;
  Block3x12 de = Block3x12::Zero(), du = Block3x12::Zero(), dw = Block3x12::Zero();
  de.block<3, 3>(0, J) = -Id;
  de.block<3, 3>(0, K) = Id;
  du.block<3, 3>(0, J) = -Id;
  du.block<3, 3>(0, I) = Id;
  dw.block<3, 3>(0, K) = Id;
  dw.block<3, 3>(0, L) = -Id;
  const Row12 de_len = (e / e_len).transpose() * de;

  // dg_i and dg_l from the rule for f(v) = c v / |v|^2 (c = |e| resp. -|e|).
  const Block3x12 Dgi = (e_len / mm) * (Id - (2.0 / mm) * m * m.transpose()) * dm + (m / mm) * de_len;
  const Block3x12 Dgl = -(e_len / nn) * (Id - (2.0 / nn) * n * n.transpose()) * dn - (n / nn) * de_len;
  // a = u.e/|e|^2 and b = w.e/|e|^2.
  const Row12 Da = (e.transpose() * du + (u - 2 * a * e).transpose() * de) / ee;
  const Row12 Db = (e.transpose() * dw + (w - 2 * b * e).transpose() * de) / ee;

  Eigen::Matrix<double, 12, 12> H;
  H.block<3, 12>(J, 0) = (a - 1) * Dgi + gi * Da - b * Dgl - gl * Db;
  H.block<3, 12>(K, 0) = (b - 1) * Dgl + gl * Db - a * Dgi - gi * Da;
  H.block<3, 12>(I, 0) = Dgi;
  H.block<3, 12>(L, 0) = Dgl;
  // Exact arithmetic gives a symmetric matrix; average away the rounding asymmetry so that
  // assembled tangents are symmetric to the last bit.
  *hess = 0.5 * (H + H.transpose());
  return theta;
}

}  // namespace oristudio
