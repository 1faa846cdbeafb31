// Real sheets at real size (docs/performance.md), checked on MERLIN's folding path (workflows/merlin-folding.yaml,
// 5 x 5 cells, MGDCM; past the load limit the tangent is indefinite) and on its pop-through
// (merlin-miura5x5.yaml): the default tolerances converge at the residual's round-off floor,
// stability labels by the inertia agree with the eigenvalue labels,
// and MUMPS' LDL' follows the path of the default solver.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "linalg/linear_solver.h"
#include "path/solver.h"

#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

PathResult run(const std::string& workflow, const std::vector<std::string>& sets) {
  PluginLoader loader;
  Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + workflow, sets, loader);
  SceneBuilder sb(loader, w.scene);
  const SceneInstance sc = sb.build({}, {});
  PathResult p = solve_path(sc.model, sc.bc, w.path);
  INFO(p.summary.message);
  REQUIRE(p.summary.ok());
  return p;
}

// Largest difference of the states of two paths with the same increments: of u relative to
// max|u|, and of the load factor.
struct Difference {
  double u = 0, load_factor = 0;
};
Difference difference(const PathResult& a, const PathResult& b) {
  REQUIRE(a.states.size() == b.states.size());
  Difference d;
  double umax = 0;
  for (size_t k = 0; k < a.states.size(); ++k) {
    d.u = std::max(d.u, (a.states[k].u - b.states[k].u).lpNorm<Eigen::Infinity>());
    umax = std::max(umax, b.states[k].u.lpNorm<Eigen::Infinity>());
    d.load_factor = std::max(d.load_factor, std::abs(a.states[k].load_factor - b.states[k].load_factor));
  }
  d.u /= std::max(umax, 1e-300);
  return d;
}

// The folding path converged to MERLIN's |du| <= 1e-6 relative to the structure size only,
// the residual tested loosely: the reference the default tolerances are checked against.
const std::vector<std::string> kCorrectionOnly = {"analysis.load.correction_tolerance=1e-9",
                                                  "analysis.load.residual_tolerance=1e-3"};

}  // namespace

TEST_CASE("folding path: the default tolerances converge, also where round-off exceeds them", "[folding][tolerance]") {
  // With bars 1000 times stiffer (E0 = 1e9) the residual of the folding path stagnates at
  // about 1e-5 (eps * max|K_ii| * max|x| * sqrt(dofs)), far above 1e-8 of the load: the default
  // residual tolerance alone could never be met. Converged at the round-off floor, the states
  // agree with those converged on the correction alone.
  for (const char* E0 : {"1.0e6", "1.0e9"}) {
    INFO("E0 = " << E0);
    const std::string bar = std::string("materials.bar.E0=") + E0;
    const PathResult p = run("merlin-folding.yaml", {bar});
    CHECK(p.states.size() == 21);
    std::vector<std::string> reference = kCorrectionOnly;
    reference.push_back(bar);
    const Difference d = difference(p, run("merlin-folding.yaml", reference));
    CHECK(d.u < 1e-7);
    CHECK(d.load_factor < 1e-7);
  }
}

TEST_CASE("pop-through: stability labels by the inertia agree with the eigenvalue labels", "[folding][inertia]") {
  // MGDCM through two limit points: stable, unstable past the first, stable again past the
  // second. Labels and located critical points must not depend on how the labels are computed.
  const PathResult ev = run("merlin-miura5x5.yaml", {"analysis.stability=true", "analysis.labels=eigenvalues"});
  const PathResult in = run("merlin-miura5x5.yaml", {"analysis.stability=true", "analysis.labels=inertia"});
  REQUIRE(in.states.size() == ev.states.size());
  int unstable = 0, with_values = 0;
  for (size_t k = 0; k < ev.states.size(); ++k) {
    INFO("state " << k);
    CHECK(in.states[k].stable == ev.states[k].stable);
    unstable += !ev.states[k].stable;
    CHECK(in.states[k].negative_eigenvalues >= 0);
    CHECK((in.states[k].negative_eigenvalues == 0) == (ev.states[k].lowest_eigenvalues[0] > 0));
    with_values += !in.states[k].lowest_eigenvalues.empty();
  }
  CHECK(unstable > 10);
  // Eigenvalues only at the ends of the two located critical points (and the re-solves there).
  CHECK(with_values == 4);
  CHECK(difference(in, ev).u == 0);
  std::vector<const PathEvent*> a, b;
  for (const auto& e : ev.events)
    if (e.kind == "critical-point") a.push_back(&e);
  for (const auto& e : in.events)
    if (e.kind == "critical-point") b.push_back(&e);
  REQUIRE(a.size() == 2);
  REQUIRE(b.size() == 2);
  for (size_t k = 0; k < a.size(); ++k) {
    CHECK(b[k]->step == a[k]->step);
    CHECK(b[k]->load_factor == Approx(a[k]->load_factor).epsilon(1e-9));
  }
  // A label costs no factorization of its own where the tangent is positive definite, and at
  // most one (the shifted LLT of the tolerance band) where it has negative pivots.
  int negative = 0;
  for (const auto& s : in.states) negative += s.negative_eigenvalues > 0;
  INFO(negative << " states with negative pivots, " << in.timings.label_factorizations << " label factorizations");
  CHECK(in.timings.label_factorizations <= negative);
}

TEST_CASE("folding path: MUMPS' LDL' follows the default solver's path", "[folding][mumps]") {
  if (!mumps_available()) return;
  const PathResult ref = run("merlin-folding.yaml", {});
  const PathResult m = run("merlin-folding.yaml", {"analysis.linear_solver=mumps"});
  CHECK(m.timings.linear_solver == "mumps-ldlt");
  const Difference d = difference(m, ref);
  CHECK(d.u < 1e-7);
  CHECK(d.load_factor < 1e-7);
}
