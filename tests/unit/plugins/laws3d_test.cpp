// Tests of the 3D laws plugins/laws/ogden_bar.cpp and enhanced_linear_spring.cpp, created
// through their registered factories (the plugin sources are compiled into this executable):
//  * against MERLIN's Ogden.m and EnhancedLinear.m evaluations (table_ogden.csv,
//    table_enhancedlinear.csv), relative 1e-9;
//  * every partial derivative against central finite differences of the next lower one,
//    in all three ranges of the enhanced linear law;
//  * parameter declarations and constructor checks.
#include <catch2/catch.hpp>

#include "support/reference_csv.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "oristudio/plugin.h"

#ifndef ORISTUDIO_REFERENCE_DIR
#error "ORISTUDIO_REFERENCE_DIR must point at shared/reference"
#endif

namespace {

using oristudio::test::read_csv;

const oristudio::PluginEntry& find_plugin(const std::string& name, oristudio::PluginKind kind) {
  for (const auto& e : oristudio::detail::local_plugin_registry())
    if (name == e.name && e.kind == kind) return e;
  FAIL("plugin " << name << " is not registered");
  throw std::logic_error("unreachable");
}

// Completes `values` against the plugin's declaration (as the host does) and constructs it.
oristudio::ParamSet completed(const oristudio::PluginEntry& e, oristudio::ParamSet values) {
  std::string err;
  const bool ok = values.complete(e.params(), &err);
  INFO(err);
  REQUIRE(ok);
  return values;
}

std::unique_ptr<oristudio::BarLaw> make_ogden(double E0, double A) {
  const auto& e = find_plugin("ogden-bar", oristudio::PluginKind::BarLaw);
  oristudio::ParamSet p;
  p.set("E0", E0);
  p.set("A", A);
  return reinterpret_cast<oristudio::BarLawFactory>(e.factory)(completed(e, p));
}

std::unique_ptr<oristudio::SpringLaw> make_enhanced(double k, double t1, double t2) {
  const auto& e = find_plugin("enhanced-linear-spring", oristudio::PluginKind::SpringLaw);
  oristudio::ParamSet p;
  p.set("k", k);
  p.set("theta1", t1);
  p.set("theta2", t2);
  return reinterpret_cast<oristudio::SpringLawFactory>(e.factory)(completed(e, p));
}

bool rel_close(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(1.0, std::abs(b)); }

// Central difference of f at x with step h.
double cdiff(const std::function<double(double)>& f, double x, double h) { return (f(x + h) - f(x - h)) / (2 * h); }

// FD agreement: relative to the size of the derivative, with an absolute floor for values
// that vanish (the truncation error is O(h^2) f''' and the rounding O(eps f / h)).
void check_fd(const char* what, double exact, double fd, double scale) {
  INFO(what << ": exact " << exact << " fd " << fd);
  CHECK(std::abs(exact - fd) <= 1e-6 * std::max({1.0, std::abs(exact), scale}));
}

}  // namespace

TEST_CASE("ogden-bar matches MERLIN's Ogden.m (table_ogden.csv)", "[laws3d][ogden]") {
  const double E0 = 1e4, A = 0.1;
  const auto law = make_ogden(E0, A);
  CHECK_FALSE(law->is_null());
  const auto rows = read_csv("table_ogden.csv");
  REQUIRE(rows.size() >= 10);
  for (double L : {1.0, 2.0, 0.37}) {
    for (const auto& r : rows) {
      const double lambda = r[0], Ex = r[1], S = r[2], C = r[3], W = r[4];
      INFO("lambda = " << lambda << ", L = " << L);
      REQUIRE(rel_close(Ex, 0.5 * (lambda * lambda - 1), 1e-12));
      const auto ev = law->evaluate(lambda * L, L);
      // U = A L W; U_l = A dW/dlambda = A S lambda (dE/dlambda = lambda);
      // U_ll = (A/L) d2W/dlambda2 = (A/L)(S + lambda^2 C).
      CHECK(rel_close(ev.U / (A * L), W, 1e-9));
      CHECK(rel_close(ev.U_l / A, S * lambda, 1e-9));
      CHECK(rel_close(ev.U_ll * L / A, S + lambda * lambda * C, 1e-9));
    }
  }
}

