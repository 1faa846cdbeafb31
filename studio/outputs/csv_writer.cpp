// CSV outputs (docs/summary-json.md): energy profiles, the optimization history, the stages
// table and the bifurcation diagram.
#include <cmath>
#include <cstdio>

#include "common/csv.h"
#include "common/finite.h"
#include "outputs/outputs.h"
#include "outputs/summary_json.h"

namespace oristudio::studio {

namespace {

// `displacement` is the axis (the first control); with several controls, one column per control
// follows at the end, so the columns before keep their places.
CsvTable profile_table(const PathResult& p, const DisplacementAxis& axis) {
  std::vector<std::string> h = {"step",           "load_factor", "displacement", "reaction", "E_total",
                                "E_bar",          "E_spring",    "E_fold",       "E_bend",   "newton_iterations",
                                "min_eigenvalue", "stable"};
  const auto& controls = axis.controls();
  const size_t extra = controls.size() > 1 ? controls.size() : 0;
  for (size_t k = 0; k < extra; ++k) h.push_back(controls[k].column);
  CsvTable t(h);
  for (const auto& s : p.states) {
    std::vector<Cell> row = {double(s.step),
                             s.load_factor,
                             axis.at(s),
                             s.reaction,
                             s.energy.total(),
                             s.energy.bar,
                             s.energy.spring,
                             s.energy.fold,
                             s.energy.bend,
                             double(s.newton_iterations),
                             s.lowest_eigenvalues.empty() ? Cell() : Cell(s.lowest_eigenvalues[0]),
                             s.stable ? 1.0 : 0.0};
    for (size_t k = 0; k < extra; ++k) row.push_back(axis.value(k, s));
    t.add(row);
  }
  return t;
}

CsvTable history_table(const Workflow& w, const std::vector<HistoryRow>& history) {
  std::vector<std::string> h = {"stage", "iteration", "evaluation", "objective"};
  for (const auto& v : w.design) h.push_back(v.name);
  h.push_back("first_order_optimality");
  h.push_back("step");
  h.push_back("max_constraint_violation");
  CsvTable t(h);
  for (const auto& hr : history) {
    const IterationRecord& r = hr.record;
    std::vector<Cell> row = {double(hr.stage), double(r.iteration), double(r.evaluation), r.objective};
    for (int k = 0; k < r.design.size(); ++k) row.push_back(r.design[k]);
    // NaN: no gradient at this evaluation (a derivative-free optimizer), so no value.
    row.push_back(std::isnan(r.first_order_optimality) ? Cell() : Cell(r.first_order_optimality));
    row.push_back(r.step);
    row.push_back(r.max_constraint_violation);
    t.add(row);
  }
  return t;
}

CsvTable stages_table(const Workflow& w, const std::vector<StageRecord>& stages) {
  std::vector<std::string> h = {"stage"};
  for (const auto& e : w.stages.entries) h.push_back(e.key);
  for (const auto& v : w.design) h.push_back(v.name);
  for (const char* c : {"objective", "objective_unoptimized", "bistable", "energy_barrier", "branch_switches",
                        "branch_switches_unoptimized"})
    h.push_back(c);
  for (const auto& c : w.constraints) h.push_back("residual_" + c.label());
  h.push_back("termination");
  CsvTable t(h);
  for (const StageRecord& s : stages) {
    const StageResult& r = s.result;
    const DesignEvaluation& un = s.unoptimized;
    std::vector<std::string> row = {std::to_string(r.stage)};
    auto num = [&](const Cell& v) {
      return number_text(v, "stages.csv, stage " + row[0] + ", column " + h[row.size()]);
    };
    for (const auto& e : w.stages.entries) row.push_back(num(r.parameters.at(e.key)));
    for (int k = 0; k < r.optimization.design.size(); ++k) row.push_back(num(r.optimization.design[k]));
    row.push_back(num(r.optimization.objective));
    row.push_back(num(un.ok ? Cell(un.objective) : Cell()));  // no value when it could not be analysed
    row.push_back(!r.bistability.decided ? "" : r.bistability.bistable ? "1" : "0");
    row.push_back(num(r.energy_barrier));
    row.push_back(std::to_string(count_switches(r.evaluation.path)));
    row.push_back(un.ok ? std::to_string(count_switches(un.path)) : "");
    for (int k = 0; k < r.optimization.constraint_residuals.size(); ++k)
      row.push_back(num(r.optimization.constraint_residuals[k]));
    row.push_back(to_string(r.optimization.termination));
    t.add_text(row);
  }
  return t;
}

class CsvWriter : public OutputWriter {
 public:
  const char* name() const override { return "csv"; }

  void write_stage(const RunResults& run, const StageRecord& s, OutputFiles& out) override {
    out.write(s.tag + "/profile_optimal.csv", profile_table(s.result.evaluation.path, run.axis).str());
    if (s.unoptimized.ok)
      out.write(s.tag + "/profile_unoptimized.csv", profile_table(s.unoptimized.path, run.axis).str());
    // Rewritten after every stage, so it always lists the stages finished so far.
    out.write("stages.csv", stages_table(*run.workflow, run.stages).str());
  }

  void write(const RunResults& run, OutputFiles& out) override {
    const Workflow& w = *run.workflow;
    if (run.bifurcation) out.write("bifurcation.csv", to_csv(*run.bifurcation));
    if (w.optimize && run.initial.ok) out.write("history.csv", history_table(w, run.history).str());
    for (const DesignOutput& d : run.designs())
      out.write("profile_" + d.tag + ".csv", profile_table(*d.path, run.axis).str());
  }
};

}  // namespace

std::unique_ptr<OutputWriter> make_csv_writer() { return std::make_unique<CsvWriter>(); }

}  // namespace oristudio::studio
