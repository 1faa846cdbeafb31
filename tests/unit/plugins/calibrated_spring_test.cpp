// calibrated-spring: the Filipov et al. (2017) stiffness formulas and every partial derivative.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <oristudio/plugin.h>

using namespace oristudio;

namespace {
std::unique_ptr<SpringLaw> make(const std::string& role, double Ls) {
  for (auto& e : detail::local_plugin_registry())
    if (std::string(e.name) == "calibrated-spring") {
      ParamSet p;
      p.set("role", role);
      p.set("E", 2.0e3);
      p.set("nu", 0.3);
      p.set("thickness", 0.05);
      p.set("crease_length_scale", Ls);
      std::string err;
      REQUIRE(p.complete(e.params(), &err));
      return reinterpret_cast<SpringLawFactory>(e.factory)(p);
    }
  FAIL("calibrated-spring is not registered");
  return nullptr;
}
}  // namespace

TEST_CASE("calibrated-spring: stiffness formulas and partial derivatives", "[laws][calibrated]") {
  const double D = 2.0e3 * std::pow(0.05, 3) / (12 * (1 - 0.09));
  for (const char* role : {"bend", "fold"}) {
    const auto law = make(role, 0.2);
    const double L = 1.7, th0 = 2.9, th = 3.4;
    const SpringLawEval e = law->evaluate(th, th0, L);
    // U = 1/2 k(L) L dtheta^2 with Filipov's k.
    const double k = std::string(role) == "bend" ? D * std::cbrt(L / 0.05) / L
                                                 : 1.0 / (0.2 / D + 1.0 / (0.55 * D * std::cbrt(L / 0.05)));
    CHECK(e.U == Approx(0.5 * k * L * 0.25).epsilon(1e-13));
    const double h = 1e-6;
    auto U = [&](double a, double b, double l) { return law->evaluate(a, b, l).U; };
    auto Ut = [&](double a, double b, double l) { return law->evaluate(a, b, l).U_t; };
    CHECK(e.U_t == Approx((U(th + h, th0, L) - U(th - h, th0, L)) / (2 * h)).epsilon(1e-8));
    CHECK(e.U_tt == Approx((Ut(th + h, th0, L) - Ut(th - h, th0, L)) / (2 * h)).epsilon(1e-8));
    CHECK(e.U_r == Approx((U(th, th0 + h, L) - U(th, th0 - h, L)) / (2 * h)).epsilon(1e-8));
    CHECK(e.U_tr == Approx((Ut(th, th0 + h, L) - Ut(th, th0 - h, L)) / (2 * h)).epsilon(1e-8));
    CHECK(e.U_L == Approx((U(th, th0, L + h) - U(th, th0, L - h)) / (2 * h)).epsilon(1e-7));
    CHECK(e.U_tL == Approx((Ut(th, th0, L + h) - Ut(th, th0, L - h)) / (2 * h)).epsilon(1e-7));
  }
  // A crease without its own length scale is as stiff as the panel next to it allows.
  const auto f0 = make("fold", 0.0);
  CHECK(f0->evaluate(1.0, 0.0, 1.0).U_tt == Approx(0.55 * D * std::cbrt(1.0 / 0.05)).epsilon(1e-12));
}
