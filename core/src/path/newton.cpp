// The Newton iteration shared by every equilibrium solve (newton.h), the path's residual and
// descent steps, and solve_equilibrium.
#include "path/newton.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace oristudio {
namespace detail {

namespace {

// Force scale for relative residuals: the reactions at constrained dofs, or, when those vanish
// (an energy-free state), the force that moves a dof by the tolerance-free length scale.
// kmax: max |K_ff(i,i)|.
double force_scale(const Eigen::VectorXd& g, const std::vector<int>& free, double kmax, double size) {
  std::vector<char> isfree(g.size(), 0);
  for (int d : free) isfree[d] = 1;
  double react = 0;
  for (int d = 0; d < g.size(); ++d)
    if (!isfree[d]) react += g[d] * g[d];
  react = std::sqrt(react);
  return std::max({react, kmax * size, 1e-300});
}

// The step of the path's Newton: K_ff du = -r (regularized when K_ff is singular); in descent
// mode shifted until positive definite, so that du lowers the energy.
class PathStep : public NewtonStep {
 public:
  PathStep(bool descent, double reuse_below) : descent_(descent), reuse_below_(descent ? 0.0 : reuse_below) {}

  bool solve(SolveContext& c, const Eigen::VectorXd&, const NewtonIterate& at, Eigen::VectorXd& du,
             std::string* why) override {
    // A chord step on the factorization at hand (NewtonAcceleration::reuse_below): near
    // convergence, taken only when it contracts the correction by half; else a full step.
    if (chord_ok_ && at.last_step < reuse_below_ * at.length && at.last_step <= 0.5 * at.prev_step &&
        c.holds_tangent() && c.S.solve(-at.r, du) && du.norm() <= 0.5 * at.last_step)
      return true;
    bool indefinite = false;
    bool ok = tangent_solve(c, -at.r, du, &indefinite, descent_);
    chord_ok_ = ok && reuse_below_ > 0;
    if (descent_ && (indefinite || !ok || du.dot(at.r) >= 0)) {
      chord_ok_ = false;
      // Shift until the system is positive definite: a step that lowers the energy.
      double mu = std::max(at.kdiag, 1e-300) * 1e-6;
      for (int tries = 0; tries < 60; ++tries, mu *= 4) {
        ok = factor_solve(c, c.A.shifted_Kff(mu), -at.r, du, &indefinite, true);
        if (ok && !indefinite) break;
      }
    }
    if (ok) return true;
    chord_ok_ = false;
    // Singular tangent: fall back to a regularized step rather than stop.
    const double kmax = std::max(at.kdiag, 1e-300);
    if (factor_solve(c, c.A.shifted_Kff(1e-10 * kmax), -at.r, du)) return true;
    *why = "tangent stiffness could not be factorized (singular at a bifurcation or mechanism)";
    return false;
  }

  // On the residual norm (Newton may converge to any equilibrium) or, in descent mode, on the
  // energy (Armijo: only stable equilibria attract).
  double merit(const Eval& trial, const Eigen::VectorXd&) override { return descent_ ? trial.E : trial.r.norm(); }
  bool accept(const NewtonIterate& at, double merit, double alpha, const Eigen::VectorXd& du) override {
    if (descent_) return merit <= at.E + 1e-4 * alpha * at.r.dot(du) + 1e-14 * std::abs(at.E);
    return merit <= (1 - 1e-4 * alpha) * at.rn || at.converged_residual;
  }

