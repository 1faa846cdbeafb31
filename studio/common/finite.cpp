#include "common/finite.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace oristudio::studio {

std::string number_text(double v, const std::string& what) {
  if (!std::isfinite(v)) throw NonFiniteResult(what + " is " + (std::isnan(v) ? "NaN" : v > 0 ? "inf" : "-inf"));
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string number_text(const std::optional<double>& v, const std::string& what) {
  return v ? number_text(*v, what) : std::string();
}

void require_finite(const Eigen::MatrixXd& m, const std::string& what) {
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j)))
        throw NonFiniteResult(what + ": row " + std::to_string(i) + ", column " + std::to_string(j) + " is not finite");
}

namespace {

void walk(nlohmann::json& j, const std::string& path, std::vector<std::string>& bad) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    bad.push_back(path);
    j = nullptr;
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      walk(it.value(), path.empty() ? it.key() : path + "." + it.key(), bad);
  } else if (j.is_array()) {
    for (size_t k = 0; k < j.size(); ++k) walk(j[k], path + "." + std::to_string(k), bad);
  }
}

// The first non-finite quantity of a state, by name; "".
std::string nonfinite_quantity(const PathState& s) {
  const std::pair<const char*, double> q[] = {{"load_factor", s.load_factor}, {"displacement", s.displacement},
                                              {"reaction", s.reaction},       {"E_bar", s.energy.bar},
                                              {"E_spring", s.energy.spring},  {"E_fold", s.energy.fold},
                                              {"E_bend", s.energy.bend}};
  for (const auto& [name, v] : q)
    if (!std::isfinite(v)) return std::string(name) + " is " + (std::isnan(v) ? "NaN" : "infinite");
  for (size_t k = 0; k < s.lowest_eigenvalues.size(); ++k)
    if (!std::isfinite(s.lowest_eigenvalues[k]))
      return (k == 0 ? std::string("min_eigenvalue") : "eigenvalue " + std::to_string(k)) + " is " +
             (std::isnan(s.lowest_eigenvalues[k]) ? "NaN" : "infinite");
  if (!s.u.allFinite()) return "the displacement field is not finite";
  return "";
}

}  // namespace

std::vector<std::string> null_nonfinite(nlohmann::json& j) {
  std::vector<std::string> bad;
  walk(j, "", bad);
  return bad;
}

std::string first_nonfinite_state(const SceneInstance& scene, const PathResult& path, int* state) {
  for (size_t k = 0; k < path.states.size(); ++k) {
    const PathState& s = path.states[k];
    const std::string q = nonfinite_quantity(s);
    if (q.empty()) continue;
    if (state) *state = static_cast<int>(k);
    std::ostringstream m;
    m << "a number overflowed at increment " << s.step << " (load factor " << s.load_factor << "): " << q;
    const Eigen::VectorXd u = s.u.allFinite() ? s.u : Eigen::VectorXd::Zero(scene.model.num_dofs());
    const std::string element = scene.model.first_nonfinite_element(u);
    if (!element.empty()) {
      m << "; the energy or force of " << element << " is not finite";
    } else {
      double largest = 0;
      const std::string stiffest = scene.model.stiffest_element(u, &largest);
      m << "; the tangent stiffness is beyond double precision";
      if (!stiffest.empty()) m << " (its largest entry, " << largest << ", is in " << stiffest << ")";
    }
    m << ": scale the stiffnesses (materials) or the lengths towards 1";
    return m.str();
  }
  return "";
}

void check_finite(DesignEvaluation& ev, const std::string& what) {
  int k = -1;
  const std::string why = first_nonfinite_state(ev.scene, ev.path, &k);
  if (why.empty()) return;
  ev.path.states.resize(k);
  ev.path.summary.termination = Termination::Failed;
  ev.path.summary.message = why;
  ev.ok = false;
  ev.message = "analysis of " + what + " failed: " + why;
}

std::string nonfinite_iteration(const IterationRecord& r, const std::vector<DesignVariable>& vars) {
  std::string q;
  if (!std::isfinite(r.objective)) q = "the objective";
  for (int k = 0; q.empty() && k < r.design.size(); ++k)
    if (!std::isfinite(r.design[k]))
      q = "design variable " + (k < static_cast<int>(vars.size()) ? vars[k].name : std::to_string(k));
  if (q.empty() && !std::isfinite(r.step)) q = "the step";
  if (q.empty() && !std::isfinite(r.max_constraint_violation)) q = "the constraint violation";
  if (q.empty() && std::isinf(r.first_order_optimality)) q = "the first-order optimality";
  if (q.empty()) return "";
  return "a number overflowed at optimizer evaluation " + std::to_string(r.evaluation) + " (iteration " +
         std::to_string(r.iteration) + "): " + q + " is not finite";
}

}  // namespace oristudio::studio
