// oristudio_bench_shape: node-coordinate shape design at scale (docs/performance.md,
// "Shape design at scale").
//
// A Miura sheet of n x n cells (the scaling benchmark's scene, bench/miura_sheet.h: centre node
// pushed down by 1 in 5 increments) designed over the z of every interior node ((2n - 1)^2
// variables, 361 at n = 10). For the stored energy at the end of the path and for a
// barrier-shaped objective E(peak state) - E(last state) (the energy-barrier objective's two
// adjoint terms), prints the time of one analysis, of one Newton iteration and of one design
// gradient by the adjoint, split into the objective's partial derivatives, the adjoint solves with
// lambda^T dR/dX0, and d(X0)/dp. The goal: one gradient <= 1.5 Newton iterations.
//
//   oristudio_bench_shape [--n 10] [--repeat 5] [--increments 5]
//
// Timings are process CPU times, the minimum over the repeats (the machine is shared).
#include <algorithm>
#include <map>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "design/adjoint.h"
#include "design/design.h"
#include <oristudio/plugin_loader.h>

#include "miura_sheet.h"

using namespace oristudio;

namespace {

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr, "%s\nusage: oristudio_bench_shape [--n 10] [--repeat 5] [--increments 5]\n", why);
  std::exit(2);
}

// Process CPU seconds of f() (the machine is shared: wall time counts the other processes too).
template <class F>
double cpu(F&& f) {
  const double c0 = bench::cpu_seconds();
  f();
  return bench::cpu_seconds() - c0;
}

struct Split {
  double build = 1e300, path = 1e300, newton = 1e300;       // scene, path, one Newton iteration
  double partials = 1e300, adjoint = 1e300, chain = 1e300;  // the gradient's parts
  double fresh = 1e300, matrix = 1e300;                     // the same without the path's factorization
  AdjointStats stats;
  int iterations = 0, free = 0;
  double gradient() const { return partials + adjoint + chain; }
};

void keep_min(double& a, double b) { a = std::min(a, b); }

}  // namespace

