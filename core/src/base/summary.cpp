#include "base/summary.h"

namespace oristudio {

const char* to_string(Termination t) {
  switch (t) {
    case Termination::Converged:
      return "converged";
    case Termination::StepLimit:
      return "step_limit";
    case Termination::Diverged:
      return "diverged";
    case Termination::Unstable:
      return "unstable";
    case Termination::Infeasible:
      return "infeasible";
    case Termination::Failed:
      return "failed";
  }
  return "failed";
}

}  // namespace oristudio
