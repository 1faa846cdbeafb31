// Load control with MGDCM path following (modified generalized displacement control, MERLIN's
// algorithm; Liu & Paulino 2017): the load lambda * F, lambda found by the constraint of the
// first iteration's load-response vector, passing limit points and snap-backs.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "path/critical_point.h"
#include "path/newton.h"
#include "path/path_method.h"
#include "path/solver.h"
#include "path/solve_context.h"
#include "path/stability.h"

namespace oristudio {
namespace detail {
namespace {

// One MGDCM increment's start and result.
struct Increment {
  Eigen::VectorXd u0;  ///< converged state it starts from, at load factor lam0
  double lam0 = 0;
  double b = 0;          ///< load step b_lambda
  Eigen::VectorXd prev;  ///< the previous increment's first load-response vector (empty: first increment)
  double sign = 1;       ///< generalized stiffness sign before the increment (updated past a limit point)
  /// The previous increment's change of the free dofs and of the load factor (empty: none);
  /// NewtonAcceleration::secant_predictor.
  Eigen::VectorXd secant;
  double secant_lam = 0;
  // Result:
  Eigen::VectorXd u, first;  ///< state reached; this increment's first load-response vector
  double lam = 0;
  int iterations = 0;
};

class LoadPath {
 public:
  LoadPath(const Model& model, const BoundaryConditions& bc, const LoadPathOptions& opt);
  PathResult run();

 private:
  PathState record(const Eigen::VectorXd& u, double lambda, int step, int iters, bool values = false);
  bool increment(Increment& inc);
  void secant_start(Increment& inc, const Eigen::VectorXd& du1);
  void check_critical_point(PathState& a, PathState& c, const Increment& taken);
  bool refine_critical(const PathState& a, const PathState& c, const Increment& taken, PathState& at, int* solves,
                       std::string* note);
  void report_progress(int inc, double lambda, const Eigen::VectorXd& U) const;

