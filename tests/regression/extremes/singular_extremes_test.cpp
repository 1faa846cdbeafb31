// Extremes of the solution: a singular tangent at a bifurcation point (pitchfork of a symmetric
// structure) and an optimizer step that lands on an infeasible geometry.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "design/design.h"
#include "path/solver.h"

#include "extremes_common.h"

using namespace oristudio;
using namespace oristudio::extremes;

namespace {

// Two-bar column: nodes 0 (0,0) pinned, 1 (0,1) free, 2 (0,2) guided in x and pushed down by
// delta; bars 0-1, 1-2 (kb), an angle spring at node 1 (ks, rest pi). Straight under
// compression, the lateral stiffness of node 1 is K_xx = 4 ks / l^2 - kb delta / l with
// l = 1 - delta/2: a pitchfork at kb delta (1 - delta/2) = 4 ks.
const double kb = 1.0, ks = 0.01;
Model column(double spring_k = ks) {
  Model m;
  m.dim = 2;
  m.X0.resize(6);
  m.X0 << 0, 0, 0, 1, 0, 2;
  m.families = {bar_family("bar", kb), spring_family("spring", ElementKind::PlanarSpring, spring_k, "spring")};
  m.bars = {Bar{{0, 1}, 0, 0}, Bar{{1, 2}, 0, 0}};
  m.springs = {PlanarSpring{{0, 1, 2}, 1, 0}};
  m.update_rest_state();
  return m;
}
BoundaryConditions column_bc(double delta) {
  BoundaryConditions bc;
  bc.fixed = {0, 1, 4};
  bc.prescribed = {{5, -delta}};
  return bc;
}
double lateral_stiffness(double delta) {
  const double l = 1 - delta / 2;
  return 4 * ks / (l * l) - kb * delta / l;
}
const double delta_c = 1 - std::sqrt(1 - 8 * ks / kb);  // root of delta (1 - delta/2) = 4 ks/kb

}  // namespace

TEST_CASE("extremes: two-bar column, straight path through the pitchfork: eigenvalue crosses zero, clean run",
          "[extremes][bifurcation]") {
  const Model m = column();
  PathOptions po;
  po.increments = 10;
  po.stable_tracking = false;
  po.num_eigenvalues = 2;
  const double delta = 0.1;
  const PathResult r = solve_displacement_path(m, column_bc(delta), po);
  INFO(to_string(r.summary.termination) << ": " << r.summary.message);
  CHECK(clean(r.summary));
  REQUIRE(all_finite(r));
  REQUIRE(r.states.size() == 11);
  for (const auto& s : r.states) {
    const double d = -s.u[5];
    REQUIRE(!s.lowest_eigenvalues.empty());
    // Straight: no lateral motion, the lowest eigenvalue is the lateral stiffness (the axial
    // one is 2 kb); the label flips at delta_c.
    CHECK(std::abs(s.u[2]) <= 1e-14);
    CHECK(s.lowest_eigenvalues[0] == Approx(std::min(lateral_stiffness(d), 2 * kb)).margin(1e-9));
    if (d < delta_c - 1e-3) CHECK(s.stable);
    if (d > delta_c + 1e-3) CHECK_FALSE(s.stable);
  }
}

TEST_CASE("extremes: two-bar column with stable tracking leaves the pitchfork on the buckled branch",
          "[extremes][bifurcation]") {
  const Model m = column();
  PathOptions po;
  po.increments = 10;
  po.stable_tracking = true;
  const double delta = 0.1;
  const PathResult r = solve_displacement_path(m, column_bc(delta), po);
  INFO(to_string(r.summary.termination) << ": " << r.summary.message);
  CHECK(clean(r.summary));
  REQUIRE(all_finite(r));
  CHECK(r.summary.ok());
  bool switched = false;
  for (const auto& e : r.events) {
    CHECK(!e.message.empty());
    if (e.kind == "branch-switch") {
      switched = true;
      CHECK(e.displacement >= delta_c - 0.011);
      CHECK(e.energy_after <= e.energy_before);
    }
  }
  CHECK(switched);
  const auto& last = r.states.back();
  CHECK(std::abs(last.u[2]) > 1e-3);                    // buckled sideways
  CHECK(last.energy.total() < kb * delta * delta / 4);  // below the straight state
  CHECK(last.stable);
}

