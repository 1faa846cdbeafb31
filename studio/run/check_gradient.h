#pragma once
// `oristudio check-gradient`: the adjoint design gradient of a workflow's objective against
// central finite differences, variable by variable, at the workflow's start design. For plugin
// authors (docs/plugins.md, "Checking an objective's gradient"), as check_jacobian is for
// pattern generators.
#include <string>
#include <vector>

#include "workflow/workflow.h"

namespace oristudio::studio {

struct GradientCheckOptions {
  /// Central-difference step of variable i, relative: h_i = step * s_i, s_i = upper - lower for a
  /// bounded variable, else max(|p_i|, 1).
  double step = 1e-6;
  /// A component agrees when |adjoint - fd| <= tolerance * max(|fd|, max_j |fd_j|, tiny):
  /// relative to the largest component, so that a component that is round-off of a large
  /// gradient is not compared on its own scale.
  double tolerance = 1e-5;
};

struct GradientCheckRow {
  std::string variable;  ///< the design variable's name (its label for node coordinates)
  double value = 0;      ///< p_i
  double step = 0;       ///< h_i
  double adjoint = 0;    ///< dJ/dp_i by the adjoint
  double fd = 0;         ///< (J(p + h_i e_i) - J(p - h_i e_i)) / (2 h_i)
  double error = 0;      ///< |adjoint - fd| / the scale of GradientCheckOptions::tolerance
  bool ok = false;
};

struct GradientCheck {
  bool ok = false;       ///< every design evaluated and every row agrees
  double objective = 0;  ///< J(p0)
  std::vector<GradientCheckRow> rows;
  std::string message;  ///< when !ok: the evaluation that failed or the rows that disagree
};

/// Inputs: a validated workflow with design variables (w.design non-empty) and its loader.
/// Evaluates J and its adjoint gradient at the start design and the central differences of J,
/// 1 + 2 n path solves for n variables. Throws std::invalid_argument when `w` has no design.
GradientCheck check_gradient(const Workflow& w, PluginLoader& loader, const GradientCheckOptions& options);

/// The table a person reads: one row per variable, then the verdict line.
std::string gradient_check_text(const GradientCheck& check);

}  // namespace oristudio::studio
