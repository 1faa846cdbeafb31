// The paper's Section 2 acceptance figures, through the workflow and the plugins exactly as a
// user runs them (workflows/one-crease.yaml).
#include <catch2/catch.hpp>

#include <cmath>

#include "design/design.h"
#include "path/solver.h"
#include "design/stages.h"

#include "support/one_crease_closed_form.h"
#include "workflow/design_problem.h"
#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

const std::string kWorkflow = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/one-crease.yaml";

struct Loaded {
  PluginLoader loader;
  Workflow w;
  std::vector<WeightedObjective> objectives;
  explicit Loaded(const std::vector<std::string>& sets) {
    w = load_workflow(kWorkflow, sets, loader);
    objectives = studio::workflow_objectives(w, loader);
  }
};

using oristudio::test::one_crease_energy;  // the paper's eq. (5)-(9) in closed form

}  // namespace

TEST_CASE("one-crease: the energy profile matches the closed form", "[one-crease]") {
  Loaded L({});
  SceneBuilder sb(L.loader, L.w.scene);
  const auto ev = evaluate_design(sb, L.w.design, L.objectives, L.w.path, Eigen::VectorXd::Constant(1, 1.0), false);
  REQUIRE(ev.ok);
  for (const auto& s : ev.path.states)
    CHECK(s.energy.total() == Approx(one_crease_energy(1.0, 2.0, s.displacement, 1.0, 0.025)).margin(1e-12));
}

TEST_CASE("one-crease: optimum h0* = 0.7396 (paper) from h0 = 1", "[one-crease][acceptance]") {
  Loaded L({});
  SceneBuilder sb(L.loader, L.w.scene);
  const auto os = optimize_design(sb, L.w.design, L.objectives, L.w.path, L.w.optimizer);
  INFO(os.message);
  REQUIRE(os.termination == Termination::Converged);
  // The paper reports 0.7396; our optimum agrees to 1e-4 (measured: 0.739555).
  CHECK(std::abs(os.design[0] - 0.7396) <= 1e-4);
  CHECK(os.objective < 0.5 * os.initial_objective);
  // History: objective non-increasing, optimality recorded.
  for (size_t k = 1; k < os.history.size(); ++k) CHECK(os.history[k].objective <= os.history[k - 1].objective);
  CHECK(os.history.back().first_order_optimality < 1e-6);
}

// The units must not decide where the optimizer stops. With both stiffnesses
// x1e-12 the gradient is ~1e-12, under an absolute optimality tolerance of 1e-10 at the start:
// without scaling the optimizer "converged" at h0 = 1. Lengths x1e-6 with the bar stiffness
// x1e12 store the same energies (1/2 k d^2), so h0* must scale with the lengths.
TEST_CASE("one-crease: the optimum does not depend on the units", "[one-crease][scaling]") {
  auto optimum = [](const std::vector<std::string>& sets) {
    Loaded L(sets);
    SceneBuilder sb(L.loader, L.w.scene);
    return optimize_design(sb, L.w.design, L.objectives, L.w.path, L.w.optimizer);
  };
  const auto ref = optimum({});
  REQUIRE(ref.termination == Termination::Converged);
  SECTION("stiffnesses x1e-12") {
    const auto os = optimum({"materials.bar.k=1e-12", "materials.spring.k=2.5e-14"});
    INFO(os.message);
    REQUIRE(os.termination == Termination::Converged);
    CHECK(os.design[0] == Approx(ref.design[0]).epsilon(1e-6));
    CHECK(os.objective == Approx(1e-12 * ref.objective).epsilon(1e-6));
  }
  SECTION("lengths x1e-6, bar stiffness x1e12") {
    const auto os = optimum({"pattern.params.l0=2e-6", "pattern.params.h0=1e-6", "displacements.0.value.y=-1.5e-6",
                             "design.0.lower=1e-8", "design.0.upper=1.99e-6", "materials.bar.k=1e12"});
    INFO(os.message);
    REQUIRE(os.termination == Termination::Converged);
    CHECK(os.design[0] == Approx(1e-6 * ref.design[0]).epsilon(1e-6));
  }
  SECTION("scaling: none keeps the absolute test, which stops at the start of the scaled problem") {
    const auto os = optimum({"materials.bar.k=1e-12", "materials.spring.k=2.5e-14", "optimizer.scaling=none"});
    CHECK(os.design[0] == 1.0);
  }
}

