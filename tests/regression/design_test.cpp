// Exact design gradients (adjoint) against central finite differences on
// planar and 3D scenes and for every objective plugin; the staged schedule of eq. (26); the
// developability constraint; a failing stage.
#include <catch2/catch.hpp>

#include <cmath>

#include "design/adjoint.h"
#include "design/design.h"
#include "design/stages.h"

#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

struct Setup {
  PluginLoader loader;
  Workflow w;
  std::vector<WeightedObjective> objectives;
  Setup(const std::string& file, const std::vector<std::string>& sets) {
    w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + file, sets, loader);
  }
  void objective(const std::string& name, const ParamSet& p = {}) {
    ParamSet q = p;
    objectives = {{name, 1.0, std::shared_ptr<const Objective>(loader.make_objective(name, q))}};
  }
  /// The workflow's design problem with this setup's objectives.
  DesignProblem problem() const {
    DesignProblem P;
    P.variables = w.design;
    P.objectives = objectives;
    P.path = w.path;
    P.optimizer = w.optimizer;
    return P;
  }
};

// Central differences of the objective with step h_i = rel * max(1, |p_i|).
Eigen::VectorXd fd_gradient(const SceneBuilder& sb, const std::vector<DesignVariable>& vars,
                            const std::vector<WeightedObjective>& obj, const PathOptions& po, const Eigen::VectorXd& p,
                            double rel) {
  Eigen::VectorXd g(p.size());
  for (int i = 0; i < p.size(); ++i) {
    const double h = rel * std::max(1.0, std::abs(p[i]));
    Eigen::VectorXd a = p, b = p;
    a[i] += h;
    b[i] -= h;
    const auto ea = evaluate_design(sb, vars, obj, po, a, false), eb = evaluate_design(sb, vars, obj, po, b, false);
    REQUIRE(ea.ok);
    REQUIRE(eb.ok);
    g[i] = (ea.objective - eb.objective) / (2 * h);
  }
  return g;
}

void check_gradient(Setup& s, const std::vector<DesignVariable>& vars, const Eigen::VectorXd& p, double rel_step,
                    double tol = 1e-6) {
  SceneBuilder sb(s.loader, s.w.scene);
  const auto ev = evaluate_design(sb, vars, s.objectives, s.w.path, p, true);
  REQUIRE(ev.ok);
  const Eigen::VectorXd fd = fd_gradient(sb, vars, s.objectives, s.w.path, p, rel_step);
  INFO(s.objectives[0].name << ": adjoint " << ev.gradient.transpose() << "\n  fd " << fd.transpose());
  CHECK(fd.norm() > 0);
  CHECK((ev.gradient - fd).norm() <= tol * fd.norm());
}

