// Tests of oristudio::dihedral_angle (core/src/model/dihedral.cpp):
//  * against MERLIN's FoldKe evaluations (merlin/table_dihedral.csv): theta, J and H within
//    1e-9, absolute for entries of magnitude <= 1 and relative above (|a-b| <= 1e-9 max(1,|b|));
//  * against forward-over-forward automatic differentiation (nested Eigen AutoDiffScalar) of an
//    independent templated atan2 formula, gradient and Hessian within 1e-10 relative to the
//    largest entry, including angles within 1e-7 of 0, pi and 2pi;
//  * against MERLIN's arccos form on random hinges, the sign convention (valley < pi), symmetry
//    under reordering, and invariance under rigid motions.
#include <catch2/catch.hpp>

#include "support/reference_csv.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "model/elements.h"

#ifndef ORISTUDIO_REFERENCE_DIR
#error "ORISTUDIO_REFERENCE_DIR must point at shared/reference"
#endif

namespace {

using Vec3 = Eigen::Vector3d;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

using oristudio::test::read_csv;

bool close(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(1.0, std::abs(b)); }

// Independent reference: MERLIN's arccos form, as written in bar-and-hinge.md.
double merlin_arccos_theta(const Vec3& xj, const Vec3& xk, const Vec3& xi, const Vec3& xl) {
  const Vec3 rkj = xk - xj, rij = xi - xj, rkl = xk - xl;
  const Vec3 m = rij.cross(rkj), n = rkj.cross(rkl);
  double c = m.dot(n) / (m.norm() * n.norm());
  c = std::max(-1.0, std::min(1.0, c));
  const double s = std::abs(n.dot(rij)) < 1e-8 ? 1.0 : (n.dot(rij) > 0 ? 1.0 : -1.0);
  double th = s * std::acos(c);
  if (th < 0) th += 2 * M_PI;
  return th;
}

// Templated atan2 dihedral for automatic differentiation (written independently of the
// kernel: components spelled out, no Eigen geometry module on the scalar type).
template <class T>
T theta_generic(const Eigen::Matrix<T, 12, 1>& x) {
  auto v = [&](int node, int c) { return x(3 * node + c); };
  // nodes: 0 = j, 1 = k, 2 = i, 3 = l
  T e[3], u[3], w[3], m[3], n[3];
  for (int c = 0; c < 3; ++c) {
    e[c] = v(1, c) - v(0, c);
    u[c] = v(2, c) - v(0, c);
    w[c] = v(1, c) - v(3, c);
  }
  auto cross = [](const T* p, const T* q, T* r) {
    r[0] = p[1] * q[2] - p[2] * q[1];
    r[1] = p[2] * q[0] - p[0] * q[2];
    r[2] = p[0] * q[1] - p[1] * q[0];
  };
  cross(u, e, m);
  cross(e, w, n);
  using std::atan2;
  using std::sqrt;
  const T elen = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  const T y = elen * (n[0] * u[0] + n[1] * u[1] + n[2] * u[2]);
  const T xx = m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
  T th = atan2(y, xx);
  if (th < 0) th = th + 2 * M_PI;  // the shift does not change the derivatives
  return th;
}

using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, 12, 1>>;
using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, 12, 1>>;

// theta, gradient and Hessian by forward-over-forward AD.
void autodiff_theta(const Vec12& x, double* th, Vec12* g, Mat12* H) {
  Eigen::Matrix<Outer, 12, 1> xa;
  for (int p = 0; p < 12; ++p) {
    xa(p).value() = Inner(x(p), 12, p);
    xa(p).derivatives().resize(12);
    for (int q = 0; q < 12; ++q)
      xa(p).derivatives()(q) = Inner(p == q ? 1.0 : 0.0, Eigen::Matrix<double, 12, 1>::Zero());
  }
  const Outer r = theta_generic<Outer>(xa);
  *th = r.value().value();
  *g = r.value().derivatives();
  for (int q = 0; q < 12; ++q) H->row(q) = r.derivatives()(q).derivatives().transpose();
}

double kernel(const Vec12& x, Vec12* g, Mat12* H) {
  return oristudio::dihedral_angle(x.segment<3>(0), x.segment<3>(3), x.segment<3>(6), x.segment<3>(9), g, H);
}

// Hinge with axis along x from the origin, wing i at +y in the plane z = 0 (so face (j, k, i)
// has normal +z), wing l rotated by psi about the axis from +y towards +z: a flat sheet is
// psi = pi, and psi < pi lifts l towards the normal side of face (j,k,i) (a valley fold).
Vec12 hinge_at(double psi) {
  Vec12 x;
  x << 0, 0, 0, 1.3, 0, 0, 0.4, 1.0, 0, 0.7, 0.8 * std::cos(psi), 0.8 * std::sin(psi);
  return x;
}

Vec12 random_hinge(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Vec12 x;
  for (int p = 0; p < 12; ++p) x(p) = U(rng);
  return x;
}

Mat12 blockdiag(const Eigen::Matrix3d& R) {
  Mat12 B = Mat12::Zero();
  for (int b = 0; b < 4; ++b) B.block<3, 3>(3 * b, 3 * b) = R;
  return B;
}

void check_against_autodiff(const Vec12& x) {
  Vec12 g, ga;
  Mat12 H, Ha;
  const double th = kernel(x, &g, &H);
  double tha;
  autodiff_theta(x, &tha, &ga, &Ha);
  INFO("x = " << x.transpose());
  // Same value modulo the wrap (the two can round to opposite sides of 0 = 2pi).
  const double dth = std::remainder(th - tha, 2 * M_PI);
  CHECK(std::abs(dth) <= 1e-13);
  const double gscale = std::max(1.0, ga.cwiseAbs().maxCoeff());
  const double hscale = std::max(1.0, Ha.cwiseAbs().maxCoeff());
  CHECK((g - ga).cwiseAbs().maxCoeff() <= 1e-10 * gscale);
  CHECK((H - Ha).cwiseAbs().maxCoeff() <= 1e-10 * hscale);
  CHECK((H - H.transpose()).cwiseAbs().maxCoeff() == 0.0);
}

}  // namespace

