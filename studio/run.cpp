#include "run.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include <oristudio/stages.h>
#include <oristudio/version.h>
#include <functional>
#include <set>
#include <array>
#include <oristudio/bifurcation.h>

#include "io.h"
#include "pattern_report.h"
#ifdef ORISTUDIO_HAVE_RENDER
#include <oristudio/render/render.h>
#endif

namespace oristudio::studio {

namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

struct render_series_data {
  std::vector<double> x, y, z;
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A progress line on a terminal, plain log lines otherwise.
class Log {
 public:
  explicit Log(bool quiet) : quiet_(quiet), tty_(isatty(2)) {}
  void info(const std::string& m) {
    if (quiet_) return;
    end_progress();
    std::cerr << "oristudio: " << m << "\n";
  }
  void warn(const std::string& m) {
    end_progress();
    std::cerr << "oristudio: warning: " << m << "\n";
  }
  void progress(const std::string& m) {
    if (quiet_) return;
    if (tty_) {
      std::cerr << "\r\033[K" << m << std::flush;
      open_ = true;
    } else {
      std::cerr << "oristudio: " << m << "\n";
    }
  }
  void end_progress() {
    if (open_) std::cerr << "\n";
    open_ = false;
  }
  // What the run is doing now ("stage 2/5  iteration 3"), shown before the increment ticker.
  void set_phase(const std::string& m) { phase_ = m; }
  // The increment ticker of a path solve: on a terminal only, at most five updates a second.
  void increment(const PathProgress& p) {
    if (quiet_ || !tty_) return;
    const auto now = Clock::now();
    if (open_ && std::chrono::duration<double>(now - last_tick_).count() < 0.2) return;
    last_tick_ = now;
    std::ostringstream m;
    if (!phase_.empty()) m << phase_ << "  ";
    m << "increment " << p.step << " (" << static_cast<int>(100 * p.fraction) << " % of the path";
    const double left = p.seconds_left();
    if (std::isfinite(left) && p.seconds > 1) m << ", ~" << static_cast<int>(left + 0.5) << " s left";
    m << ")";
    progress(m.str());
  }
  bool tty() const { return tty_; }

