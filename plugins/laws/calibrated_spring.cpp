// calibrated-spring: linear rotational springs whose stiffness is calibrated from the sheet's
// material (MERLIN2's 'auto' option, after Filipov et al., IJSS 2017). With the plate rigidity
// D = E t^3 / (12 (1 - nu^2)) and the hinge length L (the law receives it per hinge):
//   bend (panel diagonal): stiffness per length k = D (L / t)^(1/3) / L,
//   fold (crease):         k = 1 / (1 / (D / L*) + 1 / (0.55 D (L / t)^(1/3))),
// and U = 1/2 k(L) L (theta - theta0)^2. L only enters through k(L) L, whose derivative the shape
// sensitivities need (U_L, U_tL).
#include <oristudio/law_plugin.h>

#include <cmath>
#include <stdexcept>

namespace {

class CalibratedSpring : public oristudio::SpringLaw {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.string("role", std::nullopt, "which hinges: fold (creases) or bend (panel diagonals)").choices({"fold", "bend"});
    p.real("E", std::nullopt, "Young's modulus of the sheet").greater_than(0);
    p.real("nu", 0.3, "Poisson's ratio of the sheet").at_least(0).less_than(0.5);
    p.real("thickness", std::nullopt, "sheet thickness t").greater_than(0);
    p.real("crease_length_scale", 0.0, "L*, the crease's own length scale (fold role only; 0 = rigid crease zone)")
        .at_least(0);
    return p;
  }
  explicit CalibratedSpring(const oristudio::ParamSet& p)
      : fold_(p.string("role") == "fold"), t_(p.real("thickness")), Ls_(p.real("crease_length_scale")) {
    const double E = p.real("E"), nu = p.real("nu");
    D_ = E * t_ * t_ * t_ / (12 * (1 - nu * nu));
  }

  // K(L) = k(L) L and its derivative.
  void stiffness(double L, double* K, double* dK) const {
    if (!fold_) {
      *K = D_ * std::cbrt(L / t_);  // D (L/t)^(1/3)
      *dK = *K / (3 * L);
      return;
    }
    const double a = Ls_ / D_;
    const double b = 1.0 / (0.55 * D_ * std::cbrt(L / t_));
    const double c = 1.0 / (a + b);
    *K = c * L;
    *dK = c + c * c * b / 3;  // c + L dc/dL, dc/dL = c^2 b / (3 L)
  }

  oristudio::SpringLawEval evaluate(double th, double th0, double L) const override {
    double K, dK;
    stiffness(L, &K, &dK);
    const double d = th - th0;
    oristudio::SpringLawEval e;
    e.U = 0.5 * K * d * d;
    e.U_t = K * d;
    e.U_tt = K;
    e.U_r = -K * d;
    e.U_tr = -K;
    e.U_L = 0.5 * dK * d * d;
    e.U_tL = dK * d;
    return e;
  }

 private:
  bool fold_;
  double t_, Ls_, D_ = 0;
};

}  // namespace

ORISTUDIO_REGISTER_SPRING_LAW(
    CalibratedSpring, "calibrated-spring",
    "Linear hinge with stiffness from E, nu, thickness (MERLIN2 'auto', Filipov et al. 2017).");
