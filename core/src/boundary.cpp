#include "oristudio/boundary.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "oristudio/summary.h"

namespace oristudio {

const char* to_string(Termination t) {
  switch (t) {
    case Termination::Converged: return "converged";
    case Termination::StepLimit: return "step_limit";
    case Termination::Diverged: return "diverged";
    case Termination::Unstable: return "unstable";
    case Termination::Infeasible: return "infeasible";
    case Termination::Failed: return "failed";
  }
  return "failed";
}

bool BoundaryConditions::check(int n, std::string* error) const {
  std::set<int> fx;
  for (int d : fixed) {
    if (d < 0 || d >= n) { if (error) *error = "support refers to dof " + std::to_string(d) + " outside the model"; return false; }
    fx.insert(d);
  }
  std::set<int> pr;
  for (const auto& p : prescribed) {
    if (p.dof < 0 || p.dof >= n) { if (error) *error = "prescribed displacement refers to dof " + std::to_string(p.dof) + " outside the model"; return false; }
    if (fx.count(p.dof)) {
      if (error) *error = "dof " + std::to_string(p.dof) + " (node " + std::to_string(p.dof) + ") is both supported and prescribed";
      return false;
    }
    if (!pr.insert(p.dof).second) { if (error) *error = "dof " + std::to_string(p.dof) + " is prescribed twice"; return false; }
    if (!std::isfinite(p.value)) { if (error) *error = "prescribed displacement is not finite"; return false; }
  }
  for (const auto& l : loads)
    if (l.dof < 0 || l.dof >= n) { if (error) *error = "load refers to dof " + std::to_string(l.dof) + " outside the model"; return false; }
  return true;
}

std::vector<int> BoundaryConditions::free_dofs(int n) const {
  std::vector<char> c(n, 0);
  for (int d : fixed) c[d] = 1;
  for (const auto& p : prescribed) c[p.dof] = 1;
  std::vector<int> f;
  for (int d = 0; d < n; ++d) if (!c[d]) f.push_back(d);
  return f;
}

double BoundaryConditions::prescribed_norm() const {
  double s = 0;
  for (const auto& p : prescribed) s += p.value * p.value;
  return std::sqrt(s);
}

}  // namespace oristudio
