#pragma once
// What an objective reads of a solved equilibrium path: the states (displacements, energies,
// reactions, stability labels), the boundary conditions, and the few model evaluations at a
// state that objectives and their partial derivatives need (docs/plugins.md, "Objectives").
//
// The context is a view: the core builds it from its Model, BoundaryConditions and PathResult
// and keeps them alive while the objective runs. It needs neither the solver nor sparse
// matrices, so an objective plugin sees neither.
#include <Eigen/Dense>
#include <vector>

#include "oristudio/boundary.h"
#include "oristudio/energy_split.h"

namespace oristudio {

class Model;
struct PathResult;

class ObjectiveContext {
 public:
  /// The context of `path`, solved on `model` under `bc`; all three must outlive the context.
  ObjectiveContext(const Model& model, const BoundaryConditions& bc, const PathResult& path);

  // ---- the path: states k = 0 .. num_states()-1 (state 0 is the undeformed state) ----
  int num_states() const;
  /// Full displacement vector u of state k (size num_dofs(), node-major).
  const Eigen::VectorXd& u(int k) const;
  /// The energy recorded with state k, split by bucket, as the path reports it.
  const EnergySplit& energy(int k) const;
  /// dE/d(displacement) at state k: the force along the imposed displacement (displacement
  /// control) or lambda |F| (load control).
  double reaction(int k) const;
  /// The path parameter of state k: t in [0,1] (displacement control) or lambda (load control).
  double load_factor(int k) const;
  /// The path's displacement at state k: t |prescribed| (displacement control) or the monitored
  /// dof (load control).
  double displacement(int k) const;
  /// Stability label of state k (docs/solver.md), and the number of negative eigenvalues of its
  /// free-dof tangent (-1: not known).
  bool stable(int k) const;
  int negative_eigenvalues(int k) const;

  // ---- the model and its boundary conditions ----
  int dim() const;       ///< 2 (planar) or 3
  int num_dofs() const;  ///< num_nodes * dim
  /// Undeformed coordinates X0 (size num_dofs(), node-major): the design.
  const Eigen::VectorXd& X0() const;
  const BoundaryConditions& bc() const;
  /// Dofs neither fixed nor prescribed, ascending (the rows of the adjoint system).
  const std::vector<int>& free_dofs() const;

  // ---- model evaluations at state k (u = u(k)), with the partial derivatives an objective
  //      term returns (StateSensitivity): in u at fixed X0, and in X0 at fixed u ----
  /// The model's energy at u(k), recomputed element by element (Model::energy); equal to
  /// energy(k) up to the round-off of the path's thread split.
  EnergySplit model_energy(int k) const;
  /// E(u(k)) and, if dE_du != nullptr, the internal force dE/du (size num_dofs()).
  double energy_gradient(int k, Eigen::VectorXd* dE_du) const;
  /// The explicit dE/dX0 at fixed u = u(k) (size num_dofs()).
  void energy_dX0(int k, Eigen::VectorXd* dE_dX0) const;
  /// F_w = w . dE/du at u(k): the internal force along a direction w (size num_dofs()).
  double directional_force(int k, const Eigen::VectorXd& w) const;
  /// The partial derivatives of F_w at u(k), times `scale` (the chain-rule factor of an
  /// objective h(F_w): h'(F_w)), each optional:
  ///   d_du  = scale * K w            (K = d2E/du2, symmetric),
  ///   d_dX0 = scale * (d2E/du dX0)^T w.
  void directional_force_gradient(int k, const Eigen::VectorXd& w, double scale, Eigen::VectorXd* d_du,
                                  Eigen::VectorXd* d_dX0) const;

 private:
  const Model* model_;
  const BoundaryConditions* bc_;
  const PathResult* path_;
};

}  // namespace oristudio
