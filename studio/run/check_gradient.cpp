#include "run/check_gradient.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "model/scene.h"
#include "workflow/design_problem.h"

namespace oristudio::studio {

namespace {

double relative_step_scale(const DesignVariable& v, double p) {
  if (std::isfinite(v.lower) && std::isfinite(v.upper) && v.upper > v.lower) return v.upper - v.lower;
  return std::max(std::abs(p), 1.0);
}

}  // namespace

GradientCheck check_gradient(const Workflow& w, PluginLoader& loader, const GradientCheckOptions& o) {
  if (w.design.empty())
    throw std::invalid_argument("check-gradient: the workflow has no design variables (a `design:` block)");
  const DesignProblem P = design_problem(w, loader);
  const SceneBuilder scene(loader, w.scene);
  Eigen::VectorXd p(P.variables.size());
  for (size_t i = 0; i < P.variables.size(); ++i) p[i] = P.variables[i].initial;

  GradientCheck c;
  const DesignEvaluation e0 = evaluate_design(scene, P.variables, P.objectives, P.path, p, true);
  if (!e0.ok) {
    c.message = "the start design does not evaluate: " + e0.message;
    return c;
  }
  c.objective = e0.objective;
  for (size_t i = 0; i < P.variables.size(); ++i) {
    GradientCheckRow r;
    r.variable = P.variables[i].name;
    r.value = p[i];
    r.step = o.step * relative_step_scale(P.variables[i], p[i]);
    r.adjoint = e0.gradient[i];
    Eigen::VectorXd a = p, b = p;
    a[i] += r.step;
    b[i] -= r.step;
    const DesignEvaluation ea = evaluate_design(scene, P.variables, P.objectives, P.path, a, false);
    const DesignEvaluation eb = evaluate_design(scene, P.variables, P.objectives, P.path, b, false);
    if (!ea.ok || !eb.ok) {
      c.rows.push_back(r);
      c.message = "variable '" + r.variable + "': the design at p " + (ea.ok ? "- h" : "+ h") + " does not evaluate (" +
                  (ea.ok ? eb.message : ea.message) + "); give a smaller --step";
      return c;
    }
    r.fd = (ea.objective - eb.objective) / (2 * r.step);
    c.rows.push_back(r);
  }
  double largest = 0;
  for (const auto& r : c.rows) largest = std::max(largest, std::abs(r.fd));
  int bad = 0;
  for (auto& r : c.rows) {
    const double scale = std::max({std::abs(r.fd), largest, 1e-300});
    r.error = std::abs(r.adjoint - r.fd) / scale;
    r.ok = r.error <= o.tolerance;
    if (!r.ok) ++bad;
  }
  c.ok = bad == 0;
  if (!c.ok)
    c.message = std::to_string(bad) + " of " + std::to_string(c.rows.size()) +
                " components of the adjoint gradient differ from central differences by more than the tolerance";
  return c;
}

std::string gradient_check_text(const GradientCheck& c) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "objective J(p0) = %.12g\n%-24s %14s %12s %20s %20s %10s\n", c.objective, "variable",
                "value", "step", "adjoint dJ/dp", "central difference", "error");
  out += line;
  for (const auto& r : c.rows) {
    std::snprintf(line, sizeof line, "%-24s %14.8g %12.3g %20.12g %20.12g %10.2e %s\n", r.variable.c_str(), r.value,
                  r.step, r.adjoint, r.fd, r.error, r.ok ? "ok" : "DIFFERS");
    out += line;
  }
  out += c.ok ? "the adjoint gradient agrees with central differences\n" : c.message + "\n";
  return out;
}

}  // namespace oristudio::studio
