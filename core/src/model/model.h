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
#include <utility>
#include <vector>

#include "oristudio/energy_split.h"
#include "oristudio/law.h"

namespace oristudio {

enum class ElementKind { Bar, PlanarSpring, Hinge };

/// A material family: a named group of elements sharing one law instance.
struct Family {
  std::string name;
  ElementKind kind = ElementKind::Bar;
  std::string law_name;                         ///< plugin name, for reports
  std::shared_ptr<const BarLaw> bar_law;        ///< set when kind == Bar
  std::shared_ptr<const SpringLaw> spring_law;  ///< set otherwise
  /// Energy split bucket this family reports into: "bar", "spring", "fold" or "bend".
  std::string bucket = "bar";
  bool is_null() const;
};

/// How an element's energy factor follows the undeformed coordinates: d(factor)/d(X0[dof]) as
/// (dof, derivative) pairs. Empty: the factor does not depend on X0.
using FactorGradient = std::vector<std::pair<int, double>>;

struct Bar {
  int n[2];
  int family;
  double L0;  ///< rest length (from the undeformed geometry)
  /// Multiplies the family law's energy: A_i / A with calibrated bar areas
  /// (ModelOptions::bar_areas or calibrator), 1 otherwise. Set when the model is built; it does
  /// not change with update_rest_state(), but its derivative in X0 is known (shape design).
  double area_factor = 1.0;
  FactorGradient area_factor_dX0;  ///< d(area_factor)/dX0 (calibrated areas)
};

struct PlanarSpring {
  int n[3];  ///< (a, b, c): joint b, angle from ray b->a to ray b->c
  int family;
  double theta0;  ///< rest angle, from the undeformed geometry
};

struct Hinge {
  int n[4];  ///< [j, k, i, l]: axis j->k, wings i and l
  int family;
  double theta0;            ///< rest angle in [0, 2pi)
  double L0;                ///< rest axis length |X_k - X_j| (scales the law)
  bool rest_from_geometry;  ///< true: theta0 = dihedral(X0) (depends on the design)
  /// Multiplies the family law's energy: k_i / k with calibrated hinge stiffnesses
  /// (ModelOptions::calibrator), 1 otherwise; set when the model is built, like Bar::area_factor.
  double stiffness_factor = 1.0;
  FactorGradient stiffness_factor_dX0;  ///< its derivative in X0 at fixed Model::length_scale
  double stiffness_factor_dscale = 0;   ///< and its derivative in Model::length_scale
};

class Model {
 public:
  int dim = 2;
  Eigen::VectorXd X0;  ///< undeformed coordinates, size num_nodes()*dim
  std::vector<Family> families;
  std::vector<Bar> bars;
  std::vector<PlanarSpring> springs;
  std::vector<Hinge> hinges;
  /// Added to every diagonal entry of the free-dof tangent (Assembler::Kff()) where it is
  /// assembled: MERLIN2 regularizes K by 1e-8 I. Energies and forces do not see it.
  double tangent_shift = 0;
  /// A length the hinge stiffness factors depend on (MERLIN2's Ls when it defaults to twice the
  /// mean fold length) and its derivative in X0; empty when no factor depends on it.
  double length_scale = 0;
  FactorGradient length_scale_dX0;

  int num_nodes() const { return static_cast<int>(X0.size()) / dim; }
  int num_dofs() const { return static_cast<int>(X0.size()); }
  int find_family(const std::string& name) const;  ///< -1 if absent

  /// Recomputes every rest length / rest angle taken from X0 (after X0 changed).
  void update_rest_state();

  /// Energy at displacement u (size num_dofs()).
  EnergySplit energy(const Eigen::VectorXd& u) const;
  /// Energy E(u), its gradient g = dE/du (the internal force) and, if K != nullptr, the
  /// tangent stiffness K = d2E/du2 (num_dofs x num_dofs, symmetric).
  double energy_gradient_hessian(const Eigen::VectorXd& u, Eigen::VectorXd* g, Eigen::SparseMatrix<double>* K) const;
  /// Sensitivities with respect to the undeformed coordinates at fixed displacement u:
  ///   gX = dE/dX0 (size num_dofs()), and if KuX != nullptr the mixed second derivative
  ///   KuX = d2E/du dX0 (num_dofs x num_dofs, row = u, column = X0), i.e. dR/dX0.
  /// Element factors that follow X0 (area_factor_dX0, stiffness_factor_dX0, length_scale_dX0)
  /// are differentiated too.
  void reference_sensitivities(const Eigen::VectorXd& u, Eigen::VectorXd* gX, Eigen::SparseMatrix<double>* KuX) const;
  /// KuX^T w (size num_dofs()) for a weight w over the dofs (size num_dofs()), without forming
  /// KuX: the adjoint's lambda^T dR/dX0 in one element loop (adjoint.h).
  Eigen::VectorXd mixed_sensitivity_product(const Eigen::VectorXd& u, const Eigen::VectorXd& w) const;

  /// Sparsity pattern of K (computed from the element connectivity; reusable).
  std::vector<Eigen::Triplet<double>> stiffness_pattern() const;

