// The generators' bistable workflows (workflows/kresling-snap*.yaml, waterbomb-popthrough.yaml)
// and a shape design over a generator parameter (kresling-design.yaml), run through the library:
//  * a Kresling storey designed for two heights is stress-free in its bars at both (bar energy
//    <= 1e-10 of the path's peak at the second height, the top free to turn);
//  * under displacement control (stable tracking) and under load control (MGDCM) the second
//    stable state is found: an interior local minimum of the energy where the reaction changes
//    sign from negative to positive, stable, at the designed height;
//  * the waterbomb base pops through to its mirror image, a stable interior minimum;
//  * the adjoint design gradient over kresling parameters equals central differences, and the
//    optimizer puts the second stable height where the press ends.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "design/design.h"
#include "path/solver.h"

#include "support/design_fd.h"
#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

struct Run {
  PluginLoader loader;
  Workflow w;
  PathResult path;
  Run(const std::string& file, const std::vector<std::string>& sets) {
    w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + file, sets, loader);
    SceneBuilder sb(loader, w.scene);
    const SceneInstance sc = sb.build({}, {});
    path = solve_path(sc.model, sc.bc, w.path);
  }
};

// Index of the state where the reaction (displacement control) or the load factor (load
// control) changes sign from negative to positive, the second stable equilibrium; -1 if none.
int second_zero(const std::vector<PathState>& st, bool load_control) {
  auto f = [&](size_t k) { return load_control ? st[k].load_factor : st[k].reaction; };
  for (size_t k = 1; k + 1 < st.size(); ++k)
    if (f(k) < 0 && f(k + 1) >= 0) return std::abs(f(k)) < std::abs(f(k + 1)) ? int(k) : int(k + 1);
  return -1;
}

// The barrier (the first local maximum of the energy) and the lowest state after it, the
// second well; checks that the well is an interior local minimum well below the barrier.
struct Wells {
  size_t peak = 0, low = 0;
};
Wells second_well(const std::vector<PathState>& st) {
  Wells w;
  while (w.peak + 1 < st.size() && st[w.peak + 1].energy.total() >= st[w.peak].energy.total()) ++w.peak;
  w.low = w.peak;
  while (w.low + 1 < st.size() && st[w.low + 1].energy.total() <= st[w.low].energy.total()) ++w.low;
  INFO("barrier at state " << w.peak << " E " << st[w.peak].energy.total() << ", well at " << w.low << " E "
                           << st[w.low].energy.total());
  CHECK(w.low > w.peak);
  CHECK(w.low + 1 < st.size());  // interior: the energy rises again after it
  CHECK(st[w.low].energy.total() < 0.1 * st[w.peak].energy.total());
  return w;
}

// A displacement-controlled path of a bistable design (prescribed travel `full` at t = 1): the
// second well and the second zero of the reaction lie at travel `expected` (within `tol`), are
// stable, and hold bar energy at most `bar_share` of the barrier's.
void check_second_state(const std::string& file, double full, double expected, double tol, double bar_share) {
  Run r(file, {});
  INFO(r.path.summary.message);
  REQUIRE(r.path.summary.ok());
  const auto& st = r.path.states;
  const Wells w = second_well(st);
  const int zero = second_zero(st, false);
  REQUIRE(zero > 0);
  CHECK(std::abs(st[w.low].load_factor * full - expected) <= tol);
  CHECK(std::abs(st[zero].load_factor * full - expected) <= tol);
  CHECK(st[w.low].stable);
  CHECK(st[zero].stable);
  CHECK(st[w.low].energy.bar <= bar_share * st[w.peak].energy.bar);
}

double peak_bar_energy(const std::vector<PathState>& st) {
  double e = 0;
  for (const auto& s : st) e = std::max(e, s.energy.bar);
  return e;
}

}  // namespace

