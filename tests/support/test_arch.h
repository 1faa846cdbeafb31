#pragma once
// Planar trusses of the core tests (adjoint, path methods, bifurcations).
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include <oristudio/boundary.h>
#include "model/model.h"

#include "support/test_laws.h"

namespace oristudio::test {

// The two families of a planar truss: "bar" (linear bars, stiffness k_bar) and "spring"
// (linear planar springs, stiffness k_spring, energy bucket "spring"), in that order.
inline std::vector<Family> planar_families(double k_bar, double k_spring) {
  Family fb, fs;
  fb.name = "bar";
  fb.kind = ElementKind::Bar;
  fb.bar_law = std::make_shared<TestLinearBar>(k_bar);
  fs.name = "spring";
  fs.kind = ElementKind::PlanarSpring;
  fs.bucket = "spring";
  fs.spring_law = std::make_shared<TestLinearSpring>(k_spring);
  return {fb, fs};
}

// An asymmetric truss: 5 nodes on a shallow arch, bars between neighbours and second
// neighbours, springs at the interior joints. Nodes 0 and 4 pinned, node 2 pushed down.
inline Model make_arch(const Eigen::VectorXd& X0) {
  Model m;
  m.dim = 2;
  m.X0 = X0;
  m.families = planar_families(2.0, 0.05);
  for (int k = 0; k < 4; ++k) m.bars.push_back(Bar{{k, k + 1}, 0, 0});
  for (int k = 1; k < 4; ++k) m.springs.push_back(PlanarSpring{{k - 1, k, k + 1}, 1, 0});
  m.update_rest_state();
  return m;
}

inline Eigen::VectorXd arch_X0() {
  Eigen::VectorXd X(10);
  X << 0, 0, 1.0, 0.55, 2.1, 0.8, 3.05, 0.5, 4.0, 0.0;
  return X;
}

inline BoundaryConditions arch_bc() {
  BoundaryConditions bc;
  bc.fixed = {0, 1, 8, 9};
  bc.prescribed = {{5, -0.9}};  // node 2, y
  return bc;
}

}  // namespace oristudio::test
