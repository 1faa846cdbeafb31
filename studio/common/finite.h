#pragma once
// No output file ever holds NaN or inf (docs/reliability.md, "Numbers").
//  * In the results: a path state, an optimizer iteration or a bifurcation point with a
//    non-finite number is an error that names the increment and the element (or the
//    evaluation), found where it is computed (steps.cpp), before anything is written.
//  * In the writers, one place: every number written as text (CSV cells) goes through
//    number_text(), summary.json through null_nonfinite(), VTU/PNG frames through
//    require_finite(); each refuses a non-finite value. A cell with no value (no eigenvalues
//    computed, no gradient for a derivative-free optimizer) is written empty, never as `nan`.
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "design/design.h"
#include "model/scene.h"
#include "path/solver.h"

namespace oristudio::studio {

/// A result with a non-finite number (an overflow): the run fails with exit code 3.
class NonFiniteResult : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// %.17g of v (reads back to the same double). Throws NonFiniteResult naming `what` if v is not
/// finite.
std::string number_text(double v, const std::string& what);
/// number_text(*v), or "" for no value.
std::string number_text(const std::optional<double>& v, const std::string& what);

/// Throws NonFiniteResult naming `what` if an entry of m is not finite.
void require_finite(const Eigen::MatrixXd& m, const std::string& what);

/// Replaces every non-finite number in j by null; returns their key paths ("stages.2.objective").
std::vector<std::string> null_nonfinite(nlohmann::json& j);

/// The first state of `path` with a non-finite number, as a sentence naming the increment, the
/// quantity and the element responsible (Model::first_nonfinite_element, or the stiffest element
/// when the tangent overflows); "" when every number is finite. `state` receives its index.
std::string first_nonfinite_state(const SceneInstance& scene, const PathResult& path, int* state);

/// Checks an analysed design (`what`: "the initial design"): with a non-finite state its path
/// keeps the states before it, and the evaluation fails (ok = false) with the message above.
void check_finite(DesignEvaluation& ev, const std::string& what);

/// The first optimizer-iteration number that is not finite (objective, design, step, constraint
/// violation, first-order optimality), as a sentence naming the evaluation; "". A NaN first-order
/// optimality is not one: it means "no value", the evaluation had no gradient (a derivative-free
/// optimizer, or a gradient-based one's line search).
std::string nonfinite_iteration(const IterationRecord& r, const std::vector<DesignVariable>& vars);

}  // namespace oristudio::studio
