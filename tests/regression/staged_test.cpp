// The paper's staged runs (Sections 3.3 and 4.3) through their workflows.
#include <catch2/catch.hpp>

#include <cmath>

#include "design/stages.h"

#include "workflow/workflow.h"
#include "workflow/design_problem.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

struct Staged {
  PluginLoader loader;
  Workflow w;
  DesignProblem P;
  explicit Staged(const std::string& file) {
    w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + file, {}, loader);
    P = design_problem(w, loader);
  }
};

}  // namespace

TEST_CASE("three-crease staged optimization: 11 stages, decreasing objective, bistable kinked optimum",
          "[stages][three-crease][acceptance]") {
  Staged s("three-crease-staged.yaml");
  REQUIRE(s.w.stages.M == 10);
  SceneBuilder sb(s.loader, s.w.scene);
  std::vector<double> unopt;
  const StagedSummary ss = run_stages(sb, s.P, s.w.stages, [&](const StageResult&) {
    Eigen::Vector2d p0(0.5236, 0.6236);
    unopt.push_back(evaluate_design(sb, s.P.variables, s.P.objectives, s.P.path, p0, false).objective);
  });
  INFO(ss.message);
  REQUIRE(ss.termination == Termination::Converged);
  REQUIRE(ss.stages.size() == 11);
  // The stage parameters are eq. (26) at k = 0..10.
  for (const auto& st : ss.stages) {
    const double k3 = std::pow(st.stage, 3) / 1000.0;
    CHECK(st.parameters.at("materials.bar.k") == Approx(1.2 + 0.6 * k3));
    CHECK(st.parameters.at("materials.spring2.k") == Approx(0.8 - 0.5 * k3));
  }
  // The objective decreases from stage to stage (measured: 2.617 -> 1.178).
  for (size_t k = 1; k < ss.stages.size(); ++k)
    CHECK(ss.stages[k].optimization.objective <= ss.stages[k - 1].optimization.objective + 1e-9);
  const StageResult& last = ss.stages.back();
  // Margin: the final optimum stores less than half of the unoptimized design's energy under the
  // same final parameters (measured: 1.18 vs 8.83).
  CHECK(last.optimization.objective < 0.5 * unopt.back());
  // Bistable by the verdict: a released, stable second state.
  CHECK(last.bistability.bistable);
  CHECK(last.bistability.min_eigenvalue > 0);
  CHECK(last.energy_barrier > 0);
  // The kink at joint 1: the angle between bars 1 and 2 at rest moved away from the initial one.
  const double kink0 = 0.5236 - 0.6236, kink = last.optimization.design[0] - last.optimization.design[1];
  CHECK(std::abs(kink - kink0) > 0.2);
  // Eq. (17) holds at every optimum.
  for (const auto& st : ss.stages) CHECK(st.optimization.constraint_residuals[0] <= 1e-9);
}

TEST_CASE("Miura-unit staged optimization: developable optima that store less energy", "[stages][miura]") {
  Staged s("miura-unit-staged.yaml");
  SceneBuilder sb(s.loader, s.w.scene);
  Eigen::VectorXd p0(3);
  for (int k = 0; k < 3; ++k) p0[k] = s.P.variables[k].initial;
  std::vector<double> unopt;
  const StagedSummary ss = run_stages(sb, s.P, s.w.stages, [&](const StageResult&) {
    unopt.push_back(evaluate_design(sb, s.P.variables, s.P.objectives, s.P.path, p0, false).objective);
  });
  INFO(ss.message);
  REQUIRE(ss.termination == Termination::Converged);
  REQUIRE(ss.stages.size() == 5);
  for (size_t k = 0; k < ss.stages.size(); ++k) {
    const auto& st = ss.stages[k];
    CHECK(std::abs(st.optimization.constraint_residuals[0]) <= 1e-8);  // developability at node 5
    CHECK(st.optimization.objective < unopt[k] - 0.01);                // measured: 2.5 % lower
  }
  // Bistability emerges: the final optimum has a second stable state (released load, positive
  // lowest eigenvalue) and an energy barrier.
  CHECK(ss.stages.back().bistability.bistable);
  CHECK(ss.stages.back().energy_barrier > 0);
  // The stage objectives are within 3 % of the paper's (2.15, 2.38, 2.60, 2.82, 3.03).
  const double paper[] = {2.15, 2.38, 2.60, 2.82, 3.03};
  for (int k = 0; k < 5; ++k) CHECK(std::abs(ss.stages[k].optimization.objective - paper[k]) <= 0.03 * paper[k]);
}

namespace {

// Staged run of miura-unit-popthrough.yaml (with `sets`), and the unoptimized design's
// evaluation at every stage's parameters.
struct PopThrough {
  StagedSummary ss;
  std::vector<DesignEvaluation> unopt;
};
PopThrough pop_through(const std::vector<std::string>& sets) {
  PopThrough r;
  PluginLoader loader;
  Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/miura-unit-popthrough.yaml", sets, loader);
  DesignProblem P;
  P.variables = w.design;
  P.constraints = w.constraints;
  P.path = w.path;
  P.optimizer = w.optimizer;
  P.objectives.push_back(
      {"stored-energy", 1.0, std::shared_ptr<const Objective>(loader.make_objective("stored-energy", {}))});
  SceneBuilder sb(loader, w.scene);
  Eigen::VectorXd p0(3);
  for (int k = 0; k < 3; ++k) p0[k] = P.variables[k].initial;
  r.ss = run_stages(sb, P, w.stages, [&](const StageResult&) {
    r.unopt.push_back(evaluate_design(sb, P.variables, P.objectives, P.path, p0, false));
  });
  return r;
}

int switches(const PathResult& p) {
  int n = 0;
  for (const auto& e : p.events) n += e.kind == "branch-switch";
  return n;
}

double peak(const PathResult& p) {
  double e = 0;
  for (const auto& x : p.states) e = std::max(e, x.energy.total());
  return e;
}

}  // namespace