const std::vector<std::string> kTight = {"analysis.stable_tracking=false", "analysis.stability=false",
                                         "analysis.newton.residual_tolerance=1e-13",
                                         "analysis.newton.correction_tolerance=1e-13"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("adjoint vs FD: Miura unit, node coordinates and a pattern parameter, every objective",
          "[adjoint][fd][miura]") {
  for (const char* obj : {"stored-energy", "reaction-at-end"}) {
    Setup s("merlin-unitcell.yaml", with(kTight, {"analysis.increments=15", "displacements.0.value.z=-0.4"}));
    s.objective(obj);
    std::vector<DesignVariable> vars(4);
    vars[0].name = "cx";
    vars[0].coordinates = {{4, 0, 1.0}};
    vars[0].lower = -10;
    vars[0].upper = 10;
    vars[1].name = "cy";
    vars[1].coordinates = {{4, 1, 1.0}};
    vars[1].lower = -10;
    vars[1].upper = 10;
    vars[2].name = "cz";
    vars[2].coordinates = {{4, 2, 1.0}};
    vars[2].lower = -10;
    vars[2].upper = 10;
    vars[3].name = "gamma";
    vars[3].lower = 1;
    vars[3].upper = 80;
    // Node 4 slightly off its Miura position so no derivative vanishes by symmetry.
    Eigen::Vector4d p(1.85, 1.75, 0.95, 30.0);
    check_gradient(s, vars, p, 1e-6);
  }
}

TEST_CASE("adjoint vs FD: 2x2 Miura, pattern parameters with the exact pattern Jacobian", "[adjoint][fd][miura]") {
  Setup s("merlin-unitcell.yaml",
          with(kTight, {"pattern.name=miura", "pattern.params.x_divs=2", "pattern.params.y_divs=2",
                        "supports.0.nodes=[0]", "supports.1.nodes=[20]", "supports.2.nodes=[4, 24]",
                        "analysis.increments=10", "displacements.0.value.z=-0.3"}));
  s.objective("stored-energy");
  std::vector<DesignVariable> vars(3);
  vars[0].name = "theta";
  vars[0].lower = 30;
  vars[0].upper = 80;
  vars[1].name = "gamma";
  vars[1].lower = 5;
  vars[1].upper = 60;
  vars[2].name = "a";
  vars[2].lower = 1;
  vars[2].upper = 3;
  check_gradient(s, vars, Eigen::Vector3d(58.0, 31.0, 2.1), 1e-6);
}

TEST_CASE("adjoint vs FD: one-crease, every objective plugin incl. the energy barrier", "[adjoint][fd][planar]") {
  for (const char* obj : {"stored-energy", "reaction-at-end", "energy-barrier"}) {
    Setup s("one-crease.yaml", with(kTight, {"analysis.increments=60"}));
    s.objective(obj);
    std::vector<DesignVariable> vars = {{"h0", 0.01, 1.99, 0.74}, {"l0", 1.0, 3.0, 2.0}};
    check_gradient(s, vars, Eigen::Vector2d(0.74, 2.05), 1e-6);
  }
}

TEST_CASE("adjoint vs FD: the energy barrier with an interior valley and with the valley at the end",
          "[adjoint][fd][barrier]") {
  // workflows/one-crease-barrier.yaml: h0 = 0.75 has its second stable state inside the stroke
  // (state 53 of 60), h0 = 0.82 at its end (the reaction turned in the last increment).
  for (double h0 : {0.75, 0.82}) {
    Setup s("one-crease-barrier.yaml", kTight);
    s.objective("energy-barrier");
    std::vector<DesignVariable> vars = {{"h0", 0.5, 1.5, h0}, {"l0", 1.0, 3.0, 2.0}};
    INFO("h0 = " << h0);
    check_gradient(s, vars, Eigen::Vector2d(h0, 2.0), 1e-6);
  }
}

TEST_CASE("the paper's eq. (33) versus the exact adjoint gradient", "[adjoint][eq33]") {
  // Eq. (33): dU/dx0 = dU/dx0|_u - u^T d2U/(dx0 du). Measured here, reported in docs/adjoint.md.
  Setup s("merlin-unitcell.yaml", with(kTight, {"analysis.increments=15", "displacements.0.value.z=-0.4"}));
  s.objective("stored-energy");
  SceneBuilder sb(s.loader, s.w.scene);
  const auto ev = evaluate_design(sb, {}, s.objectives, s.w.path, Eigen::VectorXd(0), true);
  REQUIRE(ev.ok);
  const Model& m = ev.scene.model;
  const Eigen::VectorXd& u = ev.path.states.back().u;
  Eigen::VectorXd gX;
  Eigen::SparseMatrix<double> KuX;
  m.reference_sensitivities(u, &gX, &KuX);
  const Eigen::VectorXd eq33 = gX - KuX.transpose() * u;
  const double rel = (eq33 - ev.dJ_dX0).norm() / ev.dJ_dX0.norm();
  WARN("Miura unit: |eq33 - exact| / |exact| = " << rel);
  CHECK(rel > 1e-3);  // eq. (33) is not the exact gradient
  // The exact one equals dE/dX0 at fixed u here (stored energy at equilibrium).
  CHECK((gX - ev.dJ_dX0).norm() <= 1e-8 * gX.norm());
}

TEST_CASE("three-crease stage parameters follow eq. (26) and the paper's list", "[stages]") {
  ScheduleEntry kb{"materials.bar.k", 1.2, 1.8, ScheduleLaw::Cubic, ""};
  ScheduleEntry ks{"materials.spring2.k", 0.8, 0.3, ScheduleLaw::Cubic, ""};
  // The paper's list (Section 3.3), printed to 4 decimals.
  const double paper_kb[] = {1.2000, 1.2006, 1.2046, 1.2162, 1.2384, 1.2750, 1.3296, 1.4058, 1.5072, 1.6374, 1.8000};
  const double paper_ks[] = {0.8000, 0.7995, 0.7960, 0.7865, 0.7680, 0.7375, 0.6920, 0.6285, 0.5440, 0.4355, 0.3000};
  for (int k = 0; k <= 10; ++k) {
    CHECK(StageSchedule::value(kb, k, 10) == Approx(1.2 + 0.6 * k * k * k / 1000.0).epsilon(1e-15));
    CHECK(StageSchedule::value(ks, k, 10) == Approx(0.8 - 0.5 * k * k * k / 1000.0).epsilon(1e-15));
    // The paper prints set (3) as K_b = 1.2046; eq. (26) gives 1.2048 (a misprint: every other
    // entry of both lists agrees to the 4 printed decimals).
    if (k == 2)
      CHECK(std::abs(StageSchedule::value(kb, k, 10) - paper_kb[k]) == Approx(2e-4).margin(1e-9));
    else
      CHECK(std::abs(StageSchedule::value(kb, k, 10) - paper_kb[k]) <= 5e-5);
    CHECK(std::abs(StageSchedule::value(ks, k, 10) - paper_ks[k]) <= 5e-5);
  }
  ScheduleEntry tol{"optimizer.xtol_rel", 1e-3, 1e-10, ScheduleLaw::Cubic, ""};
  CHECK(StageSchedule::value(tol, 0, 10) == 1e-3);
  CHECK(StageSchedule::value(tol, 10, 10) == Approx(1e-10));
  ScheduleEntry geo{"optimizer.xtol_rel", 1e-3, 1e-9, ScheduleLaw::Geometric, ""};
  CHECK(StageSchedule::value(geo, 5, 10) == Approx(1e-6));
}

TEST_CASE("developability holds to 1e-8 at a constrained optimum", "[constraints][miura]") {
  Setup s("merlin-unitcell.yaml", with(kTight, {"analysis.increments=10", "displacements.0.value.z=-0.3"}));
  s.objective("stored-energy");
  DesignProblem P;
  P.objectives = s.objectives;
  P.path = s.w.path;
  P.variables.resize(3);
  const char* n[] = {"cx", "cy", "cz"};
  const double x0[] = {1.732, 1.803, 0.866};
  for (int c = 0; c < 3; ++c) {
    P.variables[c].name = n[c];
    P.variables[c].coordinates = {{4, c, 1.0}};
    P.variables[c].initial = x0[c] * 1.02;
    P.variables[c].lower = x0[c] * 0.8;
    P.variables[c].upper = x0[c] * 1.2;
  }
  ConstraintSpec dev;
  dev.kind = ConstraintKind::Developability;
  dev.vertex = 4;
  P.constraints = {dev};
  P.optimizer.algorithm = "LD_SLSQP";
  P.optimizer.max_evaluations = 60;
  P.optimizer.optimality_tolerance = 1e-7;
  SceneBuilder sb(s.loader, s.w.scene);
  const auto os = optimize_design(sb, P);
  INFO(os.message);
  REQUIRE((os.termination == Termination::Converged || os.termination == Termination::StepLimit));
  REQUIRE(os.constraint_residuals.size() == 1);
  CHECK(std::abs(os.constraint_residuals[0]) <= 1e-8);
  CHECK(os.objective < os.initial_objective);
}

TEST_CASE("constraint gradients (developability, its band, Kawasaki, reach) match finite differences",
          "[constraints][fd]") {
  Setup s("merlin-unitcell.yaml", {});
  SceneBuilder sb(s.loader, s.w.scene);
  std::vector<DesignVariable> vars(3);
  for (int c = 0; c < 3; ++c) {
    vars[c].name = "c" + std::to_string(c);
    vars[c].coordinates = {{4, c, 1.0}};
    vars[c].lower = -9;
    vars[c].upper = 9;
  }
  ConstraintSpec a, b;
  a.kind = ConstraintKind::Developability;
  a.vertex = 4;
  b.kind = ConstraintKind::Kawasaki;
  b.vertex = 4;
  // Developability as a band |h| <= 0.01: its two sides, h - 0.01 and -h - 0.01.
  ConstraintSpec up = a, down = a;
  up.band = down.band = 0.01;
  up.side = 1;
  down.side = -1;
  const std::vector<ConstraintSpec> cs = {a, b, up, down};
  const Eigen::Vector3d p(1.7, 1.9, 0.8);
  Eigen::MatrixXd J;
  const Eigen::VectorXd c0 = evaluate_constraints(sb, vars, cs, p, &J);
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d pp = p, pm = p;
    pp[i] += 1e-6;
    pm[i] -= 1e-6;
    const Eigen::VectorXd fd =
        (evaluate_constraints(sb, vars, cs, pp, nullptr) - evaluate_constraints(sb, vars, cs, pm, nullptr)) / 2e-6;
    CHECK((J.col(i) - fd).norm() <= 1e-7 * std::max(1.0, fd.norm()));
  }
  CHECK(c0[2] == Approx(c0[0] - 0.01).epsilon(1e-14));
  CHECK(c0[3] == Approx(-c0[0] - 0.01).epsilon(1e-14));
  CHECK_FALSE(up.equality());
  CHECK(a.equality());
  // The Miura vertex is developable and flat-foldable as generated.
  const Eigen::Vector3d miura(sb.build().pattern.nodes(4, 0), sb.build().pattern.nodes(4, 1),
                              sb.build().pattern.nodes(4, 2));
  const Eigen::VectorXd cm = evaluate_constraints(sb, vars, cs, miura, nullptr);
  CHECK(std::abs(cm[0]) < 1e-12);
  CHECK(std::abs(cm[1]) < 1e-12);
}