TEST_CASE("one-crease with K_spr = 0: h0* = u/2 and no stored energy", "[one-crease][acceptance]") {
  Loaded L({"materials.spring.k=0"});
  SceneBuilder sb(L.loader, L.w.scene);
  const auto os = optimize_design(sb, L.w.design, L.objectives, L.w.path, L.w.optimizer);
  INFO(os.message);
  CHECK(std::abs(os.design[0] - 0.75) <= 1e-6);
  CHECK(os.objective < 1e-10);
}

TEST_CASE("one-crease: the optimal design is bistable", "[one-crease][acceptance][bistable]") {
  Loaded L({});
  SceneBuilder sb(L.loader, L.w.scene);
  const auto os = optimize_design(sb, L.w.design, L.objectives, L.w.path, L.w.optimizer);
  REQUIRE(os.termination == Termination::Converged);
  const auto ev = evaluate_design(sb, L.w.design, L.objectives, L.w.path, os.design, false);
  REQUIRE(ev.ok);
  const auto& st = ev.path.states;
  // An interior local minimum of the computed energy profile...
  int kmin = -1;
  for (size_t k = 1; k + 1 < st.size(); ++k)
    if (st[k].energy.total() < st[k - 1].energy.total() && st[k].energy.total() <= st[k + 1].energy.total() &&
        k > st.size() / 2)
      kmin = static_cast<int>(k);
  REQUIRE(kmin > 0);
  // ... where the reaction changes sign (zero reaction between the neighbours).
  CHECK(st[kmin - 1].reaction < 0);
  CHECK(st[kmin + 1].reaction > 0);
  CHECK(st[kmin].energy.total() > 0);  // metastable: the spring keeps some energy (Fig. 2b)
  // Release the load there: the joint stays, in a stable equilibrium with zero reaction.
  const Model& m = ev.scene.model;
  BoundaryConditions released = ev.scene.bc;
  released.prescribed.clear();
  const auto free = released.free_dofs(m.num_dofs());
  Eigen::VectorXd u = st[kmin].u;
  NewtonOptions no;
  no.residual_tolerance = 1e-13;
  const Summary s = solve_equilibrium(m, released, free, u, no);
  REQUIRE(s.ok());
  CHECK(std::abs(u[3] - st[kmin].u[3]) < 0.05);  // stays near the second state (joint y)
  CHECK(-u[3] > 1.3);                            // far from the undeformed state
  Eigen::VectorXd vals;
  lowest_eigenpairs(m, free, u, 2, &vals, nullptr);
  CHECK(vals[0] > 0);  // a strict local minimum of the energy: a second stable state
}

TEST_CASE("one-crease: design gradient matches central finite differences", "[one-crease][fd]") {
  // Two design variables so the geometry Jacobian of the pattern is exercised too.
  Loaded L({"analysis.newton.residual_tolerance=1e-14"});
  std::vector<DesignVariable> vars = {{"h0", 0.01, 1.99, 1.0}, {"l0", 1.5, 3.0, 2.0}};
  SceneBuilder sb(L.loader, L.w.scene);
  for (const Eigen::Vector2d p : {Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(0.8, 2.2), Eigen::Vector2d(0.3, 1.9)}) {
    const auto ev = evaluate_design(sb, vars, L.objectives, L.w.path, p, true);
    REQUIRE(ev.ok);
    CHECK_FALSE(ev.numerical_geometry_jacobian);
    Eigen::Vector2d fd;
    for (int i = 0; i < 2; ++i) {
      const double h = 1e-5;
      Eigen::Vector2d pp = p, pm = p;
      pp[i] += h;
      pm[i] -= h;
      fd[i] = (evaluate_design(sb, vars, L.objectives, L.w.path, pp, false).objective -
               evaluate_design(sb, vars, L.objectives, L.w.path, pm, false).objective) /
              (2 * h);
    }
    INFO("p = " << p.transpose() << " adjoint " << ev.gradient.transpose() << " fd " << fd.transpose());
    CHECK((ev.gradient - fd).norm() <= 1e-6 * fd.norm());
  }
}

