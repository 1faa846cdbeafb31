#include "outputs/summary_json.h"
#include "workflow/workflow_options.h"

namespace oristudio::studio {

using json = nlohmann::json;

json path_json(const PathResult& p, const SceneInstance& scene, const DisplacementAxis& axis) {
  json j;
  j["status"] = to_string(p.summary.termination);
  j["message"] = p.summary.message;
  j["increments"] = p.states.empty() ? 0 : static_cast<int>(p.states.size()) - 1;
  j["newton_iterations"] = p.summary.iterations;
  if (!p.states.empty()) {
    const auto& s = p.states.back();
    j["final"] = {{"displacement", axis.at(s)}, {"reaction", s.reaction},      {"E_total", s.energy.total()},
                  {"E_bar", s.energy.bar},      {"E_spring", s.energy.spring}, {"E_fold", s.energy.fold},
                  {"E_bend", s.energy.bend},    {"stable", s.stable}};
  }
  json ev = json::array();
  for (const auto& e : p.events) {
    json x = {{"step", e.step},
              {"kind", e.kind},
              {"displacement", axis.at(e, scene)},
              {"energy_before", e.energy_before},
              {"energy_after", e.energy_after},
              {"message", e.message}};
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

json bistable_json(const BistabilityVerdict& v) { return v.decided ? json(v.bistable) : json(nullptr); }

json design_json(const std::vector<DesignVariable>& vars, const Eigen::VectorXd& p) {
  json j = json::object();
  for (size_t k = 0; k < vars.size() && k < static_cast<size_t>(p.size()); ++k) j[vars[k].name] = p[k];
  return j;
}

json residuals_json(const std::vector<ConstraintSpec>& constraints, const Eigen::VectorXd& c) {
  json j = json::object();
  for (size_t k = 0; k < constraints.size() && k < static_cast<size_t>(c.size()); ++k) j[constraints[k].label()] = c[k];
  return j;
}

json settings_json(const Workflow& w, const std::string& output_dir) {
  // Every option in force, from the declarations the loader uses (workflow_options.h).
  return workflow_settings(w, output_dir);
}

int count_switches(const PathResult& p) {
  int n = 0;
  for (const auto& e : p.events) n += e.kind == "branch-switch";
  return n;
}

json stage_json(const Workflow& w, const StageRecord& s, const DisplacementAxis& axis) {
  const StageResult& r = s.result;
  const DesignEvaluation& un = s.unoptimized;
  json js;
  js["stage"] = r.stage;
  js["parameters"] = r.parameters;
  js["design"] = design_json(w.design, r.optimization.design);
  js["objective"] = r.optimization.objective;
  js["objective_unoptimized"] = un.ok ? json(un.objective) : json(nullptr);
  add_verdict(js, r.bistability, r.energy_barrier);
  js["constraint_residuals"] = residuals_json(w.constraints, r.optimization.constraint_residuals);
  js["termination"] = to_string(r.optimization.termination);
  js["nlopt_result"] = r.optimization.nlopt_result;
  js["message"] = r.optimization.message;
  js["iterations"] = r.optimization.iterations;
  js["evaluations"] = r.optimization.evaluations;
  js["branch_switches"] = count_switches(r.evaluation.path);
  js["branch_switches_unoptimized"] = un.ok ? json(count_switches(un.path)) : json(nullptr);
  js["analysis"] = path_json(r.evaluation.path, r.evaluation.scene, axis);
  return js;
}

void add_verdict(json& s, const BistabilityVerdict& b, double barrier) {
  s["bistable"] = bistable_json(b);
  s["bistability"] = b.message;
  s["energy_barrier"] = barrier;
  if (b.bistable) s["second_state"] = {{"displacement", b.displacement}, {"energy", b.energy}};
}

}  // namespace oristudio::studio
