// Maximising the energy barrier (workflows/one-crease-barrier.yaml) against a brute-force sweep
// of the design variable with the same model; an objective that is undefined at a design or
// cannot fit the path is an infeasible design or bad input, never a converged optimum.
#include <catch2/catch.hpp>

#include <cmath>

#include "design/design.h"
#include "design/stages.h"

#include "workflow/workflow.h"
#include "workflow/design_problem.h"

using namespace oristudio;
using namespace oristudio::studio;
using Catch::Matchers::Contains;

namespace {

struct BarrierRun {
  PluginLoader loader;
  Workflow w;
  DesignProblem P;
  explicit BarrierRun(const std::vector<std::string>& sets = {}) {
    w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/one-crease-barrier.yaml", sets, loader);
    P = design_problem(w, loader);
  }
  DesignEvaluation at(const SceneBuilder& sb, double h0) const {
    return evaluate_design(sb, P.variables, P.objectives, P.path, Eigen::VectorXd::Constant(1, h0), false);
  }
};

// The best barrier of a sweep of h0 over [lo, hi] in `n` steps: (h0, barrier); barrier 0 if
// no design of the sweep has one.
std::pair<double, double> sweep(const BarrierRun& r, const SceneBuilder& sb, double lo, double hi, int n) {
  std::pair<double, double> best{lo, 0};
  for (int i = 0; i <= n; ++i) {
    const double h0 = lo + (hi - lo) * i / n;
    const DesignEvaluation ev = r.at(sb, h0);
    if (ev.ok && -ev.objective > best.second) best = {h0, -ev.objective};
  }
  return best;
}

}  // namespace

TEST_CASE("the barrier maximisation reaches the best barrier of a sweep of h0", "[barrier][acceptance]") {
  BarrierRun r;
  REQUIRE(r.P.objectives.size() == 1);
  REQUIRE(r.P.objectives[0].weight == -1);
  SceneBuilder sb(r.loader, r.w.scene);
  // Brute force over the whole box, then finer around its best (steps 0.01 and 0.0005).
  const auto coarse = sweep(r, sb, 0.5, 1.5, 100);
  const auto fine = sweep(r, sb, coarse.first - 0.01, coarse.first + 0.01, 40);
  WARN("sweep: best barrier " << fine.second << " at h0 = " << fine.first);
  REQUIRE(fine.second > 0);
  const OptimizationSummary os = optimize_design(sb, r.P);
  INFO(os.message);
  REQUIRE(os.termination == Termination::Converged);
  const double h_opt = os.design[0], b_opt = -os.objective;
  WARN("optimizer: barrier " << b_opt << " at h0 = " << h_opt << " (" << os.evaluations << " evaluations, "
                             << os.rejected << " rejected)");
  // Within the fine sweep's step of its best design and 1 % of its best barrier (measured:
  // h0* = 0.8207, barrier 0.00838, the sweep 0.8205 and 0.00837), never below it by more.
  CHECK(std::abs(h_opt - fine.first) <= 0.0005);
  CHECK(b_opt >= fine.second * (1 - 0.01));
  CHECK(b_opt <= fine.second * (1 + 0.01));
  // Past the optimum the stroke ends before the second stable state: no barrier, and the
  // optimizer was told so (rejected designs) instead of being paid for a falling profile.
  CHECK(os.rejected > 0);
  const DesignEvaluation past = r.at(sb, h_opt + 0.01);
  CHECK_FALSE(past.ok);
  CHECK_FALSE(past.objective_error);
  CHECK_THAT(past.message, Contains("undefined at this design") && Contains("still falls at the end"));
  // At the optimum the second stable state is the end of the stroke, where the reaction has
  // just turned (the located zero of the reaction), and the released state is stable.
  const DesignEvaluation opt = r.at(sb, h_opt);
  REQUIRE(opt.ok);
  int peak = -1, valley = -1;
  CHECK(energy_barrier(opt.path, &peak, &valley) == Approx(b_opt).epsilon(1e-12));
  CHECK(valley == static_cast<int>(opt.path.states.size()) - 1);
  CHECK(opt.path.states.back().reaction >= 0);
  CHECK(assess_bistability(opt.scene, opt.path).bistable);
  // The old definition (the last state always a valley) pays more for a design whose profile
  // only falls after its peak (h0 = 1: measured 0.0159, 1.9 times the optimum), which is why
  // maximising it ran away from every design with a second stable state.
  const DesignEvaluation tall = r.at(sb, 1.0);
  CHECK_FALSE(tall.ok);
  double old_barrier = 0, run_min = tall.path.states.back().energy.total();
  for (size_t k = tall.path.states.size() - 1; k-- > 1;) {
    old_barrier = std::max(old_barrier, tall.path.states[k].energy.total() - run_min);
    run_min = std::min(run_min, tall.path.states[k].energy.total());
  }
  CHECK(old_barrier > 1.5 * b_opt);
}

TEST_CASE("a design without a barrier is infeasible; a skip beyond the path is an error", "[barrier][errors]") {
  SECTION("an initial design without a barrier: the optimization ends infeasible, saying why") {
    BarrierRun r({"pattern.params.h0=0.55"});
    SceneBuilder sb(r.loader, r.w.scene);
    const OptimizationSummary os = optimize_design(sb, r.P);
    CHECK(os.termination == Termination::Infeasible);
    CHECK_THAT(os.message, Contains("no energy barrier") && Contains("no local minimum after a peak"));
  }
  SECTION("skip beyond the path: an error naming the parameter, the path length and the workflow location") {
    BarrierRun r({"objective.skip=100"});
    SceneBuilder sb(r.loader, r.w.scene);
    const DesignEvaluation ev = r.at(sb, 0.7);
    CHECK_FALSE(ev.ok);
    CHECK(ev.objective_error);
    CHECK_THAT(ev.message, Contains("skip = 100") && Contains("61 states") && Contains("at most 59"));
    CHECK_THAT(ev.message, Contains("one-crease-barrier.yaml:") && Contains(": objective: "));
    const OptimizationSummary os = optimize_design(sb, r.P);
    CHECK(os.termination == Termination::Failed);
    CHECK_THAT(os.message, Contains("skip = 100"));
  }
}
