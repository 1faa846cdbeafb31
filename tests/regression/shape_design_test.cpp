// Node-coordinate design at scale (docs/performance.md): design[].nodes declares one variable per node (or
// per mirror orbit), and the adjoint gradient of such a many-variable design, started from the
// path's own factorization, equals central differences. workflows/miura10x10-shape.yaml on a
// 3 x 3 sheet so the test stays fast (bench/shape_at_scale.cpp measures the 10 x 10 one).
#include <catch2/catch.hpp>

#include <set>

#include "design/adjoint.h"
#include "design/design.h"

#include "support/design_fd.h"
#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

// The workflow on a 3 x 3 sheet (node (i, j) has id 7 i + j): its supports moved to that size.
std::vector<std::string> small_sheet(std::vector<std::string> more) {
  std::vector<std::string> s = {"pattern.params.x_divs=3",
                                "pattern.params.y_divs=3",
                                "supports.0.nodes=[0]",
                                "supports.1.nodes=[2, 4, 6]",
                                "supports.2.nodes=[42]",
                                "supports.3.nodes=[44, 46, 48]",
                                "analysis.newton.residual_tolerance=1e-13",
                                "analysis.newton.correction_tolerance=1e-13"};
  s.insert(s.end(), more.begin(), more.end());
  return s;
}

Workflow load(PluginLoader& loader, const std::vector<std::string>& sets) {
  return load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/miura10x10-shape.yaml", sets, loader);
}

}  // namespace

TEST_CASE("design nodes: one z variable per interior node, or per mirror orbit", "[design][nodes]") {
  PluginLoader loader;
  const Workflow w = load(loader, small_sheet({}));
  // The 5 x 5 interior nodes of the 7 x 7 grid, each its own variable, bounds z -/+ 0.5.
  REQUIRE(w.design.size() == 25);
  SceneBuilder sb(loader, w.scene);
  const Pattern pat = sb.pattern();
  std::set<int> nodes;
  for (const auto& v : w.design) {
    REQUIRE(v.coordinates.size() == 1);
    const CoordinateLink& l = v.coordinates[0];
    CHECK(l.component == 2);
    const int i = l.node / 7, j = l.node % 7;
    CHECK((i >= 1 && i <= 5 && j >= 1 && j <= 5));
    CHECK(v.initial == pat.nodes(l.node, 2));
    CHECK(v.upper - v.initial == Approx(0.5));
    CHECK(v.initial - v.lower == Approx(0.5));
    nodes.insert(l.node);
  }
  CHECK(nodes.size() == 25);
  // Mirrored about the mid-plane x = c: pairs (2 columns each) and the middle column: 15 variables.
  const Workflow m = load(loader, small_sheet({"design.0.mirror=[x]"}));
  REQUIRE(m.design.size() == 15);
  size_t links = 0;
  for (const auto& v : m.design) {
    links += v.coordinates.size();
    for (const auto& l : v.coordinates) CHECK(pat.nodes(l.node, 2) == Approx(v.initial).margin(1e-12));
  }
  CHECK(links == 25);
}

TEST_CASE(
    "design nodes: a mirror along the designed component or without images, no bounds, a second claim "
    "are refused",
    "[design][nodes]") {
  PluginLoader loader;
  CHECK_THROWS_WITH(load(loader, small_sheet({"design.0.mirror=[z]"})), Catch::Contains("design[0].mirror[0]"));
  // The Miura zigzag is not symmetric about its mid-plane normal to y.
  CHECK_THROWS_WITH(load(loader, small_sheet({"design.0.mirror=[x, y]"})), Catch::Contains("no mirror image"));
  CHECK_THROWS_WITH(load(loader, small_sheet({"design.0.move=-1"})), Catch::Contains("move must be positive"));
  CHECK_THROWS_WITH(load(loader, small_sheet({"design.0.lower=0"})), Catch::Contains("by move"));
  CHECK_THROWS_WITH(load(loader, small_sheet({"design=[{nodes: interior, component: z, move: 0.5}, "
                                              "{node: 8, component: z, lower: -1, upper: 2}]"})),
                    Catch::Contains("already a design variable"));
}

