// Displacement control at a fold of the path, on two Miura-unit scenes that used to go wrong
// (tests/data/workflows/miura-unit-fold-*.yaml): Newton escaping to a distant high-energy state
// must not be accepted when a lower state lies downhill, and step cutting must not creep towards
// the fold for ever.
#include <catch2/catch.hpp>

#include <algorithm>

#include "path/solver.h"

#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

PathResult run(const std::string& name) {
  PluginLoader loader;
  Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/tests/data/workflows/" + name, {}, loader);
  SceneBuilder sb(loader, w.scene);
  const SceneInstance sc = sb.build({}, {});
  return solve_path(sc.model, sc.bc, w.path);
}

}  // namespace

TEST_CASE("at a fold the path leaves downhill instead of jumping to a distant high state", "[fold]") {
  const PathResult p = run("miura-unit-fold-jump.yaml");
  INFO(p.summary.message);
  REQUIRE(p.summary.ok());
  // The profile stays at the unit's energy level (it used to reach 120 at the fold and 1452 at
  // the end); the snap at the fold is one recorded drop.
  double peak = 0;
  for (const auto& s : p.states) peak = std::max(peak, s.energy.total());
  CHECK(peak < 10);
  CHECK(p.states.back().energy.total() == Approx(2.681).epsilon(1e-3));
  int drops = 0;
  for (const auto& e : p.events)
    if (e.kind == "branch-switch") {
      INFO(e.message);
      CHECK(e.energy_after < e.energy_before);
      drops += 1;
    }
  CHECK(drops >= 1);
}

TEST_CASE("step cutting at a fold ends: the smallest step is bounded and the path snaps", "[fold]") {
  const PathResult p = run("miura-unit-fold-creep.yaml");
  INFO(p.summary.message);
  REQUIRE(p.summary.ok());
  CHECK(p.states.back().load_factor == Approx(1.0));
  // Sub-steps are bounded (50 per increment at most, here far fewer)
  CHECK(p.states.size() < 200);
  int switches = 0;
  for (const auto& e : p.events) switches += e.kind == "branch-switch";
  CHECK(switches >= 1);
}