TEST_CASE("kresling: a storey compatible at two heights is stress-free in its bars at both", "[generators][kresling]") {
  // Folds without stiffness: nothing but the bars acts, so the second height must be bar-free.
  Run r("kresling-snap.yaml", {"materials.fold.k=0", "analysis.stable_tracking=false"});
  INFO(r.path.summary.message);
  REQUIRE(r.path.summary.ok());
  const auto& st = r.path.states;
  // The top has moved 1.0 down (height 0.5) at t = 1.0 / 1.3: state 100 of 130.
  REQUIRE(st.size() == 131);
  REQUIRE(st[100].load_factor == Approx(1.0 / 1.3));
  const double peak = peak_bar_energy(st);
  INFO("peak bar energy " << peak << ", at the second height " << st[100].energy.bar);
  CHECK(peak > 1);
  CHECK(st[0].energy.bar == 0.0);
  CHECK(st[100].energy.bar <= 1e-10 * peak);
}

TEST_CASE("kresling: displacement control with stable tracking finds the second stable state",
          "[generators][kresling]") {
  // The designed height 0.5: a top travel of 1.0 of the prescribed 1.3. The folds' pull
  // stretches the bars a little there (3e-4 of the barrier's bar energy).
  check_second_state("kresling-snap.yaml", 1.3, 1.0, 0.011, 1e-3);
}

TEST_CASE("kresling: a two-storey tower snaps storey by storey into three stable states", "[generators][kresling]") {
  Run r("kresling-snap.yaml", {"pattern.params.storeys=2", "displacements.0.value.z=-2.3", "analysis.increments=230"});
  INFO(r.path.summary.message);
  REQUIRE(r.path.summary.ok());
  const auto& st = r.path.states;
  double barrier_bars = 0;
  for (size_t k = 0; k < 60; ++k) barrier_bars = std::max(barrier_bars, st[k].energy.bar);
  // One storey at its second height (top travel 1.0), then both (2.0): bars relaxed, stable,
  // each a local minimum of the energy along the path.
  for (int k : {100, 200}) {
    INFO("state " << k << ": travel " << st[k].load_factor * 2.3 << ", bar energy " << st[k].energy.bar);
    REQUIRE(st[k].load_factor * 2.3 == Approx(k / 100.0));
    CHECK(st[k].energy.bar <= 1e-3 * barrier_bars);
    CHECK(st[k].stable);
    CHECK(st[k].energy.total() < st[k - 5].energy.total());
    CHECK(st[k].energy.total() < st[k + 5].energy.total());
  }
  // Between them the second storey snaps: stable tracking records a switch down in energy.
  int snaps = 0;
  for (const auto& e : r.path.events) snaps += e.kind == "branch-switch" && e.energy_after < e.energy_before;
  CHECK(snaps >= 1);
}

TEST_CASE("kresling: load control (MGDCM) passes the limit point and finds the second stable state",
          "[generators][kresling][load-control]") {
  Run r("kresling-snap-load.yaml", {});
  INFO(r.path.summary.message);
  REQUIRE(r.path.summary.ok());
  const auto& st = r.path.states;
  // The limit point: the first maximum of the load factor, unstable beyond it.
  size_t kmax = 0;
  while (kmax + 1 < st.size() && st[kmax + 1].load_factor > st[kmax].load_factor) ++kmax;
  CHECK(st[kmax].load_factor > 1);
  CHECK(kmax + 1 < st.size());
  bool unstable_after = false;
  for (size_t k = kmax; k < st.size(); ++k) unstable_after |= !st[k].stable;
  CHECK(unstable_after);
  // The load reverses and crosses zero again, upwards, at a stable state near height 0.5.
  const int zero = second_zero(st, true);
  REQUIRE(zero > int(kmax));
  INFO("second zero of the load at state " << zero << ", top displacement " << st[zero].displacement);
  CHECK(st[zero].stable);
  CHECK(std::abs(st[zero].displacement + 1.0) <= 0.02);
  second_well(st);
}

TEST_CASE("waterbomb: the base pops through to its mirror image, a second stable state", "[generators][waterbomb]") {
  // The mirror image: the centre 0.25 below the corners, a travel of 0.5 of the prescribed 0.65.
  check_second_state("waterbomb-popthrough.yaml", 0.65, 0.5, 0.006, 1e-4);
}

