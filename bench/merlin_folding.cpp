// oristudio_bench_merlin: the studio's side of the MERLIN comparison
// (docs/performance.md "Against MERLIN").
//
// MERLIN v1's Miura folding example (Miura_Folding.m) at n x n cells: ConfigMiura(n,n,60,2,2,15),
// E0 = 1e6, A = 0.1, K_f = 0.1, K_b = 1e4 (K_f * 1e5), linear range 0.1..359.9 degrees; node 1
// held in y, the edge x = 0 in x, its odd nodes (1-based) in z, the odd nodes of the edge x = max
// in z; F_x = -1 at every node of that edge; MGDCM with b_lambda = 0.5, 20 increments; MERLIN's
// convergence test |du| <= 1e-6 (absolute). Prints, per n: free dofs, iterations,
// factorizations, process CPU time and wall time, where the time went, and the ratio to
// MERLIN's figures measured under GNU Octave 7.3 on this machine (docs/performance.md says how).
//
//   oristudio_bench_merlin [--n 5,10,20,40] [--solver auto|simplicial|cholmod|mumps] [--threads N]
//                          [--increments 20] [--default-tolerances] [--predicted-stop]
//                          [--reuse 0.01] [--secant] [--fast] [--compare] [--stability]
//                          [--labels auto|eigenvalues|inertia] [--repeat R] [--peak]
//
// Below each row: the factorizations' floating-point operations (LinearSolverStats: CHOLMOD's
// analysis count, MUMPS' RINFOG(3)), their achieved GFLOP/s per kind (LLT: positive definite
// tangents; LDL': indefinite ones, whose seconds include the failed LLT before each) and, with
// --peak (dgemm 2000 x 2000 on one thread through the linked BLAS), the lower bound flops / peak.
//
// --fast turns on every acceleration (predicted stop, reuse below 1e-2, secant); --compare
// also runs full Newton and prints the largest difference of the states. Plugins come from the
// build tree (or $ORISTUDIO_PLUGIN_PATH).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "linalg/linear_solver.h"
#include <oristudio/plugin_loader.h>
#include "model/scene.h"
#include "path/solver.h"

#include "bench_cli.h"
#ifdef ORISTUDIO_BENCH_HAVE_BLAS
#include "blas_peak.h"
#endif
#include "miura_sheet.h"

using namespace oristudio;

