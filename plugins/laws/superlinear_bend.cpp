// "superlinear-bend": MERLIN2's SuperLinearBend.m, the bending law of its 'auto' model (Filipov
// et al., IJSS 2017, eq. 8: panel bending stiffens with the rotation). With d = theta - theta0
// and the hinge length L (MERLIN2's L0):
//   U = (3/7) |d|^(7/3) k L,   M = dU/dtheta = sign(d) |d|^(4/3) k L,
//   tangent max((4/3) |d|^(1/3), floor) k L.
// The exact second derivative (4/3)|d|^(1/3) k L vanishes at d = 0, where Newton would see no
// stiffness; MERLIN2 floors the tangent at 0.001 k L, which differs from the exact value only for
// |d| < (0.00075)^3 = 4.2e-10 rad (the floor is a parameter; 0 gives the exact derivative).
// The rest-angle derivatives are exact: U_r = -M, U_tr = -(4/3)|d|^(1/3) k L.
#include <cmath>
#include <stdexcept>
#include <string>

#include "oristudio/law_plugin.h"

namespace {

class SuperLinearBend : public oristudio::SpringLaw {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("k", std::nullopt, "bending stiffness per unit hinge length (MERLIN2's kb)").at_least(0);
    p.real("tangent_floor", 0.001, "lower bound of the tangent, as a multiple of k L (MERLIN2: 0.001)").at_least(0);
    return p;
  }

  explicit SuperLinearBend(const oristudio::ParamSet& p) : k_(p.real("k")), floor_(p.real("tangent_floor")) {
    if (!(k_ >= 0)) throw std::invalid_argument("superlinear-bend: k must be >= 0, got " + std::to_string(k_));
    if (!(floor_ >= 0)) throw std::invalid_argument("superlinear-bend: tangent_floor must be >= 0");
  }

  oristudio::SpringLawEval evaluate(double th, double th0, double L) const override {
    const double d = th - th0, a = std::abs(d);
    const double s = d > 0 ? 1.0 : (d < 0 ? -1.0 : 0.0);
    const double c1 = std::cbrt(a);  // |d|^(1/3)
    const double c4 = a * c1;        // |d|^(4/3)
    const double kL = k_ * L;
    oristudio::SpringLawEval r;
    r.U = 3.0 / 7.0 * a * c4 * kL;  // (3/7) |d|^(7/3) k L
    r.U_t = s * c4 * kL;
    const double exact = 4.0 / 3.0 * c1 * kL;
    r.U_tt = std::max(exact, floor_ * kL);
    r.U_r = -r.U_t;
    r.U_tr = -exact;
    r.U_L = 3.0 / 7.0 * a * c4 * k_;
    r.U_tL = s * c4 * k_;
    return r;
  }

  bool is_null() const override { return k_ == 0; }
  double stiffness() const override { return k_; }

 private:
  double k_, floor_;
};

}  // namespace

ORISTUDIO_REGISTER_SPRING_LAW(SuperLinearBend, "superlinear-bend",
                              "MERLIN2's SuperLinearBend: M = sign(d)|d|^(4/3) k L, panel bending of the 'auto' model");
