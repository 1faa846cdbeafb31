// oristudio_bench_speed_accuracy: what each solver / model setting costs and what it buys.
//
// Runs representative scenes (one-crease, three-crease, Miura unit, Miura 10x10, the staged
// Miura-unit optimization) against a converged reference of the same scene (many increments,
// tight Newton tolerance) and prints, per setting: the relative error of the final stored
// energy and reaction, of the design gradient (vs a tight-tolerance adjoint reference), the
// distance of the optimum to the reference optimum, and the time. Axes: fidelity presets,
// increments, fixed vs adaptive stepping, Newton tolerance, N4B5 vs N5B8, Ogden vs linear bars,
// enhanced-linear vs linear springs, adjoint vs finite differences, dense vs sparse
// factorization (with the shares of assembly and factorization), the planar vs the 3D model of
// the corrugated scenes (one-crease-3d, three-crease-3d against the planar reference), and the
// "model only what the scene requires" switches (stability, stable tracking, images/VTU, a null
// family vs an absent one vs one assembled with a negligible stiffness), on the small scenes and,
// in full mode, on the Miura 10x10 sheet.
//
//   oristudio_bench_speed_accuracy [--short] [--out DIR]
//
// Writes DIR/speed_accuracy.csv, DIR/speed_accuracy.md and DIR/speed_accuracy.png (the error
// against time with its Pareto front; when the render layer and a display are available).
// --short: a few settings on the small scenes (CI, well under 60 s).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "design/design.h"
#include "linalg/linear_solver.h"
#include <oristudio/plugin_loader.h>
#include "model/scene.h"
#include "path/solver.h"
#include "design/stages.h"

#include "workflow/design_problem.h"
#include "workflow/workflow.h"

#ifdef ORISTUDIO_BENCH_HAVE_RENDER
#include <oristudio/render/render.h>
#endif

using namespace oristudio;
using namespace oristudio::studio;
using Clock = std::chrono::steady_clock;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
bool g_short = false;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

PluginLoader& loader() {
  static PluginLoader l;
  return l;
}

std::string wf(const std::string& name) { return std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + name; }