TEST_CASE("a failing stage ends the run with the stage and the reason, keeping earlier stages", "[stages][errors]") {
  Setup s("one-crease.yaml", {});
  s.objective("stored-energy");
  const DesignProblem P = s.problem();
  StageSchedule sched;
  sched.M = 4;
  // The spring stiffness becomes negative at stage 2: its law refuses it.
  sched.entries = {{"materials.spring.k", 0.025, -0.05, ScheduleLaw::Linear, "test"}};
  SceneBuilder sb(s.loader, s.w.scene);
  int finished = 0;
  const StagedSummary ss = run_stages(sb, P, sched, [&](const StageResult&) { ++finished; });
  CHECK(ss.termination != Termination::Converged);
  CHECK(ss.failed_stage == 2);
  CHECK(finished == 2);
  CHECK(ss.message.find("stage 2") != std::string::npos);
  CHECK(ss.message.find("k") != std::string::npos);
}

namespace {

// The Miura unit's problem as its workflow states it, started away from developable (z5 = 11.0)
// and given one evaluation: the start is the final design. r0: the start's developability residual.
struct MiuraStart {
  Setup s{"miura-unit-staged.yaml", {"design.2.initial=11.0", "optimizer.max_evaluations=1"}};
  DesignProblem P;
  SceneBuilder sb{s.loader, s.w.scene};
  double r0 = 0;
  MiuraStart() {
    s.objective("stored-energy");
    P.variables = s.w.design;
    P.objectives = s.objectives;
    P.constraints = s.w.constraints;
    P.path = s.w.path;
    P.optimizer = s.w.optimizer;
    Eigen::VectorXd p0(3);
    for (int k = 0; k < 3; ++k) p0[k] = P.variables[k].initial;
    r0 = evaluate_constraints(sb, P.variables, P.constraints, p0, nullptr)[0];
  }
};

}  // namespace