TEST_CASE("ogden-bar partial derivatives equal central differences", "[laws3d][ogden]") {
  const auto law = make_ogden(1e4, 0.1);
  for (double L : {0.5, 2.0}) {
    for (double lambda : {0.3, 0.8, 0.99, 1.0, 1.01, 1.2, 2.0}) {
      const double l = lambda * L;
      const double h = 1e-5 * L;
      INFO("l = " << l << ", L = " << L);
      const auto ev = law->evaluate(l, L);
      auto U = [&](double x, double y) { return law->evaluate(x, y).U; };
      auto Ul = [&](double x, double y) { return law->evaluate(x, y).U_l; };
      check_fd("U_l", ev.U_l, cdiff([&](double x) { return U(x, L); }, l, h), std::abs(ev.U) / L);
      check_fd("U_ll", ev.U_ll, cdiff([&](double x) { return Ul(x, L); }, l, h), std::abs(ev.U_l) / L);
      check_fd("U_L", ev.U_L, cdiff([&](double y) { return U(l, y); }, L, h), std::abs(ev.U) / L);
      check_fd("U_lL", ev.U_lL, cdiff([&](double y) { return Ul(l, y); }, L, h), std::abs(ev.U_l) / L);
    }
  }
  // Unstretched: no energy, no force, tangent E0 A / L.
  const auto ev = law->evaluate(2.0, 2.0);
  CHECK(ev.U == 0.0);
  CHECK(ev.U_l == 0.0);
  CHECK(ev.U_ll == Approx(1e4 * 0.1 / 2.0).epsilon(1e-14));
}

TEST_CASE("enhanced-linear-spring matches MERLIN's EnhancedLinear.m", "[laws3d][enhanced]") {
  // Table: kpi = 0.1, L0 = 2, limits 45 / 315 degrees; M, Kt, Phi include the L0 factor.
  const auto law = make_enhanced(0.1, 45, 315);
  CHECK_FALSE(law->is_null());
  const auto rows = read_csv("table_enhancedlinear.csv");
  REQUIRE(rows.size() >= 30);
  int below = 0, linear = 0, above = 0;
  for (const auto& r : rows) {
    const double th = r[0], th0 = r[1];
    INFO("theta = " << th << ", theta0 = " << th0);
    const auto ev = law->evaluate(th, th0, 2.0);
    CHECK(rel_close(ev.U_t, r[2], 1e-9));
    CHECK(rel_close(ev.U_tt, r[3], 1e-9));
    CHECK(rel_close(ev.U, r[4], 1e-9));
    (th < M_PI / 4 ? below : th > 7 * M_PI / 4 ? above : linear)++;
  }
  // The table exercises all three pieces.
  CHECK(below > 0);
  CHECK(linear > 0);
  CHECK(above > 0);
}

