#pragma once
// Linear laws for core tests (the plugins are tested in tests/plugins).
#include <oristudio/law.h>

#include "../../plugins/laws/linear_laws.h"

namespace oristudio::test {

// The linear laws of the linear-bar and linear-spring plugins, built from a stiffness.
struct TestLinearBar : builtin_laws::LinearBarLaw {
  using LinearBarLaw::LinearBarLaw;
};
struct TestLinearSpring : builtin_laws::LinearSpringLaw {
  using LinearSpringLaw::LinearSpringLaw;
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
