// oristudio_bench_tessellation: a real Origami Simulator tessellation pushed with stability
// labels (the goal: the 4-step push under 5 s; docs/performance.md "Against MERLIN").
//
// bench/data/BoxPleatTessellation.fold (5 776 vertices, 5 625 square faces, flat) through the
// fold-file pattern as a workflow reads it (rest_angles geometry, N4B5 panels, folds resting
// flat) with fold-square-twist.yaml's MERLIN-like materials (bars E0 = 1e4, A = 0.1; folds
// k = 0.1, panels k = 1, linear range 45..315 degrees). Supports: the pattern's `corners` set
// (the 4 sheet corners) pinned in x, y, z. Push: the vertex nearest the sheet's centre moved
// `--push` (0.01) along the sheet's normal (the axis of its smallest extent) in `--increments`
// (4) steps of displacement control, the default Newton tolerances and stability labels on
// (stable tracking and critical-point location as a workflow's defaults). Prints Newton
// iterations, factorizations, the labels' cost, the split of the time and the backend.
//
//   oristudio_bench_tessellation [--file F.fold] [--push 0.01] [--increments 4]
//                                [--solver auto|simplicial|cholmod|mumps] [--threads N]
//                                [--labels auto|eigenvalues|inertia] [--no-stability]
#include <chrono>
#include <cstdio>
#include <string>

#include "linalg/linear_solver.h"
#include <oristudio/plugin_loader.h>
#include "model/scene.h"
#include "path/solver.h"

#include "bench_cli.h"
#include "miura_sheet.h"

using namespace oristudio;