TEST_CASE("enhanced-linear-spring partial derivatives equal central differences", "[laws3d][enhanced]") {
  const auto law = make_enhanced(0.37, 45, 315);
  const double t1 = M_PI / 4, t2 = 7 * M_PI / 4;
  // Points in each range (and next to the joints), several rest angles, several lengths.
  const std::vector<double> thetas = {0.05,      0.3,       t1 - 1e-3, t1 + 1e-3,      1.0, M_PI, 4.5,
                                      t2 - 1e-3, t2 + 1e-3, 5.9,       2 * M_PI - 0.05};
  for (double L : {0.6, 2.0}) {
    for (double th0 : {0.5, 2.0, M_PI, 4.0, 6.0}) {
      for (double th : thetas) {
        INFO("theta = " << th << ", theta0 = " << th0 << ", L = " << L);
        const auto ev = law->evaluate(th, th0, L);
        auto f = [&](double t, double r, double l) { return law->evaluate(t, r, l); };
        // Step small against the distance to the joints at t1, t2 (where U_tt jumps).
        const double h = 1e-7;
        const double sU = std::abs(ev.U) + std::abs(ev.U_t);
        check_fd("U_t", ev.U_t, cdiff([&](double t) { return f(t, th0, L).U; }, th, h), sU);
        check_fd("U_tt", ev.U_tt, cdiff([&](double t) { return f(t, th0, L).U_t; }, th, h),
                 std::abs(ev.U_t) + std::abs(ev.U_tt));
        check_fd("U_r", ev.U_r, cdiff([&](double r) { return f(th, r, L).U; }, th0, h), sU);
        check_fd("U_tr", ev.U_tr, cdiff([&](double r) { return f(th, r, L).U_t; }, th0, h), std::abs(ev.U_t));
        check_fd("U_L", ev.U_L, cdiff([&](double l) { return f(th, th0, l).U; }, L, h), sU);
        check_fd("U_tL", ev.U_tL, cdiff([&](double l) { return f(th, th0, l).U_t; }, L, h), std::abs(ev.U_t));
      }
    }
  }
}

TEST_CASE("enhanced-linear-spring is C1 at the joints and stiffens at 0 and 2pi", "[laws3d][enhanced]") {
  const auto law = make_enhanced(1.0, 60, 270);
  const double t1 = M_PI / 3, t2 = 1.5 * M_PI, th0 = 2.5, d = 1e-9;
  for (double tj : {t1, t2}) {
    const auto a = law->evaluate(tj - d, th0, 1.0), b = law->evaluate(tj + d, th0, 1.0);
    CHECK(std::abs(a.U - b.U) < 1e-8);
    CHECK(std::abs(a.U_t - b.U_t) < 1e-8);
    CHECK(std::abs(a.U_tt - b.U_tt) < 1e-6);  // sec^2(0) = 1 = linear stiffness
  }
  CHECK(law->evaluate(1e-6, th0, 1.0).U_tt > 1e10);
  CHECK(law->evaluate(2 * M_PI - 1e-6, th0, 1.0).U_tt > 1e10);
}

TEST_CASE("law parameters are declared and checked", "[laws3d]") {
  const auto& el = find_plugin("enhanced-linear-spring", oristudio::PluginKind::SpringLaw);
  const auto specs = el.params();
  REQUIRE(specs.find("k"));
  CHECK(specs.find("k")->required());
  CHECK(specs.find("theta1")->default_value.has_value());
  {
    oristudio::ParamSet p;  // k missing
    std::string err;
    CHECK_FALSE(p.complete(specs, &err));
    CHECK_THAT(err, Catch::Contains("k"));
  }
  CHECK(make_enhanced(0.0, 45, 315)->is_null());
  {
    oristudio::ParamSet p;
    p.set("k", 1.0);
    p.set("theta1", 200.0);
    p.set("theta2", 100.0);
    p = completed(el, p);
    const auto factory = reinterpret_cast<oristudio::SpringLawFactory>(el.factory);
    CHECK_THROWS_AS(factory(p), std::invalid_argument);
    try {
      factory(p);
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains("theta1") && Catch::Contains("theta2"));
    }
  }
  const auto& og = find_plugin("ogden-bar", oristudio::PluginKind::BarLaw);
  {
    oristudio::ParamSet p = completed(og, oristudio::ParamSet{});
    CHECK(p.real("E0") == 1e4);
    CHECK(p.real("A") == 0.1);
    oristudio::ParamSet bad;
    bad.set("E0", -1.0);
    std::string err;
    CHECK_FALSE(bad.complete(og.params(), &err));
  }
}
