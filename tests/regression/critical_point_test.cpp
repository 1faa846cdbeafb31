// Critical points of a displacement-controlled path are located by re-solving inside the
// increment where the lowest eigenvalue of K_ff changes sign (PathOptions::refine_critical_points).
// Checked on the full three-crease model followed on its unstable branch (no stable tracking):
// the located points do not depend on the increments, and an independent solve at each located
// load factor has a singular tangent.
#include <catch2/catch.hpp>

#include <cmath>

#include "design/design.h"
#include "path/solver.h"

#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

struct Located {
  std::vector<PathEvent> events;
  SceneInstance scene;
  PathOptions path;
};

Located critical_points(int increments, bool refine) {
  PluginLoader loader;
  Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/three-crease-full.yaml",
                             {"analysis.increments=" + std::to_string(increments), "analysis.stable_tracking=false",
                              std::string("analysis.refine_critical_points=") + (refine ? "true" : "false")},
                             loader);
  SceneBuilder sb(loader, w.scene);
  Located r;
  r.scene = sb.build({}, {});
  r.path = w.path;
  const PathResult p = solve_path(r.scene.model, r.scene.bc, w.path);
  REQUIRE(p.summary.ok());
  for (const auto& e : p.events)
    if (e.kind == "critical-point") r.events.push_back(e);
  return r;
}

}  // namespace

TEST_CASE("critical points are located inside their increment, independent of the increments", "[critical-point]") {
  const Located fine = critical_points(220, true);
  const Located coarse = critical_points(55, true);
  const Located linear = critical_points(55, false);
  REQUIRE(fine.events.size() == 2);  // the two zero crossings of the lowest eigenvalue on this branch
  REQUIRE(coarse.events.size() == fine.events.size());
  REQUIRE(linear.events.size() == fine.events.size());
  for (size_t k = 0; k < fine.events.size(); ++k) {
    CHECK(fine.events[k].refined);
    CHECK(coarse.events[k].refined);
    CHECK_FALSE(linear.events[k].refined);
    // Refined: the same point from 55 or 220 increments (tolerance 1e-6 of an increment).
    CHECK(std::abs(fine.events[k].load_factor - coarse.events[k].load_factor) < 1e-7);
    // Interpolating the eigenvalue linearly over an increment of 1/55 is off by much more.
    CHECK(std::abs(linear.events[k].load_factor - fine.events[k].load_factor) >
          100 * std::abs(fine.events[k].load_factor - coarse.events[k].load_factor));
    CHECK(std::abs(coarse.events[k].eigenvalue_at) < 1e-9);
  }
}

TEST_CASE("an independent solve at a located critical point has a singular tangent", "[critical-point]") {
  const Located r = critical_points(55, true);
  REQUIRE(!r.events.empty());
  for (const auto& e : r.events) {
    // Re-solve from the undeformed state straight to the located load factor, on many small
    // increments and with no refinement, then take the lowest eigenvalues of K_ff there.
    BoundaryConditions bc = r.scene.bc;
    for (auto& p : bc.prescribed) p.value *= e.load_factor;
    PathOptions o = r.path;
    o.increments = 400;
    o.refine_critical_points = false;
    const PathResult p = solve_path(r.scene.model, bc, o);
    REQUIRE(p.summary.ok());
    Eigen::VectorXd vals;
    lowest_eigenpairs(r.scene.model, p.free_dofs, p.states.back().u, 2, &vals, nullptr);
    // The lowest eigenvalue vanishes there relative to the next one.
    INFO("located at t = " << e.load_factor << ", eigenvalues " << vals.transpose());
    CHECK(std::abs(vals[0]) < 1e-6 * std::abs(vals[1]));
  }
}

TEST_CASE("load control: the located limit points are the extremes of the load factor", "[critical-point][m1]") {
  // MERLIN's Miura 5x5 pop-through under a point load (MGDCM): the lowest eigenvalue crosses
  // zero at the limit point (lambda_max = 2.3118, MERLIN) and again at the snap-back's lower
  // limit point. At a limit point the load factor is extremal along the path, so each located
  // point must lie beyond both increments that bracket it, and not far beyond.
  PluginLoader loader;
  Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/merlin-miura5x5.yaml",
                             {"analysis.stability=true"}, loader);
  SceneBuilder sb(loader, w.scene);
  const SceneInstance sc = sb.build({}, {});
  const PathResult p = solve_path(sc.model, sc.bc, w.path);
  REQUIRE(p.summary.ok());
  std::vector<PathEvent> cps;
  for (const auto& e : p.events)
    if (e.kind == "critical-point") cps.push_back(e);
  REQUIRE(cps.size() == 2);
  for (const auto& e : cps) {
    INFO(e.message);
    CHECK(e.refined);
    CHECK(std::abs(e.eigenvalue_at) < 1e-9);
  }
  auto bracket = [&](const PathEvent& e) {
    REQUIRE(e.step >= 1);
    REQUIRE(e.step < static_cast<int>(p.states.size()));
    return std::make_pair(p.states[e.step - 1].load_factor, p.states[e.step].load_factor);
  };
  const auto [a0, b0] = bracket(cps[0]);  // upper limit point: a local maximum of lambda
  CHECK(cps[0].load_factor >= std::max(a0, b0) - 1e-12);
  CHECK(cps[0].load_factor <= std::max(a0, b0) + 1e-4);
  CHECK(cps[0].load_factor == Approx(2.3118).epsilon(1e-4));  // MERLIN's lambda_max
  const auto [a1, b1] = bracket(cps[1]);                      // lower limit point: a local minimum
  CHECK(cps[1].load_factor <= std::min(a1, b1) + 1e-12);
  CHECK(cps[1].load_factor >= std::min(a1, b1) - 1e-2);
}
