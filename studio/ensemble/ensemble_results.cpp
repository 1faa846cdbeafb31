// What an ensemble reports (ensemble.h): each case's result from its summary.json, the tables,
// and the statistics of a multi-start and of imperfect copies.
#include <algorithm>
#include <cmath>

#include "ensemble/ensemble.h"
#include "common/finite.h"

namespace oristudio::studio {

using json = nlohmann::json;

namespace {

template <class T>
json opt(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}
template <class T>
std::optional<T> get(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<T>();
}
std::optional<double> number(const json& j, const std::vector<const char*>& path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return std::nullopt;
    p = &(*p)[k];
  }
  return p->is_number() ? std::optional<double>(p->get<double>()) : std::nullopt;
}

// RFC 4180: a cell with a comma, a quote or a line break is quoted, its quotes doubled.
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}
std::string num(const std::optional<double>& v, const std::string& what) { return number_text(v, what); }
std::string num(const std::optional<long>& v) { return v ? std::to_string(*v) : ""; }

}  // namespace

json CaseResult::to_json() const {
  json d = json::array();
  for (const auto& v : design) d.push_back(opt(v));
  return {{"id", id},
          {"status", status},
          {"exit_code", exit_code},
          {"reason", reason},
          {"objective", opt(objective)},
          {"barrier", opt(barrier)},
          {"second_displacement", opt(second_displacement)},
          {"second_energy", opt(second_energy)},
          {"bistable", opt(bistable)},
          {"iterations", opt(iterations)},
          {"newton_iterations", opt(newton_iterations)},
          {"design", d},
          {"time_s", time_s},
          {"rank", rank}};
}

CaseResult CaseResult::from_json(const json& j) {
  CaseResult r;
  r.id = j.at("id").get<int>();
  r.status = j.at("status").get<std::string>();
  r.exit_code = j.at("exit_code").get<int>();
  r.reason = j.at("reason").get<std::string>();
  r.objective = get<double>(j, "objective");
  r.barrier = get<double>(j, "barrier");
  r.second_displacement = get<double>(j, "second_displacement");
  r.second_energy = get<double>(j, "second_energy");
  r.bistable = get<bool>(j, "bistable");
  r.iterations = get<long>(j, "iterations");
  r.newton_iterations = get<long>(j, "newton_iterations");
  for (const auto& v : j.at("design"))
    r.design.push_back(v.is_null() ? std::nullopt : std::optional<double>(v.get<double>()));
  r.time_s = j.at("time_s").get<double>();
  r.rank = j.at("rank").get<int>();
  return r;
}

CaseResult case_result(const Workflow& w, const json& s, int id) {
  CaseResult r;
  r.id = id;
  r.status = s.value("status", "error");
  r.exit_code = s.value("exit_code", 1);
  if (r.exit_code != 0) r.reason = s.value("message", "");
  r.objective = number(s, {"objective", "optimal"});
  if (!r.objective && !w.optimize) r.objective = number(s, {"objective", "initial"});
  r.bistable = get<bool>(s, "bistable");
  r.barrier = get<double>(s, "energy_barrier");
  r.second_displacement = number(s, {"second_state", "displacement"});
  r.second_energy = number(s, {"second_state", "energy"});
  if (s.contains("stages") && s["stages"].is_array()) {
    long it = 0;
    for (const auto& st : s["stages"]) it += st.value("iterations", 0L);
    r.iterations = it;
  } else if (s.contains("iterations")) {
    r.iterations = s["iterations"].get<long>();
  }
  const char* tag = w.optimize ? "optimal" : "initial";
  if (const auto n = number(s, {"analysis", tag, "newton_iterations"})) r.newton_iterations = static_cast<long>(*n);
  if (w.optimize)
    for (const auto& v : w.design) r.design.push_back(number(s, {"design", v.name.c_str()}));
  r.time_s = number(s, {"timings", "total_s"}).value_or(0);
  return r;
}

