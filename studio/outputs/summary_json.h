#pragma once
// The pieces of summary.json (docs/summary-json.md), built from core results.
#include <nlohmann/json.hpp>

#include "design/design.h"
#include "path/solver.h"

#include "outputs/outputs.h"
#include "workflow/workflow.h"

namespace oristudio::studio {

/// A path solve of `scene`: status, message, increments, Newton iterations, the final state, the
/// events (displacements on `axis`).
nlohmann::json path_json(const PathResult& p, const SceneInstance& scene, const DisplacementAxis& axis);
/// Design variable name -> value.
nlohmann::json design_json(const std::vector<DesignVariable>& vars, const Eigen::VectorXd& p);
/// The verdict's `bistable` value: true / false, or null when the path could not decide.
nlohmann::json bistable_json(const BistabilityVerdict& v);
/// Constraint label -> residual.
nlohmann::json residuals_json(const std::vector<ConstraintSpec>& constraints, const Eigen::VectorXd& c);
/// summary.json `settings`: every option in force (after the fidelity preset and explicit keys),
/// workflow key -> value, from the declarations (workflow_settings); `output.dir` is
/// `output_dir`, the folder written (-o included), when that is not empty.
nlohmann::json settings_json(const Workflow& w, const std::string& output_dir);
/// One entry of summary.json `stages`.
nlohmann::json stage_json(const Workflow& w, const StageRecord& s, const DisplacementAxis& axis);
/// `bistable`, `bistability`, `energy_barrier` of a design's verdict into `s`, and for a bistable
/// design `second_state`: the released second stable state's `displacement` (along the imposed
/// direction) and `energy`.
void add_verdict(nlohmann::json& s, const BistabilityVerdict& b, double barrier);
/// Branch switches recorded along a path.
int count_switches(const PathResult& p);

}  // namespace oristudio::studio