TEST_CASE("one-crease on the 3D model agrees with the planar model", "[one-crease][3d][consistency]") {
  PluginLoader loader;
  Workflow w3 = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/one-crease-3d.yaml", {}, loader);
  std::vector<WeightedObjective> obj = {
      {"stored-energy", 1.0, std::shared_ptr<const Objective>(loader.make_objective("stored-energy", ParamSet{}))}};
  SceneBuilder sb3(loader, w3.scene);
  Loaded L({});
  SceneBuilder sb2(L.loader, L.w.scene);
  // Energy profiles of the unoptimized design: the thin strip's bars share the planar bar
  // stiffness to first order (k = K_b / (2 + cos^2 a)), so the profiles agree to ~1e-5.
  const auto e3 = evaluate_design(sb3, w3.design, obj, w3.path, Eigen::VectorXd::Constant(1, 1.0), false);
  const auto e2 = evaluate_design(sb2, L.w.design, L.objectives, L.w.path, Eigen::VectorXd::Constant(1, 1.0), false);
  REQUIRE(e3.ok);
  REQUIRE(e2.ok);
  REQUIRE(e3.path.states.size() == e2.path.states.size());
  const double Emax = e2.path.states[e2.path.states.size() / 2].energy.total();
  // Around the snap-through (the crease passing the line of the supports) the strip can twist,
  // which the planar truss cannot: the 3D path leaves the planar branch there (a recorded
  // branch switch, energy 0.0845 -> 0.0801 at t = 2/3). Away from it the models agree.
  const size_t n = e2.path.states.size();
  for (size_t k = 0; k < n; ++k) {
    if (k > n / 2 && k < (5 * n) / 6) continue;
    CHECK(std::abs(e3.path.states[k].energy.total() - e2.path.states[k].energy.total()) <= 1e-4 * Emax);
  }
  // Both models find the same optimum (measured: 0.7395550 in both).
  const auto o3 = optimize_design(sb3, w3.design, obj, w3.path, w3.optimizer);
  const auto o2 = optimize_design(sb2, L.w.design, L.objectives, L.w.path, L.w.optimizer);
  CHECK(std::abs(o3.design[0] - o2.design[0]) <= 1e-5);
  CHECK(std::abs(o3.objective - o2.objective) <= 1e-5 * o2.objective);
}

// One increment gives two states, no interior minimum can show: the verdict is
// undecided (null in summary.json), not "not bistable". The same design on 60 increments is
// bistable (h0 = 0.7396, the paper's optimum), so the test can fail.
TEST_CASE("one-crease: a path too coarse to decide gives no bistability verdict", "[one-crease][bistable]") {
  for (const long n : {1L, 60L}) {
    Loaded L({"pattern.params.h0=0.7396", "analysis.increments=" + std::to_string(n)});
    SceneBuilder sb(L.loader, L.w.scene);
    const auto ev =
        evaluate_design(sb, L.w.design, L.objectives, L.w.path, Eigen::VectorXd::Constant(1, 0.7396), false);
    REQUIRE(ev.ok);
    const BistabilityVerdict v = assess_bistability(ev.scene, ev.path);
    INFO(v.message);
    CHECK(v.decided == (n > 1));
    CHECK(v.bistable == (n > 1));
    if (n == 1) CHECK(v.message.find("too coarse") != std::string::npos);
  }
}