TEST_CASE("a design that violates a constraint beyond its tolerance is infeasible, never converged",
          "[constraints][miura][errors]") {
  // The tolerance is a third of the start's residual: violated, but inside the 10x of the
  // tolerance that used to count as feasible.
  MiuraStart m;
  DesignProblem& P = m.P;
  REQUIRE(std::abs(m.r0) > 1e-3);  // measured: 0.0799
  P.constraints[0].tolerance = std::abs(m.r0) / 3;
  SECTION("the first-order optimality test does not stop at an infeasible design") {
    P.optimizer.optimality_tolerance = 1e3;  // any gradient passes it
  }
  SECTION("nor does an exhausted budget") { P.optimizer.optimality_tolerance = 0; }
  const OptimizationSummary os = optimize_design(m.sb, P);
  INFO(os.message);
  REQUIRE(os.constraint_residuals.size() == 1);
  CHECK(os.constraint_residuals[0] == Approx(m.r0));
  CHECK(os.termination == Termination::Infeasible);
  CHECK(os.nlopt_result != "OPTIMALITY_REACHED");
  // The message names the constraint (and where the workflow declares it), its residual and
  // tolerance, and what to try.
  for (const std::string part :
       {"developability@4", "miura-unit-staged.yaml:", "constraints[0]", "residual 0.0799", "tolerance 0.0266",
        "optimizer.xtol_rel", "optimizer.algorithm", "optimizer.max_evaluations"})
    CHECK_THAT(os.message, Catch::Matchers::Contains(part));
  // A staged run stops at that stage: none finished.
  int finished = 0;
  const StagedSummary ss = run_stages(m.sb, P, m.s.w.stages, [&](const StageResult&) { ++finished; });
  INFO(ss.message);
  CHECK(ss.termination == Termination::Infeasible);
  CHECK(ss.failed_stage == 0);
  CHECK(finished == 0);
  CHECK_THAT(ss.message, Catch::Matchers::Contains("stage 0 of 4 failed (infeasible)") &&
                             Catch::Matchers::Contains("no stage finished"));
}

