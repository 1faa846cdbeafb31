// PNG plots (render layer): energy profiles by element family, convergence of the optimizer,
// a staged run's profiles and designs across stages, the bifurcation diagram.
#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "outputs/render_writers.h"

namespace oristudio::studio {

// The families' energies, the total split into stable (solid) and unstable (dashed)
// stretches, the located critical points, the branch switches and the states drawn as frames.
std::vector<render::Series> energy_profile_series(const DesignOutput& d, const RunResults& run) {
  const DisplacementAxis& axis = run.axis;
  const auto& states = d.path->states;
  std::vector<render::Series> series(3);
  series[0].name = "bars";
  series[1].name = "springs / folds";
  series[2].name = "bending";
  for (const auto& s : states) {
    for (auto& se : series) se.x.push_back(axis.at(s));
    series[0].y.push_back(s.energy.bar);
    series[1].y.push_back(s.energy.spring + s.energy.fold);
    series[2].y.push_back(s.energy.bend);
  }
  if (d.scene->model.hinges.empty()) series.erase(series.begin() + 2);
  bool named[2] = {false, false};
  for (size_t i = 0; i < states.size();) {
    size_t j = i;
    while (j + 1 < states.size() && states[j + 1].stable == states[i].stable) ++j;
    render::Series t;
    const bool stable = states[i].stable;
    t.name = named[stable]                   ? ""
             : !run.workflow->path.stability ? "total"
                                             : (stable ? "total, stable" : "total, unstable");
    named[stable] = true;
    t.style = stable ? "line" : "dashed";
    t.color = {0.1, 0.1, 0.1};
    // Each stretch reaches to the next state, so the curve is unbroken.
    for (size_t k = i; k <= std::min(j + 1, states.size() - 1); ++k) {
      t.x.push_back(axis.at(states[k]));
      t.y.push_back(states[k].energy.total());
    }
    series.push_back(t);
    i = j + 1;
  }
  // Markers: frames small grey dots, critical points red diamonds, branch switches purple squares.
  render::Series crit, branch, frames;
  crit.name = "critical points";
  crit.color = {0.84, 0.1, 0.1}, crit.marker = "diamond", crit.marker_size = 13;
  branch.name = "branch switches";
  branch.color = {0.5, 0.2, 0.7}, branch.marker = "square", branch.marker_size = 11;
  frames.color = {0.4, 0.4, 0.4}, frames.marker_size = 8;
  for (const PathEvent& e : d.path->events) {
    if (e.step < 1 || e.step >= static_cast<int>(states.size())) continue;
    if (e.kind == "critical-point") {
      crit.x.push_back(axis.at(e, *d.scene));
      // Between the two increments that bracket it, unless it was located by re-solving.
      const double a = states[e.step - 1].energy.total(), b = states[e.step].energy.total();
      const double x0 = axis.at(states[e.step - 1]), x1 = axis.at(states[e.step]);
      const double w = x1 != x0 ? std::clamp((crit.x.back() - x0) / (x1 - x0), 0.0, 1.0) : 1.0;
      crit.y.push_back(e.refined ? e.energy_at : a + w * (b - a));
    } else if (e.kind == "branch-switch") {
      branch.x.push_back(axis.at(states[e.step]));
      branch.y.push_back(states[e.step].energy.total());
    }
  }
  const OutputOptions& o = run.workflow->output;
  if (o.png) {
    frames.name = "frames drawn";
    for (size_t k : frame_selection(states.size(), o.png_every, o.png_frames)) {
      frames.x.push_back(axis.at(states[k]));
      frames.y.push_back(states[k].energy.total());
    }
  }
  for (render::Series* m : {&frames, &crit, &branch}) {
    if (m->x.empty()) continue;
    m->style = "points";
    series.push_back(*m);
  }
  return series;
}

namespace {

using Series = std::vector<render::Series>;

class PlotWriter : public OutputWriter {
 public:
  explicit PlotWriter(std::shared_ptr<RenderSession> s) : session_(std::move(s)) {}
  const char* name() const override { return "plots"; }

  void write(const RunResults& run, OutputFiles& out) override {
    const bool any = !run.designs().empty() || !run.history.empty() || !run.stages.empty() || run.bifurcation;
    if (!any || !session_->available(out)) return;
    for (const DesignOutput& d : run.designs()) energy_profile(d, run, out);
    if (!run.history.empty()) convergence(run.history, out);
    if (!run.stages.empty()) stages(run, out);
    if (run.bifurcation) bifurcation(*run.bifurcation, run, out);
  }

 private:
  std::shared_ptr<RenderSession> session_;

  /// Renders a plot into `file` (relative to the output folder) and lists it.
  static void plot(const Series& series, const std::string& title, const std::string& xlabel, const std::string& ylabel,
                   const std::string& file, OutputFiles& out, bool log_y = false) {
    render::PlotOptions po;
    po.title = title;
    po.xlabel = xlabel;
    po.ylabel = ylabel;
    po.log_y = log_y;
    render::render_plot(series, po, out.path(file));
    out.add(file);
  }

