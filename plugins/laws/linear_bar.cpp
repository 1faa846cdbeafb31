// linear-bar: U = 1/2 k (l - L)^2. With this convention the paper's K_b is k (Section 2: eq. 6
// is the sum over the two bars).
#include <oristudio/law_plugin.h>

namespace {

class LinearBar : public oristudio::BarLaw {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("k", std::nullopt, "axial stiffness: energy 1/2 k (l - L)^2").at_least(0);
    return p;
  }
  explicit LinearBar(const oristudio::ParamSet& p) : k_(p.real("k")) {}
  oristudio::BarLawEval evaluate(double l, double L) const override {
    oristudio::BarLawEval e;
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

}  // namespace

ORISTUDIO_REGISTER_BAR_LAW(LinearBar, "linear-bar", "Linear bar: U = 1/2 k (l - L)^2, with k the axial stiffness.");