std::string ensemble_table(const Workflow& w, const EnsemblePlan& plan, const std::vector<CaseResult>& results) {
  std::string t = "case";
  for (const auto& c : plan.columns) t += "," + csv_cell(c);
  t += ",status,exit_code,objective,bistable,barrier,second_displacement,second_energy,iterations,newton_iterations";
  if (w.optimize)
    for (const auto& v : w.design) t += "," + csv_cell("design." + v.name);
  t += ",reason\n";
  for (const CaseResult& r : results) {
    const std::string row = "case " + std::to_string(r.id);
    t += std::to_string(r.id);
    for (const auto& kv : plan.cases.at(r.id).values) t += "," + csv_cell(kv.second);
    t += "," + csv_cell(r.status) + "," + std::to_string(r.exit_code) + "," + num(r.objective, row + " objective") +
         "," + (r.bistable ? (*r.bistable ? "1" : "0") : "") + "," + num(r.barrier, row + " barrier") + "," +
         num(r.second_displacement, row + " second_displacement") + "," + num(r.second_energy, row + " second_energy") +
         "," + num(r.iterations) + "," + num(r.newton_iterations);
    if (w.optimize)
      for (size_t k = 0; k < w.design.size(); ++k)
        t += "," + (k < r.design.size() ? num(r.design[k], row + " design") : std::string());
    t += "," + csv_cell(r.reason) + "\n";
  }
  return t;
}

std::string timings_table(const std::vector<CaseResult>& results) {
  std::string t = "case,rank,time_s\n";
  for (const CaseResult& r : results)
    t += std::to_string(r.id) + "," + std::to_string(r.rank) + "," + number_text(r.time_s, "time") + "\n";
  return t;
}

namespace {

// Distinct optima of a multi-start: the converged starts in order of objective (then id), each
// joining the first optimum whose best design is within `tolerance` of each variable's range.
json distinct_optima(const Workflow& w, const std::vector<CaseResult>& results) {
  std::vector<const CaseResult*> ok;
  for (const auto& r : results) {
    bool full = r.ok() && r.objective && r.design.size() == w.design.size();
    for (const auto& v : r.design) full = full && v.has_value();
    if (full) ok.push_back(&r);
  }
  std::sort(ok.begin(), ok.end(), [](const CaseResult* a, const CaseResult* b) {
    return *a->objective != *b->objective ? *a->objective < *b->objective : a->id < b->id;
  });
  std::vector<std::vector<const CaseResult*>> groups;
  for (const CaseResult* r : ok) {
    auto same = [&](const CaseResult* best) {
      for (size_t k = 0; k < w.design.size(); ++k)
        if (std::abs(*r->design[k] - *best->design[k]) > w.ensemble.tolerance * (w.design[k].upper - w.design[k].lower))
          return false;
      return true;
    };
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& gr) { return same(gr.front()); });
    if (g == groups.end())
      groups.push_back({r});
    else
      g->push_back(r);
  }
  json optima = json::array();
  for (const auto& g : groups) {
    json design = json::object(), cases = json::array();
    for (size_t k = 0; k < w.design.size(); ++k) design[w.design[k].name] = *g.front()->design[k];
    for (const CaseResult* r : g) cases.push_back(r->id);
    optima.push_back(
        {{"objective", *g.front()->objective}, {"design", design}, {"starts", g.size()}, {"cases", cases}});
  }
  return {{"starts", results.size()},
          {"converged", ok.size()},
          {"tolerance", w.ensemble.tolerance},
          {"distinct_optima", optima.size()},
          {"optima", optima}};
}

