#pragma once
// Why a computation stopped, in words a person can act on.
#include <string>

namespace oristudio {

enum class Termination {
  Converged,   ///< all tolerances met
  StepLimit,   ///< iteration / increment budget exhausted before convergence
  Diverged,    ///< residual grew or became non-finite; step cutting could not recover
  Unstable,    ///< converged to a state whose tangent is not positive definite
  Infeasible,  ///< the input state is outside the model's domain (degenerate geometry, ...)
  Failed       ///< any other failure (see message)
};

const char* to_string(Termination t);

struct Summary {
  Termination termination = Termination::Failed;
  std::string message;  ///< one sentence: what happened and what to try
  int iterations = 0;
  double residual = 0;  ///< final residual norm (relative where stated)
  bool ok() const { return termination == Termination::Converged; }
};

}  // namespace oristudio