TEST_CASE("kresling design: adjoint gradient over generator parameters equals finite differences",
          "[generators][adjoint][fd]") {
  PluginLoader loader;
  const Workflow w =
      load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/kresling-design.yaml",
                    {"analysis.newton.residual_tolerance=1e-13", "analysis.newton.correction_tolerance=1e-13"}, loader);
  SceneBuilder sb(loader, w.scene);
  std::vector<WeightedObjective> obj = {
      {"stored-energy", 1.0, std::shared_ptr<const Objective>(loader.make_objective("stored-energy", ParamSet{}))}};
  // second_height (the workflow's variable) with radius and height: every real parameter in use.
  std::vector<DesignVariable> vars(3);
  vars[0].name = "second_height";
  vars[0].lower = 0.3;
  vars[0].upper = 1.0;
  vars[1].name = "radius";
  vars[1].lower = 0.5;
  vars[1].upper = 2.0;
  vars[2].name = "height";
  vars[2].lower = 1.0;
  vars[2].upper = 2.0;
  const Eigen::Vector3d p(0.55, 1.05, 1.45);
  const auto ev = evaluate_design(sb, vars, obj, w.path, p, true);
  REQUIRE(ev.ok);
  const Eigen::Vector3d fd =
      test::design_central_differences(sb, vars, obj, w.path, p, Eigen::Vector3d::Constant(1e-6));
  INFO("adjoint " << ev.gradient.transpose() << "\n  fd " << fd.transpose());
  CHECK(fd.cwiseAbs().minCoeff() > 1e-3);
  CHECK((ev.gradient - fd).norm() <= 1e-6 * fd.norm());

  // The workflow's optimization: the second stable height moves to where the press ends (0.6).
  DesignProblem P;
  P.variables = w.design;
  P.objectives = obj;
  P.path = w.path;
  P.optimizer = w.optimizer;
  const auto s = optimize_design(sb, P);
  INFO(s.message);
  CHECK(s.termination == Termination::Converged);
  CHECK_FALSE(s.numerical_geometry_jacobian);
  REQUIRE(s.design.size() == 1);
  CHECK(std::abs(s.design[0] - 0.6) <= 0.01);
  CHECK(s.objective < 0.6 * s.initial_objective);
}

TEST_CASE("square twist: it folds by bending its panels (the hidden degrees of freedom)",
          "[generators][square-twist]") {
  Run soft("square-twist-fold.yaml", {});
  Run stiff("square-twist-fold.yaml", {"materials.bend.k=10000"});
  INFO(soft.path.summary.message << " / " << stiff.path.summary.message);
  REQUIRE(soft.path.summary.ok());
  REQUIRE(stiff.path.summary.ok());
  const auto& s = soft.path.states.back().energy;
  const auto& r = stiff.path.states.back().energy;
  INFO("bendable panels: E " << s.total() << " (bars " << s.bar << ", folds " << s.fold << ", bending " << s.bend
                             << "); stiff panels: E " << r.total() << " (bars " << r.bar << ")");
  // With bendable panels the sheet folds: bending and folds take the lift, the bars hardly stretch.
  CHECK(s.bend > 0.3 * s.total());
  CHECK(s.bar < 0.1 * s.total());
  // With (nearly) rigid panels the crease pattern cannot fold: the bars must stretch.
  CHECK(r.bar > 0.9 * r.total());
  CHECK(r.total() > 5 * s.total());
  // What the model does not reproduce under this loading: a second stable state. The profile
  // rises monotonically (docs/patterns.md).
  const auto& st = soft.path.states;
  for (size_t k = 1; k < st.size(); ++k) CHECK(st[k].energy.total() >= st[k - 1].energy.total());
  // Pre-creased (creases resting at 90 degrees): the flat sheet is not in equilibrium, it would
  // fold by itself (the reaction pulls the square on), and the profile has a single well.
  Run creased("square-twist-fold.yaml",
              {"pattern.params.rest_fold=90", "analysis.increments=120", "displacements.0.value.z=-1.2"});
  REQUIRE(creased.path.summary.ok());
  const auto& sc = creased.path.states;
  CHECK(sc[1].reaction < 0);
  const int well = second_zero(sc, false);
  REQUIRE(well > 0);
  CHECK(sc[well].stable);
  size_t first_push = 1;  // the first state where the sheet pushes back: the well's bottom
  while (first_push < sc.size() && sc[first_push].reaction < 0) ++first_push;
  for (size_t k = first_push; k < sc.size(); ++k) CHECK(sc[k].reaction >= 0);
}
