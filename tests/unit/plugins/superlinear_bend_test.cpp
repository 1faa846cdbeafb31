// superlinear-bend (plugins/laws/superlinear_bend.cpp), MERLIN2's SuperLinearBend.m:
//  * its energy, moment and every partial derivative against forward-over-forward AutoDiff of
//    an independent templated energy U = (3/7) |theta - theta0|^(7/3) k L in (theta, theta0, L);
//  * MERLIN2's moment and tangent (M = sign(d)|d|^(4/3) k L, max((4/3)|d|^(1/3), 0.001) k L),
//    including the floor next to d = 0, and the parameter checks.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <memory>

#include "oristudio/plugin.h"

namespace {

using Inner = Eigen::AutoDiffScalar<Eigen::Vector3d>;
using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, 3, 1>>;

std::unique_ptr<oristudio::SpringLaw> make_law(double k, double floor = -1) {
  for (const auto& e : oristudio::detail::local_plugin_registry())
    if (std::string(e.name) == "superlinear-bend" && e.kind == oristudio::PluginKind::SpringLaw) {
      oristudio::ParamSet p;
      p.set("k", k);
      if (floor >= 0) p.set("tangent_floor", floor);
      std::string err;
      REQUIRE(p.complete(e.params(), &err));
      return reinterpret_cast<oristudio::SpringLawFactory>(e.factory)(p);
    }
  FAIL("superlinear-bend is not registered");
  return nullptr;
}

// Gradient and Hessian of U over z = (theta, theta0, L) by nested AutoDiff.
void autodiff(double k, const Eigen::Vector3d& z, double* U, Eigen::Vector3d* g, Eigen::Matrix3d* H) {
  Eigen::Matrix<Outer, 3, 1> x;
  for (int i = 0; i < 3; ++i) {
    Inner v(z[i], Eigen::Vector3d::Unit(i));
    Eigen::Matrix<Inner, 3, 1> d;
    for (int j = 0; j < 3; ++j) d[j] = Inner(i == j ? 1.0 : 0.0, Eigen::Vector3d::Zero());
    x[i] = Outer(v, d);
  }
  // |d|^(7/3) as exp((7/3) log|d|): nested AutoDiff has no pow; |d| by the sign of its value.
  const Outer dd = x[0] - x[1];
  const Outer a = dd.value().value() < 0 ? Outer(-dd) : dd;
  const Outer u = exp(log(a) * Outer(7.0 / 3.0)) * x[2] * Outer(3.0 / 7.0 * k);
  *U = u.value().value();
  for (int i = 0; i < 3; ++i) {
    (*g)[i] = u.derivatives()[i].value();
    for (int j = 0; j < 3; ++j) (*H)(i, j) = u.derivatives()[i].derivatives()[j];
  }
}

bool close(double a, double b, double scale) { return std::abs(a - b) <= 1e-12 * std::max(1.0, scale); }

}  // namespace

TEST_CASE("superlinear-bend: energy and every partial derivative equal nested AutoDiff", "[laws3d][superlinear]") {
  for (double k : {0.37, 12.5})
    for (double L : {0.3, 2.0})
      for (double th0 : {M_PI, 2.5, 4.0})
        for (double d : {-1.2, -0.3, -1e-3, 1e-4, 0.02, 0.7, 1.5}) {
          const double th = th0 + d;
          INFO("k = " << k << ", L = " << L << ", theta0 = " << th0 << ", d = " << d);
          double U;
          Eigen::Vector3d g;
          Eigen::Matrix3d H;
          autodiff(k, Eigen::Vector3d(th, th0, L), &U, &g, &H);
          const auto e = make_law(k)->evaluate(th, th0, L);
          const double s = std::abs(U) + g.norm() + H.norm();
          CHECK(close(e.U, U, s));
          CHECK(close(e.U_t, g[0], s));
          CHECK(close(e.U_r, g[1], s));
          CHECK(close(e.U_L, g[2], s));
          CHECK(close(e.U_tt, H(0, 0), s));  // above the floor: |d| >= 1e-4 > 4.2e-10
          CHECK(close(e.U_tr, H(0, 1), s));
          CHECK(close(e.U_tL, H(0, 2), s));
        }
}

TEST_CASE("superlinear-bend: MERLIN2's moment and floored tangent", "[laws3d][superlinear]") {
  const double k = 2.0, L = 1.5;
  const auto law = make_law(k);
  CHECK(law->stiffness() == k);
  CHECK_FALSE(law->is_null());
  CHECK(make_law(0.0)->is_null());
  for (double d : {-0.4, 0.05, 1.1}) {
    const auto e = law->evaluate(M_PI + d, M_PI, L);
    CHECK(e.U_t == Approx((d > 0 ? 1 : -1) * std::pow(std::abs(d), 4.0 / 3.0) * k * L).epsilon(1e-14));
    CHECK(e.U_tt == Approx(std::max(4.0 / 3.0 * std::cbrt(std::abs(d)), 0.001) * k * L).epsilon(1e-14));
    CHECK(e.U == Approx(3.0 / 7.0 * std::pow(std::abs(d), 7.0 / 3.0) * k * L).epsilon(1e-14));
  }
  // The floor: 0.001 k L at rest and wherever (4/3)|d|^(1/3) < 0.001, i.e. |d| < 4.2e-10.
  CHECK(law->evaluate(M_PI, M_PI, L).U_tt == Approx(0.001 * k * L).epsilon(1e-15));
  CHECK(law->evaluate(M_PI + 1e-11, M_PI, L).U_tt == Approx(0.001 * k * L).epsilon(1e-15));
  CHECK(law->evaluate(M_PI + 1e-9, M_PI, L).U_tt > 0.001 * k * L);
  CHECK(law->evaluate(M_PI, M_PI, L).U_t == 0.0);
  // Floor 0: the exact second derivative, 0 at rest.
  CHECK(make_law(k, 0.0)->evaluate(M_PI, M_PI, L).U_tt == 0.0);
  // Parameters: k is required and >= 0.
  for (const auto& e : oristudio::detail::local_plugin_registry())
    if (std::string(e.name) == "superlinear-bend") {
      oristudio::ParamSet p;
      std::string err;
      CHECK_FALSE(p.complete(e.params(), &err));
      CHECK_THAT(err, Catch::Contains("k"));
      oristudio::ParamSet bad;
      bad.set("k", -1.0);
      CHECK_FALSE(bad.complete(e.params(), &err));
    }
}