  const LoadPathOptions& opt_;
  SolveContext c_;
  PathResult res_;
  Eigen::VectorXd F_, Ff_;
  double Fnorm_ = 0;
  int monitored_ = -1;
  double gsp0_ = 0;  // generalized stiffness parameter of the first increment
  int total_ = 0;    // iterations of converged increments
  int secant_starts_ = 0;
};

Eigen::VectorXd load_vector(const BoundaryConditions& bc, int n) {
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
  for (const auto& l : bc.loads) F[l.dof] += l.value;
  return F;
}

LoadPath::LoadPath(const Model& model, const BoundaryConditions& bc, const LoadPathOptions& opt)
    : opt_(opt),
      c_(model, bc.free_dofs(model.num_dofs()), opt.linear_solver, opt.threads, opt.dense_eigen_max_dofs),
      F_(load_vector(bc, model.num_dofs())) {
  res_.free_dofs = c_.free();
  c_.inertia_labels =
      opt.stability && use_inertia_labels(opt.labels, static_cast<int>(c_.free().size()), opt.dense_eigen_max_dofs);
  monitored_ = opt.monitored_dof;
  if (monitored_ < 0) F_.cwiseAbs().maxCoeff(&monitored_);
  Ff_ = gather(F_, c_.free());
  Fnorm_ = F_.norm();
}

PathState LoadPath::record(const Eigen::VectorXd& u, double lambda, int step, int iters, bool values) {
  PathState st;
  st.step = step;
  st.load_factor = lambda;
  st.u = u;
  c_.A.evaluate(u, nullptr, false, &st.energy);
  st.displacement = u[monitored_];
  st.reaction = lambda * Fnorm_;
  st.newton_iterations = iters;
  if (opt_.stability) label(c_, opt_.num_eigenvalues, opt_.stability_tolerance, st, nullptr, values);
  return st;
}

// One MGDCM increment from (u0, lam0) with load step b: the first iteration's load-response
// vector fixes the constraint of the later ones (MERLIN's generalized displacement control):
// every correction after the first is orthogonal to it, so the increment ends where the path
// crosses the hyperplane through the first iterate normal to it. The accelerations
// (NewtonAcceleration) keep that hyperplane: the secant start lies on it, chord steps and the
// predicted stop only change how the crossing is reached.
bool LoadPath::increment(Increment& inc) {
  const std::vector<int>& free = c_.free();
  const NewtonAcceleration& acc = opt_.acceleration;
  inc.u = inc.u0;
  inc.lam = inc.lam0;
  double last = std::numeric_limits<double>::infinity(), prev = last;  // |du| of the last two iterations
  Eigen::VectorXd dp;  // load-response vector of the factorization at hand
  bool chord = false;  // the factorization at hand is this increment's
  for (inc.iterations = 1;; ++inc.iterations) {
    const int it = inc.iterations;
    Eigen::VectorXd g;
    c_.A.evaluate(inc.u, &g, true);
    if (!g.allFinite()) return false;
    const Eigen::VectorXd R = inc.lam * Ff_ - gather(g, free);
    if (it >= 3) {
      // Converged after it - 1 corrections: the last one small (or predicted small) and the
      // residual within tolerance of the load, or at its round-off floor.
      const double rn = R.norm(), floor = residual_floor(c_, inc.u, c_.A.max_abs_diagonal());
      const bool residual = rn <= opt_.residual_tolerance * std::max(std::abs(inc.lam) * Ff_.norm(), 1e-300) ||
                            rn <= 1e-12 * Ff_.norm() || rn <= floor;
      if (residual &&
          (rn <= floor || correction_converged(last, prev, opt_.correction_tolerance * c_.size, acc.predicted_stop))) {
        inc.iterations = it - 1;
        return true;
      }
    }
    if (it > opt_.max_iterations) return false;
    Eigen::VectorXd dr, du;
    double dl = 0;
    // A chord step on this increment's factorization when the corrections contract (it must
    // halve the correction, else a full step follows).
    bool reuse = acc.reuse_below > 0 && chord && it >= 2 && last < acc.reuse_below * c_.size && last <= 0.5 * prev &&
                 c_.holds_tangent() && c_.S.solve(R, dr);
    if (reuse) {
      dl = -inc.first.dot(dr) / inc.first.dot(dp);
      du = dl * dp + dr;
      reuse = du.allFinite() && du.norm() <= 0.5 * last;
    }
    if (!reuse) {
      if (!c_.factorize_tangent()) return false;
      if (!c_.S.solve(Ff_, dp) || !c_.S.solve(R, dr)) return false;
      chord = true;
      if (it == 1) {
        if (gsp0_ == 0) {
          gsp0_ = dp.dot(dp);
          dl = inc.b;
        } else {
          // Generalized stiffness parameter: the sign flips past a limit point.
          if (inc.prev.size() && inc.prev.dot(dp) < 0) inc.sign = -inc.sign;
          dl = inc.sign * inc.b * std::sqrt(gsp0_ / dp.dot(dp));
        }
        inc.first = dp;
      } else {
        dl = -inc.first.dot(dr) / inc.first.dot(dp);
      }
      du = dl * dp + dr;
    }
    add_free(free, du, 1.0, inc.u);
    inc.lam += dl;
    prev = last;
    last = du.norm();
    if (it == 1 && acc.secant_predictor) secant_start(inc, du);
  }
}

// NewtonAcceleration::secant_predictor: the point of the secant through the last two converged
// states that lies on this increment's hyperplane (first . (u - u1) = 0, u1 the first iterate),
// when its residual is smaller than the first iterate's.
void LoadPath::secant_start(Increment& inc, const Eigen::VectorXd& du1) {
  if (inc.secant.size() == 0) return;
  const double along = inc.first.dot(inc.secant);
  const double a = inc.first.dot(du1) / along;
  if (!(along != 0) || !(a > 0) || !std::isfinite(a)) return;
  Eigen::VectorXd us = inc.u0;
  add_free(c_.free(), inc.secant, a, us);
  const double ls = inc.lam0 + a * inc.secant_lam;
  Eigen::VectorXd g1, gs;
  c_.A.evaluate(inc.u, &g1, false);
  const double r1 = (inc.lam * Ff_ - gather(g1, c_.free())).norm();
  const double E = c_.A.evaluate(us, &gs, false);
  if (!std::isfinite(E) || !gs.allFinite()) return;
  if ((ls * Ff_ - gather(gs, c_.free())).norm() < r1) {
    inc.u = us;
    inc.lam = ls;
    ++secant_starts_;
  }
}

// Locates the zero of the lowest eigenvalue inside the increment `taken` from state a to state
// c: the same increment redone with its load step scaled by s in (0, 1) reaches the path between
// them; false position / bisection on s.
bool LoadPath::refine_critical(const PathState& a, const PathState& c, const Increment& taken, PathState& at,
                               int* solves, std::string* note) {
  const ResolveAt resolve = [&](double sm, const ZeroBracket&, PathState* m, std::string* why) {
    Increment redo;
    redo.u0 = a.u;
    redo.lam0 = a.load_factor;
    redo.b = taken.b * sm;
    redo.prev = taken.prev;
    redo.sign = taken.sign;
    if (!increment(redo)) {
      *why = "; refinement stopped: the shortened increment (step x " + std::to_string(sm) + ") did not converge";
      return false;
    }
    total_ += redo.iterations;
    *m = record(redo.u, redo.lam, c.step, redo.iterations, true);
    return true;
  };
  const ZeroSearch z = find_zero(c_, a, c, 0.0, 1.0, 1e-6, resolve);
  *solves = z.solves;
  *note = z.note;
  const double ends = std::max(std::abs(a.lowest_eigenvalues[0]), std::abs(c.lowest_eigenvalues[0]));
  at = z.have_last ? z.last : (std::abs(a.lowest_eigenvalues[0]) < std::abs(c.lowest_eigenvalues[0]) ? a : c);
  if (z.outcome == ZeroSearch::Failed) return false;
  if (z.outcome == ZeroSearch::OnZero) return true;
  if (std::abs(at.lowest_eigenvalues.empty() ? 0.0 : at.lowest_eigenvalues[0]) > 1e-3 * ends) {
    *note = "; the lowest eigenvalue jumps there instead of passing through zero";
    return false;
  }
  return true;
}

// The lowest eigenvalue changed sign from a to c (increment `taken`): a critical-point event.
void LoadPath::check_critical_point(PathState& a, PathState& c, const Increment& taken) {
  with_eigenvalues(c_, opt_.num_eigenvalues, opt_.stability_tolerance, a);
  with_eigenvalues(c_, opt_.num_eigenvalues, opt_.stability_tolerance, c);
  PathEvent ev = critical_event(a, c, c.step);
  ev.message = "lowest eigenvalue crosses zero between increments " + std::to_string(c.step - 1) + " and " +
               std::to_string(c.step) + " (load factor " + std::to_string(a.load_factor) + " -> " +
               std::to_string(c.load_factor) + ")";
  if (opt_.refine_critical_points) {
    PathState at;
    int solves = 0;
    std::string note;
    const bool refined = refine_critical(a, c, taken, at, &solves, &note);
    record_location(ev, at, refined, solves, note, "load factor");
  }
  res_.events.push_back(ev);
}

void LoadPath::report_progress(int inc, double lambda, const Eigen::VectorXd& U) const {
  if (!opt_.progress) return;
  PathProgress pr;
  pr.step = inc;
  pr.load_factor = lambda;
  pr.fraction = static_cast<double>(inc) / opt_.max_increments;
  if (opt_.max_load_factor > 0) pr.fraction = std::max(pr.fraction, std::abs(lambda) / opt_.max_load_factor);
  if (opt_.max_displacement > 0) pr.fraction = std::max(pr.fraction, std::abs(U[monitored_]) / opt_.max_displacement);
  pr.fraction = std::min(1.0, pr.fraction);
  pr.seconds = seconds_since(c_.start);
  opt_.progress(pr);
}

PathResult LoadPath::run() {
  Eigen::VectorXd U = Eigen::VectorXd::Zero(F_.size());
  double lambda = 0;
  res_.states.push_back(record(U, 0, 0, 0));
  double b = opt_.initial_load_factor;
  double sign = 1;
  Eigen::VectorXd prev_first;  // previous increment's first load-response vector
  Eigen::VectorXd secant;      // and its change of the free dofs and the load factor
  double secant_lam = 0;
  int cuts = 0;
  for (int inc = 1; inc <= opt_.max_increments;) {
    Increment step;
    step.u0 = U;
    step.lam0 = lambda;
    step.b = b;
    step.prev = prev_first;
    step.secant = secant;
    step.secant_lam = secant_lam;
    step.sign = sign;
    const double sign_before = sign;
    const bool converged = increment(step);
    sign = step.sign;  // kept when the increment is redone
    total_ += step.iterations;
    if (!converged || step.iterations > opt_.slow_iterations) {
      if (++cuts > opt_.max_cuts) {
        c_.finish(res_, Termination::Diverged,
                  "MGDCM increment " + std::to_string(inc) + " failed to converge after " +
                      std::to_string(opt_.max_cuts) +
                      " reductions of the load step (lambda = " + std::to_string(lambda) + "); the path stops there",
                  total_);
        return std::move(res_);
      }
      b *= 0.5;  // MERLIN: halve b_lambda and redo the increment
      continue;
    }
    cuts = 0;
    U = step.u;
    lambda = step.lam;
    prev_first = step.first;
    secant = gather(step.u - step.u0, c_.free());
    secant_lam = step.lam - step.lam0;
    res_.states.push_back(record(U, lambda, inc, step.iterations));
    report_progress(inc, lambda, U);
    if (opt_.stability && res_.states.size() >= 2) {
      PathState& a = res_.states[res_.states.size() - 2];
      PathState& c = res_.states.back();
      step.sign = sign_before;  // the increment as it started
      if (crosses_zero(a, c)) check_critical_point(a, c, step);
    }
    if (step.iterations < opt_.fast_iterations) b *= opt_.growth;
    ++inc;
    if (opt_.max_load_factor > 0 && std::abs(lambda) >= opt_.max_load_factor) break;
    if (opt_.max_displacement > 0 && std::abs(U[monitored_]) >= opt_.max_displacement) break;
  }
  c_.finish(res_, Termination::Converged,
            "load path completed: " + std::to_string(res_.states.size() - 1) + " increments", total_,
            opt_.keep_factorization);
  return std::move(res_);
}

// "load": solve_load_path with the settings every path shares (PathCommonOptions: stability,
// linear solver, threads, progress) and the path's MGDCM settings (options.load).
class LoadControl : public PathMethod {
 public:
  PathResult solve(const Model& model, const BoundaryConditions& bc, const PathOptions& options) const override {
    LoadPathOptions lo;
    static_cast<PathCommonOptions&>(lo) = options;
    static_cast<LoadControlOptions&>(lo) = options.load;
    return solve_load_path(model, bc, lo);
  }
};

ORISTUDIO_REGISTER_PATH_METHOD(LoadControl, PathControl::Load.name, Loads,
                               "nodal loads scaled by a load factor found by MGDCM (passes limit points, "
                               "snap-through and snap-back)");

}  // namespace
}  // namespace detail

PathResult solve_load_path(const Model& model, const BoundaryConditions& bc, const LoadPathOptions& opt) {
  PathResult res;
  if (!detail::check_path_inputs(model, bc, opt, &res)) return res;
  if (bc.loads.empty()) {
    res.summary.termination = Termination::Failed;
    res.summary.message = "load control needs at least one nodal load (loads:)";
    return res;
  }
  detail::LoadPath path(model, bc, opt);
  return path.run();
}

}  // namespace oristudio