TEST_CASE("adjoint vs FD: every interior z of a Miura sheet, stored energy and a barrier-shaped objective",
          "[adjoint][fd][nodes]") {
  PluginLoader loader;
  const Workflow w = load(loader, small_sheet({}));
  SceneBuilder sb(loader, w.scene);
  Eigen::VectorXd p(w.design.size());
  // Off the pattern's Miura positions so that no derivative vanishes by symmetry.
  for (size_t k = 0; k < w.design.size(); ++k) p[k] = w.design[k].initial + 0.03 * std::sin(1.0 + 2.3 * k);
  auto stored = [&](long state) {
    ParamSet ps;
    ps.set("state", state);
    return std::shared_ptr<const Objective>(loader.make_objective("stored-energy", ps));
  };
  // E(state 2) - E(end): the energy-barrier objective's two adjoint terms (peak, valley).
  const std::vector<std::vector<WeightedObjective>> cases = {
      {{"E", 1.0, stored(-1), ""}}, {{"peak", 1.0, stored(2), ""}, {"end", -1.0, stored(-1), ""}}};
  for (const auto& obj : cases) {
    const DesignEvaluation ev = evaluate_design(sb, w.design, obj, w.path, p, true);
    REQUIRE(ev.ok);
    REQUIRE(ev.gradient.size() == 25);
    CHECK(!ev.path.factorization);  // evaluate_design does not let the path's solver escape
    const std::vector<int> some = {0, 7, 12, 24};
    std::vector<DesignVariable> vars;
    Eigen::VectorXd q(some.size()), h(some.size());
    for (size_t k = 0; k < some.size(); ++k) {
      q[k] = p[some[k]];
      h[k] = 1e-6;
    }
    // Central differences on a few components (the others held at p).
    Eigen::VectorXd fd(some.size());
    for (size_t k = 0; k < some.size(); ++k) {
      Eigen::VectorXd a = p, b = p;
      a[some[k]] += h[k];
      b[some[k]] -= h[k];
      const auto ea = evaluate_design(sb, w.design, obj, w.path, a, false);
      const auto eb = evaluate_design(sb, w.design, obj, w.path, b, false);
      REQUIRE((ea.ok && eb.ok));
      fd[k] = (ea.objective - eb.objective) / (2 * h[k]);
    }
    Eigen::VectorXd adj(some.size());
    for (size_t k = 0; k < some.size(); ++k) adj[k] = ev.gradient[some[k]];
    INFO("adjoint " << adj.transpose() << "\nfd      " << fd.transpose());
    CHECK(fd.norm() > 0);
    CHECK((adj - fd).norm() <= 1e-6 * fd.norm());
  }
}

TEST_CASE("adjoint from the path's factorization equals the adjoint from a fresh one", "[adjoint][nodes]") {
  PluginLoader loader;
  const Workflow w = load(loader, small_sheet({"objective=reaction-at-end"}));
  SceneBuilder sb(loader, w.scene);
  const SceneInstance scene = sb.build();
  PathOptions po = w.path;
  po.keep_factorization = true;
  const PathResult kept = solve_path(scene.model, scene.bc, po);
  REQUIRE(kept.summary.ok());
  REQUIRE(kept.factorization);
  PathResult plain = kept;
  plain.factorization.reset();
  const auto objective = loader.make_objective("reaction-at-end", ParamSet());
  // reaction-at-end depends on the free displacements: lambda is not round-off here.
  const ObjectiveValue v = objective->evaluate(ObjectiveContext{scene.model, scene.bc, kept}, true);
  AdjointSolver from_path(scene.model, kept);
  const AdjointResult a = from_path.gradient(v);
  const AdjointResult b = adjoint_gradient(scene.model, plain, v);
  REQUIRE((a.ok && b.ok));
  CHECK(from_path.stats().reused == 1);
  CHECK(from_path.stats().factorizations == 0);
  CHECK((a.dJ_dX0 - b.dJ_dX0).norm() <= 1e-9 * b.dJ_dX0.norm());
}
