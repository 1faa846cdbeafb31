// oristudio_bench_shape: node-coordinate shape design at scale (issue 11).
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
// Timings are the minimum over the repeats (wall clock; the machine is shared).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <oristudio/adjoint.h>
#include <oristudio/design.h>
#include <oristudio/plugin_loader.h>

#include "miura_sheet.h"

using namespace oristudio;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr, "%s\nusage: oristudio_bench_shape [--n 10] [--repeat 5] [--increments 5]\n", why);
  std::exit(2);
}

struct Split {
  double forward = 1e300, gradient = 1e300, partials = 1e300, adjoint = 1e300, geometry = 1e300;
  double newton = 1e300;  // one Newton iteration of the forward path
  int iterations = 0;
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
  std::printf("design: z of every interior node, %zu variables; minimum of %d runs (wall seconds)\n\n", vars.size(),
              repeat);
  std::printf("%-32s %6s %7s %10s %10s %10s %10s %10s %10s %8s\n", "objective", "free", "Newton", "forward ms",
              "iter ms", "grad ms", "partial ms", "adjoint ms", "dX0/dp ms", "grad/it");
  for (const auto& [label, objectives] : cases) {
    Split s;
    int free = 0;
    for (int r = 0; r < repeat; ++r) {
      auto t0 = Clock::now();
      const DesignEvaluation f = evaluate_design(builder, vars, objectives, po, p, false);
      keep_min(s.forward, since(t0));
      t0 = Clock::now();
      const DesignEvaluation g = evaluate_design(builder, vars, objectives, po, p, true);
      keep_min(s.gradient, since(t0) - s.forward);
      if (!f.ok || !g.ok) {
        std::fprintf(stderr, "%s: %s\n", label.c_str(), (f.ok ? g : f).message.c_str());
        return 3;
      }
      s.iterations = g.path.timings.newton_iterations;
      free = g.path.timings.free_dofs;
      keep_min(s.newton, g.path.timings.total_seconds / std::max(1, s.iterations));
      // The same gradient piece by piece.
      ObjectiveContext ctx{g.scene.model, g.scene.bc, g.path};
      double partials = 0, adjoint = 0;
      for (const auto& wo : objectives) {
        t0 = Clock::now();
        const ObjectiveValue v = wo.objective->evaluate(ctx, true);
        partials += since(t0);
        t0 = Clock::now();
        const AdjointResult a = adjoint_gradient(ctx, v);
        adjoint += since(t0);
        if (!a.ok) return 3;
      }
      keep_min(s.partials, partials);
      keep_min(s.adjoint, adjoint);
      t0 = Clock::now();
      const Eigen::MatrixXd J = geometry_jacobian(builder, vars, p, nullptr);
      keep_min(s.geometry, since(t0));
    }
    std::printf("%-32s %6d %7d %10.2f %10.3f %10.3f %10.3f %10.3f %10.3f %8.2f\n", label.c_str(), free, s.iterations,
                1e3 * s.forward, 1e3 * s.newton, 1e3 * s.gradient, 1e3 * s.partials, 1e3 * s.adjoint,
                1e3 * s.geometry, s.gradient / s.newton);
  }
  std::printf(
      "\n(forward = one analysis of the design: scene + path; iter = the path's time per Newton iteration;\n"
      " grad = evaluate_design with the gradient minus without; partial = the objectives' dJ/du, dJ/dX0;\n"
      " adjoint = adjoint_gradient (the solves and lambda^T dR/dX0); dX0/dp = geometry_jacobian.)\n");
  return 0;
}
