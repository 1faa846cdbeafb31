#pragma once
// Linear laws for core tests (the plugin versions are tested in tests/plugins).
#include <oristudio/law.h>

namespace oristudio::test {

struct TestLinearBar : BarLaw {
  double k;
  explicit TestLinearBar(double k_) : k(k_) {}
  BarLawEval evaluate(double l, double L) const override {
    BarLawEval e;
    e.U = 0.5 * k * (l - L) * (l - L);
    e.U_l = k * (l - L);
    e.U_ll = k;
    e.U_L = -k * (l - L);
    e.U_lL = -k;
    return e;
  }
  bool is_null() const override { return k == 0; }
};

struct TestLinearSpring : SpringLaw {
  double k;
  explicit TestLinearSpring(double k_) : k(k_) {}
  SpringLawEval evaluate(double t, double t0, double L) const override {
    SpringLawEval e;
    const double d = t - t0;
    e.U = 0.5 * k * L * d * d;
    e.U_t = k * L * d;
    e.U_tt = k * L;
    e.U_r = -k * L * d;
    e.U_tr = -k * L;
    e.U_L = 0.5 * k * d * d;
    e.U_tL = k * d;
    return e;
  }
  bool is_null() const override { return k == 0; }
  double stiffness() const override { return k; }
};

// U = 1/2 (E A / L) (l - L)^2: small-strain modulus E, cross-section area A (calibrated areas).
struct TestAreaBar : BarLaw {
  double E, A;
  TestAreaBar(double E_, double A_) : E(E_), A(A_) {}
  BarLawEval evaluate(double l, double L) const override {
    BarLawEval e;
    const double k = E * A / L, d = l - L;
    e.U = 0.5 * k * d * d;
    e.U_l = k * d;
    e.U_ll = k;
    e.U_L = -0.5 * k * d * d / L - k * d;
    e.U_lL = -k * d / L - k;
    return e;
  }
  double area() const override { return A; }
};

}  // namespace oristudio::test
