// Critical points along a path: detection, linear interpolation and the Illinois search that
// both path methods use to locate them (critical_point.h).
#include "path/critical_point.h"

#include "path/stability.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace oristudio {
namespace detail {

bool crosses_zero(const PathState& a, const PathState& b) {
  if (!a.lowest_eigenvalues.empty() && !b.lowest_eigenvalues.empty())
    return (a.lowest_eigenvalues[0] > 0) != (b.lowest_eigenvalues[0] > 0);
  // Inertia labels: the lowest eigenvalue is positive exactly when no eigenvalue is negative.
  return a.negative_eigenvalues >= 0 && b.negative_eigenvalues >= 0 &&
         (a.negative_eigenvalues == 0) != (b.negative_eigenvalues == 0);
}

void with_eigenvalues(SolveContext& c, int num_eigenvalues, double stability_tolerance, PathState& st) {
  if (!st.lowest_eigenvalues.empty()) return;
  const int negative = st.negative_eigenvalues;
  label(c, num_eigenvalues, stability_tolerance, st, nullptr, true);
  st.negative_eigenvalues = negative;
}

PathEvent critical_event(const PathState& a, const PathState& b, int step) {
  PathEvent ev;
  ev.step = step;
  ev.kind = "critical-point";
  const double x = a.lowest_eigenvalues[0] / (a.lowest_eigenvalues[0] - b.lowest_eigenvalues[0]);
  ev.load_factor = a.load_factor + x * (b.load_factor - a.load_factor);
  ev.displacement = a.displacement + x * (b.displacement - a.displacement);
  ev.energy_before = a.energy.total();
  ev.energy_after = b.energy.total();
  return ev;
}

const PathState& nearer_end(const ZeroBracket& b) { return std::abs(b.f_lo) < std::abs(b.f_hi) ? b.lo : b.hi; }

ZeroSearch find_zero(SolveContext& c, const PathState& lo, const PathState& hi, double x_lo, double x_hi,
                     double tolerance, const ResolveAt& resolve) {
  ZeroSearch z;
  ZeroBracket& b = z.bracket;
  b.lo = lo;
  b.hi = hi;
  b.x_lo = x_lo;
  b.x_hi = x_hi;
  b.f_lo = lo.lowest_eigenvalues[0];
  b.f_hi = hi.lowest_eigenvalues[0];
  const double ends = std::max(std::abs(b.f_lo), std::abs(b.f_hi));
  int side = 0;
  bool bisect = false;
  while (b.x_hi - b.x_lo > tolerance && z.solves < 60) {
    const double w = b.x_hi - b.x_lo;
    double xm = bisect ? 0.5 * (b.x_lo + b.x_hi) : (b.x_lo * b.f_hi - b.x_hi * b.f_lo) / (b.f_hi - b.f_lo);
    // Keep the trial inside the bracket, away from its ends (false position can stall there).
    xm = std::min(std::max(xm, b.x_lo + 1e-3 * w), b.x_hi - 1e-3 * w);
    PathState m;
    ++z.solves;
    if (!resolve(xm, b, &m, &z.note)) {
      z.outcome = ZeroSearch::Failed;
      return z;
    }
    const double fm = m.lowest_eigenvalues.empty() ? 0.0 : m.lowest_eigenvalues[0];
    z.last = m;
    z.have_last = true;
    // Converged on the eigenvalue itself (round-off level of the ends' eigenvalues).
    if (std::abs(fm) <= std::max(1e-10 * ends, 1e-13 * c.A.max_abs_diagonal())) {
      z.outcome = ZeroSearch::OnZero;
      return z;
    }
    if ((fm > 0) == (b.f_lo > 0)) {
      b.lo = std::move(m);
      b.x_lo = xm;
      b.f_lo = fm;
      if (side == -1) b.f_hi *= 0.5;
      side = -1;
    } else {
      b.hi = std::move(m);
      b.x_hi = xm;
      b.f_hi = fm;
      if (side == 1) b.f_lo *= 0.5;
      side = 1;
    }
    bisect = b.x_hi - b.x_lo > 0.5 * w;
  }
  z.outcome = b.x_hi - b.x_lo <= tolerance ? ZeroSearch::Tight : ZeroSearch::Exhausted;
  return z;
}

void record_location(PathEvent& ev, const PathState& at, bool refined, int solves, const std::string& note,
                     const char* parameter) {
  ev.refined = refined;
  if (refined) {
    ev.load_factor = at.load_factor;
    ev.displacement = at.displacement;
  }
  ev.energy_at = at.energy.total();
  ev.eigenvalue_at = at.lowest_eigenvalues.empty() ? 0.0 : at.lowest_eigenvalues[0];
  std::ostringstream m;
  m << "; located at " << parameter << " = " << at.load_factor << " by " << solves
    << " re-solves (lowest eigenvalue there " << ev.eigenvalue_at << ")" << note;
  ev.message += m.str();
}

}  // namespace detail
}  // namespace oristudio
