// The displacement-controlled path: prescribed dofs stepped from 0 to their values in equal
// increments, cut on failure and regrown after easy ones, with stable tracking, descent past
// folds and located critical points.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "path/critical_point.h"
#include "path/newton.h"
#include "path/path_method.h"
#include "path/solver.h"
#include "path/solve_context.h"
#include "path/stability.h"
#include "path/stable_tracking.h"

namespace oristudio {
namespace detail {
namespace {

class DisplacementPath {
 public:
  DisplacementPath(const Model& model, const BoundaryConditions& bc, const PathOptions& opt)
      : bc_(bc),
        opt_(opt),
        c_(model, bc.free_dofs(model.num_dofs()), opt.linear_solver, opt.threads, opt.dense_eigen_max_dofs),
        nominal_(1.0 / opt.increments),
        // Step cutting halves the step down to this and no further (a converged small step must
        // not let the next failures halve it again: the path would creep towards a fold for
        // ever), and a path gets at most max_substeps tries.
        min_dt_(std::ldexp(nominal_, -opt.max_cuts)),
        max_substeps_(50L * opt.increments + 100),
        dt_(nominal_) {
    c_.inertia_labels =
        opt.stability && use_inertia_labels(opt.labels, static_cast<int>(c_.free().size()), opt.dense_eigen_max_dofs);
  }

  PathResult run();

 private:
  // Outcome of one try at the increment t_ -> t1.
  enum class Try { Accepted, Cut, Failed };

  Try attempt(double t1, Eigen::VectorXd& trial, Summary& ns, std::string& jump_up);
  Summary equilibrate(const Eigen::VectorXd& from, double t0, double t1, Eigen::VectorXd& trial,
                      const PathState* before = nullptr);
  void accept(double t1, Eigen::VectorXd trial, const Summary& ns, const std::string& jump_up);
  void track_stable(PathState& st, const Eigen::MatrixXd& vecs);
  void check_critical_point(PathState& prev, PathState& st);
  int refine_critical(const PathState& lo, const PathState& hi, PathState& at, std::string* note);