 private:
  bool quiet_, tty_, open_ = false;
  std::string phase_;
  Clock::time_point last_tick_ = Clock::now();
};

json path_json(const PathResult& p) {
  json j;
  j["status"] = to_string(p.summary.termination);
  j["message"] = p.summary.message;
  j["increments"] = p.states.empty() ? 0 : static_cast<int>(p.states.size()) - 1;
  j["newton_iterations"] = p.summary.iterations;
  if (!p.states.empty()) {
    const auto& s = p.states.back();
    j["final"] = {{"displacement", s.displacement}, {"reaction", s.reaction}, {"E_total", s.energy.total()},
                  {"E_bar", s.energy.bar}, {"E_spring", s.energy.spring}, {"E_fold", s.energy.fold},
                  {"E_bend", s.energy.bend}, {"stable", s.stable}};
  }
  json ev = json::array();
  for (const auto& e : p.events) {
    json x = {{"step", e.step}, {"kind", e.kind}, {"displacement", e.displacement}, {"energy_before", e.energy_before},
              {"energy_after", e.energy_after}, {"message", e.message}};
    if (e.kind == "critical-point") {
      x["load_factor"] = e.load_factor;
      x["refined"] = e.refined;
      if (e.refined) x["energy_at"] = e.energy_at, x["eigenvalue_at"] = e.eigenvalue_at;
    }
    ev.push_back(x);
  }
  j["events"] = ev;
  return j;
}

CsvTable profile_table(const PathResult& p) {
  CsvTable t({"step", "load_factor", "displacement", "reaction", "E_total", "E_bar", "E_spring", "E_fold", "E_bend",
              "newton_iterations", "min_eigenvalue", "stable"});
  for (const auto& s : p.states)
    t.add({double(s.step), s.load_factor, s.displacement, s.reaction, s.energy.total(), s.energy.bar, s.energy.spring,
           s.energy.fold, s.energy.bend, double(s.newton_iterations),
           s.lowest_eigenvalues.empty() ? std::nan("") : s.lowest_eigenvalues[0], s.stable ? 1.0 : 0.0});
  return t;
}

json design_json(const std::vector<DesignVariable>& vars, const Eigen::VectorXd& p) {
  json j = json::object();
  for (size_t k = 0; k < vars.size() && k < static_cast<size_t>(p.size()); ++k) j[vars[k].name] = p[k];
  return j;
}

#ifdef ORISTUDIO_HAVE_RENDER
std::vector<render::Frame> frames_of(const SceneInstance& sc, const PathResult& p) {
  std::vector<render::Frame> out;
  const Model& m = sc.model;
  std::vector<std::vector<int>> polys;
  if (!sc.pattern.faces.empty()) {
    try {
      for (const auto& t : triangulate(sc.pattern, PanelScheme::N4B5).triangles) polys.push_back({t[0], t[1], t[2]});
    } catch (...) {
    }
    // N5B8 adds centre nodes; draw the original faces instead so indices stay valid.
    if (m.num_nodes() != sc.pattern.num_nodes()) polys = sc.pattern.faces;
  }
  for (const auto& s : p.states) {
    render::Frame f;
    const int n = m.num_nodes();
    f.points = Eigen::MatrixXd::Zero(n, 3);
    Eigen::MatrixXd disp = Eigen::MatrixXd::Zero(n, 3);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < m.dim; ++c) {
        f.points(i, c) = m.X0[i * m.dim + c] + s.u[i * m.dim + c];
        disp(i, c) = s.u[i * m.dim + c];
      }
    f.point_data["displacement"] = disp;
    Eigen::VectorXd strain(m.bars.size());
    for (size_t b = 0; b < m.bars.size(); ++b) {
      f.lines.push_back({m.bars[b].n[0], m.bars[b].n[1]});
      strain[b] = (f.points.row(m.bars[b].n[1]) - f.points.row(m.bars[b].n[0])).norm() / m.bars[b].L0 - 1;
    }
    f.line_data["bar_strain"] = strain;
    f.polygons = polys;
    f.time = s.displacement;
    out.push_back(std::move(f));
  }
  return out;
}
#endif

struct Outputs {
  std::string dir;
  std::vector<std::string> files;
  std::vector<std::string> warnings;
  void add(const std::string& abs) {
    files.push_back(abs.compare(0, dir.size() + 1, dir + "/") == 0 ? abs.substr(dir.size() + 1) : abs);
  }
#ifdef ORISTUDIO_HAVE_RENDER
  /// Renders a plot into `file` (relative to the output folder) and lists it.
  void plot(const std::vector<render::Series>& series, const std::string& title, const std::string& xlabel,
            const std::string& ylabel, const std::string& file, bool log_y = false) {
    render::PlotOptions po;
    po.title = title;
    po.xlabel = xlabel;
    po.ylabel = ylabel;
    po.log_y = log_y;
    render::render_plot(series, po, dir + "/" + file);
    add(dir + "/" + file);
  }
#endif
};

void write_design_outputs(const std::string& tag, const SceneInstance& sc, const PathResult& p, const Workflow& w,
                          Outputs& out, bool can_render, Log& log) {
  if (w.output.csv) {
    const std::string f = out.dir + "/profile_" + tag + ".csv";
    profile_table(p).write(f);
    out.add(f);
  }
#ifdef ORISTUDIO_HAVE_RENDER
  const auto frames = frames_of(sc, p);
  if (w.output.vtu) {
    const std::string d = out.dir + "/vtu_" + tag;
    make_dirs(d);
    for (const auto& f : render::write_vtu_series(frames, d, tag)) out.add(f);
  }
  if (w.output.png && can_render) {
    const std::string d = out.dir + "/frames_" + tag;
    make_dirs(d);
    render::SnapshotOptions so;
    so.width = w.output.width;
    so.height = w.output.height;
    so.bounds = render::frames_bounds(frames);
    for (size_t k = 0; k < frames.size(); ++k) {
      if (k % w.output.png_every != 0 && k + 1 != frames.size()) continue;
      char name[64];
      std::snprintf(name, sizeof(name), "/%s_%04zu.png", tag.c_str(), k);
      std::ostringstream title;
      title << w.name << " (" << tag << "): displacement " << p.states[k].displacement << ", energy "
            << p.states[k].energy.total() << (p.states[k].stable ? "" : "  [unstable]");
      so.title = title.str();
      render::render_snapshot(frames[k], so, d + name);
      out.add(d + name);
      log.progress("rendering " + tag + " frame " + std::to_string(k + 1) + "/" + std::to_string(frames.size()));
    }
    log.end_progress();
  }
  if (w.output.plots && can_render) {
    std::vector<render::Series> series(4);
    series[0].name = "bars";
    series[1].name = "springs / folds";
    series[2].name = "bending";
    series[3].name = "total";
    for (const auto& s : p.states) {
      for (auto& se : series) se.x.push_back(s.displacement);
      series[0].y.push_back(s.energy.bar);
      series[1].y.push_back(s.energy.spring + s.energy.fold);
      series[2].y.push_back(s.energy.bend);
      series[3].y.push_back(s.energy.total());
    }
    if (sc.model.hinges.empty()) series.erase(series.begin() + 2);
    out.plot(series, "Energy profile, " + tag + " design", "prescribed displacement", "stored energy",
             "energy_" + tag + ".png");
  }
#else
  (void)sc; (void)can_render; (void)log;
  out.warnings.push_back("built without the render layer: no VTU or PNG output");
#endif
}

}  // namespace

