// The pictures of an ensemble (render layer; compiled only with it): a 1D sweep's barrier curve
// with its verdicts, a 2D sweep's verdict map with barrier contours, a multi-start's distinct
// optima, the barriers of imperfect copies.
#include <oristudio/render/render.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>

#include "ensemble/contours.h"
#include "ensemble/ensemble.h"

namespace oristudio::studio {

namespace {

using render::Series;

// `t` as a number; false when it is not one (e.g. a fidelity name).
bool number(const std::string& t, double* x) {
  char* end = nullptr;
  *x = std::strtod(t.c_str(), &end);
  return end != t.c_str() && *end == '\0';
}

// Every text of `texts` as a number; false when one is not a number.
bool numbers(const std::vector<std::string>& texts, std::vector<double>* v) {
  for (const std::string& t : texts) {
    double x;
    if (!number(t, &x)) return false;
    v->push_back(x);
  }
  return true;
}

// The values of column `k` as numbers; false when one is not a number.
bool numbers(const EnsemblePlan& plan, size_t k, std::vector<double>* v) {
  std::vector<std::string> texts;
  for (const auto& c : plan.cases) texts.push_back(c.values.at(k).second);
  return numbers(texts, v);
}

Series points(const std::string& name, std::array<double, 3> color) {
  Series s;
  s.name = name;
  s.style = "points";
  s.color = color;
  return s;
}

constexpr std::array<double, 3> kBistable{0.10, 0.60, 0.20}, kMonostable{0.15, 0.35, 0.85}, kFailed{0.85, 0.15, 0.15};

// The order that sorts `v` increasingly; empty when two values are equal (not grid lines).
std::vector<size_t> grid_order(const std::vector<double>& v) {
  std::vector<size_t> o(v.size());
  std::iota(o.begin(), o.end(), 0);
  std::sort(o.begin(), o.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  for (size_t k = 1; k < o.size(); ++k)
    if (!(v[o[k - 1]] < v[o[k]])) return {};
  return o;
}

// Contour lines of the energy barrier over a two-parameter grid (plan.grid; the last parameter
// fastest): a monostable case has barrier 0, a failed or undecided one none.
std::vector<Series> barrier_contours(const EnsemblePlan& plan, const std::vector<CaseResult>& results) {
  std::vector<double> xl, yl;
  if (plan.grid.size() != 2 || !numbers(plan.grid[0], &xl) || !numbers(plan.grid[1], &yl)) return {};
  const size_t nx = xl.size(), ny = yl.size();
  if (nx < 2 || ny < 2) return {};
  const auto ox = grid_order(xl), oy = grid_order(yl);
  if (ox.empty() || oy.empty()) return {};
  std::map<int, const CaseResult*> by_id;
  for (const CaseResult& r : results) by_id[r.id] = &r;
  std::vector<double> gx(nx), gy(ny), f(nx * ny, NAN);
  double top = 0;
  for (size_t i = 0; i < nx; ++i) gx[i] = xl[ox[i]];
  for (size_t j = 0; j < ny; ++j) gy[j] = yl[oy[j]];
  for (size_t i = 0; i < nx; ++i)
    for (size_t j = 0; j < ny; ++j) {
      const auto it = by_id.find(static_cast<int>(ox[i] * ny + oy[j]));
      if (it == by_id.end() || !it->second->ok() || !it->second->bistable) continue;
      const CaseResult& r = *it->second;
      f[i * ny + j] = !*r.bistable ? 0.0 : r.barrier.value_or(NAN);
      if (std::isfinite(f[i * ny + j])) top = std::max(top, f[i * ny + j]);
    }
  std::vector<Series> lines;
  const auto levels = contour_levels(0, top, 3);
  for (size_t k = 0; k < levels.size(); ++k) {
    Series s;
    char name[64];
    std::snprintf(name, sizeof name, "barrier %g", levels[k]);
    s.name = name;
    s.style = "segments";
    const double shade = 0.55 - 0.2 * k;
    s.color = {shade, shade * 0.8, 0.1 + shade * 0.5};
    for (const ContourSegment& c : contour_segments(gx, gy, f, levels[k])) {
      s.x.insert(s.x.end(), {c.x0, c.x1});
      s.y.insert(s.y.end(), {c.y0, c.y1});
    }
    if (!s.x.empty()) lines.push_back(s);
  }
  return lines;
}

// The empirical distribution of the barrier over the bistable copies, with P(bistable) in the
// title.
std::vector<Series> imperfection_barriers(const Workflow& w, const EnsemblePlan& plan,
                                          const std::vector<CaseResult>& results, render::PlotOptions* po) {
  std::vector<double> b;
  for (const CaseResult& r : results)
    if (r.ok() && r.bistable && *r.bistable && r.barrier) b.push_back(*r.barrier);
  std::sort(b.begin(), b.end());
  const nlohmann::json st = ensemble_statistics(w, plan, results);
  char title[160];
  if (st.contains("p_bistable"))
    std::snprintf(title, sizeof title, "P(bistable) = %.3g, 95%% [%.3g, %.3g], of %ld copies",
                  st["p_bistable"].get<double>(), st["p_bistable_95"][0].get<double>(),
                  st["p_bistable_95"][1].get<double>(), st["sample_size"].get<long>());
  else
    std::snprintf(title, sizeof title, "No copy decided (%zu copies)", results.size());
  po->title = title;
  po->xlabel = "energy barrier of a bistable copy";
  po->ylabel = "fraction of bistable copies with a lower barrier";
  Series s = points("bistable copies", kBistable);
  s.style = b.size() >= 2 ? "line" : "points";
  for (size_t k = 0; k < b.size(); ++k) {
    s.x.push_back(b[k]);
    s.y.push_back(double(k + 1) / b.size());
  }
  if (b.empty()) return {};
  return {s};
}

// A sweep of imperfect copies: P(bistable) of each cell, against one parameter (with its 95 %
// interval) or as a map of two, each cell classed by its share of bistable copies.
std::vector<Series> robustness(const Workflow& w, const EnsemblePlan& plan, const std::vector<CaseResult>& results,
                               render::PlotOptions* po) {
  const nlohmann::json st = ensemble_statistics(w, plan, results);
  const auto value = [&](const nlohmann::json& cell, size_t k, double* v) {
    return number(cell["values"][plan.columns[k]].get<std::string>(), v);
  };
  const bool map = plan.sweep_columns == 2;
  Series p, band, hi, robust = points(">= 95 % of copies bistable", kBistable),
                      never = points("<= 5 % of copies bistable", kMonostable),
                      sensitive = points("sensitive to imperfections", {0.90, 0.60, 0.05});
  p.name = "P(bistable)";
  band.name = "95 % interval";  // one outline: along the lower bounds, back along the upper
  band.style = "dashed";
  band.color = {0.5, 0.5, 0.5};
  for (const auto& cell : st["cells"]) {
    double u, v = 0;
    if (!value(cell, 0, &u) || (map && !value(cell, 1, &v))) return {};
    if (!cell.contains("p_bistable")) continue;
    const double pb = cell["p_bistable"].get<double>();
    if (map) {
      Series& s = pb >= 0.95 ? robust : pb <= 0.05 ? never : sensitive;
      s.x.push_back(u);
      s.y.push_back(v);
      continue;
    }
    p.x.push_back(u), p.y.push_back(pb);
    band.x.push_back(u), band.y.push_back(cell["p_bistable_95"][0].get<double>());
    hi.x.push_back(u), hi.y.push_back(cell["p_bistable_95"][1].get<double>());
  }
  const std::string copies = std::to_string(plan.copies) + " imperfect copies per cell, amplitude " +
                             plan.cases.at(0).values.at(plan.sweep_columns).second;
  po->xlabel = plan.columns[0];
  po->title = (map ? "Robustness map: " : "P(bistable): ") + copies;
  po->ylabel = map ? plan.columns[1] : "P(bistable)";
  band.x.insert(band.x.end(), hi.x.rbegin(), hi.x.rend());
  band.y.insert(band.y.end(), hi.y.rbegin(), hi.y.rend());
  std::vector<Series> out;
  for (Series* s : map ? std::vector<Series*>{&robust, &sensitive, &never} : std::vector<Series*>{&p, &band})
    if (!s->x.empty()) out.push_back(*s);
  return out;
}

}  // namespace

std::vector<std::string> write_ensemble_plots(const Workflow& w, const EnsemblePlan& plan,
                                              const std::vector<CaseResult>& results, const std::string& dir,
                                              std::string* warning) {
  std::vector<std::string> files;
  const bool sweep1 = plan.kind == "sweep" && plan.sweep_columns == 1,
             sweep2 = plan.kind == "sweep" && plan.sweep_columns == 2;
  if (!w.output.plots || !(sweep1 || sweep2 || plan.kind == "multistart" || plan.kind == "imperfections")) return files;
  std::vector<double> x, y;
  if ((sweep1 || sweep2) && plan.copies == 0 && !numbers(plan, 0, &x)) return files;
  if (sweep2 && plan.copies == 0 && !numbers(plan, 1, &y)) return files;
  render::DisplayGuard display;
  if (!display.available()) {
    *warning = "no ensemble plots: " + display.message();
    return files;
  }
  render::PlotOptions po;
  std::vector<Series> series;
  std::string file;
  if (plan.kind == "multistart") {
    // One stick per distinct optimum: its objective, and how many starts reached it.
    const nlohmann::json m = ensemble_statistics(w, plan, results);
    for (const auto& o : m["optima"]) {
      Series s;
      s.name = "optimum " + std::to_string(series.size() + 1) + (o["design"].size() <= 3 ? ":" : "");
      for (const auto& [name, value] : o["design"].items()) {
        if (o["design"].size() > 3) break;  // a long design would hide the chart behind its legend
        char v[32];
        std::snprintf(v, sizeof v, "%.4g", value.get<double>());
        s.name += " " + name + " " + v;
      }
      s.x = {o["objective"].get<double>(), o["objective"].get<double>()};
      s.y = {0.0, o["starts"].get<double>()};
      series.push_back(s);
    }
    po.title = "Distinct optima of " + std::to_string(results.size()) + " starts";
    po.xlabel = "objective";
    po.ylabel = "starts that reached it";
    file = "ensemble_optima.png";
  } else if (plan.copies > 0) {
    series = robustness(w, plan, results, &po);
    po.margin = sweep2 ? 0.2 : 0;
    file = sweep2 ? "ensemble_robustness_map.png" : "ensemble_robustness.png";
  } else if (plan.kind == "imperfections") {
    series = imperfection_barriers(w, plan, results, &po);
    file = "ensemble_imperfections.png";
  } else {
    Series b = points("bistable", kBistable), m = points("monostable", kMonostable), f = points("failed", kFailed),
           curve;
    curve.name = "barrier";
    for (const CaseResult& r : results) {
      const double u = x.at(r.id), v = sweep2 ? y.at(r.id) : r.barrier.value_or(0);
      Series& s = !r.ok() || !r.bistable ? f : *r.bistable ? b : m;
      s.x.push_back(u);
      s.y.push_back(v);
      if (sweep1 && r.ok() && r.barrier) {
        curve.x.push_back(u);
        curve.y.push_back(*r.barrier);
      }
    }
    if (sweep1 && curve.x.size() >= 2) series.push_back(curve);
    if (sweep2) series = barrier_contours(plan, results);
    for (Series* s : {&b, &m, &f})
      if (!s->x.empty()) series.push_back(*s);
    po.title = sweep2 ? "Verdict map (" + std::to_string(results.size()) + " cases)" : "Energy barrier and verdict";
    po.xlabel = plan.columns[0];
    po.ylabel = sweep2 ? plan.columns[1] : "energy barrier";
    po.margin = sweep2 ? 0.2 : 0;  // the cells at the map's edges drawn whole
    file = sweep2 ? "ensemble_map.png" : "ensemble_barrier.png";
  }
  if (series.empty()) return files;
  try {
    render::render_plot(series, po, dir + "/" + file);
    files.push_back(file);
  } catch (const std::exception& e) {
    *warning = file + ": " + e.what();
  }
  return files;
}

}  // namespace oristudio::studio