  const BoundaryConditions& bc_;
  const PathOptions& opt_;
  SolveContext c_;
  PathResult res_;
  const double nominal_, min_dt_;
  const long max_substeps_;
  long substeps_ = 0;
  double t_ = 0, dt_;
  int cuts_ = 0, total_newton_ = 0, step_ = 0;
  Eigen::VectorXd u_;  // the last accepted state
};

PathResult DisplacementPath::run() {
  res_.free_dofs = c_.free();
  PathState s0;
  s0.u = Eigen::VectorXd::Zero(c_.A.model().num_dofs());
  fill_displacement_state(c_, bc_, s0);
  if (opt_.stability) label(c_, opt_.num_eigenvalues, opt_.stability_tolerance, s0, nullptr);
  res_.states.push_back(s0);
  u_ = s0.u;
  while (t_ < 1.0 - 1e-12) {
    // Never step past the next grid point so states land on t = k/N.
    const double next_grid = std::min(1.0, (std::floor(t_ / nominal_ + 1e-9) + 1) * nominal_);
    dt_ = std::min(dt_, next_grid - t_);
    const double t1 = t_ + dt_;
    if (++substeps_ > max_substeps_) {
      std::ostringstream m;
      m << "the path needed more than " << max_substeps_ << " sub-steps (steps down to " << dt_
        << " of the load factor near t = " << t_ << "); it stops at t = " << t_
        << ": the path creeps towards a fold; try more increments or a looser newton tolerance";
      c_.finish(res_, Termination::StepLimit, m.str(), total_newton_);
      return std::move(res_);
    }
    Eigen::VectorXd trial;
    Summary ns;
    std::string jump_up;
    const Try tried = attempt(t1, trial, ns, jump_up);
    if (tried == Try::Failed) return std::move(res_);
    if (tried == Try::Cut) continue;
    accept(t1, std::move(trial), ns, jump_up);
    // Grow the step back after easy increments.
    if (ns.iterations <= 4) dt_ = std::min(nominal_, dt_ * 2);
  }
  std::ostringstream m;
  m << "path completed: " << res_.states.size() - 1 << " increments, " << total_newton_ << " Newton iterations";
  c_.finish(res_, Termination::Converged, m.str(), total_newton_, opt_.keep_factorization);
  return std::move(res_);
}

// Equilibrium at load factor t1 from the converged state `from` at t0: tangent predictor
// (K_ff du_f = -K_fp du_p), Newton, and Newton again from `from` without the predictor. With
// NewtonAcceleration::secant_predictor and the state `before` from (the previous one on the
// same branch), Newton first starts from the secant through them; the tangent predictor follows
// only when that fails.
Summary DisplacementPath::equilibrate(const Eigen::VectorXd& from, double t0, double t1, Eigen::VectorXd& trial,
                                      const PathState* before) {
  const std::vector<int>& free = c_.free();
  if (before && opt_.newton.acceleration.secant_predictor && t0 > before->load_factor) {
    trial = from + (from - before->u) * ((t1 - t0) / (t0 - before->load_factor));
    prescribe(bc_, t1, trial);
    const Summary ns = newton_solve(c_, trial, opt_.newton, false);
    if (ns.ok()) return ns;
  }
  trial = from;
  {
    const Eigen::VectorXd rhs = predictor_rhs(c_, bc_, from, t0, t1);
    Eigen::VectorXd duf;
    prescribe(bc_, t1, trial);
    if (!free.empty() && tangent_solve(c_, rhs, duf)) add_free(free, duf, 1.0, trial);
  }
  Summary ns = newton_solve(c_, trial, opt_.newton, false);
  if (!ns.ok()) {
    trial = from;
    prescribe(bc_, t1, trial);
    ns = newton_solve(c_, trial, opt_.newton, false);
  }
  return ns;
}

// One try at the increment t_ -> t1: the equilibrium there (trial, ns), or at the smallest step
// the state downhill of the ended branch; Cut halves the step; Failed has set the summary.
DisplacementPath::Try DisplacementPath::attempt(double t1, Eigen::VectorXd& trial, Summary& ns, std::string& jump_up) {
  // The secant needs two states of one branch: none across a branch switch.
  const size_t n = res_.states.size();
  const bool one_branch =
      n >= 2 && (res_.events.empty() || res_.events.back().step < step_ || res_.events.back().kind != "branch-switch");
  ns = equilibrate(u_, t_, t1, trial, one_branch ? &res_.states[n - 2] : nullptr);
  total_newton_ += ns.iterations;
  auto descend_from_last = [&](Eigen::VectorXd& down) {
    const Summary ds = descend(c_, bc_, opt_.newton, u_, t1, down);
    total_newton_ += ds.iterations;
    return ds;
  };
  if (ns.ok() && jumped_up(c_, bc_, res_.states.back(), t1, trial, &jump_up)) {
    // Newton escaped to a distant, higher state. Prefer what lies downhill from the last state;
    // if that is no lower (the branch really ends and every state nearby is higher), the jump
    // stands and is reported.
    Eigen::VectorXd down;
    const Summary ds = descend_from_last(down);
    if (ds.ok() && c_.A.evaluate(down, nullptr, false) < c_.A.evaluate(trial, nullptr, false)) {
      trial = down;
      ns = ds;
      jump_up.clear();
    }
  }
  if (ns.ok()) return Try::Accepted;
  if (dt_ > min_dt_ * (1 + 1e-9)) {
    ++cuts_;
    dt_ = std::max(0.5 * dt_, min_dt_);
    return Try::Cut;
  }
  // At the smallest step the branch has ended (a fold of the displacement-controlled path):
  // leave it downhill. The path records the snap as a branch switch (accept()).
  Eigen::VectorXd down;
  const Summary ds = descend_from_last(down);
  if (ds.ok()) {
    trial = down;
    ns = ds;
    jumped_up(c_, bc_, res_.states.back(), t1, trial, &jump_up);
    return Try::Accepted;
  }
  std::ostringstream m;
  m << "increment " << step_ + 1 << " (t = " << t1 << ") failed at the smallest step (" << cuts_
    << " step cuts): " << ns.message << "; an energy-descent solve did not converge either (" << ds.message
    << "); the path stops at t = " << t_;
  const Termination why = ns.termination == Termination::StepLimit ? Termination::Diverged : ns.termination;
  c_.finish(res_, why, m.str(), total_newton_);
  return Try::Failed;
}

// Records the converged state at t1: its label, a branch switch (stable tracking or a jump), a
// critical point since the previous state, progress.
void DisplacementPath::accept(double t1, Eigen::VectorXd trial, const Summary& ns, const std::string& jump_up) {
  ++step_;
  t_ = t1;
  PathState st;
  st.step = step_;
  st.load_factor = t_;
  st.u = std::move(trial);
  st.newton_iterations = ns.iterations;
  fill_displacement_state(c_, bc_, st);
  Eigen::MatrixXd vecs;
  if (opt_.stability)
    label(c_, opt_.num_eigenvalues, opt_.stability_tolerance, st, opt_.stable_tracking ? &vecs : nullptr);
  if (opt_.stability && opt_.stable_tracking && !st.stable && vecs.cols() > 0) track_stable(st, vecs);
  const PathState& prev = res_.states.back();
  const bool switched =
      !res_.events.empty() && res_.events.back().step == step_ && res_.events.back().kind == "branch-switch";
  PathEvent jump;
  if (!switched && jump_event(prev, st, step_, jump_up, &jump)) res_.events.push_back(jump);
  if (opt_.stability && crosses_zero(prev, st)) check_critical_point(res_.states.back(), st);
  u_ = st.u;
  res_.states.push_back(std::move(st));
  cuts_ = 0;
  if (opt_.progress) {
    PathProgress pr;
    pr.step = step_;
    pr.load_factor = t_;
    pr.fraction = std::min(1.0, t_);
    pr.seconds = seconds_since(c_.start);
    opt_.progress(pr);
  }
}

// Leaves the unstable equilibrium st along its unstable mode, to the lower stable state.
void DisplacementPath::track_stable(PathState& st, const Eigen::MatrixXd& vecs) {
  PathState best;
  if (!leave_unstable(c_, bc_, opt_, st, vecs, &best)) return;
  std::ostringstream m;
  m << "unstable equilibrium at t = " << t_ << " (lowest eigenvalue " << st.lowest_eigenvalues[0]
    << "); switched to the stable branch, energy " << st.energy.total() << " -> " << best.energy.total();
  res_.events.push_back(switch_event(step_, st.displacement, st.energy.total(), best.energy.total(), m.str()));
  st = best;
}

// The lowest eigenvalue changed sign between prev and st: a critical-point event, located.
void DisplacementPath::check_critical_point(PathState& prev, PathState& st) {
  with_eigenvalues(c_, opt_.num_eigenvalues, opt_.stability_tolerance, prev);
  with_eigenvalues(c_, opt_.num_eigenvalues, opt_.stability_tolerance, st);
  PathEvent ev = critical_event(prev, st, step_);
  ev.message = "lowest eigenvalue of the tangent crosses zero between increments " + std::to_string(step_ - 1) +
               " and " + std::to_string(step_);
  if (opt_.refine_critical_points) {
    PathState at;
    std::string note;
    const int solves = refine_critical(prev, st, at, &note);
    record_location(ev, at, note.empty(), solves, note, "t");
  }
  res_.events.push_back(ev);
}

// Locates the zero of the lowest eigenvalue between two converged states on one branch (on t,
// each trial state re-converged from the nearer end of the bracket). Returns the number of
// trial solves; `at` receives the located state.
int DisplacementPath::refine_critical(const PathState& lo_state, const PathState& hi_state, PathState& at,
                                      std::string* note) {
  const ResolveAt resolve = [&](double tm, const ZeroBracket& b, PathState* m, std::string* why) {
    const PathState& near = tm - b.lo.load_factor < b.hi.load_factor - tm ? b.lo : b.hi;
    m->step = b.hi.step;
    m->load_factor = tm;
    const Summary ms = equilibrate(near.u, near.load_factor, tm, m->u);
    total_newton_ += ms.iterations;
    if (!ms.ok()) {
      *why = "; refinement stopped: no equilibrium at t = " + std::to_string(tm) + " (" + ms.message + ")";
      return false;
    }
    fill_displacement_state(c_, bc_, *m);
    label(c_, opt_.num_eigenvalues, opt_.stability_tolerance, *m, nullptr, true);
    return true;
  };
  const double tol = opt_.critical_point_tolerance * nominal_;
  const ZeroSearch z = find_zero(c_, lo_state, hi_state, lo_state.load_factor, hi_state.load_factor, tol, resolve);
  *note = z.note;
  if (z.outcome == ZeroSearch::OnZero) {
    at = z.last;
    return z.solves;
  }
  const ZeroBracket& b = z.bracket;
  at = nearer_end(b);
  if (z.outcome == ZeroSearch::Tight) {
    // The located point: interpolated in the final (tiny) bracket.
    const double x = b.f_lo / (b.f_lo - b.f_hi);
    at.load_factor = b.lo.load_factor + x * (b.hi.load_factor - b.lo.load_factor);
    at.displacement = b.lo.displacement + x * (b.hi.displacement - b.lo.displacement);
    const double ends = std::max(std::abs(lo_state.lowest_eigenvalues[0]), std::abs(hi_state.lowest_eigenvalues[0]));
    if (std::min(std::abs(b.f_lo), std::abs(b.f_hi)) > 1e-3 * ends)
      *note =
          "; the lowest eigenvalue jumps there instead of passing through zero: the path changes branch "
          "inside this increment";
  } else if (z.outcome == ZeroSearch::Exhausted) {
    *note = "; refinement stopped after " + std::to_string(z.solves) + " re-solves";
  }
  return z.solves;
}

// "displacement": the path method of solve_displacement_path.
class DisplacementControl : public PathMethod {
 public:
  PathResult solve(const Model& model, const BoundaryConditions& bc, const PathOptions& options) const override {
    return solve_displacement_path(model, bc, options);
  }
};

ORISTUDIO_REGISTER_PATH_METHOD(DisplacementControl, PathControl::Displacement.name, Displacements,
                               "prescribed displacements stepped from 0 to their values in equal increments, "
                               "cut on failure, with stable tracking past folds");

}  // namespace
}  // namespace detail

PathResult solve_displacement_path(const Model& model, const BoundaryConditions& bc, const PathOptions& opt) {
  PathResult res;
  if (!detail::check_path_inputs(model, bc, opt, &res)) return res;
  detail::DisplacementPath path(model, bc, opt);
  return path.run();
}

}  // namespace oristudio