TEST_CASE("a constraint met to its tolerance is feasible", "[constraints][miura]") {
  // The converse: a tolerance just above the start's residual makes it feasible, and the budget
  // ends the run.
  MiuraStart m;
  m.P.constraints[0].tolerance = std::abs(m.r0) * 1.001;
  m.P.optimizer.optimality_tolerance = 0;
  const OptimizationSummary os = optimize_design(m.sb, m.P);
  INFO(os.message);
  CHECK(os.termination == Termination::StepLimit);
}

TEST_CASE("a staged run whose stages stop on the evaluation budget does not report converged", "[stages][errors]") {
  Setup s("one-crease.yaml", {"optimizer.max_evaluations=2"});
  s.objective("stored-energy");
  const DesignProblem P = s.problem();
  StageSchedule sched;
  sched.M = 2;
  sched.entries = {{"materials.spring.k", 0.025, 0.03, ScheduleLaw::Linear, "test"}};
  SceneBuilder sb(s.loader, s.w.scene);
  const StagedSummary ss = run_stages(sb, P, sched, nullptr);
  INFO(ss.message);
  REQUIRE(ss.stages.size() == 3);  // every stage ran (each was a usable warm start)
  for (const auto& st : ss.stages) CHECK(st.optimization.termination == Termination::StepLimit);
  CHECK(ss.termination == Termination::StepLimit);
  CHECK(ss.message.find("stage(s) 0, 1, 2 stopped on the optimizer's budget") != std::string::npos);
}

TEST_CASE("an exception thrown during an evaluation stops NLopt and comes out of optimize_design", "[design]") {
  // The cancellation hook of a run (studio/common/interrupt.h): a progress or iteration callback throws
  // at a boundary; the exception must cross NLopt's C code (kept and rethrown, never unwound
  // through it), with the iterations before it recorded.
  struct Stop {
    int at;
  };
  Setup s("one-crease.yaml", {});
  s.objective("stored-energy");
  SceneBuilder sb(s.loader, s.w.scene);
  SECTION("from the iteration callback") {
    int seen = 0;
    try {
      optimize_design(sb, s.problem(), [&](const IterationRecord& r) {
        seen = r.iteration;
        if (r.iteration == 2) throw Stop{r.iteration};
      });
      FAIL("optimize_design returned");
    } catch (const Stop& e) {
      CHECK(e.at == 2);
    }
    CHECK(seen == 2);
  }
  SECTION("from a path solve's progress callback, in the middle of an evaluation") {
    DesignProblem P = s.problem();
    int increments = 0;
    P.path.progress = [&](const PathProgress&) {
      if (++increments == 100) throw std::runtime_error("stop at increment 100");
    };
    CHECK_THROWS_WITH(optimize_design(sb, P), "stop at increment 100");
    CHECK(increments == 100);
  }
}
