#pragma once
// The bar-and-hinge model: nodes, elements and their laws, in 2 or 3 dimensions.
//
// Dimension is a property of the model (dim = 2 or 3), not of the code: bars work in both,
// planar angle springs need dim == 2, dihedral hinges need dim == 3. All vectors of nodal
// quantities are flat, node-major: entry n*dim + c is component c of node n.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

#include "oristudio/law.h"

namespace oristudio {

enum class ElementKind { Bar, PlanarSpring, Hinge };

/// A material family: a named group of elements sharing one law instance.
struct Family {
  std::string name;
  ElementKind kind = ElementKind::Bar;
  std::string law_name;                       ///< plugin name, for reports
  std::shared_ptr<const BarLaw> bar_law;      ///< set when kind == Bar
  std::shared_ptr<const SpringLaw> spring_law;///< set otherwise
  /// Energy split bucket this family reports into: "bar", "spring", "fold" or "bend".
  std::string bucket = "bar";
  bool is_null() const;
};

struct Bar {
  int n[2];
  int family;
  double L0;  ///< rest length (from the undeformed geometry)
};

struct PlanarSpring {
  int n[3];        ///< (a, b, c): joint b, angle from ray b->a to ray b->c
  int family;
  double theta0;   ///< rest angle, from the undeformed geometry
};

struct Hinge {
  int n[4];               ///< [j, k, i, l]: axis j->k, wings i and l
  int family;
  double theta0;          ///< rest angle in [0, 2pi)
  double L0;              ///< rest axis length |X_k - X_j| (scales the law)
  bool rest_from_geometry;///< true: theta0 = dihedral(X0) (depends on the design)
};

/// Energy of a state split by bucket.
struct EnergySplit {
  double bar = 0, spring = 0, fold = 0, bend = 0;
  double total() const { return bar + spring + fold + bend; }
};

class Model {
 public:
  int dim = 2;
  Eigen::VectorXd X0;  ///< undeformed coordinates, size num_nodes()*dim
  std::vector<Family> families;
  std::vector<Bar> bars;
  std::vector<PlanarSpring> springs;
  std::vector<Hinge> hinges;

  int num_nodes() const { return static_cast<int>(X0.size()) / dim; }
  int num_dofs() const { return static_cast<int>(X0.size()); }
  int find_family(const std::string& name) const;  ///< -1 if absent

  /// Recomputes every rest length / rest angle taken from X0 (after X0 changed).
  void update_rest_state();

  /// Energy at displacement u (size num_dofs()).
  EnergySplit energy(const Eigen::VectorXd& u) const;
  /// Energy E(u), its gradient g = dE/du (the internal force) and, if K != nullptr, the
  /// tangent stiffness K = d2E/du2 (num_dofs x num_dofs, symmetric).
  double energy_gradient_hessian(const Eigen::VectorXd& u, Eigen::VectorXd* g,
                                 Eigen::SparseMatrix<double>* K) const;
  /// Sensitivities with respect to the undeformed coordinates at fixed displacement u:
  ///   gX = dE/dX0 (size num_dofs()), and if KuX != nullptr the mixed second derivative
  ///   KuX = d2E/du dX0 (num_dofs x num_dofs, row = u, column = X0), i.e. dR/dX0.
  void reference_sensitivities(const Eigen::VectorXd& u, Eigen::VectorXd* gX,
                               Eigen::SparseMatrix<double>* KuX) const;

  /// Sparsity pattern of K (computed from the element connectivity; reusable).
  std::vector<Eigen::Triplet<double>> stiffness_pattern() const;

  /// Checks element geometry (zero-length bars, degenerate wings, ...). Returns false and a
  /// message naming the element on failure.
  bool check(std::string* error) const;
};

}  // namespace oristudio