TEST_CASE("extremes: Newton at a singular tangent (column without spring, a zero-stiffness mechanism)",
          "[extremes][bifurcation]") {
  // With ks = 0 the lateral stiffness of node 1 vanishes on the straight unloaded column: the
  // free-dof tangent is exactly singular at the solution.
  const Model m = column(0.0);
  const BoundaryConditions bc = column_bc(0.0);
  const auto free = bc.free_dofs(m.num_dofs());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  u[3] = 1e-3;  // node 1 off its equilibrium along the column
  NewtonOptions no;
  const Summary s = solve_equilibrium(m, bc, free, u, no);
  INFO(to_string(s.termination) << ": " << s.message);
  CHECK(clean(s));
  CHECK(u.allFinite());
  CHECK(std::isfinite(s.residual));
  if (s.ok()) CHECK(std::abs(u[3]) <= 1e-9);
  Eigen::VectorXd vals;
  lowest_eigenpairs(m, free, Eigen::VectorXd::Zero(6), 2, &vals, nullptr);
  CHECK(vals.allFinite());
  CHECK(std::abs(vals[0]) <= 1e-12);  // the singular direction is reported
}

TEST_CASE("extremes: Newton started exactly at the pitchfork of the column", "[extremes][bifurcation]") {
  const Model m = column();
  const BoundaryConditions bc = column_bc(delta_c);
  const auto free = bc.free_dofs(m.num_dofs());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  u[5] = -delta_c;
  u[3] = -delta_c / 2 + 1e-4;  // off the straight equilibrium along the column only
  NewtonOptions no;
  const Summary s = solve_equilibrium(m, bc, free, u, no);
  INFO(to_string(s.termination) << ": " << s.message);
  CHECK(clean(s));
  REQUIRE(u.allFinite());
  REQUIRE(s.ok());
  CHECK(u[3] == Approx(-delta_c / 2).margin(1e-10));
  Eigen::VectorXd vals;
  lowest_eigenpairs(m, free, u, 2, &vals, nullptr);
  CHECK(std::abs(vals[0]) <= 1e-8);  // singular tangent at the pitchfork
}

TEST_CASE("extremes: three-crease full model through its pitchfork (u ~ 1.45): clean summary, finite path",
          "[extremes][bifurcation]") {
  for (bool tracking : {false, true}) {
    LoadedWorkflow L("three-crease-full.yaml",
                     {"displacements.0.value.y=-2.0", "analysis.increments=20",
                      std::string("analysis.stable_tracking=") + (tracking ? "true" : "false")});
    SceneBuilder sb(L.loader, L.w.scene);
    const SceneInstance sc = sb.build();
    const PathResult r = solve_path(sc.model, sc.bc, L.w.path);
    INFO("tracking " << tracking << ": " << to_string(r.summary.termination) << ": " << r.summary.message);
    CHECK(clean(r.summary));
    CHECK(r.summary.ok());
    REQUIRE(all_finite(r));
    // The symmetric path loses stability between u = 1.3 and 1.7.
    bool unstable_seen = false;
    for (const auto& s : r.states) {
      if (std::abs(s.displacement) < 1.3) CHECK(s.stable);
      if (!s.stable) unstable_seen = true;
    }
    if (!tracking) CHECK(unstable_seen);
    if (tracking) {
      bool switched = false;
      for (const auto& e : r.events) switched = switched || e.kind == "branch-switch";
      CHECK(switched);
    }
  }
}

TEST_CASE("extremes: optimizer steps onto h0 >= l0 are rejected, the step reduced and the run continues",
          "[extremes][optimizer]") {
  // K_spr = 0, u = 3.99: the optimum h0* = u/2 = 1.995 sits just below l0 = 2; the bounds allow
  // h0 up to 2.5, where the pattern refuses to build ("h0 must be smaller than l0").
  LoadedWorkflow L("one-crease.yaml", {"materials.spring.k=0", "displacements.0.value.y=-3.99", "pattern.params.h0=1.9",
                                       "design.0.upper=2.5"});
  SceneBuilder sb(L.loader, L.w.scene);
  REQUIRE_THROWS_WITH(sb.build({{"h0", 2.2}}), Catch::Matchers::Contains("must be smaller than"));
  const auto os = optimize_design(sb, L.w.design, L.objectives, L.w.path, L.w.optimizer);
  INFO(to_string(os.termination) << ": " << os.message << " (rejected " << os.rejected << ", evaluations "
                                 << os.evaluations << ")");
  CHECK(os.rejected > 0);
  CHECK(os.message.find("rejected") != std::string::npos);
  REQUIRE(os.design.size() == 1);
  CHECK(std::isfinite(os.objective));
  CHECK(os.design[0] < 2.0);  // feasible
  CHECK_NOTHROW(sb.build({{"h0", os.design[0]}}));
  CHECK(os.objective <= os.initial_objective);
  CHECK(std::abs(os.design[0] - 1.995) <= 1e-4);
}
