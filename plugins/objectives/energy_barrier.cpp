// energy-barrier: the barrier between two stable states along the energy profile, the largest
// drop from a peak to a later local minimum of the energy (find_energy_barrier in objective.h;
// docs/adjoint.md). Undefined at a design whose path has no such minimum: the optimizer treats
// the design as infeasible. Maximise it with a negative weight to design bistability on purpose.
#include <oristudio/objective_plugin.h>

#include <algorithm>

namespace {

class EnergyBarrier : public oristudio::Objective {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("skip", 1L, "ignore the first `skip` states as peaks (the undeformed state is a trivial valley)")
        .at_least(0);
    return p;
  }
  explicit EnergyBarrier(const oristudio::ParamSet& p) : skip_(p.integer("skip")) {}

  oristudio::ObjectiveValue evaluate(const oristudio::ObjectiveContext& ctx, bool with_gradient) const override {
    oristudio::ObjectiveValue v;
    const long n = ctx.num_states();
    if (skip_ > n - 2) {
      v.status = oristudio::ObjectiveStatus::Error;
      v.message = "skip = " + std::to_string(skip_) + " leaves no peak and later state on a path of " +
                  std::to_string(n) + " states (0.." + std::to_string(n - 1) + "): skip must be at most " +
                  std::to_string(std::max(0L, n - 2));
      return v;
    }
    std::vector<double> E(n), R(n);
    for (int k = 0; k < n; ++k) {
      E[k] = ctx.energy(k).total();
      R[k] = ctx.reaction(k);
    }
    const oristudio::EnergyBarrier b = oristudio::find_energy_barrier(E, R, static_cast<int>(skip_));
    if (!b.exists) {
      v.status = oristudio::ObjectiveStatus::Undefined;
      v.message = "no energy barrier: " + b.message;
      return v;
    }
    v.value = b.value;
    for (int sgn : {1, -1}) {
      const int k = sgn > 0 ? b.peak : b.valley;
      oristudio::StateSensitivity s;
      s.state = k;
      if (with_gradient) {
        ctx.energy_gradient(k, &s.dJ_du);
        ctx.energy_dX0(k, &s.dJ_dX0);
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
                             "Energy barrier along the profile: largest drop from a peak to a later local minimum "
                             "(undefined without one: the design is infeasible).");
