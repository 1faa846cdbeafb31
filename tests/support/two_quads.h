#pragma once
// Two unit quads sharing the crease x = 1 (a valley), with bars, fold and bending hinges (N4B5)
// and linear laws: the folded-sheet fixture of the core tests (element energies, objective
// context), and a deformation of it that stretches bars, folds the crease and bends both panels.
#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "model/model_builder.h"
#include "support/test_laws.h"

namespace oristudio::test {

inline Model two_quads() {
  Pattern p;
  p.dim = 3;
  p.nodes.resize(6, 3);
  p.nodes << 0, 0, 0, 1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 0, 1, 0;
  p.faces = {{0, 1, 4, 5}, {1, 2, 3, 4}};
  p.edges.push_back({1, 4, 'V'});
  std::map<std::string, FamilyLaw> laws;
  laws["bar"] = FamilyLaw{"test-bar", std::make_shared<TestLinearBar>(3.0), nullptr};
  laws["fold"] = FamilyLaw{"test-fold", nullptr, std::make_shared<TestLinearSpring>(0.7)};
  laws["bend"] = FamilyLaw{"test-bend", nullptr, std::make_shared<TestLinearSpring>(5.0)};
  return build_model(p, laws, ModelOptions{});
}

/// u_x = 0.03 s x y, u_z = 0.4 s |x - 1| + 0.05 (x y - x / 2) at every node (x, y) of the sheet.
inline Eigen::VectorXd two_quads_deformation(const Model& m, double s = 1) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.num_dofs());
  for (int n = 0; n < m.num_nodes(); ++n) {
    const double x = m.X0[3 * n], y = m.X0[3 * n + 1];
    u[3 * n] = 0.03 * s * x * y;
    u[3 * n + 2] = 0.4 * s * std::abs(x - 1) + 0.05 * (x * y - 0.5 * x);
  }
  return u;
}

}  // namespace oristudio::test
