// Declaration of the optimizer's options (design.h): the one place their keys, ranges and doc
// lines are stated.
#include <nlopt.h>

#include "design/design.h"

namespace oristudio {

namespace {

// Every algorithm name NLopt knows, without the NLOPT_ prefix (as nlopt_algorithm_from_string takes it).
std::vector<std::pair<std::string, std::string>> nlopt_names() {
  std::vector<std::pair<std::string, std::string>> names;
  for (int a = 0; a < NLOPT_NUM_ALGORITHMS; ++a)
    if (const char* n = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a))) names.push_back({n, n});
  return names;
}

const char* kAlgorithms = "an NLopt algorithm name such as LD_MMA, LD_CCSAQ, LD_SLSQP, AUGLAG, LN_COBYLA";

}  // namespace

const OptionSpecList<OptimizerOptions>& OptimizerOptions::Declared() {
  static const OptionSpecList<OptimizerOptions> d = [] {
    OptionSpecList<OptimizerOptions> o;
    o.choice("algorithm", &OptimizerOptions::algorithm, nlopt_names(), "NLopt algorithm, without the NLOPT_ prefix")
        .noun("NLopt algorithm", kAlgorithms);
    o.choice("inner_algorithm", &OptimizerOptions::inner_algorithm, nlopt_names(),
             "for AUGLAG*: the local optimizer (empty: NLopt's choice)")
        .noun("NLopt inner algorithm", kAlgorithms)
        .or_empty();
    o.real("xtol_rel", &OptimizerOptions::xtol_rel, "relative step tolerance (delta_step of eq. 27)").at_least(0);
    o.real("ftol_rel", &OptimizerOptions::ftol_rel, "relative change of the objective").at_least(0);
    o.real("ftol_abs", &OptimizerOptions::ftol_abs, "absolute change of the objective (0: off)").at_least(0);
    o.real("optimality_tolerance", &OptimizerOptions::optimality_tolerance,
           "stop at a feasible design whose projected gradient's inf-norm is below this (delta_opt of eq. 27)")
        .at_least(0);
    o.choice("scaling", &OptimizerOptions::scaling,
             std::vector<std::pair<std::string, std::string>>{{"initial", "initial"}, {"none", "none"}},
             "initial: the optimizer sees f / |f(p0)| and optimality is measured against p / (upper - lower), "
             "so a problem scaled by any factor stops where the unscaled one does; none: f as it is, optimality "
             "absolute (fmincon's way)");
    o.integer("max_evaluations", &OptimizerOptions::max_evaluations, "analyses of trial designs at most").at_least(1);
    o.real("max_time", &OptimizerOptions::max_time_seconds, "seconds at most (0: no limit)").at_least(0);
    o.boolean("move_limit", &OptimizerOptions::move_limit,
              "the move-limit heuristic of eq. (28): true / false, or a mapping of its settings");
    o.integer("move_limit.iterations", &OptimizerOptions::move_limit_iterations,
              "N of eq. (28): update k moves variable i by at most |p_i - p_i^0| / (N + k + 1)")
        .at_least(0);
    o.real("move_limit.min", &OptimizerOptions::move_limit_min, "... and at least this times (upper - lower)")
        .at_least(0)
        .at_most(1);
    return o;
  }();
  return d;
}

bool OptimizerOptions::IsValid(std::string* error) const { return Declared().check(*this, error); }

}  // namespace oristudio