TEST_CASE("dihedral_angle matches MERLIN FoldKe (table_dihedral.csv)", "[dihedral]") {
  const auto rows = read_csv("table_dihedral.csv");
  REQUIRE(rows.size() == 10);
  for (const auto& r : rows) {
    REQUIRE(r.size() == 1 + 12 + 1 + 12 + 144);
    INFO("case " << r[0]);
    Vec12 x;
    for (int p = 0; p < 12; ++p) x(p) = r[1 + p];
    Vec12 g;
    Mat12 H;
    const double th = kernel(x, &g, &H);
    CHECK(close(th, r[13], 1e-9));
    for (int p = 0; p < 12; ++p) {
      INFO("J" << p + 1);
      CHECK(close(g(p), r[14 + p], 1e-9));
    }
    for (int p = 0; p < 12; ++p)
      for (int q = 0; q < 12; ++q) {
        INFO("H" << p + 1 << "_" << q + 1);
        CHECK(close(H(p, q), r[26 + 12 * p + q], 1e-9));
      }
  }
}

TEST_CASE("dihedral_angle sign convention: flat = pi, valley < pi, mountain > pi", "[dihedral]") {
  const std::vector<double> psis = {1e-7,           1e-3, 0.5, M_PI - 1e-7, M_PI, M_PI + 1e-7, 4.0, 2 * M_PI - 1e-3,
                                    2 * M_PI - 1e-7};
  for (double psi : psis) {
    INFO("psi = " << psi);
    // The construction gives theta = psi exactly in exact arithmetic; atan2 keeps it to
    // rounding even next to 0, pi and 2pi (where arccos would lose ~1e-8).
    CHECK(std::abs(kernel(hinge_at(psi), nullptr, nullptr) - psi) <= 4e-16 * 2 * M_PI);
  }
  // Exactly flat: exactly pi. Range is [0, 2pi).
  CHECK(kernel(hinge_at(M_PI), nullptr, nullptr) == Approx(M_PI).margin(1e-15));
  for (double psi : psis) {
    const double th = kernel(hinge_at(psi), nullptr, nullptr);
    CHECK(th >= 0.0);
    CHECK(th < 2 * M_PI);
  }
}

