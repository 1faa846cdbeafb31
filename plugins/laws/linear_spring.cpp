// linear-spring: U = 1/2 k L (theta - theta0)^2, L the hinge length (1 for planar springs).
// For a planar spring the paper's K_spr is k (Section 2: eq. 7 in terms of the full angle).
#include <oristudio/law_plugin.h>

namespace {

class LinearSpring : public oristudio::SpringLaw {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("k", std::nullopt, "rotational stiffness (per unit hinge length in 3D): U = 1/2 k L (theta - theta0)^2")
        .at_least(0);
    return p;
  }
  explicit LinearSpring(const oristudio::ParamSet& p) : k_(p.real("k")) {}
  oristudio::SpringLawEval evaluate(double th, double th0, double L) const override {
    oristudio::SpringLawEval e;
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

}  // namespace

ORISTUDIO_REGISTER_SPRING_LAW(LinearSpring, "linear-spring",
                              "Linear rotational spring: U = 1/2 k L (theta - theta0)^2 (L = 1 for planar springs).");
