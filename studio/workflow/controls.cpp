#include "workflow/controls.h"

#include <cmath>
#include <sstream>

namespace oristudio::studio {

namespace {

const char* const kAxes[] = {"x", "y", "z"};

std::string selection_label(const NodeSelector& s) {
  std::ostringstream m;
  switch (s.kind) {
    case NodeSelector::Kind::Ids:
      m << (s.ids.size() == 1 ? "node " : "nodes ");
      for (size_t k = 0; k < s.ids.size(); ++k) m << (k ? ", " : "") << s.ids[k];
      break;
    case NodeSelector::Kind::Set:
      m << s.set;
      break;
    case NodeSelector::Kind::All:
      m << "all nodes";
      break;
    case NodeSelector::Kind::Boundary:
      m << "the boundary nodes";
      break;
    case NodeSelector::Kind::Interior:
      m << "the interior nodes";
      break;
    case NodeSelector::Kind::Nearest:
      m << "the node nearest (" << s.point[0] << ", " << s.point[1] << ", " << s.point[2] << ")";
      break;
    case NodeSelector::Kind::Below:
      m << "the nodes with " << kAxes[s.axis] << " <= " << s.value;
      break;
    case NodeSelector::Kind::Above:
      m << "the nodes with " << kAxes[s.axis] << " >= " << s.value;
      break;
  }
  return m.str();
}

// The dof the load path reports as its displacement: the workflow's monitor, else the largest
// |load| entry (the first of equals), as solve_load_path chooses it; -1 if the states say
// otherwise.
int monitored_dof(const Workflow& w, const SceneInstance& scene, const PathResult& path) {
  int dof = w.path.load.monitored_dof;
  if (dof < 0) {
    Eigen::VectorXd F = Eigen::VectorXd::Zero(scene.model.num_dofs());
    for (const auto& l : scene.bc.loads) F[l.dof] += l.value;
    if (F.size() == 0) return -1;
    F.cwiseAbs().maxCoeff(&dof);
  }
  for (const auto& s : path.states)
    if (dof >= s.u.size() || s.u[dof] != s.displacement) return -1;
  return dof;
}

}  // namespace

DisplacementAxis::DisplacementAxis(const Workflow& w, const SceneInstance& scene, const PathResult& path) {
  load_control_ = w.path.control == PathControl::Load;
  if (load_control_) {
    Control c;
    c.column = "displacement";
    const int dof = monitored_dof(w, scene, path), dim = scene.model.dim;
    if (dof >= 0) {
      c.node = dof / dim;
      c.component = dof % dim;
      c.label = "node " + std::to_string(c.node) + " " + kAxes[c.component];
    } else {
      c.label = "the monitored dof";
    }
    controls_.push_back(c);
    return;
  }
  for (size_t k = 0; k < w.scene.displacements.size(); ++k) {
    const DisplacementSpec& d = w.scene.displacements[k];
    for (int comp = 0; comp < 3; ++comp) {
      if (std::isnan(d.value[comp])) continue;
      Control c;
      c.entry = static_cast<int>(k);
      c.component = comp;
      c.value = d.value[comp];
      c.column = "displacement." + std::to_string(k) + "." + kAxes[comp];
      c.label = selection_label(d.nodes) + " " + kAxes[comp];
      controls_.push_back(c);
    }
  }
}

double DisplacementAxis::value(size_t k, const PathState& s) const {
  if (load_control_ || k >= controls_.size()) return s.displacement;
  return s.load_factor * controls_[k].value + 0.0;  // + 0: t = 0 times a negative value is 0, not -0
}

double DisplacementAxis::at(const PathEvent& e, const SceneInstance& scene) const {
  if (e.kind == "critical-point" && !load_control_ && !controls_.empty()) return e.load_factor * controls_[0].value;
  return from_core(e.displacement, scene);
}

double DisplacementAxis::from_core(double displacement, const SceneInstance& scene) const {
  if (load_control_ || controls_.empty()) return displacement;
  const double norm = scene.bc.prescribed_norm();
  return norm > 0 ? displacement / norm * controls_[0].value : 0.0;
}

std::string DisplacementAxis::label() const {
  if (controls_.empty()) return "prescribed displacement";
  const Control& c = controls_[0];
  std::ostringstream m;
  m << "displacement of " << c.label;
  if (load_control_)
    m << " (monitored)";
  else
    m << " (prescribed " << c.value << (controls_.size() > 1 ? "; the other controls in proportion" : "") << ")";
  return m.str();
}

nlohmann::json DisplacementAxis::json() const {
  nlohmann::json j = nlohmann::json::array();
  for (size_t k = 0; k < controls_.size(); ++k) {
    const Control& c = controls_[k];
    nlohmann::json x = {{"label", c.label}, {"component", kAxes[c.component]}};
    x["columns"] = k == 0 ? nlohmann::json::array({"displacement"}) : nlohmann::json::array();
    if (controls_.size() > 1) x["columns"].push_back(c.column);
    if (load_control_) {
      x["monitored"] = true;
      if (c.node >= 0) x["node"] = c.node;
    } else {
      x["entry"] = c.entry;
      x["value"] = c.value;
    }
    j.push_back(x);
  }
  return j;
}

}  // namespace oristudio::studio