int run_workflow(const Workflow& w, PluginLoader& loader, const RunOptions& ro) {
  const auto t0 = Clock::now();
  Log log(ro.quiet);
  Outputs out;
  out.dir = ro.output_dir.empty() ? w.output.dir : ro.output_dir;
  while (out.dir.size() > 1 && out.dir.back() == '/') out.dir.pop_back();
  json summary;
  summary["oristudio_version"] = ORISTUDIO_VERSION_STRING;
  summary["workflow"] = w.file;
  summary["name"] = w.name;
  // The settings actually used (after the fidelity preset and explicit overrides).
  summary["settings"] = {{"fidelity", w.fidelity.empty() ? "none" : w.fidelity},
                         {"control", w.path.control.name},
                         {"increments", w.path.increments},
                         {"residual_tolerance", w.path.newton.residual_tolerance},
                         {"correction_tolerance", w.path.newton.correction_tolerance},
                         {"panels", w.scene.model_options.panels == PanelScheme::N5B8 ? "N5B8" : "N4B5"},
                         {"bend_rest", w.scene.model_options.bend_rest_flat ? "flat" : "as-is"},
                         {"stability", w.path.stability},
                         {"stable_tracking", w.path.stable_tracking}};
  if (!w.pattern_report.figures.empty()) summary["import"] = pattern_report_json(w.pattern_report);
  int code = kExitOk;

  // Objectives are plugins named by the workflow (already loaded by validation).
  std::vector<WeightedObjective> objectives;
  for (size_t k = 0; k < w.objective_names.size(); ++k) {
    WeightedObjective wo;
    wo.name = w.objective_names[k].first;
    wo.weight = w.objective_names[k].second;
    wo.objective = std::shared_ptr<const Objective>(loader.make_objective(wo.name, w.objective_params[k]));
    objectives.push_back(wo);
  }
  for (const auto& m : w.warnings) {
    out.warnings.push_back(m);
    log.warn(m);
  }
  SceneBuilder scene(loader, w.scene);
  // The path options of every solve of this run, with the increment ticker.
  PathOptions path = w.path;
  path.progress = [&log](const PathProgress& p) { log.increment(p); };

  auto analyse = [&](const std::string& tag, const Eigen::VectorXd& p, DesignEvaluation& ev) {
    const auto ta = Clock::now();
    log.info("analysing the " + tag + " design");
    log.set_phase("analysing the " + tag + " design:");
    ev = evaluate_design(scene, w.design, objectives, path, p, false);
    log.end_progress();
    log.set_phase("");
    if (ev.scene.model.num_dofs() == 0 && !ev.ok) {
      ev.ok = false;
    }
    summary["timings"]["analysis_" + tag + "_s"] = seconds_since(ta);
  };

  std::function<void(bool)> staged_plots;
  Eigen::VectorXd p0(w.design.size());
  for (size_t k = 0; k < w.design.size(); ++k) p0[k] = w.design[k].initial;
  DesignEvaluation initial;
  analyse("initial", p0, initial);
  if (initial.scene.pattern.faces.empty()) summary["settings"]["panels"] = "none";  // no panels to discretise
  if (initial.scene.model.num_dofs() > 0) {
    std::vector<std::string> motions;
    const int nfree = initial.scene.bc.free_rigid_motions(initial.scene.model.X0, initial.scene.model.dim, &motions);
    if (nfree > 0) {
      std::string list;
      for (const auto& m : motions) list += (list.empty() ? "" : ", ") + m;
      out.warnings.push_back("the supports leave " + std::to_string(nfree) + " rigid-body motion(s) free (" + list +
                             "): equilibria are not unique and stable tracking may record switches that change "
                             "no energy; hold more dofs under supports");
      log.warn(out.warnings.back());
    }
  }
  summary["analysis"]["initial"] = path_json(initial.path);
  if (!objectives.empty() && initial.ok) summary["objective"]["initial"] = initial.objective;
  summary["initial_design"] = design_json(w.design, p0);
  std::string status = initial.ok ? "converged" : to_string(initial.path.summary.termination);
  std::string message = initial.ok ? "analysis completed" : initial.message;
  if (!initial.ok) code = kExitSolver;

  // Bifurcation diagram of the initial design (small scenes): CSV now, PNG with the plots.
  std::vector<DiagramSegment> bif_segments;
  if (w.bifurcation && initial.ok) {
    const auto tb = Clock::now();
    log.info("tracing the bifurcation diagram (" + std::to_string(w.bifurcation_options.steps) + " steps)");
    const BifurcationDiagram bd = trace_bifurcation(initial.scene.model, initial.scene.bc, w.bifurcation_options);
    summary["timings"]["bifurcation_s"] = seconds_since(tb);
    int unstable = 0;
    for (const auto& seg : stability_segments(bd)) unstable += !seg.stable;
    summary["bifurcation"] = {{"status", to_string(bd.summary.termination)},
                              {"message", bd.summary.message},
                              {"branches", bd.branches.size()},
                              {"unstable_segments", unstable}};
    if (w.output.csv) {
      try {
        make_dirs(out.dir);
        write_file_atomic(out.dir + "/bifurcation.csv", to_csv(bd));
        out.add(out.dir + "/bifurcation.csv");
      } catch (const std::exception& e) {
        log.warn(e.what());
        code = kExitOutput;
      }
    }
    bif_segments = stability_segments(bd);
    if (bd.summary.termination != Termination::Converged) {
      out.warnings.push_back("bifurcation diagram: " + bd.summary.message);
    }
  }

  DesignEvaluation optimal;
  bool have_optimal = false;
  DesignProblem problem;
  problem.variables = w.design;
  problem.objectives = objectives;
  problem.constraints = w.constraints;
  problem.path = path;
  problem.optimizer = w.optimizer;
  std::vector<std::string> hist_header = {"stage", "iteration", "evaluation", "objective"};
  for (const auto& v : w.design) hist_header.push_back(v.name);
  hist_header.push_back("first_order_optimality");
  hist_header.push_back("step");
  hist_header.push_back("max_constraint_violation");
  CsvTable hist(hist_header);
  std::vector<render_series_data> conv;  // per stage: (iteration, objective)
  auto hist_row = [&](int stage, const IterationRecord& r) {
    std::vector<double> row = {double(stage), double(r.iteration), double(r.evaluation), r.objective};
    for (int k = 0; k < r.design.size(); ++k) row.push_back(r.design[k]);
    row.push_back(r.first_order_optimality);
    row.push_back(r.step);
    row.push_back(r.max_constraint_violation);
    hist.add(row);
    if (static_cast<int>(conv.size()) <= stage) conv.resize(stage + 1);
    conv[stage].x.push_back(r.iteration);
    conv[stage].y.push_back(r.objective);
    conv[stage].z.push_back(r.first_order_optimality);
  };
  auto residuals_json = [&](const Eigen::VectorXd& c) {
    json j = json::object();
    for (size_t k = 0; k < w.constraints.size() && k < static_cast<size_t>(c.size()); ++k) j[w.constraints[k].label()] = c[k];
    return j;
  };
  if (w.optimize && initial.ok && !w.staged) {
    const auto to = Clock::now();
    log.info("optimizing " + std::to_string(w.design.size()) + " design variable(s) with " + w.optimizer.algorithm);
    OptimizationSummary os = optimize_design(scene, problem, [&](const IterationRecord& r) {
      hist_row(0, r);
      std::ostringstream m;
      m << "iteration " << r.iteration << "  objective " << r.objective << "  optimality " << r.first_order_optimality
        << "  elapsed " << static_cast<int>(seconds_since(to)) << " s";
      log.progress(m.str());
      log.set_phase(m.str());
    });
    log.end_progress();
    summary["timings"]["optimization_s"] = seconds_since(to);
    summary["optimizer"] = {{"algorithm", w.optimizer.algorithm},
                            {"status", to_string(os.termination)},
                            {"nlopt_result", os.nlopt_result},
                            {"message", os.message},
                            {"iterations", os.iterations},
                            {"evaluations", os.evaluations},
                            {"rejected_designs", os.rejected},
                            {"numerical_geometry_jacobian", os.numerical_geometry_jacobian}};
    if (!w.constraints.empty()) summary["constraint_residuals"] = residuals_json(os.constraint_residuals);
    if (os.numerical_geometry_jacobian)
      out.warnings.push_back("the pattern provides no exact node Jacobian: d(X0)/d(parameters) by central differences");
    status = to_string(os.termination);
    message = os.message;
    if (os.termination != Termination::Converged) code = kExitSolver;
    summary["design"] = design_json(w.design, os.design);
    summary["objective"]["optimal"] = os.objective;
    summary["iterations"] = os.iterations;
    analyse("optimal", os.design, optimal);
    have_optimal = optimal.ok;
    summary["analysis"]["optimal"] = path_json(optimal.path);
    if (optimal.ok) {
      const BistabilityVerdict b = assess_bistability(optimal.scene, optimal.path);
      summary["bistable"] = b.bistable;
      summary["bistability"] = b.message;
      summary["energy_barrier"] = energy_barrier(optimal.path);
    }
  } else if (w.optimize && initial.ok && w.staged) {
    const auto to = Clock::now();
    log.info("staged optimization: " + std::to_string(w.stages.M + 1) + " stages, " + std::to_string(w.design.size()) +
             " design variable(s), " + w.optimizer.algorithm);
    json stages = json::array();
    std::vector<std::pair<std::string, PathResult>> stage_profiles, unopt_profiles;
    CsvTable stab([&] {
      std::vector<std::string> h = {"stage"};
      for (const auto& e : w.stages.entries) h.push_back(e.key);
      for (const auto& v : w.design) h.push_back(v.name);
      h.push_back("objective");
      h.push_back("objective_unoptimized");
      h.push_back("bistable");
      h.push_back("energy_barrier");
      h.push_back("branch_switches");
      h.push_back("branch_switches_unoptimized");
      for (const auto& c : w.constraints) h.push_back("residual_" + c.label());
      h.push_back("termination");
      return h;
    }());
    auto count_switches = [](const PathResult& p) {
      int n = 0;
      for (const auto& e : p.events) n += e.kind == "branch-switch";
      return n;
    };
    StagedSummary ss = run_stages(
        scene, problem, w.stages,
        [&](const StageResult& r) {
          // Outputs of a finished stage are written at once, so a later failure keeps them.
          char tag[32];
          std::snprintf(tag, sizeof(tag), "stage_%02d", r.stage);
          const std::string d = out.dir + "/" + tag;
          DesignEvaluation un = evaluate_design(scene, w.design, objectives, path, p0, false);
          json js;
          js["stage"] = r.stage;
          js["parameters"] = r.parameters;
          js["design"] = design_json(w.design, r.optimization.design);
          js["objective"] = r.optimization.objective;
          js["objective_unoptimized"] = un.ok ? json(un.objective) : json(nullptr);
          js["bistable"] = r.bistability.bistable;
          js["bistability"] = r.bistability.message;
          js["energy_barrier"] = r.energy_barrier;
          js["constraint_residuals"] = residuals_json(r.optimization.constraint_residuals);
          js["termination"] = to_string(r.optimization.termination);
          js["nlopt_result"] = r.optimization.nlopt_result;
          js["message"] = r.optimization.message;
          js["iterations"] = r.optimization.iterations;
          js["evaluations"] = r.optimization.evaluations;
          js["branch_switches"] = count_switches(r.evaluation.path);
          js["branch_switches_unoptimized"] = un.ok ? count_switches(un.path) : -1;
          js["analysis"] = path_json(r.evaluation.path);
          stages.push_back(js);
          std::vector<std::string> row = {std::to_string(r.stage)};
          for (const auto& e : w.stages.entries) row.push_back(fmt_double(r.parameters.at(e.key)));
          for (int k = 0; k < r.optimization.design.size(); ++k) row.push_back(fmt_double(r.optimization.design[k]));
          row.push_back(fmt_double(r.optimization.objective));
          row.push_back(un.ok ? fmt_double(un.objective) : "nan");
          row.push_back(r.bistability.bistable ? "1" : "0");
          row.push_back(fmt_double(r.energy_barrier));
          row.push_back(std::to_string(count_switches(r.evaluation.path)));
          row.push_back(un.ok ? std::to_string(count_switches(un.path)) : "-1");
          for (int k = 0; k < r.optimization.constraint_residuals.size(); ++k) row.push_back(fmt_double(r.optimization.constraint_residuals[k]));
          row.push_back(to_string(r.optimization.termination));
          stab.add_text(row);
          try {
            make_dirs(d);
            if (w.output.csv) {
              profile_table(r.evaluation.path).write(d + "/profile_optimal.csv");
              out.add(d + "/profile_optimal.csv");
              if (un.ok) {
                profile_table(un.path).write(d + "/profile_unoptimized.csv");
                out.add(d + "/profile_unoptimized.csv");
              }
              stab.write(out.dir + "/stages.csv");
              if (r.stage == 0) out.add(out.dir + "/stages.csv");  // rewritten after every stage, listed once
            }
          } catch (const std::exception& e) {
            log.warn(e.what());
          }
          stage_profiles.push_back({tag, r.evaluation.path});
          if (un.ok) unopt_profiles.push_back({tag, un.path});
          std::ostringstream m;
          m << "stage " << r.stage << "/" << w.stages.M << " done: objective " << r.optimization.objective
            << (r.bistability.bistable ? " (bistable)" : "") << ", elapsed " << static_cast<int>(seconds_since(to)) << " s";
          log.info(m.str());
        },
        [&](int stage, const IterationRecord& r) {
          hist_row(stage, r);
          const double el = seconds_since(to);
          std::ostringstream m;
          m << "stage " << stage << "/" << w.stages.M << "  iteration " << r.iteration << "  objective " << r.objective
            << "  elapsed " << static_cast<int>(el) << " s";
          if (stage > 0) m << "  time left ~" << static_cast<int>(el / stage * (w.stages.M + 1 - stage)) << " s";
          log.progress(m.str());
          log.set_phase(m.str());
        });
    log.end_progress();
    summary["timings"]["optimization_s"] = seconds_since(to);
    summary["stages"] = stages;
    summary["stages_status"] = to_string(ss.termination);
    summary["stages_message"] = ss.message;
    if (ss.failed_stage >= 0) summary["failed_stage"] = ss.failed_stage;
    if (ss.failed_stage >= 0 && !ss.stages.empty() && ss.stages.back().stage == ss.failed_stage) {
      // The failed stage has no folder and no stages.csv row; its optimizer's verdict is here
      // (for an infeasible stage: where it stopped and by how much each constraint is off).
      const OptimizationSummary& f = ss.stages.back().optimization;
      summary["failed_stage_optimization"] = {{"status", to_string(f.termination)},
                                              {"nlopt_result", f.nlopt_result},
                                              {"message", f.message},
                                              {"design", design_json(w.design, f.design)},
                                              {"constraint_residuals", residuals_json(f.constraint_residuals)},
                                              {"iterations", f.iterations},
                                              {"evaluations", f.evaluations}};
    }
    status = to_string(ss.termination);
    message = ss.message;
    if (ss.termination != Termination::Converged) code = kExitSolver;
    summary["optimizer"] = {{"algorithm", w.optimizer.algorithm}, {"status", to_string(ss.termination)}, {"message", ss.message}};
    if (!ss.stages.empty() && ss.failed_stage != static_cast<int>(ss.stages.size()) - 1) {
      const StageResult& last = ss.stages.back();
      summary["design"] = design_json(w.design, last.optimization.design);
      summary["objective"]["optimal"] = last.optimization.objective;
      summary["bistable"] = last.bistability.bistable;
      summary["bistability"] = last.bistability.message;
      summary["energy_barrier"] = last.energy_barrier;
      if (!w.constraints.empty()) summary["constraint_residuals"] = residuals_json(last.optimization.constraint_residuals);
      optimal = last.evaluation;
      have_optimal = optimal.ok;
      summary["analysis"]["optimal"] = path_json(optimal.path);
    } else if (ss.stages.size() >= 2) {
      const StageResult& last = ss.stages[ss.stages.size() - 2];
      summary["design"] = design_json(w.design, last.optimization.design);
      summary["objective"]["optimal"] = last.optimization.objective;
    }
    staged_plots = [&, stage_profiles, unopt_profiles](bool can_render) {
#ifdef ORISTUDIO_HAVE_RENDER
      if (!can_render || !w.output.plots) return;
      auto overlay = [&](const std::vector<std::pair<std::string, PathResult>>& prof, const std::string& title, const std::string& file) {
        std::vector<render::Series> ser;
        for (const auto& sp : prof) {
          render::Series s;
          s.name = sp.first;
          for (const auto& st : sp.second.states) { s.x.push_back(st.displacement); s.y.push_back(st.energy.total()); }
          ser.push_back(s);
        }
        out.plot(ser, title, "prescribed displacement", "stored energy", file);
      };
      if (!stage_profiles.empty()) overlay(stage_profiles, "Energy profiles of the optimized design per stage", "energy_stages.png");
      if (!unopt_profiles.empty()) overlay(unopt_profiles, "Energy profiles of the unoptimized design per stage", "energy_unoptimized_stages.png");
      if (!stage_profiles.empty()) {
        std::vector<render::Series> ser(w.design.size());
        for (size_t k = 0; k < w.design.size(); ++k) ser[k].name = w.design[k].name;
        for (size_t st = 0; st < summary["stages"].size(); ++st)
          for (size_t k = 0; k < w.design.size(); ++k) {
            ser[k].x.push_back(static_cast<double>(st));
            ser[k].y.push_back(summary["stages"][st]["design"][w.design[k].name].get<double>());
          }
        out.plot(ser, "Design variables across stages", "stage", "value", "design_stages.png");
      }
#else
      (void)can_render;
#endif
    };
  }
  if (w.optimize && w.output.csv && initial.ok) {
    try {
      make_dirs(out.dir);
      hist.write(out.dir + "/history.csv");
      out.add(out.dir + "/history.csv");
    } catch (const std::exception& e) {
      log.warn(e.what());
      code = kExitOutput;
    }
  }
  if (!w.optimize) summary["design"] = design_json(w.design, p0);
  summary["status"] = status;
  summary["message"] = message;

  // Outputs.
  const auto tw = Clock::now();
  try {
    make_dirs(out.dir);
    bool can_render = false;
#ifdef ORISTUDIO_HAVE_RENDER
    std::unique_ptr<render::DisplayGuard> display;
    if (w.output.png || w.output.plots) {
      display = std::make_unique<render::DisplayGuard>();
      can_render = display->available();
      if (!can_render) {
        out.warnings.push_back("no PNG images: " + display->message());
        log.warn("no PNG images: " + display->message() + " (every other output is written)");
      }
    }
#endif
    if (initial.path.states.size() > 0) write_design_outputs("initial", initial.scene, initial.path, w, out, can_render, log);
    if (have_optimal) write_design_outputs("optimal", optimal.scene, optimal.path, w, out, can_render, log);
#ifdef ORISTUDIO_HAVE_RENDER
    if (can_render && w.output.plots && !conv.empty()) {
      std::vector<render::Series> obj, opt;
      // Stages follow each other along one iteration axis (stage k starts after stage k-1's last
      // iteration), so the whole continuation reads left to right.
      double offset = 0;
      for (size_t st = 0; st < conv.size(); ++st) {
        render::Series a, b;
        a.name = b.name = conv.size() > 1 ? "stage " + std::to_string(st) : std::string("objective");
        if (conv.size() == 1) b.name = "first-order optimality";
        double last = 0;
        for (size_t k = 0; k < conv[st].x.size(); ++k) {
          const double x = conv[st].x[k] + offset;
          last = std::max(last, x);
          a.x.push_back(x);
          a.y.push_back(conv[st].y[k]);
          if (std::isfinite(conv[st].z[k]) && conv[st].z[k] > 0) { b.x.push_back(x); b.y.push_back(conv[st].z[k]); }
        }
        if (!conv[st].x.empty()) offset = last + 1;
        // A stage that converged at once has a single point: draw it as a marker.
        if (a.x.size() < 2) a.style = "points";
        if (b.x.size() < 2) b.style = "points";
        obj.push_back(a);
        if (!b.x.empty()) opt.push_back(b);
      }
      const std::string xlabel = conv.size() > 1 ? "iteration (the stages in sequence)" : "iteration";
      out.plot(obj, "Convergence of the objective", xlabel, "objective", "convergence_objective.png");
      if (!opt.empty())
        out.plot(opt, "Convergence of the first-order optimality", xlabel, "first-order optimality",
                 "convergence_optimality.png", true);
    }
#endif
    if (staged_plots) staged_plots(can_render);
#ifdef ORISTUDIO_HAVE_RENDER
    if (can_render && w.output.plots && !bif_segments.empty()) {
      // One colour per branch; stable runs solid, unstable runs dashed.
      const std::array<std::array<double, 3>, 8> pal = {{{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05}, {0.17, 0.63, 0.17},
                                                         {0.84, 0.15, 0.16}, {0.58, 0.4, 0.74}, {0.55, 0.34, 0.29},
                                                         {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5}}};
      std::vector<render::Series> ser;
      std::set<std::pair<int, bool>> named;
      for (const auto& seg : bif_segments) {
        render::Series se;
        se.x = seg.x;
        se.y = seg.y;
        se.style = seg.stable ? "line" : "dashed";
        if (se.x.size() < 2) se.style = "points";
        se.color = pal[seg.branch % pal.size()];
        se.name = "branch " + std::to_string(seg.branch) + (seg.stable ? " stable" : " unstable");
        if (!named.insert({seg.branch, seg.stable}).second) se.name = "";
        ser.push_back(se);
      }
      out.plot(ser, "Bifurcation diagram (solid: stable, dashed: unstable)", "prescribed displacement",
               "stored energy", "bifurcation.png");
    }
#endif
  } catch (const std::exception& e) {
    log.warn(std::string("output failed: ") + e.what());
    out.warnings.push_back(std::string("output failed: ") + e.what());
    code = kExitOutput;
  }
  summary["timings"]["output_s"] = seconds_since(tw);
  summary["timings"]["total_s"] = seconds_since(t0);
  summary["warnings"] = out.warnings;
  summary["exit_code"] = code;
  out.files.push_back("summary.json");
  summary["files"] = out.files;
  try {
    make_dirs(out.dir);
    write_file_atomic(out.dir + "/summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "oristudio: error: " << e.what() << "\n";
    return kExitOutput;
  }
  if (code == kExitOk) log.info(message + "; outputs in " + out.dir);
  else std::cerr << "oristudio: " << (code == kExitSolver ? "solver/optimizer failure: " : "error: ") << message
                 << " (outputs in " << out.dir << ")\n";
  return code;
}

}  // namespace oristudio::studio
