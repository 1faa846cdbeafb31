#pragma once
// From a Pattern and a law per material family to a Model: triangulation of panels (3D), rest
// lengths and rest angles from the undeformed geometry.
#include <array>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "oristudio/law.h"
#include "oristudio/model.h"
#include "oristudio/pattern.h"

namespace oristudio {

/// Panel discretisation of quads/polygons (MERLIN's names).
enum class PanelScheme {
  N4B5,  ///< shorter diagonal as bar + one bending hinge per quad (MERLIN v1)
  N5B8   ///< centre node, 4 spokes, 4 bending hinges per quad (MERLIN2 default)
};

/// Bar areas calibrated from the sheet (MERLIN2's 'auto', after Filipov et al., IJSS 2017):
/// every panel's bars get areas such that the panel's in-plane stiffness under a uniform strain
/// matches an isotropic plate of thickness t and Poisson's ratio nu in its direct and Poisson
/// terms (the shear term of a bar lattice cannot match unless nu = 1/3 and is not matched).
/// In the frame of the panel's first edge: for each bar i of the panel, with direction (c, s)
/// and length L_i, sum_i A_i L_i v_i v_i^T = t Area C / E for the entries (1,1), (2,2), (1,2),
/// (1,3), (2,3), v_i = (c^2, s^2, c s), C the plane-stress matrix; the minimum-norm solution.
/// For a rectangle W x H under N5B8 this is Filipov's closed form:
/// A_X = t (H^2 - nu W^2) / (2 H (1 - nu^2)), A_Y likewise, A_D = t nu D^3 / (2 W H (1 - nu^2)).
/// A bar shared by two panels sums both contributions. Needs a face-based pattern and a bar law
/// with an area (BarLaw::area()).
struct BarAreaCalibration {
  bool enabled = false;
  double thickness = 0;
  double nu = 0.3;
};

/// Where N5B8 puts the centre node of a quad.
enum class PanelCentre {
  /// Where the diagonals cross (the midpoint of their common perpendicular when a non-planar
  /// quad's diagonals are skew); a non-convex quad is split as in N4B5 instead.
  DiagonalCrossing,
  /// MERLIN2 (PrepareData.m, findbend): the point of the shorter diagonal nearest the other one
  /// (the crossing for a planar quad), so a non-planar quad bends along its shorter diagonal;
  /// ties go to the second diagonal (p1-p3). Every quad gets a centre, as in MERLIN2.
  ShorterDiagonal
};

/// MERLIN2's 'auto' material model (PrepareData.m with MaterCalib = 'auto', MERLIN2 v1.1), for
/// N5B8 panels. With the plate modulus G = E t^3 / (12 (1 - nu^2)):
///  * bar areas (Filipov et al., IJSS 2017): a quad with edges 1..4 (in face order, edge k from
///    vertex k to k+1), W = (L1 + L3)/2, H = (L2 + L4)/2, gives edges 1 and 3
///    t |H^2 - nu W^2| / (2 H (1 - nu^2)), edges 2 and 4 t |W^2 - nu H^2| / (2 W (1 - nu^2)) and
///    each spoke t nu (H^2 + W^2)^(3/2) / (2 H W (1 - nu^2)); a triangle gives each edge
///    2 t S / (perimeter (1 - nu)), S its area. An edge of two panels sums both. The absolute
///    values mean no panel is refused.
///  * fold hinges, k per unit length = [1 / (1/Kl + 1/Km)] / L_F, Kl = G / Ls,
///    Km = 0.55 G (L_F / t)^(1/3), L_F the fold length and Ls `length_scale` used as a length
///    (MERLIN2's LScaleFactor; its comment calls it a ratio, its code does not multiply by L_F),
///    by default 2 mean(L_F) over the folds;
///  * bending hinges (one per spoke), k per unit length = G (D / t)^(1/3) / D, D the panel's full
///    diagonal through the centre node (the spoke and its opposite spoke).
/// MERLIN2 pairs values with elements in sorted node-id order (MATLAB's intersect): the
/// bending stiffness computed for a quad's k-th corner goes to the spoke of its k-th smallest
/// corner id, and in a quad whose four edges all fold the area computed for its k-th edge goes
/// to the edge with the k-th smallest node pair. `merlin2_order` reproduces that (the shared
/// unit-cell run differs by 5 % without it); false pairs each value with its own element.
/// The factors scale the families' laws (bars by A_i / BarLaw::area(), hinges by
/// k_i / SpringLaw::stiffness()); MERLIN2 uses ogden-bar (E0 = E), enhanced-linear-spring
/// (45, 315 degrees) for folds and superlinear-bend for bends. Every factor is differentiated in
/// X0 (shape design). Needs N5B8 and a face-based pattern of triangles and quads; every edge two
/// panels share is a fold (MERLIN2 knows no edge assignments: 'F' and 'J' edges fold too).
struct Merlin2Calibration {
  bool enabled = false;
  double E = 0;             ///< ModElastic
  double nu = 0.33;         ///< Poisson (MERLIN2's default)
  double thickness = 0;     ///< Thickness
  double length_scale = 0;  ///< LScaleFactor, a length; 0: 2 mean(L_F), MERLIN2's default
  bool merlin2_order = true;  ///< pair values with elements as MERLIN2 does (above)
};

struct ModelOptions {
  PanelScheme panels = PanelScheme::N4B5;
  PanelCentre centre = PanelCentre::DiagonalCrossing;  ///< N5B8 only
  /// Bending hinges rest flat (theta0 = pi, MERLIN v1) or at their initial angle (MERLIN2 "as is").
  bool bend_rest_flat = true;
  /// When finite: every bending hinge rests at this angle (radians; MERLIN2's ZeroBend = value),
  /// whatever bend_rest_flat says.
  double bend_rest_angle = std::numeric_limits<double>::quiet_NaN();
  BarAreaCalibration bar_areas;
  Merlin2Calibration merlin2;
  /// Added to the diagonal of the free-dof tangent where it is assembled (Model::tangent_shift;
  /// MERLIN2 adds 1e-8 I).
  double tangent_shift = 0;
  bool IsValid(std::string* error) const;
};

/// The law bound to one material family.
struct FamilyLaw {
  std::string law_name;
  std::shared_ptr<const BarLaw> bar_law;        ///< for bar families
  std::shared_ptr<const SpringLaw> spring_law;  ///< for spring / hinge families
};

/// Result of triangulating a face-based pattern (nodes may be appended: N5B8 centres).
struct Triangulation {
  Eigen::MatrixXd nodes;            ///< #nodes' x 3 (original nodes first)
  std::vector<BarSpec> bars;        ///< family "bar"
  std::vector<HingeSpec> hinges;    ///< family "fold" (creases) or "bend" (panel diagonals)
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_face;   ///< the pattern face each triangle comes from
  std::vector<int> face_centre;     ///< per pattern face: its N5B8 centre node, -1 if none
};

/// Triangulates the faces of a 3D pattern and creates bars and hinges (see bar-and-hinge.md):
/// every face edge and triangulation diagonal becomes a bar; every interior edge shared by two
/// triangles becomes a hinge (fold if it is a crease M/V/U/C/J of the pattern's edges, bend if
/// it is a diagonal inside a panel or an 'F' edge). Throws std::invalid_argument naming the face
/// on degenerate input.
Triangulation triangulate(const Pattern& pattern, PanelScheme scheme,
                          PanelCentre centre = PanelCentre::DiagonalCrossing);

/// Builds the model. `laws` maps each family the pattern uses to its law; a family absent
/// from `laws` or bound to a null law is dropped from assembly (it costs nothing).
/// Throws std::invalid_argument with a message naming the element on degenerate geometry.
Model build_model(const Pattern& pattern, const std::map<std::string, FamilyLaw>& laws,
                  const ModelOptions& options);

/// Families a pattern produces (its declared ones, or bar/fold/bend for face-based ones).
std::vector<std::string> pattern_families(const Pattern& pattern);

}  // namespace oristudio