namespace {

struct Args {
  std::string file = ORISTUDIO_BENCH_DATA "/BoxPleatTessellation.fold";
  double push = 0.01;
  int increments = 4, threads = 0;
  bool stability = true;
  LinearSolverKind solver = LinearSolverKind::Auto;
  StabilityLabels labels = StabilityLabels::Auto;
};

Args parse(int argc, char** argv) {
  Args a;
  CLI::App app("Origami Simulator's box-pleat tessellation pushed with stability labels (docs/performance.md)",
               "oristudio_bench_tessellation");
  app.add_option("--file", a.file, "the FOLD file")->check(CLI::ExistingFile);
  app.add_option("--push", a.push, "displacement of the centre vertex along the normal")->check(CLI::PositiveNumber);
  app.add_option("--increments", a.increments, "displacement increments")->check(CLI::PositiveNumber);
  app.add_option("--threads", a.threads, "element-loop threads (0: auto)")->check(CLI::NonNegativeNumber);
  bench::add_solver(app, &a.solver);
  bool off = false;
  app.add_flag("--no-stability", off, "no stability labels");
  app.add_option_function<std::string>(
      "--labels",
      [&a](const std::string& v) {
        if (!parse_stability_labels(v, &a.labels))
          throw CLI::ValidationError("--labels", "one of auto, eigenvalues, inertia");
      },
      "stability labels: auto, eigenvalues or inertia");
  bench::parse(app, argc, argv);
  a.stability = !off;
  return a;
}

SceneDescription tessellation_scene(const std::string& file) {
  SceneDescription d;
  d.pattern = "fold-file";
  d.pattern_params.set("file", file);
  d.pattern_params.set("rest_angles", std::string("geometry"));
  bench::add_material(d, "bar", "ogden-bar", {{"E0", 1.0e4}, {"A", 0.1}});
  bench::add_material(d, "fold", "enhanced-linear-spring", {{"k", 0.1}, {"theta1", 45.0}, {"theta2", 315.0}});
  bench::add_material(d, "bend", "enhanced-linear-spring", {{"k", 1.0}, {"theta1", 45.0}, {"theta2", 315.0}});
  SupportSpec corners;
  corners.nodes.kind = NodeSelector::Kind::Set;
  corners.nodes.set = "corners";
  corners.components = {0, 1, 2};
  d.supports.push_back(corners);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  PluginLoader loader;
  SceneDescription d = tessellation_scene(args.file);
  const double c0 = bench::cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  SceneInstance scene;
  int axis = 0;
  try {
    // The normal: the axis of the flat sheet's smallest extent; the push: at its centre.
    const Pattern p = SceneBuilder(loader, d).pattern();
    const Eigen::ArrayXd lo = p.nodes.colwise().minCoeff(), hi = p.nodes.colwise().maxCoeff();
    (hi - lo).minCoeff(&axis);
    DisplacementSpec push;
    push.nodes.kind = NodeSelector::Kind::Nearest;
    push.nodes.point = 0.5 * (lo + hi).matrix();
    push.value[axis] = -args.push;
    d.displacements.push_back(push);
    scene = SceneBuilder(loader, d).build();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: cannot build the scene: %s\n", args.file.c_str(), e.what());
    return 2;
  }
  const double build_cpu = bench::cpu_seconds() - c0;
  const double build_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  PathOptions po;
  po.increments = args.increments;
  po.stability = args.stability;
  po.labels = args.labels;
  po.linear_solver = args.solver;
  po.threads = args.threads;
  const double c1 = bench::cpu_seconds();
  const auto t1 = std::chrono::steady_clock::now();
  const PathResult r = solve_path(scene.model, scene.bc, po);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const double cpu = bench::cpu_seconds() - c1;
  const PathTimings& t = r.timings;
  const double T = std::max(t.total_seconds, 1e-12);
  const double rest =
      T - t.assembly_seconds - t.analysis_seconds - t.factorization_seconds - t.solve_seconds - t.eigen_seconds;

  std::printf("%s: %d nodes, %zu faces, %zu bars, %zu hinges; corners pinned, the vertex nearest the centre\n",
              args.file.c_str(), scene.pattern.num_nodes(), scene.pattern.faces.size(), scene.model.bars.size(),
              scene.model.hinges.size());
  std::printf("pushed %g along %c in %d increments; stability %s; scene built in %.2f s CPU (%.2f s wall)\n", args.push,
              "xyz"[axis], args.increments, args.stability ? to_string(args.labels) : "off", build_cpu, build_wall);
  std::printf("free dofs %d, K_ff entries %ld, backend %s (requested %s)\n", t.free_dofs, t.tangent_nonzeros,
              t.linear_solver.c_str(), to_string(args.solver));
  std::printf(
      "path: %s (%zu states); Newton iterations %d, factorizations %d (indefinite %d, LLT fallbacks %d), "
      "label factorizations %d\n",
      r.summary.ok() ? "converged" : r.summary.message.c_str(), r.states.size(), t.newton_iterations, t.factorizations,
      t.indefinite_factorizations, t.fallbacks, t.label_factorizations);
  std::printf("time: %.2f s CPU, %.2f s wall (path's own clock %.2f s)\n", cpu, wall, t.total_seconds);
  std::printf(
      "split of the wall time: assembly %.1f %%, analysis %.1f %%, factorization %.1f %%, solves %.1f %%, "
      "labels %.1f %%, rest %.1f %%\n",
      100 * t.assembly_seconds / T, 100 * t.analysis_seconds / T, 100 * t.factorization_seconds / T,
      100 * t.solve_seconds / T, 100 * t.eigen_seconds / T, 100 * rest / T);
  const double per_fact = t.factorizations ? t.factorization_seconds / t.factorizations : 0;
  std::printf(
      "one factorization %.3f s (%.2f GFLOP), one iteration %.3f s; labels %.3f s = %.2f factorizations "
      "per state\n",
      per_fact, 1e-9 * t.factorization_flops / std::max(t.factorizations, 1),
      t.newton_iterations ? T / t.newton_iterations : 0, t.eigen_seconds,
      per_fact > 0 && r.states.size() > 1 ? t.eigen_seconds / per_fact / (r.states.size() - 1) : 0);
  return r.summary.ok() ? 0 : 3;
}
