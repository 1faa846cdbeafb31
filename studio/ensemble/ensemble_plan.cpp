// The cases of an ensemble block (ensemble.h): grids, samples, starts and imperfect copies.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ensemble/ensemble.h"
#include "common/sampling.h"

namespace oristudio::studio {

namespace {

// The shortest of %.15g, %.16g, %.17g that reads back to `v`.
std::string exact_text(double v) {
  char buf[40];
  for (int p = 15; p <= 17; ++p) {
    std::snprintf(buf, sizeof(buf), "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// A value at u in [0, 1] of a range (linear or log).
double at(const EnsembleParameter& p, double u) {
  if (u <= 0) return p.from;  // the end points exactly
  if (u >= 1) return p.to;
  if (p.log) return std::exp(std::log(p.from) + u * (std::log(p.to) - std::log(p.from)));
  return p.from + u * (p.to - p.from);
}

// The values of a parameter in a grid.
std::vector<std::string> grid_values(const EnsembleParameter& p) {
  if (!p.range) return p.values;
  std::vector<std::string> v;
  for (int k = 0; k < p.count; ++k) v.push_back(exact_text(p.count == 1 ? p.from : at(p, double(k) / (p.count - 1))));
  return v;
}

void sweep_cases(const Workflow& w, EnsemblePlan& plan) {
  const EnsembleOptions& e = w.ensemble;
  for (const auto& p : e.parameters) plan.columns.push_back(p.key);
  if (e.sample != "grid") {
    const int dim = static_cast<int>(e.parameters.size());
    const auto pts = e.sample == "lhs"      ? latin_hypercube(e.samples, dim, e.seed)
                     : e.sample == "halton" ? halton(e.samples, dim, e.seed)
                                            : sobol(e.samples, dim, e.seed);
    for (int i = 0; i < e.samples; ++i) {
      EnsembleCase c{i, {}};
      for (int d = 0; d < dim; ++d)
        c.values.push_back({e.parameters[d].key, exact_text(at(e.parameters[d], pts[i][d]))});
      plan.cases.push_back(c);
    }
    return;
  }
  std::vector<std::vector<std::string>> values;
  size_t total = 1;
  for (const auto& p : e.parameters) {
    values.push_back(grid_values(p));
    total *= values.back().size();
  }
  for (size_t i = 0; i < total; ++i) {
    EnsembleCase c{static_cast<int>(i), {}};
    size_t rest = i;
    std::vector<std::pair<std::string, std::string>> v(values.size());
    for (size_t d = values.size(); d-- > 0;) {  // the last parameter varies fastest
      v[d] = {e.parameters[d].key, values[d][rest % values[d].size()]};
      rest /= values[d].size();
    }
    c.values = v;
    plan.cases.push_back(c);
  }
  plan.grid = values;
}

std::vector<std::string> imperfection_columns() {
  return {"imperfection.amplitude", "imperfection.distribution", "imperfection.seed"};
}

// The imperfection of copy `copy`: its seed follows from the ensemble's seed and the copy's
// number only, so every cell of a sweep sees the same perturbations (common random numbers: a
// difference between two cells is the design's, not the draw's).
std::vector<std::pair<std::string, std::string>> imperfection_values(const EnsembleOptions& e, int copy) {
  const auto k = imperfection_columns();
  return {{k[0], exact_text(e.amplitude)}, {k[1], e.distribution}, {k[2], std::to_string(case_seed(e.seed, copy))}};
}

// Every cell of the sweep in `plan` becomes e.copies imperfect copies, numbered cell by cell.
void add_copies(const EnsembleOptions& e, EnsemblePlan& plan) {
  std::vector<EnsembleCase> cells;
  cells.swap(plan.cases);
  for (const auto& k : imperfection_columns()) plan.columns.push_back(k);
  plan.copies = e.copies;
  for (const EnsembleCase& cell : cells)
    for (int j = 0; j < e.copies; ++j) {
      EnsembleCase c{static_cast<int>(plan.cases.size()), cell.values};
      for (auto& kv : imperfection_values(e, j)) c.values.push_back(kv);
      plan.cases.push_back(c);
    }
}

}  // namespace

EnsemblePlan make_plan(const Workflow& w) {
  EnsemblePlan plan;
  const EnsembleOptions& e = w.ensemble;
  if (e.multistart) {
    plan.kind = "multistart";
    const int dim = static_cast<int>(w.design.size());
    for (int k = 0; k < dim; ++k) plan.columns.push_back("design." + std::to_string(k) + ".initial");
    const auto pts = latin_hypercube(e.starts, dim, e.seed);
    for (int i = 0; i < e.starts; ++i) {
      EnsembleCase c{i, {}};
      for (int k = 0; k < dim; ++k) {
        const DesignVariable& v = w.design[k];
        c.values.push_back({plan.columns[k], exact_text(v.lower + pts[i][k] * (v.upper - v.lower))});
      }
      plan.cases.push_back(c);
    }
  } else if (e.imperfections && e.parameters.empty()) {
    plan.kind = "imperfections";
    plan.columns = imperfection_columns();
    for (int i = 0; i < e.copies; ++i) plan.cases.push_back({i, imperfection_values(e, i)});
  } else {
    plan.kind = "sweep";
    sweep_cases(w, plan);
    plan.sweep_columns = plan.columns.size();
    if (e.imperfections) add_copies(e, plan);
  }
  return plan;
}

std::vector<std::string> case_overrides(const Workflow& w, const EnsembleCase& c,
                                        const std::vector<std::string>& sets) {
  std::vector<std::string> o = sets;
  for (const auto& kv : c.values) o.push_back(kv.first + "=" + kv.second);
  if (w.ensemble.case_outputs == "minimal")
    for (const char* k : {"output.vtu=false", "output.png=false", "output.plots=false"}) o.push_back(k);
  o.push_back("ensemble=~");
  return o;
}

std::string case_name(int id, size_t count) {
  std::string s = std::to_string(id);
  const size_t width = std::max<size_t>(4, std::to_string(count == 0 ? 0 : count - 1).size());
  return std::string(width > s.size() ? width - s.size() : 0, '0') + s;
}

}  // namespace oristudio::studio
