// Geometric kernels of bars and planar springs (dihedral hinges: dihedral.cpp).
#include <cmath>

#include "model/elements.h"

namespace oristudio {

double bar_length(const double* xa, const double* xb, int dim, Eigen::VectorXd* grad, Eigen::MatrixXd* hess) {
  Eigen::VectorXd d(dim);
  for (int c = 0; c < dim; ++c) d[c] = xb[c] - xa[c];
  const double l = d.norm();
  if (grad || hess) {
    const Eigen::VectorXd n = d / l;
    if (grad) {
      grad->resize(2 * dim);
      grad->head(dim) = -n;
      grad->tail(dim) = n;
    }
    if (hess) {
      // d2l/dd2 = (I - n n^T)/l: only the transverse motion changes the direction.
      const Eigen::MatrixXd H = (Eigen::MatrixXd::Identity(dim, dim) - n * n.transpose()) / l;
      hess->resize(2 * dim, 2 * dim);
      hess->topLeftCorner(dim, dim) = H;
      hess->bottomRightCorner(dim, dim) = H;
      hess->topRightCorner(dim, dim) = -H;
      hess->bottomLeftCorner(dim, dim) = -H;
    }
  }
  return l;
}

namespace {
// Polar angle alpha(r) = atan2(r.y, r.x): gradient (-y, x)/rho^2 and its Hessian.
Eigen::Vector2d polar_gradient(const Eigen::Vector2d& r) { return Eigen::Vector2d(-r.y(), r.x()) / r.squaredNorm(); }
Eigen::Matrix2d polar_hessian(const Eigen::Vector2d& r) {
  const double x = r.x(), y = r.y(), rho4 = r.squaredNorm() * r.squaredNorm();
  Eigen::Matrix2d H;
  H << 2 * x * y, y * y - x * x, y * y - x * x, -2 * x * y;
  return H / rho4;
}
}  // namespace

double planar_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, double reference,
                    Eigen::Matrix<double, 6, 1>* grad, Eigen::Matrix<double, 6, 6>* hess) {
  const Eigen::Vector2d ra = a - b, rc = c - b;
  const double cross = ra.x() * rc.y() - ra.y() * rc.x();
  const double dot = ra.dot(rc);
  double phi = std::atan2(cross, dot);
  // The nearest branch to the rest angle keeps phi continuous through pi and beyond; the
  // derivatives do not depend on the branch.
  const double two_pi = 2 * M_PI;
  phi += two_pi * std::round((reference - phi) / two_pi);
  if (grad) {
    // phi = alpha(rc) - alpha(ra)
    const Eigen::Vector2d ga = -polar_gradient(ra), gc = polar_gradient(rc);
    grad->segment<2>(0) = ga;
    grad->segment<2>(2) = -(ga + gc);
    grad->segment<2>(4) = gc;
  }
  if (hess) {
    const Eigen::Matrix2d Ha = -polar_hessian(ra), Hc = polar_hessian(rc);
    hess->setZero();
    hess->block<2, 2>(0, 0) = Ha;
    hess->block<2, 2>(4, 4) = Hc;
    hess->block<2, 2>(2, 2) = Ha + Hc;
    hess->block<2, 2>(0, 2) = -Ha;
    hess->block<2, 2>(2, 0) = -Ha;
    hess->block<2, 2>(4, 2) = -Hc;
    hess->block<2, 2>(2, 4) = -Hc;
  }
  return phi;
}

}  // namespace oristudio