  static void energy_profile(const DesignOutput& d, const RunResults& run, OutputFiles& out) {
    plot(energy_profile_series(d, run), "Energy profile, " + d.tag + " design", run.axis.label(), "stored energy",
         "energy_" + d.tag + ".png", out);
  }

  // Stages follow each other along one iteration axis (stage k starts after stage k-1's last
  // iteration), so the whole continuation reads left to right.
  static void convergence(const std::vector<HistoryRow>& history, OutputFiles& out) {
    int nstages = 0;
    for (const auto& h : history) nstages = std::max(nstages, h.stage + 1);
    Series obj, opt;
    double offset = 0;
    for (int st = 0; st < nstages; ++st) {
      render::Series a, b;
      a.name = b.name = nstages > 1 ? "stage " + std::to_string(st) : std::string("objective");
      if (nstages == 1) b.name = "first-order optimality";
      double last = 0;
      for (const auto& h : history) {
        if (h.stage != st) continue;
        const double x = h.record.iteration + offset, z = h.record.first_order_optimality;
        last = std::max(last, x);
        a.x.push_back(x);
        a.y.push_back(h.record.objective);
        if (std::isfinite(z) && z > 0) {
          b.x.push_back(x);
          b.y.push_back(z);
        }
      }
      if (!a.x.empty()) offset = last + 1;
      // A stage that converged at once has a single point: draw it as a marker.
      if (a.x.size() < 2) a.style = "points";
      if (b.x.size() < 2) b.style = "points";
      obj.push_back(a);
      if (!b.x.empty()) opt.push_back(b);
    }
    const std::string xlabel = nstages > 1 ? "iteration (the stages in sequence)" : "iteration";
    plot(obj, "Convergence of the objective", xlabel, "objective", "convergence_objective.png", out);
    if (!opt.empty())
      plot(opt, "Convergence of the first-order optimality", xlabel, "first-order optimality",
           "convergence_optimality.png", out, true);
  }

  static void stages(const RunResults& run, OutputFiles& out) {
    const Workflow& w = *run.workflow;
    Series optimized, unoptimized;
    auto profile = [&](const std::string& name, const PathResult& p) {
      render::Series s;
      s.name = name;
      for (const auto& st : p.states) {
        s.x.push_back(run.axis.at(st));
        s.y.push_back(st.energy.total());
      }
      return s;
    };
    for (const StageRecord& s : run.stages) {
      optimized.push_back(profile(s.tag, s.result.evaluation.path));
      if (s.unoptimized.ok) unoptimized.push_back(profile(s.tag, s.unoptimized.path));
    }
    plot(optimized, "Energy profiles of the optimized design per stage", run.axis.label(), "stored energy",
         "energy_stages.png", out);
    if (!unoptimized.empty())
      plot(unoptimized, "Energy profiles of the unoptimized design per stage", run.axis.label(), "stored energy",
           "energy_unoptimized_stages.png", out);
    Series design(w.design.size());
    for (size_t k = 0; k < w.design.size(); ++k) design[k].name = w.design[k].name;
    for (size_t st = 0; st < run.stages.size(); ++st)
      for (size_t k = 0; k < w.design.size(); ++k) {
        design[k].x.push_back(static_cast<double>(st));
        design[k].y.push_back(run.stages[st].result.optimization.design[k]);
      }
    plot(design, "Design variables across stages", "stage", "value", "design_stages.png", out);
  }

  // One colour per branch; stable runs solid, unstable runs dashed.
  static void bifurcation(const BifurcationDiagram& bd, const RunResults& run, OutputFiles& out) {
    const std::vector<DiagramSegment> segments = stability_segments(bd);
    if (segments.empty()) return;
    const std::array<std::array<double, 3>, 8> pal = {{{0.12, 0.47, 0.71},
                                                       {1.0, 0.5, 0.05},
                                                       {0.17, 0.63, 0.17},
                                                       {0.84, 0.15, 0.16},
                                                       {0.58, 0.4, 0.74},
                                                       {0.55, 0.34, 0.29},
                                                       {0.89, 0.47, 0.76},
                                                       {0.5, 0.5, 0.5}}};
    Series ser;
    std::set<std::pair<int, bool>> named;
    for (const auto& seg : segments) {
      render::Series se;
      for (double x : seg.x) se.x.push_back(run.axis.from_core(x, run.initial.scene));
      se.y = seg.y;
      se.style = seg.stable ? "line" : "dashed";
      if (se.x.size() < 2) se.style = "points";
      se.color = pal[seg.branch % pal.size()];
      se.name = "branch " + std::to_string(seg.branch) + (seg.stable ? " stable" : " unstable");
      if (!named.insert({seg.branch, seg.stable}).second) se.name = "";
      ser.push_back(se);
    }
    plot(ser, "Bifurcation diagram (solid: stable, dashed: unstable)", run.axis.label(), "stored energy",
         "bifurcation.png", out);
  }
};

}  // namespace

std::unique_ptr<OutputWriter> make_plot_writer(std::shared_ptr<RenderSession> session) {
  return std::make_unique<PlotWriter>(std::move(session));
}

}  // namespace oristudio::studio
