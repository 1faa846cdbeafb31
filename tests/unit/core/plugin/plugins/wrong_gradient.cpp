// test-wrong-gradient: the stored energy at the end of the path with a wrong explicit derivative
// (dJ/dX0 scaled by `factor`), so that `oristudio check-gradient` has a gradient to refuse
// (tests/cli/check_gradient_test.cpp).
#include <oristudio/objective_plugin.h>

namespace {

class WrongGradient : public oristudio::Objective {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("factor", 1.1, "dJ/dX0 is multiplied by this (1: the exact gradient)");
    return p;
  }
  explicit WrongGradient(const oristudio::ParamSet& p) : factor_(p.real("factor")) {}
  oristudio::ObjectiveValue evaluate(const oristudio::ObjectiveContext& ctx, bool with_gradient) const override {
    oristudio::ObjectiveValue v;
    oristudio::StateSensitivity s;
    s.state = ctx.num_states() - 1;
    if (with_gradient) {
      v.value = ctx.energy_gradient(s.state, &s.dJ_du);
      ctx.energy_dX0(s.state, &s.dJ_dX0);
      s.dJ_dX0 *= factor_;
    } else {
      v.value = ctx.model_energy(s.state).total();
    }
    v.terms.push_back(std::move(s));
    return v;
  }

 private:
  double factor_;
};

}  // namespace

ORISTUDIO_REGISTER_OBJECTIVE(WrongGradient, "test-wrong-gradient",
                             "Test objective: the end energy with dJ/dX0 scaled by `factor`.");
