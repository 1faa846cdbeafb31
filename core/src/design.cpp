// Nested shape optimization (paper eq. 10, 17, 32): every design evaluation rebuilds the scene,
// follows the prescribed path to its end and differentiates the objective by the adjoint.
#include "oristudio/design.h"

#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "oristudio/adjoint.h"

namespace oristudio {

DesignEvaluation evaluate_design(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                 const std::vector<WeightedObjective>& objectives, const PathOptions& path_options,
                                 const Eigen::VectorXd& p, bool with_gradient) {
  DesignEvaluation ev;
  std::map<std::string, double> over;
  for (size_t k = 0; k < vars.size(); ++k) over[vars[k].name] = p[k];
  try {
    ev.scene = scene.build(over);
  } catch (const std::exception& e) {
    ev.ok = false;
    ev.message = std::string("infeasible design: ") + e.what();
    return ev;
  }
  ev.path = solve_path(ev.scene.model, ev.scene.bc, path_options);
  if (!ev.path.summary.ok()) {
    ev.ok = false;
    ev.message = "analysis failed: " + ev.path.summary.message;
    return ev;
  }
  ObjectiveContext ctx{ev.scene.model, ev.scene.bc, ev.path};
  Eigen::VectorXd dJdX = Eigen::VectorXd::Zero(ev.scene.model.num_dofs());
  ev.objective = 0;
  for (const auto& wo : objectives) {
    ObjectiveValue v = wo.objective->evaluate(ctx, with_gradient);
    if (!v.ok) {
      ev.ok = false;
      ev.message = "objective '" + wo.name + "': " + v.message;
      return ev;
    }
    ev.objective += wo.weight * v.value;
    if (with_gradient) {
      AdjointResult a = adjoint_gradient(ctx, v);
      if (!a.ok) {
        ev.ok = false;
        ev.message = "objective '" + wo.name + "': " + a.message;
        return ev;
      }
      dJdX += wo.weight * a.dJ_dX0;
    }
  }
  if (with_gradient) {
    std::vector<std::string> names;
    for (const auto& v : vars) names.push_back(v.name);
    bool numerical = false;
    const Eigen::MatrixXd J = scene.node_jacobian(over, names, &numerical);
    ev.numerical_geometry_jacobian = numerical;
    ev.gradient = J.transpose() * dJdX;
  }
  ev.ok = std::isfinite(ev.objective);
  if (!ev.ok) ev.message = "objective is not finite";
  return ev;
}

bool OptimizerOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) { if (error) *error = m; return false; };
  if (static_cast<int>(nlopt_algorithm_from_string(algorithm.c_str())) < 0)
    return fail("unknown NLopt algorithm '" + algorithm + "' (use names such as LD_MMA, LD_SLSQP, LD_CCSAQ, LN_COBYLA, AUGLAG)");
  if (!inner_algorithm.empty() && static_cast<int>(nlopt_algorithm_from_string(inner_algorithm.c_str())) < 0)
    return fail("unknown NLopt inner algorithm '" + inner_algorithm + "'");
  if (max_evaluations < 1) return fail("max_evaluations must be >= 1");
  if (!(xtol_rel >= 0) || !(ftol_rel >= 0) || !(ftol_abs >= 0) || !(optimality_tolerance >= 0))
    return fail("tolerances must be >= 0");
  return true;
}

namespace {

const char* nlopt_words(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "objective reached the stop value";
    case NLOPT_FTOL_REACHED: return "relative/absolute change of the objective below ftol";
    case NLOPT_XTOL_REACHED: return "relative change of the design below xtol (step tolerance)";
    case NLOPT_MAXEVAL_REACHED: return "evaluation budget (max_evaluations) exhausted";
    case NLOPT_MAXTIME_REACHED: return "time budget exhausted";
    case NLOPT_FAILURE: return "NLopt failure";
    case NLOPT_INVALID_ARGS: return "invalid arguments (bounds or start point)";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff errors limited progress";
    case NLOPT_FORCED_STOP: return "stopped by OriStudio";
    default: return "unknown result";
  }
}

