// The optimizer of the nested shape optimization (paper eq. 10, 17, 28, 32): NLopt over the
// design variables, each evaluation an analysis of the design (design.cpp), with the move-limit
// heuristic, the problem's own scales (OptimizerOptions::scaling) and the termination in words.
#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include "design/design.h"

namespace oristudio {

namespace {

const char* nlopt_words(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "objective reached the stop value";
    case NLOPT_FTOL_REACHED:
      return "relative/absolute change of the objective below ftol";
    case NLOPT_XTOL_REACHED:
      return "relative change of the design below xtol (step tolerance)";
    case NLOPT_MAXEVAL_REACHED:
      return "evaluation budget (max_evaluations) exhausted";
    case NLOPT_MAXTIME_REACHED:
      return "time budget exhausted";
    case NLOPT_FAILURE:
      return "NLopt failure (often: the algorithm does not support this kind of constraint)";
    case NLOPT_INVALID_ARGS:
      return "invalid arguments (bounds, start point, or a constraint the algorithm does not support)";
    case NLOPT_OUT_OF_MEMORY:
      return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff errors limited progress";
    case NLOPT_FORCED_STOP:
      return "stopped by OriStudio";
    default:
      return "unknown result";
  }
}

bool supports_equality(const std::string& alg) {
  return alg == "LD_SLSQP" || alg == "LN_COBYLA" || alg.rfind("AUGLAG", 0) == 0 || alg == "GN_ISRES";
}
bool supports_inequality(const std::string& alg) {
  return supports_equality(alg) || alg == "LD_MMA" || alg == "LD_CCSAQ" || alg == "GN_ORIG_DIRECT" ||
         alg == "GN_ORIG_DIRECT_L" || alg == "GN_AGS";
}

struct Ctx {
  const SceneBuilder* scene;
  const DesignProblem* prob;
  IterationCallback cb;
  OptimizationSummary* sum;
  Eigen::VectorXd best_x;
  double best_f = std::numeric_limits<double>::infinity();
  double best_viol = std::numeric_limits<double>::infinity();
  bool best_feasible = false;
  bool have_best = false;
  bool optimality_reached = false;
  /// OptimizerOptions::scaling "initial": NLopt minimizes f / f_scale, and first-order
  /// optimality is measured on that objective against p_i / var_scale_i; "none": 1 and 1.
  double f_scale = 1;
  Eigen::VectorXd var_scale;
  int failures = 0;
  std::string last_failure;
  std::string objective_error;  ///< an objective that cannot be evaluated at all: the run stops
  nlopt_opt opt = nullptr;
  /// An exception thrown during an evaluation (a callback asking to stop, a plugin error): kept
  /// here and rethrown once NLopt has returned, since it must not unwind through NLopt's C code.
  std::exception_ptr error;
};

double violation(const Eigen::VectorXd& c, const std::vector<ConstraintSpec>& cs) {
  double v = 0;
  for (int k = 0; k < c.size(); ++k) v = std::max(v, cs[k].equality() ? std::abs(c[k]) : std::max(0.0, c[k]));
  return v;
}

// A design is feasible when every constraint holds to its own stated tolerance
// (ConstraintSpec::tolerance): |h| <= tolerance for an equality, g <= tolerance for an
// inequality. The one slack is the roundoff of evaluating a residual: an angle constraint sums
// four to eight sector angles of order pi and subtracts 2 pi (or 0), which double precision
// gets right to some 1e-15, so a tolerance set below that floor would make every design
// infeasible. 1e-13 absolute covers it and stays 1000x below the default tolerance (1e-10).
// (This used to accept 10x an equality's tolerance: the Miura unit with AUGLAG/LD_MMA stopped
// "converged" with a developability residual of -0.0059 against a tolerance of 0.001.)
constexpr double kResidualRoundoff = 1e-13;

// The constraint furthest beyond its tolerance (relative to the tolerance), or -1 if c is
// feasible. A non-finite residual is a violation.
int worst_violated(const Eigen::VectorXd& c, const std::vector<ConstraintSpec>& cs) {
  int worst = -1;
  double worst_ratio = 0;
  for (int k = 0; k < c.size(); ++k) {
    const double v = cs[k].equality() ? std::abs(c[k]) : c[k];
    if (v <= cs[k].tolerance + kResidualRoundoff) continue;
    const double ratio = std::isfinite(v) ? v / cs[k].tolerance : std::numeric_limits<double>::infinity();
    if (worst < 0 || ratio > worst_ratio) {
      worst = k;
      worst_ratio = ratio;
    }
  }
  return worst;
}

// Inf-norm of the projected gradient of the Lagrangian, with least-squares multipliers for the
// active constraints (bound-active variables excluded).
// In the optimizer's own scale (Ctx::f_scale, var_scale): the gradient of f / f_scale with
// respect to p_i / var_scale_i is g_i var_scale_i / f_scale, and a constraint's gradient row is
// scaled by var_scale the same way (its value keeps its own units).
double first_order_optimality(const Eigen::VectorXd& x, const Eigen::VectorXd& g_raw,
                              const std::vector<DesignVariable>& v, const Eigen::VectorXd& c,
                              const Eigen::MatrixXd& A_raw, const std::vector<ConstraintSpec>& cs, double f_scale,
                              const Eigen::VectorXd& var_scale) {
  const int n = static_cast<int>(x.size());
  const Eigen::VectorXd g = g_raw.cwiseProduct(var_scale) / f_scale;
  const Eigen::MatrixXd A = A_raw.size() ? Eigen::MatrixXd(A_raw * var_scale.asDiagonal()) : A_raw;
  std::vector<int> freev;
  for (int i = 0; i < n; ++i) {
    const double span = std::max(1.0, std::abs(x[i]));
    const bool at_lo = x[i] <= v[i].lower + 1e-10 * span, at_hi = x[i] >= v[i].upper - 1e-10 * span;
    if (!((at_lo && g[i] > 0) || (at_hi && g[i] < 0))) freev.push_back(i);
  }
  std::vector<int> act;
  for (int k = 0; k < c.size(); ++k)
    if (cs[k].equality() || c[k] > -1e-8) act.push_back(k);
  Eigen::VectorXd gf(freev.size());
  for (size_t i = 0; i < freev.size(); ++i) gf[i] = g[freev[i]];
  if (!act.empty() && !freev.empty()) {
    Eigen::MatrixXd Af(freev.size(), act.size());
    for (size_t i = 0; i < freev.size(); ++i)
      for (size_t k = 0; k < act.size(); ++k) Af(i, k) = A(act[k], freev[i]);
    const Eigen::VectorXd mu = Af.completeOrthogonalDecomposition().solve(-gf);
    gf += Af * mu;
  }
  return gf.size() ? gf.lpNorm<Eigen::Infinity>() : 0.0;
}

double objective_value(Ctx& c, unsigned n, const double* x, double* grad) {
  const DesignProblem& P = *c.prob;
  Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(x, n);
  DesignEvaluation ev = evaluate_design(*c.scene, P.variables, P.objectives, P.path, p, grad != nullptr);
  c.sum->evaluations++;
  Eigen::VectorXd cv;
  Eigen::MatrixXd A;
  if (ev.ok && !P.constraints.empty()) {
    try {
      cv = evaluate_constraints(*c.scene, P.variables, P.constraints, p, grad ? &A : nullptr);
    } catch (const std::exception& e) {
      ev.ok = false;
      ev.message = e.what();
    }
  }
  if (!ev.ok && ev.objective_error) {
    c.objective_error = ev.message;
    if (c.opt) nlopt_force_stop(c.opt);
  }
  if (!ev.ok) {
    // An infeasible or non-converging design is rejected: a penalty that grows away from the
    // best design makes the optimizer shorten its step and return.
    c.failures++;
    c.sum->rejected++;
    c.last_failure = ev.message;
    const Eigen::VectorXd ref = c.have_best ? c.best_x : c.sum->initial_design;
    const double base = c.have_best ? c.best_f : c.sum->initial_objective;
    const double w = 1e3 * std::max(1.0, std::abs(base));
    const Eigen::VectorXd d = p - ref;
    if (grad)
      for (unsigned i = 0; i < n; ++i) grad[i] = 2 * w * d[i];
    return base + w * (1e-3 + d.squaredNorm());
  }
  if (ev.numerical_geometry_jacobian) c.sum->numerical_geometry_jacobian = true;
  if (grad)
    for (unsigned i = 0; i < n; ++i) grad[i] = ev.gradient[i];
  const double viol = P.constraints.empty() ? 0.0 : violation(cv, P.constraints);
  const bool feasible = P.constraints.empty() || worst_violated(cv, P.constraints) < 0;
  const bool better = !c.have_best || (feasible && (!c.best_feasible || ev.objective < c.best_f)) ||
                      (!feasible && !c.best_feasible && viol < c.best_viol);
  if (better) {
    IterationRecord r;
    r.iteration = static_cast<int>(c.sum->history.size());
    r.evaluation = c.sum->evaluations;
    r.objective = ev.objective;
    r.design = p;
    r.max_constraint_violation = viol;
    r.first_order_optimality =
        grad ? first_order_optimality(p, ev.gradient, P.variables, cv, A, P.constraints, c.f_scale, c.var_scale)
             : std::nan("");
    r.step = c.have_best ? (p - c.best_x).norm() : 0.0;
    c.sum->history.push_back(r);
    if (c.cb) c.cb(r);
    c.best_f = ev.objective;
    c.best_x = p;
    c.best_viol = viol;
    c.best_feasible = feasible;
    c.have_best = true;
    // The projected gradient is blind to a violated equality (it projects onto the level set
    // through p, not onto h = 0): first-order optimality counts only at a feasible design.
    if (grad && feasible && P.optimizer.optimality_tolerance > 0 &&
        r.first_order_optimality <= P.optimizer.optimality_tolerance) {
      c.optimality_reached = true;
      if (c.opt) nlopt_force_stop(c.opt);
    }
  }
  return ev.objective;
}

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
  Ctx& c = *static_cast<Ctx*>(data);
  try {
    const double f = objective_value(c, n, x, grad);
    if (c.f_scale != 1) {
      if (grad)
        for (unsigned i = 0; i < n; ++i) grad[i] /= c.f_scale;
      return f / c.f_scale;
    }
    return f;
  } catch (...) {
    c.error = std::current_exception();
    if (c.opt) nlopt_force_stop(c.opt);
    if (grad) std::fill(grad, grad + n, 0.0);
    return std::numeric_limits<double>::infinity();
  }
}