int main(int argc, char** argv) {
  int n = 10, repeat = 5, increments = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (i + 1 >= argc) usage(("missing value after " + s).c_str());
    const int v = std::atoi(argv[++i]);
    if (v < 1) usage((s + ": expected an integer >= 1").c_str());
    if (s == "--n")
      n = v;
    else if (s == "--repeat")
      repeat = v;
    else if (s == "--increments")
      increments = v;
    else
      usage(("unknown argument " + s).c_str());
  }
  PluginLoader loader;
  SceneBuilder builder(loader, bench::pushed_sheet(n, 1.0));
  const Pattern pattern = builder.pattern();
  std::vector<DesignVariable> vars;
  for (int i = 1; i < 2 * n; ++i)
    for (int j = 1; j < 2 * n; ++j) {
      DesignVariable v;
      const int node = bench::miura_node(n, i, j);
      v.coordinates = {{node, 2, 1.0}};
      v.name = "node" + std::to_string(node) + ".z";
      v.initial = pattern.nodes(node, 2);
      v.lower = v.initial - 0.5;
      v.upper = v.initial + 0.5;
      vars.push_back(v);
    }
  Eigen::VectorXd p(vars.size());
  for (size_t k = 0; k < vars.size(); ++k) p[k] = vars[k].initial;
  PathOptions po;
  po.increments = increments;
  po.stability = false;
  po.stable_tracking = false;

  auto stored = [&](long state) {
    ParamSet ps;
    ps.set("state", state);
    return std::shared_ptr<const Objective>(loader.make_objective("stored-energy", ps));
  };
  const std::vector<std::pair<std::string, std::vector<WeightedObjective>>> cases = {
      {"stored energy (end)", {{"E", 1.0, stored(-1), ""}}},
      {"barrier-shaped E(k/2) - E(end)", {{"Epeak", 1.0, stored(increments / 2), ""}, {"Eend", -1.0, stored(-1), ""}}},
  };
  std::printf("OriStudio shape design at scale: Miura %dx%d, centre pushed down by 1 in %d increments\n", n, n,
              increments);
  std::printf("design: z of every interior node, %zu variables; minimum of %d runs (process CPU time)\n\n", vars.size(),
              repeat);
  std::printf("%-32s %5s %6s %8s %8s %8s | %8s %8s %8s %8s %7s | %8s %8s\n", "objective", "free", "Newton", "scene",
              "path", "iter", "grad", "partial", "adjoint", "dJ/dp", "grad/it", "fresh", "dX0/dp");
  for (const auto& c : cases) {
    // Named copies, not structured bindings: lambdas below capture them (C++17, clang 14).
    const auto& label = c.first;
    const auto& objectives = c.second;
    Split s;
    for (int r = 0; r < repeat; ++r) {
      std::map<std::string, double> over;
      std::vector<CoordinateAssignment> coords;
      design_to_scene(vars, p, &over, &coords);
      SceneInstance scene;
      keep_min(s.build, cpu([&] { scene = builder.build(over, coords); }));
      PathOptions kept = po;
      kept.keep_factorization = true;
      PathResult path;
      const double t_path = cpu([&] { path = solve_path(scene.model, scene.bc, kept); });
      if (!path.summary.ok()) {
        std::fprintf(stderr, "%s: %s\n", label.c_str(), path.summary.message.c_str());
        return 3;
      }
      keep_min(s.path, t_path);
      s.iterations = path.timings.newton_iterations;
      s.free = path.timings.free_dofs;
      keep_min(s.newton, t_path / std::max(1, s.iterations));
      const ObjectiveContext ctx{scene.model, scene.bc, path};
      std::vector<ObjectiveValue> values;
      keep_min(s.partials, cpu([&] {
                 for (const auto& wo : objectives) values.push_back(wo.objective->evaluate(ctx, true));
               }));
      // As evaluate_design does: all objectives' terms in one adjoint.
      ObjectiveValue all;
      Eigen::VectorXd dJdX;
      AdjointSolver adjoint(scene.model, path);
      keep_min(s.adjoint, cpu([&] {
                 for (size_t k = 0; k < values.size(); ++k) add_weighted_terms(values[k], objectives[k].weight, &all);
                 dJdX = adjoint.gradient(all).dJ_dX0;
               }));
      s.stats = adjoint.stats();
      bool numerical = false;
      Eigen::VectorXd g;
      keep_min(s.chain, cpu([&] { g = design_gradient(builder, vars, p, scene, dJdX, &numerical); }));
      // Without the path's factorization (a new pattern, analysis and factorization per design).
      PathResult plain = path;
      plain.factorization.reset();
      keep_min(s.fresh, cpu([&] {
                 AdjointSolver fresh(scene.model, plain);
                 fresh.gradient(all);
               }));
      keep_min(s.matrix, cpu([&] { geometry_jacobian(builder, vars, p, nullptr).transpose() * dJdX; }));
    }
    std::printf("%-32s %5d %6d %8.2f %8.2f %8.3f | %8.3f %8.3f %8.3f %8.3f %7.2f | %8.3f %8.3f\n", label.c_str(),
                s.free, s.iterations, 1e3 * s.build, 1e3 * s.path, 1e3 * s.newton, 1e3 * s.gradient(), 1e3 * s.partials,
                1e3 * s.adjoint, 1e3 * s.chain, s.gradient() / s.newton, 1e3 * s.fresh, 1e3 * s.matrix);
    std::printf("%-32s adjoint: %d solves, %d with the path's factorization (%d refinement steps), %d factorizations\n",
                "", s.stats.solves, s.stats.reused, s.stats.refinement_steps, s.stats.factorizations);
  }
  std::printf(
      "\n(process CPU ms, minimum of the runs. scene = its build; path = the analysis; iter = path / Newton\n"
      " iterations; grad = partial (the objectives' dJ/du, dJ/dX0) + adjoint (AdjointSolver from the path's\n"
      " factorization: the solves and lambda^T dR/dX0) + dJ/dp (design_gradient); grad/it = gradient / iteration,\n"
      " goal <= 1.5. fresh = the adjoint without the path's factorization; dX0/dp = the dense\n"
      " geometry_jacobian route to dJ/dp.)\n");
  return 0;
}
