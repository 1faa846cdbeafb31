#pragma once
// Geometric design constraints on the undeformed pattern (paper eq. 17 and 32: h(x0) = 0),
// each with its exact gradient with respect to the undeformed coordinates X0.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "model/scene.h"

namespace oristudio {

enum class ConstraintKind {
  Developability,  ///< equality: sum of the sector angles at an interior vertex = 2 pi
  Kawasaki,        ///< equality: alternating sum of the sector angles at a vertex = 0 (flat-foldable)
  Reach            ///< inequality, the paper's eq. (17): the chain can reach the imposed displacement
};

const char* to_string(ConstraintKind k);

struct ConstraintSpec {
  ConstraintKind kind = ConstraintKind::Developability;
  int vertex = -1;         ///< Developability, Kawasaki: pattern node id
  std::vector<int> chain;  ///< Reach: node ids from a support to the moved joint
  /// Reach: required margin (g = |u| + margin - L_chain + (X_k - X_0).e <= 0).
  double margin = 0;
  /// What feasible means: |h| <= tolerance (equality) or g <= tolerance (inequality). A final
  /// design beyond it ends the optimization Infeasible. Equality constraints are handed to
  /// NLopt with it (inequalities with 1e-12).
  double tolerance = 1e-10;
  /// Developability, Kawasaki as a tolerance band |h| <= band instead of h = 0 (e.g. the
  /// manufacturing tolerance of a sheet): one side of the band per spec, side = +1 for
  /// h - band <= 0 and -1 for -h - band <= 0 (an inequality); side = 0: the equality h = 0.
  double band = 0;
  int side = 0;
  std::string where;  ///< "file:line:col: key" for messages
  bool equality() const { return kind != ConstraintKind::Reach && side == 0; }
  std::string label() const;
};

/// Value of a constraint (equality: h = 0; inequality: g <= 0) and dvalue/dX0 over the model's
/// dofs (size = model.num_dofs(); nodes appended by the triangulation get zeros).
struct ConstraintValue {
  double value = 0;
  Eigen::VectorXd dX0;
};

/// Evaluates `c` on a built scene. Throws std::invalid_argument (with c.where) when the vertex
/// is not interior, the chain is not connected by bars, or the pattern has no faces (for the
/// angle constraints).
ConstraintValue evaluate_constraint(const ConstraintSpec& c, const SceneInstance& scene);

/// Sector angles at `vertex`, in cyclic order around it (faces of the pattern), with their
/// gradients: grads[i] is d alpha_i / dX (pattern nodes x 3, flattened node-major).
std::vector<double> sector_angles(const Pattern& p, int vertex, std::vector<Eigen::VectorXd>* grads);

}  // namespace oristudio