struct Ctx {
  const SceneBuilder* scene;
  const std::vector<DesignVariable>* vars;
  const std::vector<WeightedObjective>* objectives;
  const PathOptions* path;
  const OptimizerOptions* opt;
  IterationCallback cb;
  OptimizationSummary* sum;
  Eigen::VectorXd best_x, last_x;
  double best_f = std::numeric_limits<double>::infinity();
  bool have_best = false;
  bool optimality_reached = false;
  int failures = 0;
  std::string last_failure;
  double fscale = 1;
};

double projected_gradient_norm(const Eigen::VectorXd& x, const Eigen::VectorXd& g, const std::vector<DesignVariable>& v) {
  double n = 0;
  for (int i = 0; i < x.size(); ++i) {
    const double span = std::max(1.0, std::abs(x[i]));
    const bool at_lo = x[i] <= v[i].lower + 1e-12 * span, at_hi = x[i] >= v[i].upper - 1e-12 * span;
    double gi = g[i];
    if ((at_lo && gi > 0) || (at_hi && gi < 0)) gi = 0;
    n = std::max(n, std::abs(gi));
  }
  return n;
}

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  Ctx& c = *static_cast<Ctx*>(data);
  Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(x, n);
  DesignEvaluation ev = evaluate_design(*c.scene, *c.vars, *c.objectives, *c.path, p, grad != nullptr);
  c.sum->evaluations++;
  if (!ev.ok) {
    // An infeasible or non-converging design is rejected: a penalty that grows away from the
    // best design makes the optimizer shorten its step and return.
    c.failures++;
    c.last_failure = ev.message;
    const Eigen::VectorXd ref = c.have_best ? c.best_x : c.sum->initial_design;
    const double base = c.have_best ? c.best_f : 0.0;
    const double w = 1e3 * std::max(1.0, std::abs(base));
    const Eigen::VectorXd d = p - ref;
    if (grad) for (unsigned i = 0; i < n; ++i) grad[i] = 2 * w * d[i];
    return base + w * (1 + d.squaredNorm());
  }
  if (ev.numerical_geometry_jacobian) c.sum->numerical_geometry_jacobian = true;
  if (grad) for (unsigned i = 0; i < n; ++i) grad[i] = ev.gradient[i];
  if (!c.have_best || ev.objective < c.best_f) {
    IterationRecord r;
    r.iteration = static_cast<int>(c.sum->history.size());
    r.evaluation = c.sum->evaluations;
    r.objective = ev.objective;
    r.design = p;
    r.first_order_optimality = grad ? projected_gradient_norm(p, ev.gradient, *c.vars) : std::nan("");
    r.step = c.have_best ? (p - c.best_x).norm() : 0.0;
    c.sum->history.push_back(r);
    if (c.cb) c.cb(r);
    c.best_f = ev.objective;
    c.best_x = p;
    c.have_best = true;
    if (grad && c.opt->optimality_tolerance > 0 && r.first_order_optimality <= c.opt->optimality_tolerance) {
      c.optimality_reached = true;
    }
  }
  return ev.objective;
}

}  // namespace