TEST_CASE("Miura unit on MERLIN2's supports: the unoptimized design pops through, the optimum does not",
          "[stages][miura]") {
  // Developable within the paper's deviation (band 0.0153): every claim of Fig. 11 in one run.
  const PopThrough r = pop_through({});
  INFO(r.ss.message);
  REQUIRE(r.ss.termination == Termination::Converged);
  REQUIRE(r.ss.stages.size() == 5);
  const double paper[] = {2.15, 2.38, 2.60, 2.82, 3.03};
  for (size_t k = 0; k < r.ss.stages.size(); ++k) {
    const auto& st = r.ss.stages[k];
    INFO("stage " << k);
    REQUIRE(r.unopt[k].ok);
    CHECK(switches(r.unopt[k].path) >= 1);                          // (Fig. 11a) the unoptimized design snaps
    CHECK(switches(st.evaluation.path) == 0);                       // (Fig. 11b) the optimum follows one branch
    CHECK(st.optimization.objective < r.unopt[k].objective - 0.1);  // measured: 0.12-0.14 lower
    CHECK(st.bistability.bistable);                                 // a local minimum of the profile, released: stable
    CHECK(st.energy_barrier > 0.01);                                // measured 0.023-0.035
    // The unoptimized path peaks at several times the optimum's end energy (measured 13.4-16.3
    // against 2.2-3.1); the optimum's never exceeds its end value.
    CHECK(peak(st.evaluation.path) <= st.optimization.objective * (1 + 1e-9));
    CHECK(peak(r.unopt[k].path) > 3 * st.optimization.objective);
    REQUIRE(st.optimization.constraint_residuals.size() == 2);  // the two sides of the band
    for (int c = 0; c < 2; ++c) CHECK(st.optimization.constraint_residuals[c] <= 1e-10);
    // Stage objectives: measured +0.5 to +2.5 % of the paper's.
    CHECK(std::abs(st.optimization.objective - paper[k]) <= 0.03 * paper[k]);
  }
}

TEST_CASE("Miura unit on MERLIN2's supports, exactly developable: no switch, but no bistability either",
          "[stages][miura]") {
  const PopThrough r = pop_through({"constraints.0.band=~"});
  INFO(r.ss.message);
  REQUIRE(r.ss.termination == Termination::Converged);
  REQUIRE(r.ss.stages.size() == 5);
  for (size_t k = 0; k < r.ss.stages.size(); ++k) {
    const auto& st = r.ss.stages[k];
    CHECK(switches(r.unopt[k].path) >= 1);
    CHECK(switches(st.evaluation.path) == 0);
    CHECK(std::abs(st.optimization.constraint_residuals[0]) <= 1e-8);
    CHECK_FALSE(st.bistability.bistable);  // an exactly developable vertex folds smoothly here
  }
}

TEST_CASE("Miura unit on MERLIN2's supports: the paper's own stage designs, analysed", "[stages][miura][paper]") {
  // The designs the paper reports per stage (Fig. 12 and its list), as undeformed coordinates of
  // node 5, analysed (not optimized) with the stage's K_b, K_f. They are not exactly developable
  // (deficits +0.0087, +0.0055, -0.0132, -0.0161, -0.0153 rad; the paper: "up to a deviation of
  // 0.0153"), and under these supports the cone-like ones (short of 2 pi, stages 3-5) are bistable
  // while stages 1-2 are monotonic: the behaviour of the paper's Fig. 12.
  PluginLoader loader;
  Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/miura-unit-popthrough.yaml", {}, loader);
  const double design[5][3] = {{24.20, 29.24, 11.97},
                               {24.03, 29.03, 12.04},
                               {24.29, 29.33, 12.23},
                               {24.30, 29.30, 12.27},
                               {24.28, 29.30, 12.26}};
  const double paper_objective[5] = {2.15, 2.38, 2.60, 2.82, 3.03};
  std::vector<double> barrier;
  for (int k = 0; k < 5; ++k) {
    SceneBuilder sb(loader, w.scene);
    sb.set_material_param("bend", "k", 0.5 - 0.05 * k);
    sb.set_material_param("fold", "k", 0.04 + 0.005 * k);
    const SceneInstance sc = sb.build({}, {{4, 0, design[k][0]}, {4, 1, design[k][1]}, {4, 2, design[k][2]}});
    const PathResult p = solve_path(sc.model, sc.bc, w.path);
    REQUIRE(p.summary.ok());
    const double end = p.states.back().energy.total();
    INFO("stage " << k + 1 << ": end energy " << end);
    CHECK(std::abs(end - paper_objective[k]) <= 0.035 * paper_objective[k]);  // measured +1.7 to +3.1 %
    const BistabilityVerdict v = assess_bistability(sc, p);
    CHECK(v.bistable == (k >= 2));
    barrier.push_back(energy_barrier(p));
  }
  CHECK(barrier[3] > barrier[2]);  // the barrier grows from stage 3 to 4 (the paper: every stage)
}
