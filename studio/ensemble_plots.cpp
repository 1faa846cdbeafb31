// The pictures of an ensemble (render layer; compiled only with it): a 1D sweep's barrier curve
// with its verdicts, a 2D sweep's verdict map, a multi-start's distinct optima.
#include <oristudio/render/render.h>

#include <cstdlib>

#include "ensemble.h"

namespace oristudio::studio {

namespace {

using render::Series;

// The values of column `k` as numbers; false when one is not a number (e.g. fidelity names).
bool numbers(const EnsemblePlan& plan, size_t k, std::vector<double>* v) {
  for (const auto& c : plan.cases) {
    const std::string& t = c.values.at(k).second;
    char* end = nullptr;
    const double x = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') return false;
    v->push_back(x);
  }
  return true;
}

Series points(const std::string& name, std::array<double, 3> color) {
  Series s;
  s.name = name;
  s.style = "points";
  s.color = color;
  return s;
}

constexpr std::array<double, 3> kBistable{0.10, 0.60, 0.20}, kMonostable{0.15, 0.35, 0.85}, kFailed{0.85, 0.15, 0.15};

}  // namespace

std::vector<std::string> write_ensemble_plots(const Workflow& w, const EnsemblePlan& plan,
                                              const std::vector<CaseResult>& results, const std::string& dir,
                                              std::string* warning) {
  std::vector<std::string> files;
  const bool sweep1 = plan.kind == "sweep" && plan.columns.size() == 1,
             sweep2 = plan.kind == "sweep" && plan.columns.size() == 2;
  if (!w.output.plots || !(sweep1 || sweep2 || plan.kind == "multistart")) return files;
  std::vector<double> x, y;
  if ((sweep1 || sweep2) && !numbers(plan, 0, &x)) return files;
  if (sweep2 && !numbers(plan, 1, &y)) return files;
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
      s.name = "optimum " + std::to_string(series.size() + 1);
      s.x = {o["objective"].get<double>(), o["objective"].get<double>()};
      s.y = {0.0, o["starts"].get<double>()};
      series.push_back(s);
    }
    po.title = "Distinct optima of " + std::to_string(results.size()) + " starts";
    po.xlabel = "objective";
    po.ylabel = "starts that reached it";
    file = "ensemble_optima.png";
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
    for (Series* s : {&b, &m, &f})
      if (!s->x.empty()) series.push_back(*s);
    po.title = sweep2 ? "Verdict map (" + std::to_string(results.size()) + " cases)" : "Energy barrier and verdict";
    po.xlabel = plan.columns[0];
    po.ylabel = sweep2 ? plan.columns[1] : "energy barrier";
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