OptimizationSummary optimize_design(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                    const std::vector<WeightedObjective>& objectives, const PathOptions& path_options,
                                    const OptimizerOptions& options, IterationCallback on_iteration) {
  OptimizationSummary sum;
  const auto t0 = std::chrono::steady_clock::now();
  std::string err;
  if (!options.IsValid(&err) || !path_options.IsValid(&err)) {
    sum.termination = Termination::Failed;
    sum.message = err;
    return sum;
  }
  const unsigned n = static_cast<unsigned>(vars.size());
  sum.initial_design.resize(n);
  std::vector<double> lb(n), ub(n), x(n);
  for (unsigned i = 0; i < n; ++i) {
    lb[i] = vars[i].lower;
    ub[i] = vars[i].upper;
    x[i] = std::min(std::max(vars[i].initial, lb[i]), ub[i]);
    sum.initial_design[i] = x[i];
  }
  {
    DesignEvaluation e0 = evaluate_design(scene, vars, objectives, path_options, sum.initial_design, false);
    if (!e0.ok) {
      sum.termination = Termination::Infeasible;
      sum.message = "the initial design cannot be analysed: " + e0.message;
      sum.design = sum.initial_design;
      return sum;
    }
    sum.initial_objective = e0.objective;
  }
  const nlopt_algorithm alg = static_cast<nlopt_algorithm>(nlopt_algorithm_from_string(options.algorithm.c_str()));
  nlopt_opt o = nlopt_create(alg, n);
  nlopt_opt inner = nullptr;
  if (!options.inner_algorithm.empty() || options.algorithm.rfind("AUGLAG", 0) == 0 || options.algorithm == "G_MLSL_LDS") {
    const std::string in = options.inner_algorithm.empty() ? "LD_MMA" : options.inner_algorithm;
    inner = nlopt_create(static_cast<nlopt_algorithm>(nlopt_algorithm_from_string(in.c_str())), n);
    nlopt_set_xtol_rel(inner, options.xtol_rel);
    nlopt_set_ftol_rel(inner, options.ftol_rel);
    nlopt_set_local_optimizer(o, inner);
  }
  Ctx c;
  c.scene = &scene;
  c.vars = &vars;
  c.objectives = &objectives;
  c.path = &path_options;
  c.opt = &options;
  c.cb = on_iteration;
  c.sum = &sum;
  nlopt_set_lower_bounds(o, lb.data());
  nlopt_set_upper_bounds(o, ub.data());
  nlopt_set_min_objective(o, nlopt_objective, &c);
  nlopt_set_xtol_rel(o, options.xtol_rel);
  nlopt_set_ftol_rel(o, options.ftol_rel);
  if (options.ftol_abs > 0) nlopt_set_ftol_abs(o, options.ftol_abs);
  nlopt_set_maxeval(o, options.max_evaluations);
  if (options.max_time_seconds > 0) nlopt_set_maxtime(o, options.max_time_seconds);
  // Stop on first-order optimality: NLopt has no such criterion, so a stop value is not
  // enough; force the stop from the objective callback instead.
  struct Guard { nlopt_opt o; Ctx* c; };
  double fmin = 0;
  nlopt_result r;
  {
    auto wrapped = [](unsigned nn, const double* xx, double* g, void* d) -> double {
      auto* gd = static_cast<Guard*>(d);
      const double f = nlopt_objective(nn, xx, g, gd->c);
      if (gd->c->optimality_reached) nlopt_force_stop(gd->o);
      return f;
    };
    Guard gd{o, &c};
    nlopt_set_min_objective(o, wrapped, &gd);
    r = nlopt_optimize(o, x.data(), &fmin);
  }
  sum.nlopt_result = nlopt_result_to_string(r) ? nlopt_result_to_string(r) : std::to_string(static_cast<int>(r));
  sum.design = c.have_best ? c.best_x : sum.initial_design;
  sum.objective = c.have_best ? c.best_f : sum.initial_objective;
  sum.iterations = static_cast<int>(sum.history.size());
  std::ostringstream m;
  if (c.optimality_reached) {
    sum.termination = Termination::Converged;
    sum.nlopt_result = "OPTIMALITY_REACHED";
    m << "first-order optimality below " << options.optimality_tolerance;
  } else if (r == NLOPT_MAXEVAL_REACHED || r == NLOPT_MAXTIME_REACHED) {
    sum.termination = Termination::StepLimit;
    m << nlopt_words(r) << "; raise optimizer.max_evaluations or loosen the tolerances";
  } else if (r > 0) {
    sum.termination = Termination::Converged;
    m << nlopt_words(r);
  } else {
    sum.termination = c.have_best ? Termination::Failed : Termination::Diverged;
    m << "NLopt stopped: " << nlopt_words(r);
  }
  if (c.failures > 0) m << " (" << c.failures << " trial designs rejected; last: " << c.last_failure << ")";
  sum.message = m.str();
  if (inner) nlopt_destroy(inner);
  nlopt_destroy(o);
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace oristudio