TEST_CASE("dihedral_angle agrees with MERLIN's arccos form and reorderings", "[dihedral]") {
  std::mt19937 rng(20170512);
  int compared = 0;
  for (int t = 0; t < 500; ++t) {
    const Vec12 x = random_hinge(rng);
    const double th = kernel(x, nullptr, nullptr);
    const double dist = std::min({th, std::abs(th - M_PI), 2 * M_PI - th});
    if (dist < 1e-3) continue;  // arccos itself is inaccurate there (and MERLIN's 1e-8 band)
    ++compared;
    INFO("x = " << x.transpose());
    const Vec3 j = x.segment<3>(0), k = x.segment<3>(3), i = x.segment<3>(6), l = x.segment<3>(9);
    CHECK(std::abs(th - merlin_arccos_theta(j, k, i, l)) <= 1e-9);
    // Reversing the axis and swapping the wings is the same hinge; either alone views the
    // hinge from the other side of the sheet: 2pi - theta.
    CHECK(std::abs(oristudio::dihedral_angle(k, j, l, i, nullptr, nullptr) - th) <= 1e-12);
    CHECK(std::abs(oristudio::dihedral_angle(j, k, l, i, nullptr, nullptr) - (2 * M_PI - th)) <= 1e-12);
    CHECK(std::abs(oristudio::dihedral_angle(k, j, i, l, nullptr, nullptr) - (2 * M_PI - th)) <= 1e-12);
  }
  CHECK(compared > 400);
}

TEST_CASE("dihedral_angle derivatives equal nested AutoDiff", "[dihedral]") {
  SECTION("angles next to 0, pi and 2pi, and across the range") {
    for (double psi : {1e-7, 1e-6, 1e-3, 1.0, M_PI - 1e-6, M_PI - 1e-7, M_PI, M_PI + 1e-7, M_PI + 1e-6, 5.0,
                       2 * M_PI - 1e-6, 2 * M_PI - 1e-7}) {
      INFO("psi = " << psi);
      check_against_autodiff(hinge_at(psi));
    }
  }
  SECTION("random hinges") {
    std::mt19937 rng(7);
    for (int t = 0; t < 200; ++t) check_against_autodiff(random_hinge(rng));
  }
  SECTION("reference configurations") {
    for (const auto& r : read_csv("table_dihedral.csv")) {
      Vec12 x;
      for (int p = 0; p < 12; ++p) x(p) = r[1 + p];
      check_against_autodiff(x);
    }
  }
}

TEST_CASE("dihedral_angle derivatives are continuous across the wrap at 0 = 2pi", "[dihedral]") {
  Vec12 g0, g1;
  Mat12 H0, H1;
  const double a = kernel(hinge_at(1e-9), &g0, &H0);
  const double b = kernel(hinge_at(2 * M_PI - 1e-9), &g1, &H1);
  CHECK(a < 1e-8);
  CHECK(b > 2 * M_PI - 1e-8);
  // J and H are smooth in psi; 2e-9 apart they differ by O(1e-9).
  CHECK((g0 - g1).cwiseAbs().maxCoeff() < 1e-7);
  CHECK((H0 - H1).cwiseAbs().maxCoeff() < 1e-7);
}

TEST_CASE("dihedral_angle is invariant under rigid motions", "[dihedral]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 50; ++t) {
    const Vec12 x = t < 5 ? hinge_at(std::vector<double>{1e-6, M_PI - 1e-6, M_PI, M_PI + 1e-6, 2 * M_PI - 1e-6}[t])
                          : random_hinge(rng);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(3 * U(rng), Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized()).toRotationMatrix();
    const Vec3 c(5 * U(rng), 5 * U(rng), 5 * U(rng));
    Vec12 y;
    for (int b = 0; b < 4; ++b) y.segment<3>(3 * b) = R * x.segment<3>(3 * b) + c;
    Vec12 gx, gy;
    Mat12 Hx, Hy;
    const double tx = kernel(x, &gx, &Hx), ty = kernel(y, &gy, &Hy);
    INFO("x = " << x.transpose());
    CHECK(std::abs(std::remainder(tx - ty, 2 * M_PI)) <= 1e-12);
    const Mat12 B = blockdiag(R);
    CHECK((B * gx - gy).cwiseAbs().maxCoeff() <= 1e-11 * std::max(1.0, gx.cwiseAbs().maxCoeff()));
    CHECK((B * Hx * B.transpose() - Hy).cwiseAbs().maxCoeff() <= 1e-11 * std::max(1.0, Hx.cwiseAbs().maxCoeff()));
    // A rigid motion does not change theta: J is orthogonal to the 6 rigid modes.
    for (int c3 = 0; c3 < 3; ++c3) {
      double tsum = 0;
      for (int b = 0; b < 4; ++b) tsum += gx(3 * b + c3);
      CHECK(std::abs(tsum) <= 1e-12 * std::max(1.0, gx.cwiseAbs().maxCoeff()));
    }
  }
}
