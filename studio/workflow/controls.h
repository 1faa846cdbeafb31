#pragma once
// The displacement a person prescribed, as the axis of every profile, plot and frame title
// (docs/summary-json.md, "Column meanings"). Under displacement control a workflow's
// `displacements` entries impose values per component; each imposed component of each entry is
// one control, whose value at a state is the load factor t times the value written (signed), so
// `displacements: [{nodes: joint2, value: {y: -22}}]` reads 0 .. -22, however many nodes the
// entry moves. Under load control the axis is the monitored dof (a node and a component).
// (The core's PathState::displacement is t·|ū|, the length along the whole prescribed vector: it
// stays the PVD time and the abscissa of bifurcation.csv.)
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/scene.h"
#include "path/solver.h"

#include "workflow/workflow.h"

namespace oristudio::studio {

struct Control {
  std::string column;  ///< CSV column: "displacement.<entry>.<x|y|z>" ("displacement" for the axis)
  std::string label;   ///< for axes and titles: "joint2 y", "node 60 z"
  int entry = -1;      ///< index in the workflow's `displacements` (-1: the monitored dof)
  int component = 0;   ///< 0 x, 1 y, 2 z
  double value = 0;    ///< the value written (displacement control)
  int node = -1;       ///< the monitored node (load control)
};

/// The controls of a run and how to read them off a state.
class DisplacementAxis {
 public:
  DisplacementAxis() = default;
  /// From the workflow and its initial scene (load control: the monitored dof, the workflow's
  /// `analysis.load.monitor` or else the solver's choice, the largest |load| entry, checked
  /// against the states of `path`).
  DisplacementAxis(const Workflow& w, const SceneInstance& scene, const PathResult& path);

  const std::vector<Control>& controls() const { return controls_; }
  bool load_control() const { return load_control_; }
  /// The axis value at a state: the first control (`displacement` column, plots, titles).
  double at(const PathState& s) const { return value(0, s); }
  /// Control k at a state.
  double value(size_t k, const PathState& s) const;
  /// An event's axis value (events carry t·|ū| of `scene`, or their load factor).
  double at(const PathEvent& e, const SceneInstance& scene) const;
  /// The axis value of a core displacement t·|ū| of `scene` (bifurcation diagrams, events).
  double from_core(double displacement, const SceneInstance& scene) const;
  /// For plot axes: "displacement of joint2 y (prescribed -22)", "displacement of node 60 z
  /// (monitored)".
  std::string label() const;
  /// For frame titles: "joint2 y", "node 60 z".
  std::string short_label() const { return controls_.empty() ? "displacement" : controls_[0].label; }
  /// summary.json `controls`: what the displacement columns are.
  nlohmann::json json() const;

 private:
  std::vector<Control> controls_;
  bool load_control_ = false;
};

}  // namespace oristudio::studio
