#pragma once
// The linear laws, by stiffness: what the linear-bar and linear-spring plugins evaluate, and the
// linear laws the core tests build models with (tests/support/test_laws.h), so the formulas stand
// once. Header-only, on the public law API.
#include <oristudio/law.h>

namespace oristudio {
namespace builtin_laws {

/// U = 1/2 k (l - L)^2, k the axial stiffness (the paper's K_b: Section 2, eq. 6 sums the bars).
class LinearBarLaw : public BarLaw {
 public:
  explicit LinearBarLaw(double k) : k_(k) {}
  BarLawEval evaluate(double l, double L) const override {
    BarLawEval e;
    const double d = l - L;
    e.U = 0.5 * k_ * d * d;
    e.U_l = k_ * d;
    e.U_ll = k_;
    e.U_L = -k_ * d;
    e.U_lL = -k_;
    return e;
  }
  bool is_null() const override { return k_ == 0; }

 private:
  double k_;
};

/// U = 1/2 k L (theta - theta0)^2, L the hinge length (1 for planar springs; the paper's K_spr
/// is k, Section 2, eq. 7 in terms of the full angle).
class LinearSpringLaw : public SpringLaw {
 public:
  explicit LinearSpringLaw(double k) : k_(k) {}
  SpringLawEval evaluate(double th, double th0, double L) const override {
    SpringLawEval e;
    const double d = th - th0;
    e.U = 0.5 * k_ * L * d * d;
    e.U_t = k_ * L * d;
    e.U_tt = k_ * L;
    e.U_r = -k_ * L * d;
    e.U_tr = -k_ * L;
    e.U_L = 0.5 * k_ * d * d;
    e.U_tL = k_ * d;
    return e;
  }
  bool is_null() const override { return k_ == 0; }
  double stiffness() const override { return k_; }

 private:
  double k_;
};

}  // namespace builtin_laws
}  // namespace oristudio
