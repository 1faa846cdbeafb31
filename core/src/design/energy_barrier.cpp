// The energy barrier of a path (objective.h, docs/adjoint.md): used by the energy-barrier
// objective and by the bistability report of every optimization (summary.json energy_barrier).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "oristudio/objective.h"

namespace oristudio {

EnergyBarrier find_energy_barrier(const std::vector<double>& E, const std::vector<double>& R, int first) {
  EnergyBarrier b;
  const int n = static_cast<int>(std::min(E.size(), R.size()));
  first = std::max(first, 0);
  if (first >= n - 1) {
    b.message =
        "the path has " + std::to_string(n) + " states, none after state " + std::to_string(first) + " to fall into";
    return b;
  }
  double scale = 0;
  for (int k = 0; k < n; ++k) scale = std::max(scale, std::abs(E[k]));
  const double floor = 1e-12 * scale;
  // One pass: the highest state so far (the peak candidates are first..j-1) against each valley j.
  int peak = first;
  for (int j = first + 1; j < n; ++j) {
    const bool falls_in = E[j] < E[j - 1];
    const bool climbs_out = j + 1 < n ? E[j] <= E[j + 1] : R[j] >= 0;
    const double drop = E[peak] - E[j];
    if (falls_in && climbs_out && drop > floor && drop > b.value) {
      b.exists = true;
      b.value = drop;
      b.peak = peak;
      b.valley = j;
    }
    if (E[j] > E[peak]) peak = j;
  }
  if (!b.exists) {
    b.message = "the energy profile has no local minimum after a peak (states " + std::to_string(first) + ".." +
                std::to_string(n - 1) + ")";
    if (E[n - 1] < E[n - 2] && R[n - 1] < 0) {
      std::ostringstream m;
      m << "; the energy still falls at the end of the path (reaction " << R[n - 1]
        << "), so the last state is no valley: a longer path may reach one";
      b.message += m.str();
    }
  }
  return b;
}

}  // namespace oristudio
