#pragma once
// Shared helpers of the extremes suite: linear laws for hand-built models, workflow loading,
// and finiteness checks of path results.
#include "design/design.h"
#include <oristudio/law.h>
#include "model/model.h"
#include "path/solver.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_laws.h"
#include "workflow/design_problem.h"
#include "workflow/workflow.h"

namespace oristudio::extremes {

/// A number with all its digits, for --set overrides.
inline std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// The linear laws of the core tests.
using LinearBar = test::TestLinearBar;
using LinearSpring = test::TestLinearSpring;

inline Family bar_family(const std::string& name, double k) {
  Family f;
  f.name = name;
  f.kind = ElementKind::Bar;
  f.law_name = "test-linear-bar";
  f.bar_law = std::make_shared<LinearBar>(k);
  f.bucket = "bar";
  return f;
}

inline Family spring_family(const std::string& name, ElementKind kind, double k, const std::string& bucket) {
  Family f;
  f.name = name;
  f.kind = kind;
  f.law_name = "test-linear-spring";
  f.spring_law = std::make_shared<LinearSpring>(k);
  f.bucket = bucket;
  return f;
}

inline std::map<std::string, FamilyLaw> linear_laws(double kb, double kf) {
  std::map<std::string, FamilyLaw> laws;
  laws["bar"] = FamilyLaw{"test-linear-bar", std::make_shared<LinearBar>(kb), nullptr};
  laws["fold"] = FamilyLaw{"test-linear-spring", nullptr, std::make_shared<LinearSpring>(kf)};
  laws["bend"] = FamilyLaw{"test-linear-spring", nullptr, std::make_shared<LinearSpring>(kf)};
  laws["spring"] = FamilyLaw{"test-linear-spring", nullptr, std::make_shared<LinearSpring>(kf)};
  return laws;
}

/// A workflow of workflows/ loaded with --set style overrides, with its objectives.
struct LoadedWorkflow {
  PluginLoader loader;
  studio::Workflow w;
  std::vector<WeightedObjective> objectives;
  LoadedWorkflow(const std::string& file, const std::vector<std::string>& sets) {
    w = studio::load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + file, sets, loader);
    objectives = studio::workflow_objectives(w, loader);
  }
};

inline bool finite(const EnergySplit& e) {
  return std::isfinite(e.bar) && std::isfinite(e.spring) && std::isfinite(e.fold) && std::isfinite(e.bend);
}

/// Every recorded state is finite (displacements, energies, reaction, eigenvalues).
inline bool all_finite(const PathResult& r) {
  for (const auto& s : r.states) {
    if (!s.u.allFinite() || !finite(s.energy) || !std::isfinite(s.reaction) || !std::isfinite(s.displacement))
      return false;
    for (double v : s.lowest_eigenvalues)
      if (!std::isfinite(v)) return false;
  }
  return true;
}

/// A summary a person can act on: a known termination and, unless converged, a message.
inline bool clean(const Summary& s) { return s.termination == Termination::Converged || !s.message.empty(); }

}  // namespace oristudio::extremes
