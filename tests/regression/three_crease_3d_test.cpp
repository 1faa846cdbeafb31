// The paper's Section 3 structure on the 3D bar-and-hinge model (workflows/three-crease-3d.yaml,
// pattern three-crease-3d) against the planar model (workflows/three-crease.yaml), as
// one_crease_test.cpp checks one-crease-3d against one-crease: energy and reaction along the
// path, and the design gradient with respect to theta10 and theta20.
#include <catch2/catch.hpp>

#include <cmath>

#include "design/design.h"
#include "path/solver.h"

#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

struct Run {
  PluginLoader loader;
  Workflow w;
  std::vector<WeightedObjective> objectives;
  DesignEvaluation ev;
  explicit Run(const std::string& file) {
    w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + file, {}, loader);
    objectives = {
        {"stored-energy", 1.0, std::shared_ptr<const Objective>(loader.make_objective("stored-energy", ParamSet{}))}};
    const std::vector<DesignVariable> vars = {{"theta10", -1.5707, 1.5707, 0.5236},
                                              {"theta20", -1.5707, 1.5707, 0.6236}};
    SceneBuilder sb(loader, w.scene);
    ev = evaluate_design(sb, vars, objectives, w.path, Eigen::Vector2d(0.5236, 0.6236), true);
  }
};

}  // namespace

TEST_CASE("three-crease on the 3D model agrees with the planar model", "[three-crease][3d][consistency]") {
  Run r3("three-crease-3d.yaml"), r2("three-crease.yaml");
  REQUIRE(r3.ev.ok);
  REQUIRE(r2.ev.ok);
  CHECK_FALSE(r3.ev.numerical_geometry_jacobian);
  const auto& s3 = r3.ev.path.states;
  const auto& s2 = r2.ev.path.states;
  REQUIRE(s3.size() == s2.size());
  double Emax = 0, Rmax = 0;
  for (const auto& s : s2) {
    Emax = std::max(Emax, std::abs(s.energy.total()));
    Rmax = std::max(Rmax, std::abs(s.reaction));
  }
  // The strip prescribes both nodes of joint 2's crease line: its displacement is sqrt(2) times
  // the planar one at the same load factor and its reaction 1/sqrt(2) times (the same dE/dt).
  double dE = 0, dR = 0;
  for (size_t k = 0; k < s2.size(); ++k) {
    REQUIRE(s3[k].displacement == Approx(std::sqrt(2.0) * s2[k].displacement).epsilon(1e-12));
    dE = std::max(dE, std::abs(s3[k].energy.total() - s2[k].energy.total()));
    dR = std::max(dR, std::abs(s3[k].reaction * std::sqrt(2.0) - s2[k].reaction));
    CHECK(s3[k].stable == s2[k].stable);
  }
  INFO("max |dE| / Emax = " << dE / Emax << ", max |dR| / Rmax = " << dR / Rmax);
  // Measured: 4.9e-7 and 1.5e-6 (the diagonal bars share the planar bar stiffness to first
  // order in the strain only, and the bars stretch by up to 18 %; the error goes as width^2).
  CHECK(dE <= 2e-6 * Emax);
  CHECK(dR <= 5e-6 * Rmax);
  // The design gradient of the final stored energy (exact adjoint on both models).
  const double dG = (r3.ev.gradient - r2.ev.gradient).norm() / r2.ev.gradient.norm();
  INFO("gradient 3D " << r3.ev.gradient.transpose() << ", planar " << r2.ev.gradient.transpose() << ", relative "
                      << dG);
  CHECK(dG <= 1e-5);  // measured: 1.9e-6
}
