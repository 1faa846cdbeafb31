// Branch switches of the displacement path: stable tracking, descent from ended branches and
// jumps (stable_tracking.h).
#include "path/stable_tracking.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "path/newton.h"
#include "path/stability.h"

namespace oristudio {
namespace detail {

namespace {

// Descent solves get at least 200 iterations: leaving a state downhill takes more than
// re-converging near one.
NewtonOptions descent_options(const NewtonOptions& newton) {
  NewtonOptions dn = newton;
  dn.max_iterations = std::max(dn.max_iterations, 200);
  return dn;
}

// Work of the reaction over the step from a to b (trapezoidal rule).
double reaction_work(const PathState& a, const PathState& b) {
  return 0.5 * (b.reaction + a.reaction) * (b.displacement - a.displacement);
}

double energy_scale(const PathState& a, const PathState& b) {
  return std::max({std::abs(b.energy.total()), std::abs(a.energy.total()), 1e-300});
}

}  // namespace

PathEvent switch_event(int step, double displacement, double before, double after, const std::string& message) {
  PathEvent ev;
  ev.step = step;
  ev.kind = "branch-switch";
  ev.displacement = displacement;
  ev.energy_before = before;
  ev.energy_after = after;
  ev.message = message;
  return ev;
}

Summary descend(SolveContext& c, const BoundaryConditions& bc, const NewtonOptions& newton, const Eigen::VectorXd& from,
                double t, Eigen::VectorXd& down) {
  down = from;
  prescribe(bc, t, down);
  return newton_solve(c, down, descent_options(newton), true);
}

bool leave_unstable(SolveContext& c, const BoundaryConditions& bc, const PathOptions& opt, const PathState& st,
                    const Eigen::MatrixXd& vecs, PathState* best) {
  const Eigen::VectorXd v = vecs.col(0).normalized();
  bool found = false;
  for (double sign : {1.0, -1.0}) {
    Eigen::VectorXd up = st.u;
    add_free(c.free(), v, sign * opt.perturbation * c.size, up);
    const Summary ds = newton_solve(c, up, descent_options(opt.newton), true);
    if (!ds.ok()) continue;
    PathState cand = st;
    cand.u = up;
    fill_displacement_state(c, bc, cand);
    label(c, opt.num_eigenvalues, opt.stability_tolerance, cand, nullptr);
    if (!cand.stable) continue;
    if (!found || cand.energy.total() < best->energy.total()) {
      *best = cand;
      found = true;
    }
  }
  const double drop_noise = 1e-12 * std::abs(st.energy.total()) + 1e-14 * c.A.max_abs_diagonal() * c.size * c.size;
  return found && best->energy.total() < st.energy.total() - drop_noise;
}

bool jumped_up(SolveContext& c, const BoundaryConditions& bc, const PathState& prev, double t1,
               const Eigen::VectorXd& x, std::string* why) {
  PathState probe;
  probe.load_factor = t1;
  probe.u = x;
  fill_displacement_state(c, bc, probe);
  const double dE = probe.energy.total() - prev.energy.total();
  const double work = reaction_work(prev, probe);
  const double scale = energy_scale(prev, probe);
  // Only a gross excess counts: a quarter of the energy appearing from nowhere. A kink of the
  // energy (the reaction jumping, e.g. a hinge passing through flat) makes the trapezoidal
  // work miss by a few per cent, and the reaction of a nearly unloaded path is round-off.
  const double noise = 1e-10 * c.A.max_abs_diagonal() * c.size * c.size;
  const double excess = std::max(0.25 * scale, noise);
  if (!(dE > excess && dE - work > excess)) return false;
  // ... and the state must have moved far for the step: a continuous path whose energy only
  // starts to grow (a zero-energy mechanism meeting its end) moves as little as the step.
  const double moved = (x - prev.u).norm();
  const double expected = std::abs(t1 - prev.load_factor) * bc.prescribed_norm();
  if (!(moved > std::max(10 * expected, 1e-3 * c.size))) return false;
  std::ostringstream m;
  m << "the energy rose " << prev.energy.total() << " -> " << probe.energy.total()
    << " while the reaction's work over the step is " << work;
  *why = m.str();
  return true;
}

bool jump_event(const PathState& prev, const PathState& st, int step, const std::string& jump_up, PathEvent* ev) {
  const double dE = st.energy.total() - prev.energy.total();
  const double work = reaction_work(prev, st);
  const double scale = energy_scale(prev, st);
  if (!jump_up.empty()) {
    *ev = switch_event(step, st.displacement, prev.energy.total(), st.energy.total(),
                       "the path jumped up to another branch between t = " + std::to_string(prev.load_factor) +
                           " and t = " + std::to_string(st.load_factor) + ": " + jump_up +
                           "; no lower equilibrium lies downhill of the previous state");
    return true;
  }
  if (std::abs(dE - work) > 0.02 * scale && dE < 0) {
    std::ostringstream m;
    m << "the path jumped to another branch between t = " << prev.load_factor << " and t = " << st.load_factor
      << " (the previous branch ends in a fold): energy " << prev.energy.total() << " -> " << st.energy.total();
    *ev = switch_event(step, st.displacement, prev.energy.total(), st.energy.total(), m.str());
    return true;
  }
  return false;
}

}  // namespace detail
}  // namespace oristudio
