// "ogden-bar": MERLIN's hyperelastic bar law (bar-and-hinge.md, "Bars: Ogden-type hyperelastic
// law"; Liu & Paulino, PRSA 2017, Sec. 3.1), with MERLIN's fixed exponents alpha1 = 5,
// alpha2 = 1 and initial modulus C0 = E0:
//   W(lambda) = C0/(alpha1 - alpha2) [(lambda^alpha1 - 1)/alpha1 - (lambda^alpha2 - 1)/alpha2]
//             = (E0/4) [(lambda^5 - 1)/5 - (lambda - 1)],          lambda = l/L,
//   U(l, L)   = A L W(l/L).
// In terms of MERLIN's stress measures (E = Green strain, dE/dlambda = lambda):
//   W' = dW/dlambda = S lambda = (E0/4)(lambda^4 - 1),   W'' = S + lambda^2 C = E0 lambda^3,
// with S the 2nd Piola-Kirchhoff stress and C = dS/dE the tangent modulus.
#include <cmath>
#include <stdexcept>
#include <string>

#include "oristudio/law_plugin.h"

namespace {

class OgdenBar : public oristudio::BarLaw {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("E0", 1e4, "initial (small-strain) modulus C0, same in tension and compression").greater_than(0);
    p.real("A", 0.1, "cross-section area of every bar of the family").greater_than(0);
    return p;
  }

  double area() const override { return A_; }
  explicit OgdenBar(const oristudio::ParamSet& p) : E0_(p.real("E0")), A_(p.real("A")) {
    // The host validates parameters against Params(); repeat the essential checks so a
    // directly constructed law cannot be silently nonsensical.
    if (!(E0_ > 0)) throw std::invalid_argument("ogden-bar: E0 must be > 0, got " + std::to_string(E0_));
    if (!(A_ > 0)) throw std::invalid_argument("ogden-bar: A must be > 0, got " + std::to_string(A_));
  }

  /// l: current length (> 0), L: rest length (> 0). Returns U = A L W(l/L) and its exact
  /// partials in l and L (law.h).
  oristudio::BarLawEval evaluate(double l, double L) const override {
    const double lam = l / L;
    const double lam2 = lam * lam, lam4 = lam2 * lam2;
    const double c = E0_ / 4;  // C0 / (alpha1 - alpha2)
    // The energy expanded in the stretch s = lambda - 1 = (l - L)/L: (lambda^5 - 1)/5 -
    // (lambda - 1) = s^2 (2 + 2s + s^2 + s^3/5). The unexpanded form cancels to ~1e-16 c
    // absolute, 1e-7 of the bar energy at the strains of a first small step (1e-6..1e-5;
    // docs/merlin.md). W1 = c s (4 + ...) keeps its relative accuracy (~1e-16 / s) either way,
    // and stays as it was, so the forces, the tangent and every path are unchanged.
    const double s = (l - L) / L;
    const double W = c * s * s * (2 + s * (2 + s * (1 + s / 5)));
    const double W1 = c * (lam4 - 1);    // dW/dlambda
    const double W2 = E0_ * lam2 * lam;  // d2W/dlambda2
    oristudio::BarLawEval r;
    r.U = A_ * L * W;
    // dlambda/dl = 1/L, dlambda/dL = -lambda/L.
    r.U_l = A_ * W1;
    r.U_ll = A_ * W2 / L;
    r.U_L = A_ * (W - lam * W1);
    r.U_lL = -A_ * lam * W2 / L;
    return r;
  }

 private:
  double E0_, A_;
};

}  // namespace

ORISTUDIO_REGISTER_BAR_LAW(OgdenBar, "ogden-bar",
                           "MERLIN's Ogden-type hyperelastic bar (alpha = 5, 1): U = A L W(l/L)");
