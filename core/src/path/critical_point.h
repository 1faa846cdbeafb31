#pragma once
// Critical points along a path (internal): where the lowest eigenvalue of K_ff changes sign
// between two converged states, and its location by re-solving inside the increment.
#include <functional>
#include <string>

#include "path/solver.h"
#include "path/solve_context.h"

namespace oristudio {
namespace detail {

/// The lowest eigenvalue changed sign from a to b (both labelled: by their lowest eigenvalues,
/// or by their inertia).
bool crosses_zero(const PathState& a, const PathState& b);

/// Gives a state labelled by its inertia its lowest eigenvalues (the ends of a critical point
/// to be located need their numbers).
void with_eigenvalues(SolveContext& c, int num_eigenvalues, double stability_tolerance, PathState& st);

/// The critical-point event between a and b at `step`: load factor and displacement linearly
/// interpolated on the lowest eigenvalue, energies of both ends (message left to the caller).
PathEvent critical_event(const PathState& a, const PathState& b, int step);

/// A bracket of the zero: states at the path parameters x_lo < x_hi with (Illinois-modified)
/// lowest eigenvalues f_lo, f_hi of opposite signs.
struct ZeroBracket {
  PathState lo, hi;
  double x_lo = 0, x_hi = 1, f_lo = 0, f_hi = 0;
};

/// Re-solves the path at parameter x inside the bracket into *state (labelled). False: no
/// equilibrium there (`note` says why, in the event message's words).
using ResolveAt = std::function<bool(double x, const ZeroBracket& bracket, PathState* state, std::string* note)>;

struct ZeroSearch {
  enum Outcome {
    OnZero,    ///< a re-solved state has |lambda_min| at round-off level: `last`
    Tight,     ///< the bracket is narrower than the tolerance
    Failed,    ///< a re-solve found no equilibrium (note set by ResolveAt)
    Exhausted  ///< 60 re-solves
  } outcome = Exhausted;
  ZeroBracket bracket;  ///< the final bracket
  PathState last;       ///< the last re-solved state (valid when solves > 0 and not only failed)
  bool have_last = false;
  int solves = 0;
  std::string note;
};

/// Illinois false position on x in [x_lo, x_hi] (bisection after a step that did not halve the
/// bracket: a jump of the eigenvalue, not a smooth crossing, makes false position crawl), until
/// the bracket is below `tolerance`. Round-off level: 1e-10 of the ends' |lambda_min|, or 1e-13
/// max|K_ii| of the last assembled tangent.
ZeroSearch find_zero(SolveContext& c, const PathState& lo, const PathState& hi, double x_lo, double x_hi,
                     double tolerance, const ResolveAt& resolve);

/// The nearer to zero of the bracket's ends (by their Illinois-modified eigenvalues).
const PathState& nearer_end(const ZeroBracket& b);

/// Puts the located critical point `at` (refined: the re-solves reached the zero of the lowest
/// eigenvalue) into `ev`; `parameter` names the path parameter in the message.
void record_location(PathEvent& ev, const PathState& at, bool refined, int solves, const std::string& note,
                     const char* parameter);

}  // namespace detail
}  // namespace oristudio