 private:
  bool descent_;
  double reuse_below_;
  bool chord_ok_ = false;  // S holds a tangent factorized in this solve
};

// The line search: step lengths 1, 1/2, ... until `step` accepts one; none accepted: the longest
// finite one. False when no trial is finite. On return u holds the new iterate, alpha its length.
bool line_search(SolveContext& c, const NewtonIterate& at, const Eigen::VectorXd& du, int trials, NewtonStep& step,
                 Eigen::VectorXd& u, double& alpha) {
  const std::vector<int>& free = c.free();
  Eigen::VectorXd trial, fallback;
  double fallback_alpha = 0;
  alpha = 1.0;
  for (int ls = 0; ls < trials; ++ls, alpha *= 0.5) {
    trial = u;
    add_free(free, du, alpha, trial);
    const Eval e = evaluate(c, trial, ls == 0);
    if (!e.finite) continue;
    const double merit = step.merit(e, trial);
    if (!std::isfinite(merit)) continue;
    if (step.accept(at, merit, alpha, du)) {
      u = trial;
      return true;
    }
    if (fallback.size() == 0) {
      fallback = trial;
      fallback_alpha = alpha;
    }
  }
  if (fallback.size() == 0) return false;
  u = fallback;
  alpha = fallback_alpha;
  return true;
}

}  // namespace

bool correction_converged(double last, double prev, double limit, bool predicted) {
  if (last <= limit) return true;
  return predicted && std::isfinite(prev) && last <= 0.5 * prev && last * last / prev <= limit;
}

Summary newton_iterate(SolveContext& c, Eigen::VectorXd& u, const NewtonSettings& set, NewtonStep& step) {
  Summary s;
  const std::vector<int>& free = c.free();
  const double size = c.size;
  if (free.empty()) {
    s.termination = Termination::Converged;
    s.message = "no free degrees of freedom";
    return s;
  }
  const bool bounded = std::isfinite(set.max_distance);
  const Eigen::VectorXd start = bounded ? gather(u, free) : Eigen::VectorXd();
  double last_step = std::numeric_limits<double>::infinity(), prev_step = last_step;
  for (int it = 0; it <= set.max_iterations; ++it) {
    NewtonIterate at;
    at.E = c.A.evaluate(u, &at.g, true);
    s.iterations = it;
    if (!std::isfinite(at.E) || !at.g.allFinite()) {
      s.termination = Termination::Diverged;
      s.message = "energy or force became non-finite (element inverted or law out of range)";
      const std::string where = c.A.model().first_nonfinite_element(u);
      if (!where.empty()) s.message += " at " + where;
      return s;
    }
    at.r = gather(at.g, free);
    at.kdiag = c.A.max_abs_diagonal();
    at.scale = force_scale(at.g, free, at.kdiag, size);
    at.rn = at.r.norm();
    s.residual = at.rn / at.scale;
    const double floor = set.roundoff_floor ? residual_floor(c, u, at.kdiag) : 0.0;
    at.converged_residual = at.rn <= std::max(set.residual_tolerance * at.scale, floor);
    const double length = set.correction_relative_to_state ? std::max(size, u.norm()) : size;
    at.length = length;
    at.last_step = last_step;
    at.prev_step = prev_step;
    if (at.converged_residual &&
        (it == 0 || at.rn <= floor ||
         correction_converged(last_step, prev_step, set.correction_tolerance * length, set.predicted_stop))) {
      s.termination = Termination::Converged;
      s.message = "converged";
      return s;
    }
    if (it == set.max_iterations) break;
    Eigen::VectorXd du;
    std::string why;
    if (!step.solve(c, u, at, du, &why)) {
      s.termination = Termination::Diverged;
      s.message = why;
      return s;
    }
    double alpha = 1.0;
    if (!line_search(c, at, du, set.line_search_trials, step, u, alpha)) {
      s.termination = Termination::Diverged;
      s.message = "Newton step leads to a non-finite state and the line search found no decrease";
      return s;
    }
    prev_step = last_step;
    last_step = alpha * du.norm();
    if (bounded && (gather(u, free) - start).norm() > set.max_distance) {
      s.termination = Termination::Diverged;
      s.message = "an iterate wandered farther than " + std::to_string(set.max_distance) + " from the initial guess";
      return s;
    }
  }
  s.termination = Termination::StepLimit;
  std::ostringstream m;
  m << "Newton did not converge in " << set.max_iterations << " iterations (relative residual " << s.residual
    << "); use more increments or raise newton.max_iterations";
  s.message = m.str();
  return s;
}

Summary newton_solve(SolveContext& c, Eigen::VectorXd& u, const NewtonOptions& opt, bool descent) {
  NewtonSettings set;
  set.max_iterations = opt.max_iterations;
  set.residual_tolerance = opt.residual_tolerance;
  set.correction_tolerance = opt.correction_tolerance;
  set.line_search_trials = opt.line_search ? opt.max_line_search + 1 : 1;
  set.predicted_stop = opt.acceleration.predicted_stop;
  PathStep step(descent, opt.acceleration.reuse_below);
  return newton_iterate(c, u, set, step);
}

Summary newton(const Model& model, const std::vector<int>& free, Eigen::VectorXd& u, const NewtonOptions& opt,
               bool descent) {
  SolveContext c(model, free, LinearSolverKind::Auto, 0, kDenseEigenMaxDofs);
  return newton_solve(c, u, opt, descent);
}

}  // namespace detail

Summary solve_equilibrium(const Model& model, const BoundaryConditions& bc, const std::vector<int>& free_dofs,
                          Eigen::VectorXd& u, const NewtonOptions& options) {
  return solve_equilibrium(model, bc, free_dofs, u, options, nullptr);
}

Summary solve_equilibrium(const Model& model, const BoundaryConditions& bc, const std::vector<int>& free_dofs,
                          Eigen::VectorXd& u, const NewtonOptions& options, PathTimings* timings) {
  (void)bc;
  detail::SolveContext c(model, free_dofs, LinearSolverKind::Auto, 0, kDenseEigenMaxDofs);
  const Summary s = detail::newton_solve(c, u, options, false);
  if (timings) {
    c.report(*timings);
    timings->newton_iterations = s.iterations;
  }
  return s;
}

}  // namespace oristudio
