// oristudio_bench_scaling: how the solver's time grows with the size of the model.
//
// Builds Miura-ori sheets of n x n unit cells in code (pattern "miura" with the materials and
// the support layout of workflows/merlin-miura5x5.yaml, generalized to any n: node (0,0) fixed,
// the even nodes of the edge x = 0 held in x and z, node (2n,0) in y and z, the even nodes of
// the edge x = 2n in z), pushes the centre node down under displacement control and prints, per
// n: nodes, dofs, increments, Newton iterations, time per Newton iteration, the shares of
// assembly and factorization, and the total time; then fits time ~ dofs^p on log-log axes.
//
//   oristudio_bench_scaling [--short] [--n 5,10,20] [--solver auto|dense|simplicial|cholmod]
//                           [--threads N] [--increments 5] [--displacement 1.0] [--stability]
//
// --short runs n = 5, 10 only (for CI). Plugins come from the build tree (or
// $ORISTUDIO_PLUGIN_PATH), like the CLI's.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "linalg/linear_solver.h"
#include <oristudio/plugin_loader.h>
#include "model/scene.h"
#include "path/solver.h"

#include "bench_cli.h"
#include "miura_sheet.h"

using namespace oristudio;

namespace {

struct Args {
  std::vector<int> sizes = {5, 10, 20, 40, 80};
  LinearSolverKind solver = LinearSolverKind::Auto;
  int threads = 0;
  int increments = 5;
  double displacement = 1.0;
  bool stability = false;
};

Args parse(int argc, char** argv) {
  Args a;
  CLI::App app("How the solver's time grows with the size of the model", "oristudio_bench_scaling");
  bool short_run = false;
  app.add_flag("--short", short_run, "n = 5, 10 only (for CI)");
  bench::add_sizes(app, &a.sizes);
  bench::add_solver(app, &a.solver);
  app.add_option("--threads", a.threads, "element-loop threads (0: auto)")->check(CLI::NonNegativeNumber);
  app.add_option("--increments", a.increments, "increments")->check(CLI::PositiveNumber);
  app.add_option("--displacement", a.displacement, "the centre node's downward displacement");
  app.add_flag("--stability", a.stability, "label the stability of every converged state");
  bench::parse(app, argc, argv);
  if (short_run) a.sizes = {5, 10};
  return a;
}

struct Row {
  int n = 0, nodes = 0, dofs = 0, free = 0;
  long nnz = 0;
  int increments = 0, iterations = 0;
  PathTimings t;
  double build_seconds = 0;
  bool ok = false;
  std::string message;
};

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  std::printf(
      "OriStudio scaling benchmark: Miura n x n, centre node pushed down by %g in %d increments, stability %s\n",
      args.displacement, args.increments, args.stability ? "on" : "off");
  std::printf("linear solver: %s (CHOLMOD %s), element-loop threads: %s, hardware threads: %u\n\n",
              to_string(args.solver), cholmod_available() ? "available" : "not built",
              args.threads == 0 ? "auto" : std::to_string(args.threads).c_str(), std::thread::hardware_concurrency());
  std::printf("%4s %7s %7s %7s %9s %5s %6s %12s %6s %6s %6s %9s  %-22s %s\n", "n", "nodes", "DOFs", "free", "nnz(Kff)",
              "incr", "Newton", "ms/iteration", "asm%", "fact%", "solve%", "total s", "factorization", "threads");
  std::fflush(stdout);
  PluginLoader loader;
  std::vector<Row> rows;
  for (int n : args.sizes) {
    Row r;
    r.n = n;
    const auto t0 = std::chrono::steady_clock::now();
    SceneInstance scene;
    try {
      SceneBuilder builder(loader, bench::pushed_sheet(n, args.displacement));
      scene = builder.build();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "n = %d: cannot build the scene: %s\n", n, e.what());
      return 1;
    }
    r.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.nodes = scene.model.num_nodes();
    r.dofs = scene.model.num_dofs();
    r.free = static_cast<int>(scene.bc.free_dofs(r.dofs).size());
    if (args.solver == LinearSolverKind::DenseLDLT && r.free > 6000) {
      std::printf("%4d %7d %7d %7d   (dense factorization skipped above 6000 free dofs: n^2 memory, n^3 time)\n", n,
                  r.nodes, r.dofs, r.free);
      std::fflush(stdout);
      continue;
    }
    PathOptions po;
    po.increments = args.increments;
    po.stability = args.stability;
    po.stable_tracking = false;
    po.linear_solver = args.solver;
    po.threads = args.threads;
    const PathResult res = solve_path(scene.model, scene.bc, po);
    r.ok = res.summary.ok();
    r.message = res.summary.message;
    r.increments = static_cast<int>(res.states.size()) - 1;
    r.iterations = res.summary.iterations;
    r.t = res.timings;
    r.nnz = r.t.tangent_nonzeros;
    const double T = std::max(r.t.total_seconds, 1e-12);
    std::printf("%4d %7d %7d %7d %9ld %5d %6d %12.3f %6.1f %6.1f %6.1f %9.3f  %-22s %d%s\n", n, r.nodes, r.dofs, r.free,
                r.nnz, r.increments, r.iterations, 1e3 * T / std::max(1, r.iterations), 100 * r.t.assembly_seconds / T,
                100 * (r.t.analysis_seconds + r.t.factorization_seconds) / T, 100 * r.t.solve_seconds / T, T,
                r.t.linear_solver.c_str(), r.t.threads, r.ok ? "" : "  (path stopped early)");
    if (!r.ok) std::printf("     %s\n", r.message.c_str());
    std::fflush(stdout);
    rows.push_back(r);
  }
  std::printf(
      "\n(asm%% = element loops; fact%% = symbolic analysis + numeric factorizations; solve%% = triangular solves;\n"
      " the rest is vector bookkeeping%s. Scene construction is not included.)\n",
      args.stability ? " and stability labels" : "");
  // Growth with the size: least squares on log-log axes.
  std::vector<double> x, per_it, total, asm_it, fact_it;
  for (const Row& r : rows) {
    if (r.iterations < 1) continue;
    x.push_back(r.free);
    per_it.push_back(r.t.total_seconds / r.iterations);
    total.push_back(r.t.total_seconds);
    asm_it.push_back(std::max(r.t.assembly_seconds, 1e-9) / r.iterations);
    fact_it.push_back(std::max(r.t.analysis_seconds + r.t.factorization_seconds, 1e-9) / r.iterations);
  }
  if (x.size() >= 2) {
    std::printf("\nGrowth with the number of free DOFs N (least-squares fit of log time on log N, %zu sizes):\n",
                x.size());
    std::printf("  time per Newton iteration ~ N^%.2f\n", bench::loglog_slope(x, per_it));
    std::printf("    assembly per iteration      ~ N^%.2f\n", bench::loglog_slope(x, asm_it));
    std::printf("    factorization per iteration ~ N^%.2f\n", bench::loglog_slope(x, fact_it));
    std::printf("  total time of the path       ~ N^%.2f\n", bench::loglog_slope(x, total));
    if (x.size() >= 3) {
      std::vector<double> xl(x.end() - 2, x.end()), yl(per_it.end() - 2, per_it.end());
      std::printf("  (between the two largest sizes: time per iteration ~ N^%.2f)\n", bench::loglog_slope(xl, yl));
    }
  }
  for (const Row& r : rows)
    if (!r.ok) return 1;
  return 0;
}
