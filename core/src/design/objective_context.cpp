#include "oristudio/objective_context.h"

#include <Eigen/Sparse>

#include "model/model.h"
#include "path/solver.h"

namespace oristudio {

ObjectiveContext::ObjectiveContext(const Model& model, const BoundaryConditions& bc, const PathResult& path)
    : model_(&model), bc_(&bc), path_(&path) {}

int ObjectiveContext::num_states() const { return static_cast<int>(path_->states.size()); }
// at(): a state index out of range is an objective's bug; it throws rather than reading past the path.
const Eigen::VectorXd& ObjectiveContext::u(int k) const { return path_->states.at(k).u; }
const EnergySplit& ObjectiveContext::energy(int k) const { return path_->states.at(k).energy; }
double ObjectiveContext::reaction(int k) const { return path_->states.at(k).reaction; }
double ObjectiveContext::load_factor(int k) const { return path_->states.at(k).load_factor; }
double ObjectiveContext::displacement(int k) const { return path_->states.at(k).displacement; }
bool ObjectiveContext::stable(int k) const { return path_->states.at(k).stable; }
int ObjectiveContext::negative_eigenvalues(int k) const { return path_->states.at(k).negative_eigenvalues; }

int ObjectiveContext::dim() const { return model_->dim; }
int ObjectiveContext::num_dofs() const { return model_->num_dofs(); }
const Eigen::VectorXd& ObjectiveContext::X0() const { return model_->X0; }
const BoundaryConditions& ObjectiveContext::bc() const { return *bc_; }
const std::vector<int>& ObjectiveContext::free_dofs() const { return path_->free_dofs; }

EnergySplit ObjectiveContext::model_energy(int k) const { return model_->energy(u(k)); }

double ObjectiveContext::energy_gradient(int k, Eigen::VectorXd* dE_du) const {
  return model_->energy_gradient_hessian(u(k), dE_du, nullptr);
}

void ObjectiveContext::energy_dX0(int k, Eigen::VectorXd* dE_dX0) const {
  model_->reference_sensitivities(u(k), dE_dX0, nullptr);
}

double ObjectiveContext::directional_force(int k, const Eigen::VectorXd& w) const {
  Eigen::VectorXd g;
  model_->energy_gradient_hessian(u(k), &g, nullptr);
  return w.dot(g);
}

void ObjectiveContext::directional_force_gradient(int k, const Eigen::VectorXd& w, double scale, Eigen::VectorXd* d_du,
                                                  Eigen::VectorXd* d_dX0) const {
  // One expression each, scale included: Eigen folds the scalar into the sparse product, so
  // scaling afterwards would round differently.
  if (d_du) {
    Eigen::VectorXd g;
    Eigen::SparseMatrix<double> K;
    model_->energy_gradient_hessian(u(k), &g, &K);
    *d_du = scale * (K * w);  // d(w.g)/du = K w (K symmetric)
  }
  if (d_dX0) {
    Eigen::SparseMatrix<double> KuX;
    model_->reference_sensitivities(u(k), nullptr, &KuX);
    *d_dX0 = scale * (KuX.transpose() * w);  // d(w.g)/dX0 at fixed u
  }
}

}  // namespace oristudio
