#pragma once
// The energy of a state per element: where a bar-and-hinge model stores its energy (colour
// maps of panels and creases, docs/outputs.md).
#include <Eigen/Dense>

#include "model/model.h"

namespace oristudio {

/// Energy of a state per element, in the model's element order (entries of elements whose family
/// has no law are 0). Their sum is Model::energy(u).total() up to round-off.
struct ElementEnergies {
  Eigen::VectorXd bar;     ///< size model.bars.size()
  Eigen::VectorXd spring;  ///< size model.springs.size()
  Eigen::VectorXd hinge;   ///< size model.hinges.size()
};

/// The energy of every element of `model` at displacement u (size num_dofs()).
ElementEnergies element_energies(const Model& model, const Eigen::VectorXd& u);

}  // namespace oristudio
