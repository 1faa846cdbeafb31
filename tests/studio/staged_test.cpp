// The paper's staged runs (Sections 3.3 and 4.3) through their workflows.
#include <catch2/catch.hpp>

#include <cmath>

#include <oristudio/stages.h>

#include "workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

struct Staged {
  PluginLoader loader;
  Workflow w;
  DesignProblem P;
  explicit Staged(const std::string& file) {
    w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + file, {}, loader);
    P.variables = w.design;
    P.constraints = w.constraints;
    P.path = w.path;
    P.optimizer = w.optimizer;
    for (size_t k = 0; k < w.objective_names.size(); ++k)
      P.objectives.push_back({w.objective_names[k].first, w.objective_names[k].second,
                              std::shared_ptr<const Objective>(loader.make_objective(w.objective_names[k].first, w.objective_params[k]))});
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
    CHECK(st.optimization.objective < unopt[k] - 0.01);                 // measured: 2.5 % lower
  }
  // Bistability emerges: the final optimum has a second stable state (released load, positive
  // lowest eigenvalue) and an energy barrier.
  CHECK(ss.stages.back().bistability.bistable);
  CHECK(ss.stages.back().energy_barrier > 0);
  // The stage objectives are within 3 % of the paper's (2.15, 2.38, 2.60, 2.82, 3.03).
  const double paper[] = {2.15, 2.38, 2.60, 2.82, 3.03};
  for (int k = 0; k < 5; ++k) CHECK(std::abs(ss.stages[k].optimization.objective - paper[k]) <= 0.03 * paper[k]);
}