std::string fmt_g(double v, int prec = 3) {
  if (std::isnan(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}

// ---------------------------------------------------------------- scenes

struct Scene {
  std::string key;   ///< short name in the tables
  std::string file;  ///< workflow
  std::vector<std::string> sets;
  bool three_d = false;               ///< panels / bar / spring laws apply
  std::vector<DesignVariable> gvars;  ///< variables of the gradient check
  Eigen::VectorXd gp;
  std::vector<int> increments;  ///< increments axis
  int ref_increments = 400;
  bool optimize = false, staged = false;
  std::string file_3d;               ///< the same scene on the 3D bar-and-hinge model (planar scenes)
  std::string null_family = "bend";  ///< the family of the null-vs-absent axis (3D scenes)
};

std::string even_list(int from, int to) {
  std::string s = "[";
  for (int i = from; i <= to; i += 2) s += (i == from ? "" : ",") + std::to_string(i);
  return s + "]";
}

std::vector<Scene> scenes() {
  std::vector<Scene> v;
  {
    Scene s{"one-crease", "one-crease.yaml", {}};
    s.gvars = {{"h0", 0.01, 1.99, 0.74}, {"l0", 1.0, 3.0, 2.0}};
    s.gp = Eigen::Vector2d(1.0, 2.0);
    s.increments = {5, 10, 20, 50, 100};
    s.ref_increments = 800;
    s.optimize = true;
    s.file_3d = "one-crease-3d.yaml";
    v.push_back(s);
  }
  {
    Scene s{"three-crease", "three-crease.yaml", {}};
    s.gvars = {{"theta10", 0.1, 1.2, 0.5236}, {"theta20", 0.1, 1.2, 0.6236}};
    s.gp = Eigen::Vector2d(0.5236, 0.6236);
    s.increments = {20, 50, 110, 220};
    s.ref_increments = 1760;
    s.file_3d = "three-crease-3d.yaml";
    v.push_back(s);
  }
  {
    Scene s{"miura-unit", "merlin-unitcell.yaml", {}};
    s.three_d = true;
    s.gvars.resize(3);
    const char* n[] = {"cx", "cy", "cz"};
    for (int c = 0; c < 3; ++c) {
      s.gvars[c].name = n[c];
      s.gvars[c].coordinates = {{4, c, 1.0}};
      s.gvars[c].lower = -10;
      s.gvars[c].upper = 10;
    }
    s.gp = Eigen::Vector3d(1.85, 1.75, 0.95);
    s.increments = {10, 20, 50, 150};
    s.ref_increments = 1200;
    v.push_back(s);
  }
  {
    // Miura 10x10: the supports of merlin-miura5x5.yaml generalized (as bench/scaling.cpp).
    const int n = 10, col = 2 * n + 1, last = 2 * n * col;
    Scene s{"miura-10x10",
            "miura5x5-popthrough.yaml",
            {"pattern.params.x_divs=10", "pattern.params.y_divs=10", "supports.1.nodes=" + even_list(2, 2 * n),
             "supports.2.nodes=[" + std::to_string(last) + "]", "supports.3.nodes=" + even_list(last + 2, last + 2 * n),
             "displacements.0.value.z=-1.0", "analysis.increments=20"}};
    s.three_d = true;
    s.gvars = {{"theta", 30, 80, 60}, {"gamma", 5, 60, 30}};
    s.gp = Eigen::Vector2d(60, 30);
    s.increments = {5, 10, 20, 40};
    s.ref_increments = 160;
    v.push_back(s);
  }
  {
    Scene s{"miura-staged", "miura-unit-staged.yaml", {}};
    s.three_d = true;
    s.staged = true;
    s.increments = {20, 60};
    s.ref_increments = 240;
    v.push_back(s);
  }
  return v;
}

// ---------------------------------------------------------------- one setting

/// What a setting changes, applied to a loaded workflow (after the overrides).
struct Setting {
  std::string axis, name;
  std::vector<std::string> sets;        ///< extra workflow overrides
  std::function<void(Workflow&)> edit;  ///< then this
  std::string ref = "default";          ///< which reference: default | n5b8
  std::string file;                     ///< another workflow of the same scene (sc.sets not applied)
  int min_reps = 1;                     ///< repetitions of the path at least (timing of small savings)
};

struct PathRun {
  bool ok = false;
  std::string message;
  double energy = kNaN, reaction = kNaN, max_reaction = 0, max_energy = 0;
  double displacement = kNaN;  ///< of the final state (|prescribed vector| at t = 1)
  double seconds = kNaN;       ///< mean over the repetitions
  double min_seconds = kNaN;   ///< fastest repetition
  int reps = 0;
  PathTimings timings;
  int states = 0;
};

Workflow load(const Scene& sc, const Setting* st) {
  const bool other = st && !st->file.empty();
  std::vector<std::string> sets = other ? std::vector<std::string>{} : sc.sets;
  if (st) sets.insert(sets.end(), st->sets.begin(), st->sets.end());
  Workflow w = load_workflow(wf(other ? st->file : sc.file), sets, loader());
  if (st && st->edit) st->edit(w);
  return w;
}

double min_time() { return g_short ? 0.02 : 0.25; }

PathRun run_path(const Workflow& w, int min_reps = 1) {
  PathRun r;
  SceneBuilder sb(loader(), w.scene);
  const SceneInstance inst = sb.build();
  double total = 0;
  r.min_seconds = std::numeric_limits<double>::infinity();
  PathResult res;
  do {
    const auto t0 = Clock::now();
    res = solve_path(inst.model, inst.bc, w.path);
    const double t = seconds_since(t0);
    total += t;
    r.min_seconds = std::min(r.min_seconds, t);
    ++r.reps;
  } while ((total < min_time() || r.reps < min_reps) && r.reps < 30);
  r.seconds = total / r.reps;
  r.ok = res.summary.ok() && !res.states.empty();
  r.message = res.summary.message;
  r.timings = res.timings;
  r.states = static_cast<int>(res.states.size());
  if (!res.states.empty()) {
    r.energy = res.states.back().energy.total();
    r.reaction = res.states.back().reaction;
    r.displacement = res.states.back().displacement;
    for (const auto& s : res.states) {
      r.max_reaction = std::max(r.max_reaction, std::abs(s.reaction));
      r.max_energy = std::max(r.max_energy, std::abs(s.energy.total()));
    }
  }
  return r;
}

std::vector<WeightedObjective> objectives(const Workflow& w) {
  std::vector<WeightedObjective> out;
  if (w.objectives.empty()) {
    ParamSet p;
    out.push_back(
        {"stored-energy", 1.0, std::shared_ptr<const Objective>(loader().make_objective("stored-energy", p))});
    return out;
  }
  return workflow_objectives(w, loader());
}

struct GradRun {
  bool ok = false;
  Eigen::VectorXd g;
  double seconds = kNaN;
};

/// fd_step <= 0: adjoint; else central differences with h = fd_step * max(1, |p_i|).
GradRun run_gradient(const Scene& sc, const Workflow& w, double fd_step) {
  GradRun r;
  if (sc.gvars.empty()) return r;
  SceneBuilder sb(loader(), w.scene);
  const auto obj = objectives(w);
  double total = 0;
  int reps = 0;
  do {
    const auto t0 = Clock::now();
    if (fd_step <= 0) {
      const auto ev = evaluate_design(sb, sc.gvars, obj, w.path, sc.gp, true);
      r.ok = ev.ok;
      r.g = ev.gradient;
    } else {
      r.ok = true;
      r.g.resize(sc.gp.size());
      for (int i = 0; i < sc.gp.size(); ++i) {
        const double h = fd_step * std::max(1.0, std::abs(sc.gp[i]));
        Eigen::VectorXd a = sc.gp, b = sc.gp;
        a[i] += h;
        b[i] -= h;
        const auto ea = evaluate_design(sb, sc.gvars, obj, w.path, a, false);
        const auto eb = evaluate_design(sb, sc.gvars, obj, w.path, b, false);
        r.ok = r.ok && ea.ok && eb.ok;
        r.g[i] = (ea.objective - eb.objective) / (2 * h);
      }
    }
    total += seconds_since(t0);
    ++reps;
  } while (total < min_time() && reps < 20);
  r.seconds = total / reps;
  return r;
}

struct OptRun {
  bool ok = false;
  Eigen::VectorXd p;
  double seconds = kNaN;
  std::string message;
};

OptRun run_optimum(const Scene& sc, Workflow w) {
  OptRun r;
  if (!sc.optimize && !sc.staged) return r;
  SceneBuilder sb(loader(), w.scene);
  DesignProblem P;
  P.variables = w.design;
  P.objectives = objectives(w);
  P.constraints = w.constraints;
  P.path = w.path;
  P.optimizer = w.optimizer;
  const auto t0 = Clock::now();
  if (sc.staged) {
    const StagedSummary ss = run_stages(sb, P, w.stages);
    r.ok = ss.failed_stage < 0 && !ss.stages.empty();
    r.message = ss.message;
    if (!ss.stages.empty()) r.p = ss.stages.back().optimization.design;
  } else {
    const auto os = optimize_design(sb, P);
    r.ok = os.termination != Termination::Failed;
    r.message = os.message;
    r.p = os.design;
  }
  r.seconds = seconds_since(t0);
  return r;
}

// ---------------------------------------------------------------- rows

struct Row {
  std::string scene, axis, setting;
  bool ok = false;
  std::string note;
  double t_path = kNaN, err_E = kNaN, err_R = kNaN;
  double assembly_share = kNaN, factor_share = kNaN, eigen_share = kNaN;
  double t_path_min = kNaN;
  int increments = 0, newton = 0, dofs = 0;
  std::string backend;
  double t_grad = kNaN, err_G = kNaN;
  double t_opt = kNaN, err_P = kNaN;
};

struct Reference {
  PathRun path;
  double energy_scale = 0;  ///< > 0: errors of E relative to max(|E_ref|, this) instead of |E_ref|
  GradRun grad;
  OptRun opt;
};

std::vector<Row> g_rows;

void print_row(const Row& r) {
  std::printf("%-13s %-11s %-24s %-4s %9s %9s %9s %9s %9s %9s %9s %5s %5s %s\n", r.scene.c_str(), r.axis.c_str(),
              r.setting.c_str(), r.ok ? "ok" : "FAIL", fmt_g(r.t_path).c_str(), fmt_g(r.err_E).c_str(),
              fmt_g(r.err_R).c_str(), fmt_g(r.t_grad).c_str(), fmt_g(r.err_G).c_str(), fmt_g(r.t_opt).c_str(),
              fmt_g(r.err_P).c_str(), fmt_g(r.assembly_share, 2).c_str(), fmt_g(r.factor_share, 2).c_str(),
              r.note.c_str());
  std::fflush(stdout);
}

double rel(double a, double b, double scale) { return std::abs(a - b) / std::max(std::abs(b), scale); }

/// Runs one setting: its path always; its gradient and optimum when asked.
void measure(const Scene& sc, const Setting& st, const Reference& ref, bool grad, bool opt, double fd_step = 0) {
  Row r;
  r.scene = sc.key;
  r.axis = st.axis;
  r.setting = st.name;
  try {
    const Workflow w = load(sc, &st);
    r.increments = w.path.increments;
    const PathRun p = run_path(w, st.min_reps);
    r.ok = p.ok;
    if (!p.ok) r.note = p.message.substr(0, 60);
    r.t_path = p.seconds;
    r.t_path_min = p.min_seconds;
    r.err_E = rel(p.energy, ref.path.energy, ref.energy_scale > 0 ? ref.energy_scale : 1e-300);
    // Another workflow of the scene may prescribe a different vector (the 3D strip moves two
    // nodes per planar joint): compare the work-conjugate force dE/dt = reaction * |prescribed|.
    const double scale = st.file.empty() ? 1.0 : p.displacement / ref.path.displacement;
    r.err_R = rel(p.reaction * scale, ref.path.reaction, 1e-3 * ref.path.max_reaction);
    if (p.timings.total_seconds > 0) {
      r.assembly_share = p.timings.assembly_seconds / p.timings.total_seconds;
      r.factor_share = (p.timings.analysis_seconds + p.timings.factorization_seconds + p.timings.solve_seconds) /
                       p.timings.total_seconds;
      r.eigen_share = p.timings.eigen_seconds / p.timings.total_seconds;
    }
    r.newton = p.timings.newton_iterations;
    r.dofs = p.timings.free_dofs;
    r.backend = p.timings.linear_solver;
    if (grad && ref.grad.ok) {
      const GradRun g = run_gradient(sc, w, fd_step);
      r.t_grad = g.seconds;
      if (g.ok)
        r.err_G = (g.g - ref.grad.g).norm() / ref.grad.g.norm();
      else
        r.note += " gradient failed";
    }
    if (opt && ref.opt.ok) {
      const OptRun o = run_optimum(sc, w);
      r.t_opt = o.seconds;
      if (o.p.size() == ref.opt.p.size()) r.err_P = (o.p - ref.opt.p).norm();
      if (!o.ok) r.note += " optimum: " + o.message.substr(0, 50);
    }
  } catch (const WorkflowError& e) {
    r.note = e.messages().empty() ? "workflow error" : e.messages().front();
  } catch (const std::exception& e) {
    r.note = e.what();
  }
  print_row(r);
  g_rows.push_back(r);
}

Setting tight(const Scene& sc) {
  Setting s{"reference", "ref"};
  const int n = sc.ref_increments;
  s.edit = [n](Workflow& w) {
    w.path.increments = n;
    w.path.newton.residual_tolerance = 1e-12;
    w.path.newton.correction_tolerance = 1e-12;
    w.path.newton.max_iterations = 100;
  };
  return s;
}

Reference make_reference(const Scene& sc, const Setting& st, bool opt) {
  Reference ref;
  const auto t0 = Clock::now();
  const Workflow w = load(sc, &st);
  ref.path = run_path(w);
  if (!sc.gvars.empty()) ref.grad = run_gradient(sc, w, 0);
  if (opt) ref.opt = run_optimum(sc, w);
  std::printf("# reference %s (%s): %d increments, E = %.12g, R = %.12g, %s; %.2f s%s\n", sc.key.c_str(),
              st.name.c_str(), w.path.increments, ref.path.energy, ref.path.reaction, ref.path.ok ? "ok" : "FAILED",
              seconds_since(t0), ref.opt.ok ? "" : (opt ? " (optimum failed)" : ""));
  std::fflush(stdout);
  return ref;
}

Setting preset(const Scene& sc, const std::string& name) {
  int inc = 50;
  double tol = 1e-9;
  PanelScheme ps = PanelScheme::N4B5;
  if (name == "draft") inc = 20, tol = 1e-6;
  if (name == "exact") inc = 200, tol = 1e-12, ps = PanelScheme::N5B8;
  Setting s{"preset", name};
  const bool d3 = sc.three_d;
  s.edit = [=](Workflow& w) {
    w.path.increments = inc;
    w.path.newton.residual_tolerance = tol;
    w.path.newton.correction_tolerance = tol;
    if (d3) w.scene.model_options.panels = ps;
  };
  return s;
}

Setting edit(const std::string& axis, const std::string& name, std::function<void(Workflow&)> f,
             std::vector<std::string> sets = {}) {
  Setting s{axis, name, std::move(sets), std::move(f)};
  return s;
}

void run_scene(const Scene& sc) {
  const bool full = !g_short;
  const bool opt = sc.optimize || sc.staged;
  std::printf("\n## %s (%s)\n", sc.key.c_str(), sc.file.c_str());
  const Reference ref = make_reference(sc, tight(sc), opt);
  if (!ref.path.ok) {
    std::printf("# reference failed: %s\n", ref.path.message.c_str());
  }
  const bool grad = !sc.gvars.empty() && (full || sc.key != "miura-10x10");
  // workflow as written
  measure(sc, Setting{"workflow", "as written"}, ref, grad, opt && (full || sc.key == "one-crease"));
  // planar vs 3D model: the same scene as a 3D strip of panels, against the planar reference
  if (!sc.file_3d.empty()) {
    Setting s3{"model", "3D strip (" + sc.file_3d + ")"};
    s3.file = sc.file_3d;
    measure(sc, Setting{"model", "planar (" + sc.file + ")"}, ref, grad, opt);
    measure(sc, s3, ref, grad, opt);
  }
  // presets
  for (const char* p : {"draft", "standard", "exact"}) {
    if (!full && std::string(p) == "exact" && sc.three_d) continue;
    measure(sc, preset(sc, p), ref, grad, opt && (full || sc.key == "one-crease"));
  }
  if (sc.staged) return;  // the staged scene measures presets and the optimum only
  // increments (fixed number, adaptive cutting on)
  for (int n : sc.increments) {
    if (!full && n != sc.increments.front() && n != sc.increments.back()) continue;
    measure(sc, edit("increments", std::to_string(n), [n](Workflow& w) { w.path.increments = n; }), ref, grad && full,
            opt && full);
  }
  // fixed vs adaptive stepping at the coarsest step
  for (const auto& [stepping, cuts] : {std::pair<const char*, int>{"fixed ", 0}, {"adaptive ", 12}}) {
    const int n = sc.increments.front(), max_cuts = cuts;
    measure(sc,
            edit("stepping", stepping + std::to_string(n),
                 [n, max_cuts](Workflow& w) {
                   w.path.increments = n;
                   w.path.max_cuts = max_cuts;
                 }),
            ref, false, false);
  }
  // Newton tolerance
  for (double tol : {1e-4, 1e-6, 1e-9, 1e-12}) {
    if (!full && tol != 1e-4 && tol != 1e-9) continue;
    measure(sc,
            edit("newton-tol", fmt_g(tol, 1),
                 [tol](Workflow& w) {
                   w.path.newton.residual_tolerance = tol;
                   w.path.newton.correction_tolerance = tol;
                 }),
            ref, grad, opt && full);
  }
  // adjoint vs finite differences (at the workflow's analysis settings)
  if (grad) {
    measure(sc, Setting{"gradient", "adjoint"}, ref, true, false);
    for (double h : {1e-4, 1e-6, 1e-8}) {
      if (!full && h != 1e-6) continue;
      measure(sc, Setting{"gradient", "central FD h=" + fmt_g(h, 1)}, ref, true, false, h);
    }
  }
  // stability labels and stable tracking (at least 3 repetitions: the savings are small shares)
  const int reps = full ? 3 : 1;
  for (int f = 0; f < 3; ++f) {
    const bool stab = f > 0, track = f > 1;
    Setting s =
        edit("features", std::string("stability ") + (stab ? "on" : "off") + ", tracking " + (track ? "on" : "off"),
             [stab, track](Workflow& w) {
               w.path.stability = stab;
               w.path.stable_tracking = track;
             });
    s.min_reps = reps;
    measure(sc, s, ref, false, false);
  }
  if (sc.three_d) {
    // discretisation and laws: modelling choices, measured against their own reference too
    if (full) {
      Setting n5 = tight(sc);
      n5.name = "ref N5B8";
      const auto inner = n5.edit;
      n5.edit = [inner](Workflow& w) {
        inner(w);
        w.scene.model_options.panels = PanelScheme::N5B8;
      };
      const Reference r5 = make_reference(sc, n5, false);
      for (PanelScheme ps : {PanelScheme::N4B5, PanelScheme::N5B8})
        measure(sc,
                edit("panels vs N5B8 ref", ps == PanelScheme::N4B5 ? "N4B5" : "N5B8",
                     [ps](Workflow& w) { w.scene.model_options.panels = ps; }),
                r5, grad, false);
    }
    measure(sc, Setting{"bars", "ogden-bar"}, ref, false, false);
    measure(sc, Setting{"bars", "linear-bar k=E0 A/a=500", {"materials.bar={law: linear-bar, k: 500}"}}, ref, false,
            false);
    measure(sc, Setting{"springs", "enhanced-linear"}, ref, false, false);
    measure(sc,
            Setting{"springs",
                    "linear",
                    {"materials.fold={law: linear-spring, k: 0.1}", "materials.bend={law: linear-spring, k: 1.0}"}},
            ref, false, false);
    // a null family (k = 0: skipped in assembly) vs the family absent (never built) vs the same
    // family with a negligible stiffness (k = 1e-8: assembled, with its entries in the tangent's
    // pattern: what skipping saves; 1e-8 rather than a subnormal-prone 1e-300); errors of this
    // axis are against the null-family run (the same mechanics, k = 0)
    const std::string fam = sc.null_family;
    Setting null_family{"family", fam + " k=0 (null)", {"materials." + fam + ".k=0"}};
    null_family.min_reps = reps;
    Reference nref;
    nref.path = run_path(load(sc, &null_family));
    // the scales of the errors: the scene's (the null family may leave a mechanism, E = 0)
    nref.energy_scale = ref.path.max_energy;
    nref.path.max_reaction = std::max(nref.path.max_reaction, ref.path.max_reaction);
    measure(sc, null_family, nref, false, false);
    Setting absent =
        edit("family", fam + " absent",
             [fam](Workflow& w) {
               auto& m = w.scene.materials;
               m.erase(std::remove_if(m.begin(), m.end(), [&fam](const MaterialSpec& s) { return s.family == fam; }),
                       m.end());
             },
             {"materials." + fam + ".k=0"});
    absent.min_reps = reps;
    measure(sc, absent, nref, false, false);
    Setting tiny{"family", fam + " k=1e-8 (assembled)", {"materials." + fam + ".k=1e-8"}};
    tiny.min_reps = reps;
    measure(sc, tiny, nref, false, false);
    // factorization backends
    for (LinearSolverKind k :
         {LinearSolverKind::DenseLDLT, LinearSolverKind::SimplicialLDLT, LinearSolverKind::Cholmod}) {
      if (k == LinearSolverKind::Cholmod && !cholmod_available()) continue;
      if (!full && k == LinearSolverKind::Cholmod) continue;
      measure(sc, edit("solver", to_string(k), [k](Workflow& w) { w.path.linear_solver = k; }), ref, false, false);
    }
  }
}

// ---------------------------------------------------------------- the CLI: images and VTU

/// The scene's workflow run by the CLI (without its optimization), with and without images and VTU.
void time_cli(const Scene& sc, const std::string& out) {
  std::printf("\n## CLI outputs (%s through `oristudio run`)\n", sc.key.c_str());
  struct Case {
    std::string name, sets;
  };
  const std::vector<Case> cases = {{"csv only (png=false, vtu=false)", "--set output.png=false --set output.vtu=false"},
                                   {"vtu (png=false)", "--set output.png=false --set output.vtu=true"},
                                   {"png + vtu", "--set output.png=true --set output.vtu=true"}};
  std::string scene_sets;
  for (const auto& s : sc.sets) scene_sets += " --set \"" + s + "\"";
  for (const auto& c : cases) {
    Row r;
    r.scene = sc.key;
    r.axis = "cli-output";
    r.setting = c.name;
    const std::string cmd = std::string("\"") + ORISTUDIO_CLI + "\" run \"" + wf(sc.file) + "\" -q -o \"" + out +
                            "/cli-run\"" + scene_sets + " " + c.sets + " --set design=[] > \"" + out +
                            "/cli.log\" 2>&1";
    const int reps = g_short ? 1 : 3;
    double total = 0;
    int rc = 0;
    for (int k = 0; k < reps; ++k) {
      const auto t0 = Clock::now();
      rc |= std::system(cmd.c_str());
      total += seconds_since(t0);
    }
    r.ok = rc == 0;
    if (!r.ok) r.note = "see " + out + "/cli.log";
    r.t_path = total / reps;
    print_row(r);
    g_rows.push_back(r);
  }
}

// ---------------------------------------------------------------- outputs

void write_outputs(const std::string& out, double total_seconds) {
  std::filesystem::create_directories(out);
  {
    std::ofstream f(out + "/speed_accuracy.csv");
    f << "scene,axis,setting,ok,increments,newton_iterations,free_dofs,backend,path_seconds,err_energy,err_reaction,"
         "assembly_share,factorization_share,eigen_share,path_seconds_min,gradient_seconds,err_gradient,optimum_"
         "seconds,"
         "err_optimum,note\n";
    for (const auto& r : g_rows) {
      std::string note = r.note;
      std::replace(note.begin(), note.end(), ',', ';');
      std::replace(note.begin(), note.end(), '\n', ' ');
      f << r.scene << ',' << r.axis << ',' << r.setting << ',' << (r.ok ? 1 : 0) << ',' << r.increments << ','
        << r.newton << ',' << r.dofs << ',' << r.backend << ',' << fmt_g(r.t_path, 6) << ',' << fmt_g(r.err_E, 6) << ','
        << fmt_g(r.err_R, 6) << ',' << fmt_g(r.assembly_share, 4) << ',' << fmt_g(r.factor_share, 4) << ','
        << fmt_g(r.eigen_share, 4) << ',' << fmt_g(r.t_path_min, 6) << ',' << fmt_g(r.t_grad, 6) << ','
        << fmt_g(r.err_G, 6) << ',' << fmt_g(r.t_opt, 6) << ',' << fmt_g(r.err_P, 6) << ',' << note << '\n';
    }
  }
  {
    std::ofstream f(out + "/speed_accuracy.md");
    f << "| scene | axis | setting | ok | incr | Newton | path s | min s | err E | err R | asm | fact | eig | grad s | "
         "err grad | opt s | "
         "|p*-p*ref| |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : g_rows) {
      f << "| " << r.scene << " | " << r.axis << " | " << r.setting << " | " << (r.ok ? "ok" : "FAIL") << " | "
        << (r.increments ? std::to_string(r.increments) : "-") << " | " << (r.newton ? std::to_string(r.newton) : "-")
        << " | " << fmt_g(r.t_path) << " | " << fmt_g(r.t_path_min) << " | " << fmt_g(r.err_E, 2) << " | "
        << fmt_g(r.err_R, 2) << " | " << fmt_g(r.assembly_share, 2) << " | " << fmt_g(r.factor_share, 2) << " | "
        << fmt_g(r.eigen_share, 2) << " | " << fmt_g(r.t_grad) << " | " << fmt_g(r.err_G, 2) << " | " << fmt_g(r.t_opt)
        << " | " << fmt_g(r.err_P, 2) << " |\n";
    }
    f << "\nerr E, err R: relative error of the final stored energy and reaction against the scene's reference "
         "(many increments, Newton tolerance 1e-12); err grad: relative error of dJ/dp against the reference's adjoint "
         "gradient; |p*-p*ref|: distance of the optimum to the reference optimum; asm / fact / eig: shares of the path "
         "time "
         "in assembly, in factorization + solves and in stability eigenvalues; path s: mean of the "
         "repetitions, min s: the fastest (switch rows: at least 3 in full mode); model rows: the 3D strip against the "
         "planar reference (reaction compared as dE/dt, the 3D strip prescribes two nodes per planar joint). Total "
         "benchmark time "
      << fmt_g(total_seconds, 3) << " s.\n";
  }
#ifdef ORISTUDIO_BENCH_HAVE_RENDER
  try {
    render::DisplayGuard display;
    if (!display.available()) {
      std::printf("# no PNG: %s\n", display.message().c_str());
      return;
    }
    std::vector<render::Series> series;
    std::map<std::string, size_t> index;
    std::vector<std::pair<double, double>> pts;
    for (const auto& r : g_rows) {
      if (!r.ok || std::isnan(r.err_E) || std::isnan(r.t_path) || r.axis == "cli-output") continue;
      const std::string key = r.scene;
      if (!index.count(key)) {
        index[key] = series.size();
        render::Series s;
        s.name = key;
        s.style = "points";
        series.push_back(s);
      }
      const double y = std::max(r.err_E, 1e-16);
      series[index[key]].x.push_back(std::log10(r.t_path));
      series[index[key]].y.push_back(y);
      pts.push_back({std::log10(r.t_path), y});
    }
    // Pareto front over every scene: no other point is both faster and more accurate.
    std::sort(pts.begin(), pts.end());
    render::Series front;
    front.name = "Pareto front";
    front.style = "line";
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : pts)
      if (p.second < best) {
        best = p.second;
        front.x.push_back(p.first);
        front.y.push_back(p.second);
      }
    series.push_back(front);
    render::PlotOptions po;
    po.title = "speed vs accuracy: relative error of the final energy";
    po.xlabel = "log10(path time / s)";
    po.ylabel = "relative error of E (floor 1e-16)";
    po.log_y = true;
    render::render_plot(series, po, out + "/speed_accuracy.png");
  } catch (const std::exception& e) {
    std::printf("# no PNG: %s\n", e.what());
  }
#else
  std::printf("# no PNG: built without the render layer\n");
#endif
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "bench-out";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--short")
      g_short = true;
    else if (a == "--out" && i + 1 < argc)
      out = argv[++i];
    else {
      std::fprintf(stderr, "usage: oristudio_bench_speed_accuracy [--short] [--out DIR]\n");
      return 2;
    }
  }
  std::filesystem::create_directories(out);
  const auto t0 = Clock::now();
  std::printf("oristudio_bench_speed_accuracy%s: times are wall-clock seconds (mean of repetitions)\n",
              g_short ? " --short" : "");
  std::printf("%-13s %-11s %-24s %-4s %9s %9s %9s %9s %9s %9s %9s %5s %5s %s\n", "scene", "axis", "setting", "ok",
              "path_s", "err_E", "err_R", "grad_s", "err_grad", "opt_s", "err_opt", "asm", "fact", "note");
  int failures = 0;
  for (const Scene& sc : scenes()) {
    if (g_short && sc.key != "one-crease" && sc.key != "miura-unit") continue;
    try {
      run_scene(sc);
    } catch (const std::exception& e) {
      std::printf("# %s: %s\n", sc.key.c_str(), e.what());
      ++failures;
    }
  }
  for (const Scene& sc : scenes())
    if (sc.key == "one-crease" || (!g_short && sc.key == "miura-10x10")) time_cli(sc, out);
  const double total = seconds_since(t0);
  write_outputs(out, total);
  std::printf("\n# total %.1f s; wrote %s/speed_accuracy.{csv,md,png}\n", total, out.c_str());
  return failures ? 1 : 0;
}
