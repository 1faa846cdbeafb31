// test-other: a bar law living next to test-good, to check that only requested libraries open.
#include <oristudio/plugin.h>

namespace {
class TestOther : public oristudio::BarLaw {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("k", 1.0, "stiffness").at_least(0);
    return p;
  }
  explicit TestOther(const oristudio::ParamSet& p) : k_(p.real("k")) {}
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

 private:
  double k_;
};
}  // namespace

ORISTUDIO_REGISTER_BAR_LAW(TestOther, "test-other", "Loader test: a bar law next to test-good.");