struct ConCtx {
  Ctx* c;
  size_t index;
};

double constraint_cb(unsigned n, const double* x, double* grad, void* data) {
  ConCtx& cc = *static_cast<ConCtx*>(data);
  const DesignProblem& P = *cc.c->prob;
  Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(x, n);
  try {
    Eigen::MatrixXd A;
    std::vector<ConstraintSpec> one{P.constraints[cc.index]};
    const Eigen::VectorXd v = evaluate_constraints(*cc.c->scene, P.variables, one, p, grad ? &A : nullptr);
    if (grad)
      for (unsigned i = 0; i < n; ++i) grad[i] = A(0, i);
    return v[0];
  } catch (const std::exception&) {
    if (grad)
      for (unsigned i = 0; i < n; ++i) grad[i] = 0;
    return 1e3;  // an infeasible geometry violates the constraint
  }
}

nlopt_result run_nlopt(Ctx& c, const std::vector<double>& lb, const std::vector<double>& ub, std::vector<double>& x,
                       int maxeval) {
  const DesignProblem& P = *c.prob;
  const OptimizerOptions& O = P.optimizer;
  const unsigned n = static_cast<unsigned>(x.size());
  nlopt_opt o = nlopt_create(static_cast<nlopt_algorithm>(nlopt_algorithm_from_string(O.algorithm.c_str())), n);
  nlopt_opt inner = nullptr;
  if (!O.inner_algorithm.empty() || O.algorithm.rfind("AUGLAG", 0) == 0) {
    const std::string in = O.inner_algorithm.empty() ? "LD_MMA" : O.inner_algorithm;
    inner = nlopt_create(static_cast<nlopt_algorithm>(nlopt_algorithm_from_string(in.c_str())), n);
    nlopt_set_xtol_rel(inner, O.xtol_rel);
    nlopt_set_ftol_rel(inner, O.ftol_rel);
    nlopt_set_maxeval(inner, maxeval);
    nlopt_set_local_optimizer(o, inner);
  }
  c.opt = o;
  nlopt_set_lower_bounds(o, lb.data());
  nlopt_set_upper_bounds(o, ub.data());
  nlopt_set_min_objective(o, objective_cb, &c);
  std::vector<ConCtx> cons(P.constraints.size());
  for (size_t k = 0; k < P.constraints.size(); ++k) {
    cons[k] = {&c, k};
    if (P.constraints[k].equality())
      nlopt_add_equality_constraint(o, constraint_cb, &cons[k], P.constraints[k].tolerance);
    else
      nlopt_add_inequality_constraint(o, constraint_cb, &cons[k], 1e-12);
  }
  nlopt_set_xtol_rel(o, O.xtol_rel);
  nlopt_set_ftol_rel(o, O.ftol_rel);
  if (O.ftol_abs > 0) nlopt_set_ftol_abs(o, O.ftol_abs / c.f_scale);
  nlopt_set_maxeval(o, maxeval);
  if (O.max_time_seconds > 0) nlopt_set_maxtime(o, O.max_time_seconds);
  double fmin = 0;
  const nlopt_result r = nlopt_optimize(o, x.data(), &fmin);
  if (inner) nlopt_destroy(inner);
  nlopt_destroy(o);
  c.opt = nullptr;
  if (c.error) std::rethrow_exception(c.error);
  return r;
}