// P(bistable) over the copies that gave a verdict, with a 95 % Wilson interval, and the barrier's
// spread over the bistable copies.
json bistability_statistics(const std::vector<CaseResult>& results) {
  long n = 0, k = 0;
  std::vector<double> barriers;
  for (const auto& r : results) {
    if (!r.ok() || !r.bistable) continue;
    ++n;
    if (*r.bistable) {
      ++k;
      if (r.barrier) barriers.push_back(*r.barrier);
    }
  }
  json j = {{"copies", results.size()},
            {"sample_size", n},
            {"bistable", k},
            {"failed", static_cast<long>(results.size()) - n}};
  if (n == 0) return j;
  const double p = double(k) / n, z = 1.959963984540054, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n),
               half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  j["p_bistable"] = p;
  j["p_bistable_95"] = {std::max(0.0, centre - half), std::min(1.0, centre + half)};
  if (!barriers.empty()) {
    double mean = 0, var = 0;
    for (double b : barriers) mean += b;
    mean /= barriers.size();
    for (double b : barriers) var += (b - mean) * (b - mean);
    j["barrier"] = {{"mean", mean},
                    {"std", barriers.size() > 1 ? std::sqrt(var / (barriers.size() - 1)) : 0.0},
                    {"min", *std::min_element(barriers.begin(), barriers.end())},
                    {"max", *std::max_element(barriers.begin(), barriers.end())}};
  }
  return j;
}

// A sweep of imperfect copies: the statistics of each cell's copies.
json cell_statistics(const EnsemblePlan& plan, const std::vector<CaseResult>& results) {
  const size_t cells = plan.cases.size() / plan.copies;
  std::vector<std::vector<CaseResult>> by_cell(cells);
  for (const CaseResult& r : results) by_cell.at(r.id / plan.copies).push_back(r);
  json list = json::array();
  for (size_t c = 0; c < cells; ++c) {
    json values = json::object();
    const EnsembleCase& first = plan.cases.at(c * plan.copies);
    for (size_t k = 0; k < plan.sweep_columns; ++k) values[first.values[k].first] = first.values[k].second;
    json j = bistability_statistics(by_cell[c]);
    j["copies"] = plan.copies;
    j["finished"] = by_cell[c].size();
    j["cell"] = c;
    j["values"] = values;
    list.push_back(j);
  }
  return {{"copies_per_cell", plan.copies}, {"cells", list}};
}

}  // namespace

json ensemble_statistics(const Workflow& w, const EnsemblePlan& plan, const std::vector<CaseResult>& results) {
  if (plan.kind == "multistart") return distinct_optima(w, results);
  if (plan.kind == "imperfections") return bistability_statistics(results);
  if (plan.copies > 0) return cell_statistics(plan, results);
  return nullptr;
}

std::string cells_table(const EnsemblePlan& plan, const nlohmann::json& stats) {
  std::string t = "cell";
  for (size_t k = 0; k < plan.sweep_columns; ++k) t += "," + csv_cell(plan.columns[k]);
  t += ",copies,finished,sample_size,bistable,p_bistable,p_bistable_low,p_bistable_high,barrier_mean,barrier_std,"
       "barrier_min,barrier_max\n";
  const auto field = [](const json& j, const char* key) {
    return j.contains(key) ? std::optional<double>(j[key].get<double>()) : std::nullopt;
  };
  for (const json& c : stats["cells"]) {
    const std::string row = "cell " + std::to_string(c["cell"].get<long>());
    t += std::to_string(c["cell"].get<long>());
    for (size_t k = 0; k < plan.sweep_columns; ++k)
      t += "," + csv_cell(c["values"][plan.columns[k]].get<std::string>());
    t += "," + std::to_string(c["copies"].get<long>()) + "," + std::to_string(c["finished"].get<long>()) + "," +
         std::to_string(c["sample_size"].get<long>()) + "," + std::to_string(c["bistable"].get<long>()) + "," +
         num(field(c, "p_bistable"), row + " p_bistable");
    for (int k = 0; k < 2; ++k)
      t += "," +
           num(c.contains("p_bistable_95") ? std::optional<double>(c["p_bistable_95"][k].get<double>()) : std::nullopt,
               row + " p_bistable_95");
    const json b = c.contains("barrier") ? c["barrier"] : json::object();
    for (const char* k : {"mean", "std", "min", "max"}) t += "," + num(field(b, k), row + " barrier");
    t += "\n";
  }
  return t;
}

}  // namespace oristudio::studio
