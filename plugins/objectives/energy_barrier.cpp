// energy-barrier: the barrier between two stable states along the energy profile, defined as
// the largest drop from a peak to a later valley, max_k (E_k - min_{j>k} E_j). Zero for a
// monotone profile. Minimise it with a negative weight to design bistability on purpose.
#include <oristudio/plugin.h>

namespace {

class EnergyBarrier : public oristudio::Objective {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("skip", 1L, "ignore the first `skip` states (the undeformed state is a trivial valley)").at_least(0);
    return p;
  }
  explicit EnergyBarrier(const oristudio::ParamSet& p) : skip_(p.integer("skip")) {}

  oristudio::ObjectiveValue evaluate(const oristudio::ObjectiveContext& ctx, bool with_gradient) const override {
    oristudio::ObjectiveValue v;
    const auto& st = ctx.path.states;
    const int n = static_cast<int>(st.size());
    int peak = -1, valley = -1;
    double best = 0;
    // Running minimum from the end: O(n).
    int jmin = n - 1;
    for (int k = n - 2; k >= skip_; --k) {  // (compared in 64 bits: a huge skip must not wrap)
      if (st[k + 1].energy.total() < st[jmin].energy.total()) jmin = k + 1;
      const double drop = st[k].energy.total() - st[jmin].energy.total();
      if (drop > best) { best = drop; peak = k; valley = jmin; }
    }
    v.value = best;
    if (peak < 0) return v;  // monotone: no barrier, zero gradient
    for (int sgn : {1, -1}) {
      const int k = sgn > 0 ? peak : valley;
      oristudio::StateSensitivity s;
      s.state = k;
      if (with_gradient) {
        ctx.model.energy_gradient_hessian(st[k].u, &s.dJ_du, nullptr);
        ctx.model.reference_sensitivities(st[k].u, &s.dJ_dX0, nullptr);
        s.dJ_du *= sgn;
        s.dJ_dX0 *= sgn;
      }
      v.terms.push_back(std::move(s));
    }
    return v;
  }

 private:
  long skip_;
};

}  // namespace

ORISTUDIO_REGISTER_OBJECTIVE(EnergyBarrier, "energy-barrier",
                             "Energy barrier between two stable states along the profile: largest peak-to-later-valley drop.");