// The problem's own scales at its start (OptimizerOptions::scaling): a stiffness or length unit
// must not decide where the optimizer stops. An objective that vanishes at p0, or a variable
// without finite bounds, keeps the unit scale (or |p0_i|).
void set_scales(Ctx& c, const OptimizerOptions& O, const std::vector<double>& lb, const std::vector<double>& ub,
                const Eigen::VectorXd& p0) {
  const int n = static_cast<int>(p0.size());
  c.var_scale = Eigen::VectorXd::Ones(n);
  c.f_scale = 1;
  if (O.scaling != "initial") return;
  const double f0 = std::abs(c.sum->initial_objective);
  if (std::isfinite(f0) && f0 > 1e-300) c.f_scale = f0;
  for (int i = 0; i < n; ++i) {
    const double range = ub[i] - lb[i];
    if (std::isfinite(range) && range > 0)
      c.var_scale[i] = range;
    else if (std::abs(p0[i]) > 0)
      c.var_scale[i] = std::abs(p0[i]);
  }
}

}  // namespace

OptimizationSummary optimize_design(const SceneBuilder& scene, const DesignProblem& P, IterationCallback on_iteration) {
  OptimizationSummary sum;
  const auto t0 = std::chrono::steady_clock::now();
  std::string err;
  const OptimizerOptions& O = P.optimizer;
  if (!O.IsValid(&err) || !P.path.IsValid(&err)) {
    sum.termination = Termination::Failed;
    sum.message = err;
    return sum;
  }
  bool has_eq = false, has_ineq = false;
  for (const auto& c : P.constraints) (c.equality() ? has_eq : has_ineq) = true;
  if ((has_eq && !supports_equality(O.algorithm)) || (has_ineq && !supports_inequality(O.algorithm))) {
    sum.termination = Termination::Failed;
    sum.message = "NLopt algorithm " + O.algorithm + " does not support " + (has_eq ? "equality" : "inequality") +
                  " constraints: use LD_SLSQP, AUGLAG (inner_algorithm: LD_MMA) or LN_COBYLA";
    return sum;
  }
  const unsigned n = static_cast<unsigned>(P.variables.size());
  sum.initial_design.resize(n);
  std::vector<double> lb(n), ub(n), x(n);
  for (unsigned i = 0; i < n; ++i) {
    lb[i] = P.variables[i].lower;
    ub[i] = P.variables[i].upper;
    x[i] = std::min(std::max(P.variables[i].initial, lb[i]), ub[i]);
    sum.initial_design[i] = x[i];
  }
  {
    DesignEvaluation e0 = evaluate_design(scene, P.variables, P.objectives, P.path, sum.initial_design, false);
    if (!e0.ok) {
      sum.termination = e0.objective_error ? Termination::Failed : Termination::Infeasible;
      sum.message = "the initial design cannot be analysed: " + e0.message;
      sum.design = sum.initial_design;
      return sum;
    }
    sum.initial_objective = e0.objective;
  }
  Ctx c;
  c.scene = &scene;
  c.prob = &P;
  c.cb = on_iteration;
  c.sum = &sum;
  set_scales(c, O, lb, ub, sum.initial_design);
  nlopt_result r;
  if (!O.move_limit) {
    r = run_nlopt(c, lb, ub, x, O.max_evaluations);
  } else {
    // Eq. (28): a sequence of sub-problems in a shrinking box around the current iterate.
    const Eigen::VectorXd p0 = sum.initial_design;
    r = NLOPT_MAXEVAL_REACHED;
    for (int k = 0; sum.evaluations < O.max_evaluations && !c.optimality_reached && c.objective_error.empty(); ++k) {
      const Eigen::VectorXd pk = c.have_best ? c.best_x : p0;
      std::vector<double> l2(n), u2(n), xk(pk.data(), pk.data() + n);
      for (unsigned i = 0; i < n; ++i) {
        const double range = std::isfinite(ub[i] - lb[i]) ? ub[i] - lb[i] : std::max(1.0, std::abs(pk[i]));
        const double d =
            std::max(std::abs(pk[i] - p0[i]), O.move_limit_min * range) / (O.move_limit_iterations + k + 1);
        l2[i] = std::max(lb[i], pk[i] - d);
        u2[i] = std::min(ub[i], pk[i] + d);
      }
      const int before = sum.evaluations;
      r = run_nlopt(c, l2, u2, xk, std::min(10, O.max_evaluations - sum.evaluations));
      const Eigen::VectorXd pn = c.have_best ? c.best_x : p0;
      if (sum.evaluations == before) break;
      if ((pn - pk).norm() <= O.xtol_rel * std::max(1.0, pk.norm()) && k > 0) {
        r = NLOPT_XTOL_REACHED;
        break;
      }
      if (sum.evaluations >= O.max_evaluations) r = NLOPT_MAXEVAL_REACHED;
    }
  }
  sum.nlopt_result = nlopt_result_to_string(r) ? nlopt_result_to_string(r) : std::to_string(static_cast<int>(r));
  sum.design = c.have_best ? c.best_x : sum.initial_design;
  sum.objective = c.have_best ? c.best_f : sum.initial_objective;
  sum.iterations = static_cast<int>(sum.history.size());
  std::string constraint_error;
  try {
    sum.constraint_residuals = evaluate_constraints(scene, P.variables, P.constraints, sum.design, nullptr);
  } catch (const std::exception& e) {
    constraint_error = e.what();
  }
  const int bad = constraint_error.empty() ? worst_violated(sum.constraint_residuals, P.constraints) : -1;
  const char* advice =
      "; try tighter optimizer tolerances (optimizer.xtol_rel, optimizer.ftol_rel; with AUGLAG they also bound the "
      "inner "
      "optimizer), another algorithm (optimizer.algorithm: LD_SLSQP or LN_COBYLA, or AUGLAG with another "
      "inner_algorithm) or more evaluations (optimizer.max_evaluations)";
  std::ostringstream m;
  if (!c.objective_error.empty()) {
    sum.termination = Termination::Failed;
    m << "stopped: " << c.objective_error;
  } else if (!constraint_error.empty()) {
    sum.termination = Termination::Infeasible;
    m << "the constraints cannot be evaluated at the final design: " << constraint_error;
  } else if (bad >= 0) {
    // Checked first: whatever NLopt or the optimality test said, a design that violates a
    // constraint beyond its stated tolerance is not an optimum.
    const ConstraintSpec& cs = P.constraints[bad];
    sum.termination = Termination::Infeasible;
    int others = -1;
    for (int k = 0; k < sum.constraint_residuals.size(); ++k)
      others += worst_violated(sum.constraint_residuals.segment(k, 1), {P.constraints[k]}) >= 0;
    m << "the final design violates constraint " << cs.label();
    if (!cs.where.empty()) m << " (" << cs.where << ")";
    m << ": residual " << sum.constraint_residuals[bad] << ", tolerance " << cs.tolerance << " ("
      << (cs.equality() ? "|h| <= tolerance" : "g <= tolerance") << ")";
    if (others > 0) m << ", and " << others << " more constraint(s) are violated";
    m << "; NLopt stopped with: " << nlopt_words(r) << advice;
  } else if (c.optimality_reached) {
    sum.termination = Termination::Converged;
    sum.nlopt_result = "OPTIMALITY_REACHED";
    m << "first-order optimality below " << O.optimality_tolerance;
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
  if (c.failures > 0 && c.objective_error.empty())
    m << " (" << c.failures << " trial designs rejected; last: " << c.last_failure << ")";
  sum.message = m.str();
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

OptimizationSummary optimize_design(const SceneBuilder& scene, const std::vector<DesignVariable>& vars,
                                    const std::vector<WeightedObjective>& objectives, const PathOptions& path_options,
                                    const OptimizerOptions& options, IterationCallback on_iteration) {
  DesignProblem P;
  P.variables = vars;
  P.objectives = objectives;
  P.path = path_options;
  P.optimizer = options;
  return optimize_design(scene, P, std::move(on_iteration));
}

}  // namespace oristudio
