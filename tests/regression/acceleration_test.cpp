// Fewer factorizations (docs/solver.md): analysis.newton.acceleration / analysis.load.acceleration are
// declared options, off by default; on, the path equals the full-Newton path within the Newton
// tolerance with fewer factorizations.
#include <catch2/catch.hpp>

#include "path/solver.h"

#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

// workflows/miura10x10-shape.yaml's analysis on a 5 x 5 sheet (node (i, j) has id 11 i + j): the
// scaling benchmark's path at n = 5.
Workflow five_by_five(PluginLoader& loader, std::vector<std::string> more = {}) {
  std::vector<std::string> s = {"pattern.params.x_divs=5", "pattern.params.y_divs=5",
                                "supports.0.nodes=[0]",    "supports.1.nodes=[2, 4, 6, 8, 10]",
                                "supports.2.nodes=[110]",  "supports.3.nodes=[112, 114, 116, 118, 120]"};
  s.insert(s.end(), more.begin(), more.end());
  return load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/miura10x10-shape.yaml", s, loader);
}

}  // namespace

TEST_CASE("acceleration keys: declared, off by default, checked", "[newton][acceleration]") {
  PluginLoader loader;
  const Workflow plain = five_by_five(loader);
  CHECK(!plain.path.newton.acceleration.predicted_stop);
  CHECK(plain.path.newton.acceleration.reuse_below == 0);
  CHECK(!plain.path.newton.acceleration.secant_predictor);
  CHECK(!plain.path.load.acceleration.predicted_stop);
  const Workflow fast = five_by_five(
      loader, {"analysis.newton.acceleration.predicted_stop=true", "analysis.newton.acceleration.reuse_below=0.01",
               "analysis.newton.acceleration.secant_predictor=true", "analysis.load.acceleration.reuse_below=0.02"});
  CHECK(fast.path.newton.acceleration.predicted_stop);
  CHECK(fast.path.newton.acceleration.reuse_below == 0.01);
  CHECK(fast.path.newton.acceleration.secant_predictor);
  CHECK(fast.path.load.acceleration.reuse_below == 0.02);
  CHECK_THROWS_WITH(five_by_five(loader, {"analysis.newton.acceleration.reuse_below=1"}),
                    Catch::Contains("analysis.newton.acceleration.reuse_below"));
}

TEST_CASE("accelerated Newton follows the full-Newton path within the tolerance, with fewer factorizations",
          "[newton][acceleration]") {
  PluginLoader loader;
  const Workflow w = five_by_five(loader);
  SceneBuilder sb(loader, w.scene);
  const SceneInstance scene = sb.build();
  const PathResult full = solve_path(scene.model, scene.bc, w.path);
  REQUIRE(full.summary.ok());
  double umax = 0;
  for (const auto& st : full.states) umax = std::max(umax, st.u.lpNorm<Eigen::Infinity>());
  REQUIRE(umax > 0.5);  // the centre goes down by 1
  struct Case {
    const char* name;
    NewtonAcceleration acc;
  };
  std::vector<Case> cases(4);
  cases[0] = {"predicted stop", {}};
  cases[0].acc.predicted_stop = true;
  cases[1] = {"reuse below 1e-2", {}};
  cases[1].acc.reuse_below = 1e-2;
  cases[2] = {"secant predictor", {}};
  cases[2].acc.secant_predictor = true;
  cases[3] = {"all three", {}};
  cases[3].acc = {true, 1e-2, true};
  for (const auto& c : cases) {
    PathOptions po = w.path;
    po.newton.acceleration = c.acc;
    const PathResult fast = solve_path(scene.model, scene.bc, po);
    INFO(c.name << ": " << fast.summary.message);
    REQUIRE(fast.summary.ok());
    REQUIRE(fast.states.size() == full.states.size());  // displacement control: the same grid
    double du = 0;
    for (size_t k = 0; k < full.states.size(); ++k)
      du = std::max(du, (fast.states[k].u - full.states[k].u).lpNorm<Eigen::Infinity>());
    INFO("factorizations " << fast.timings.factorizations << " against " << full.timings.factorizations
                           << "; state difference " << du / umax);
    // Both converged to correction_tolerance (1e-9) of the length scale: equal to 1e-7 of |u|.
    CHECK(du <= 1e-7 * umax);
    // Each alone never costs more; all three together took 40 against 38 here (the secant start
    // and chord steps interfere: docs/solver.md), so only their equality to full Newton is asserted.
    if (c.acc.predicted_stop + (c.acc.reuse_below > 0) + c.acc.secant_predictor == 1)
      CHECK(fast.timings.factorizations <= full.timings.factorizations);
    if (c.acc.reuse_below > 0 && !c.acc.secant_predictor)
      CHECK(fast.timings.factorizations < full.timings.factorizations);
  }
}