  /// The first element (in the order bars, springs, hinges) whose energy or force is not finite
  /// at displacement u, described for a person ("bar 3 (nodes 1-2, family 'bar', ...)"); ""
  /// if every element is finite.
  std::string first_nonfinite_element(const Eigen::VectorXd& u) const;
  /// The element whose tangent stiffness at displacement u has the largest entry in magnitude
  /// (the first with a non-finite entry, if any), described as above, and that entry in
  /// `largest` (may be null); "" for a model without elements. Names the cause of a tangent that
  /// overflows double precision (eigenvalues of inf) while energies and forces are finite.
  std::string stiffest_element(const Eigen::VectorXd& u, double* largest) const;
  /// Checks element geometry (zero-length bars, degenerate wings, ...). Returns false and a
  /// message naming the element on failure.
  bool check(std::string* error) const;
};

/// Fast repeated assembly of one Model for one set of free dofs.
///
/// The sparsity pattern of K (all dofs) and of K_ff (free rows and columns) is computed once,
/// with, for every element matrix entry, its slot in K's value array: an assembly scatters
/// straight into the values (no triplets, no sorting) and K_ff's values are gathered from K's
/// through a precomputed index map. Families with a null law are skipped, as in Model.
///
/// The element loop runs on several threads when the model is large enough to pay for them
/// (`threads`: 0 = automatic, 1 = serial, N = at most N). Each thread accumulates into its own
/// buffers over a fixed, contiguous range of elements and the buffers are summed in a fixed
/// order, so results are bitwise reproducible from run to run; the serial loop reproduces
/// Model::energy_gradient_hessian bit for bit.
///
/// The last evaluation is remembered: asking again at the same u (bitwise) for no more than
/// was computed costs nothing (a converged Newton state is re-used by the reaction, the
/// stability label and the next tangent predictor).
///
/// The Model must outlive the Assembler and must not change while it is in use.
class Assembler {
 public:
  /// free_dofs: the rows/columns of Kff(), in this order (BoundaryConditions::free_dofs()).
  /// Throws std::invalid_argument on element or dof indices out of range.
  Assembler(const Model& model, std::vector<int> free_dofs, int threads = 0);

  /// Evaluates the energy at u (returned), its split by bucket, the gradient g (full, size
  /// num_dofs()) if g != nullptr, and, with `hessian`, the values of K() and Kff().
  double evaluate(const Eigen::VectorXd& u, Eigen::VectorXd* g, bool hessian, EnergySplit* split = nullptr);

  /// Tangent of the last evaluation with `hessian` (all dofs; symmetric, both triangles).
  const Eigen::SparseMatrix<double>& K() const { return K_; }
  /// Its free-dof submatrix (same as restrict_to(K(), free_dofs()), plus the tangent shift on
  /// the diagonal); every diagonal entry is stored, so adding a multiple of the identity keeps
  /// the pattern.
  const Eigen::SparseMatrix<double>& Kff() const { return Kff_; }
  /// Positions of the diagonal entries of Kff() in its value array.
  const std::vector<int>& Kff_diagonal() const { return ff_diag_; }
  /// max_i |Kff_ii| of the last Hessian (0 without free dofs).
  double max_abs_diagonal() const;
  /// Copy of Kff() + shift * I.
  Eigen::SparseMatrix<double> shifted_Kff(double shift) const;
  /// The multiple of I added to Kff() at every assembly: Model::tangent_shift unless set here
  /// (the adjoint sets 0: its derivative needs the exact tangent).
  void set_tangent_shift(double shift) { shift_ = shift; }

  const std::vector<int>& free_dofs() const { return free_; }
  const Model& model() const { return model_; }
  /// Threads the element loop uses for this model (1 below the size threshold).
  int threads() const { return threads_; }

  /// Element work (sum over elements of (element dofs)^2) each thread must get at least:
  /// a Miura sheet of 14 x 14 cells (about 2500 dofs) is the smallest to use two threads
  /// for its tangent; gradients alone (a tenth of the work) only from ten times that size.
  static constexpr long kParallelMinWork = 200000;
  static constexpr long kParallelMinWorkGradient = 4000000;

  /// Wall time spent in evaluate() and the counts of calls that computed something.
  double seconds() const { return seconds_; }
  long evaluations() const { return evaluations_; }
  long hessian_evaluations() const { return hessians_; }
  long reused() const { return reused_; }

 private:
  struct Item {
    int kind;   // 0 bar, 1 spring, 2 hinge
    int index;  // into the model's element vector
    long slot;  // offset of its ndof^2 slots in slots_
  };
  struct Buffers {
    double E = 0;
    EnergySplit split;
    Eigen::VectorXd g;
    std::vector<double> K;
  };
  void run_range(size_t begin, size_t end, const Eigen::VectorXd& x, bool grad, bool hess, double* E,
                 EnergySplit* split, double* g, double* K) const;

  const Model& model_;
  std::vector<int> free_;
  std::vector<Item> items_;
  std::vector<int> bucket_;       // per family: 0 bar, 1 spring, 2 fold, 3 bend
  std::vector<int> slots_;        // per element entry (column-major), index into K_'s values
  std::vector<size_t> split_at_;  // item ranges of the threads: [split_at_[t], split_at_[t+1])
  Eigen::SparseMatrix<double> K_, Kff_;
  std::vector<int> ff_from_;  // Kff_ value k = K_ value ff_from_[k] (-1: structural zero)
  std::vector<int> ff_diag_;
  int threads_ = 1;
  double shift_ = 0;
  long work_ = 0;
  std::vector<Buffers> buffers_;  // threads 1..T-1
  // Memo of the last evaluation.
  Eigen::VectorXd u_last_, g_last_;
  double E_last_ = 0;
  EnergySplit split_last_;
  bool have_last_ = false, last_grad_ = false, last_hess_ = false;
  double seconds_ = 0;
  long evaluations_ = 0, hessians_ = 0, reused_ = 0;
};

}  // namespace oristudio