namespace {

struct Args {
  std::vector<int> sizes = {5, 10, 20, 40};
  LinearSolverKind solver = LinearSolverKind::Auto;
  int threads = 0, increments = 20, repeat = 1;
  bool merlin_tolerance = true, compare = false, stability = false, peak = false;
  StabilityLabels labels = StabilityLabels::Auto;
  NewtonAcceleration acc;
};

Args parse(int argc, char** argv) {
  Args a;
  CLI::App app("MERLIN v1's Miura folding path at n x n cells (docs/performance.md)", "oristudio_bench_merlin");
  bench::add_sizes(app, &a.sizes);
  bench::add_solver(app, &a.solver);
  app.add_option("--threads", a.threads, "element-loop threads (0: auto)")->check(CLI::NonNegativeNumber);
  app.add_option("--increments", a.increments, "MGDCM increments")->check(CLI::PositiveNumber);
  app.add_option("--repeat", a.repeat, "runs per size (the fastest is printed)")->check(CLI::PositiveNumber);
  bool defaults = false, fast = false;
  app.add_flag("--default-tolerances", defaults, "the studio's tolerances instead of MERLIN's |du| <= 1e-6");
  app.add_flag("--predicted-stop", a.acc.predicted_stop, "Newton acceleration: predicted stop");
  app.add_option("--reuse", a.acc.reuse_below, "Newton acceleration: reuse the factorization below this");
  app.add_flag("--secant", a.acc.secant_predictor, "Newton acceleration: secant predictor");
  app.add_flag("--fast", fast, "every acceleration: predicted stop, reuse below 1e-2, secant");
  app.add_flag("--compare", a.compare, "also run full Newton and print the largest state difference");
  app.add_flag("--stability", a.stability, "label the stability of every converged state");
  app.add_option_function<std::string>(
      "--labels",
      [&a](const std::string& v) {
        if (!parse_stability_labels(v, &a.labels))
          throw CLI::ValidationError("--labels", "one of auto, eigenvalues, inertia");
        a.stability = true;
      },
      "stability labels: auto, eigenvalues or inertia (implies --stability)");
#ifdef ORISTUDIO_BENCH_HAVE_BLAS
  app.add_flag("--peak", a.peak, "measure dgemm's GFLOP/s (2000 x 2000, 1 thread): the bound flops / peak");
#endif
  bench::parse(app, argc, argv);
  a.merlin_tolerance = !defaults;
  if (fast) {
    a.acc.predicted_stop = a.acc.secant_predictor = true;
    if (app.count("--reuse") == 0) a.acc.reuse_below = 1e-2;
  }
  std::string err;
  if (!a.acc.IsValid(&err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    std::exit(2);
  }
  return a;
}

// Miura_Folding.m generalized to n x n cells (0-based ids: MERLIN's node 1 is id 0).
SceneDescription folding_scene(int n) {
  SceneDescription d = bench::miura_sheet(n, 60.0, 2.0, 2.0, 15.0);
  bench::add_material(d, "bar", "ogden-bar", {{"E0", 1.0e6}, {"A", 0.1}});
  bench::add_material(d, "fold", "enhanced-linear-spring", {{"k", 0.1}, {"theta1", 0.1}, {"theta2", 359.9}});
  bench::add_material(d, "bend", "enhanced-linear-spring", {{"k", 1.0e4}, {"theta1", 0.1}, {"theta2", 359.9}});
  const int ny = 2 * n;
  std::vector<int> left, left_even, right_even, right;
  for (int j = 0; j <= ny; ++j) {
    left.push_back(bench::miura_node(n, 0, j));
    right.push_back(bench::miura_node(n, 2 * n, j));
    if (j % 2 == 0) left_even.push_back(left.back()), right_even.push_back(right.back());
  }
  bench::add_support(d, {0}, {1});
  bench::add_support(d, left, {0});
  bench::add_support(d, left_even, {2});
  bench::add_support(d, right_even, {2});
  LoadSpec push;
  push.nodes = bench::node_ids(right);
  push.force[0] = -1;
  d.loads.push_back(push);
  return d;
}

// MERLIN v1 under GNU Octave 7.3 on this machine, median process time, reference BLAS and
// OpenBLAS (docs/performance.md, "Against MERLIN"); 0: not measured.
struct MerlinFigure {
  int n;
  double reference_blas, openblas;
};
constexpr MerlinFigure kMerlin[] = {{5, 3.7, 3.2}, {10, 13.1, 8.9}, {20, 59.5, 44.3}, {40, 273, 208}};

MerlinFigure merlin(int n) {
  for (const auto& m : kMerlin)
    if (m.n == n) return m;
  return {n, 0, 0};
}

struct Run {
  PathResult res;
  double cpu = 0, wall = 0;
};

Run run_path(const SceneInstance& scene, const Args& a, const NewtonAcceleration& acc) {
  PathOptions po;
  po.control = PathControl::Load;
  po.stability = a.stability;
  po.stable_tracking = false;
  po.labels = a.labels;
  po.linear_solver = a.solver;
  po.threads = a.threads;
  LoadControlOptions& lo = po.load;
  lo.initial_load_factor = 0.5;
  lo.max_increments = a.increments;
  lo.acceleration = acc;
  if (a.merlin_tolerance) {
    // MERLIN: |du| <= 1e-6, no residual test (the residual test here is met at its floor).
    lo.correction_tolerance = 1e-6 / structure_size(scene.model);
    lo.residual_tolerance = 1e-3;
  }
  Run r;
  const double c0 = bench::cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  r.res = solve_path(scene.model, scene.bc, po);
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu = bench::cpu_seconds() - c0;
  return r;
}

// Largest difference between the states of two paths with the same increments, relative to
// the largest displacement; -1 when the paths have different numbers of states.
double state_difference(const PathResult& a, const PathResult& b, double* lambda) {
  *lambda = 0;
  if (a.states.size() != b.states.size()) return -1;
  double du = 0, umax = 0;
  for (size_t k = 0; k < a.states.size(); ++k) {
    du = std::max(du, (a.states[k].u - b.states[k].u).lpNorm<Eigen::Infinity>());
    umax = std::max(umax, b.states[k].u.lpNorm<Eigen::Infinity>());
    *lambda = std::max(*lambda, std::abs(a.states[k].load_factor - b.states[k].load_factor));
  }
  return du / std::max(umax, 1e-300);
}

// The factorizations' flops, achieved speed per kind, and the bound flops / peak (0: not
// measured). The split is of wall time; on a loaded machine the process got cpu_share of a
// core (its CPU / wall seconds, one thread), so the speeds are also given per CPU second.
void print_flops(const PathTimings& t, double peak_gflops, double cpu_share) {
  const double ldl = t.indefinite_flops, llt = t.factorization_flops - ldl;
  const double llt_s = t.factorization_seconds - t.indefinite_seconds, ldl_s = t.indefinite_seconds;
  const int n_ldl = t.indefinite_factorizations, n_llt = t.factorizations - t.fallbacks - n_ldl;
  auto rate = [](double f, double s) { return s > 0 ? 1e-9 * f / s : 0.0; };
  auto each = [](double f, int k) { return k > 0 ? 1e-9 * f / k : 0.0; };
  std::printf(
      "     flops: %.3g GFLOP (LLT %.3g in %d, %.3g each; LDL' %.3g in %d, %.3g each); GFLOP/s LLT %.3g, "
      "LDL' %.3g per wall s, %.3g, %.3g per CPU s",
      1e-9 * t.factorization_flops, 1e-9 * llt, n_llt, each(llt, n_llt), 1e-9 * ldl, n_ldl, each(ldl, n_ldl),
      rate(llt, llt_s), rate(ldl, ldl_s), rate(llt, llt_s * cpu_share), rate(ldl, ldl_s * cpu_share));
  if (peak_gflops > 0)
    std::printf("; bound flops/peak %.3g s (factorizations %.3g s wall, %.3g s CPU)",
                1e-9 * t.factorization_flops / peak_gflops, t.factorization_seconds,
                t.factorization_seconds * cpu_share);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  std::printf("MERLIN folding path (Miura_Folding.m at n x n): MGDCM, b_lambda 0.5, %d increments, %s\n",
              args.increments, args.merlin_tolerance ? "MERLIN's |du| <= 1e-6" : "default tolerances");
  std::printf(
      "linear solver %s (CHOLMOD %s, MUMPS %s); accelerations: predicted stop %s, reuse below %g, secant %s; "
      "stability %s\n",
      to_string(args.solver), cholmod_available() ? "yes" : "no", mumps_available() ? "yes" : "no",
      args.acc.predicted_stop ? "on" : "off", args.acc.reuse_below, args.acc.secant_predictor ? "on" : "off",
      args.stability ? to_string(args.labels) : "off");
  std::printf("times: process CPU seconds (all threads) and wall seconds, median of %d; the split is of wall time\n\n",
              args.repeat);
  std::printf("%4s %6s %4s %5s %5s %5s %8s %8s | %5s %5s %5s %5s %5s %5s %5s | %7s %6s %s\n", "n", "free", "inc",
              "iter", "fact", "indef", "cpu s", "wall s", "asm%", "anl%", "llt%", "ldl%", "slv%", "lab%", "rest%",
              "MERLIN", "ratio", "backend");
  double peak = 0;
#ifdef ORISTUDIO_BENCH_HAVE_BLAS
  if (args.peak) {
    const bench::BlasPeak p = bench::blas_peak();
    peak = p.gflops_cpu;
    std::printf(
        "peak: dgemm 2000 x 2000, 1 thread: %.2f GFLOP/s by CPU time, %.2f by wall time (the bound uses CPU)\n\n",
        p.gflops_cpu, p.gflops_wall);
  }
#endif
  std::fflush(stdout);
  PluginLoader loader;
  int failures = 0;
  for (int n : args.sizes) {
    SceneInstance scene;
    try {
      SceneBuilder builder(loader, folding_scene(n));
      scene = builder.build();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "n = %d: cannot build the scene: %s\n", n, e.what());
      return 1;
    }
    std::vector<Run> runs;
    for (int k = 0; k < args.repeat; ++k) runs.push_back(run_path(scene, args, args.acc));
    std::sort(runs.begin(), runs.end(), [](const Run& x, const Run& y) { return x.cpu < y.cpu; });
    const Run& r = runs[runs.size() / 2];
    const PathTimings& t = r.res.timings;
    const double T = std::max(t.total_seconds, 1e-12);
    const double llt = t.factorization_seconds - t.indefinite_seconds;
    const double rest =
        T - t.assembly_seconds - t.analysis_seconds - t.factorization_seconds - t.solve_seconds - t.eigen_seconds;
    const MerlinFigure m = merlin(n);
    std::printf("%4d %6d %4zu %5d %5d %5d %8.3f %8.3f | %5.1f %5.1f %5.1f %5.1f %5.1f %5.1f %5.1f | ", n, t.free_dofs,
                r.res.states.size() - 1, r.res.summary.iterations, t.factorizations, t.indefinite_factorizations, r.cpu,
                r.wall, 100 * t.assembly_seconds / T, 100 * t.analysis_seconds / T, 100 * llt / T,
                100 * t.indefinite_seconds / T, 100 * t.solve_seconds / T, 100 * t.eigen_seconds / T, 100 * rest / T);
    if (m.openblas > 0)
      std::printf("%7.1f %5.0fx", m.openblas, m.openblas / r.cpu);
    else
      std::printf("%7s %6s", "-", "-");
    std::printf(" %s%s\n", t.linear_solver.c_str(), r.res.summary.ok() ? "" : "  (path stopped early)");
    print_flops(t, peak, r.wall > 0 ? std::min(1.0, r.cpu / r.wall) : 1.0);
    if (!r.res.summary.ok()) {
      std::printf("     %s\n", r.res.summary.message.c_str());
      ++failures;
    }
    if (args.compare) {
      const Run full = run_path(scene, args, NewtonAcceleration{});
      double dl = 0;
      const double du = state_difference(r.res, full.res, &dl);
      if (du < 0)
        std::printf("     full Newton: %zu states against %zu: the step adaptation differs\n", full.res.states.size(),
                    r.res.states.size());
      else
        std::printf(
            "     full Newton: %d iterations, %d factorizations, cpu %.3f s; largest difference of the states "
            "%.2e (relative to max|u|), of the load factor %.2e\n",
            full.res.summary.iterations, full.res.timings.factorizations, full.cpu, du, dl);
    }
    std::fflush(stdout);
  }
  std::printf(
      "\n(asm = element loops, anl = symbolic analyses, llt = factorizations of positive definite tangents,\n"
      " ldl = of indefinite ones (a failed LLT and its LDL'), slv = triangular solves, lab = stability labels;\n"
      " MERLIN = MERLIN v1 under GNU Octave 7.3 with OpenBLAS on this machine, process seconds;\n"
      " ratio = MERLIN / this run's process CPU time)\n");
  return failures ? 1 : 0;
}
