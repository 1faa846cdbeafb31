#pragma once
// From a Pattern and a law per material family to a Model: triangulation of panels (3D), rest
// lengths and rest angles from the undeformed geometry.
#include <array>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "oristudio/law.h"
#include "model/model.h"
#include "base/options.h"
#include "oristudio/pattern.h"

namespace oristudio {

/// Panel discretisation of quads/polygons (MERLIN's names).
enum class PanelScheme {
  N4B5,  ///< shorter diagonal as bar + one bending hinge per quad (MERLIN v1)
  N5B8   ///< centre node, 4 spokes, 4 bending hinges per quad (MERLIN2 default)
};

/// A model option (ModelOptions::Declared()) whose value does not fit the pattern or the laws:
/// `key` is the option's name ("bend_rest_angles", "bar_areas"), detail() says why without it.
/// what() is "key: detail". The workflow loader reports it at the option's line.
class ModelOptionError : public std::invalid_argument {
 public:
  ModelOptionError(const std::string& key, const std::string& detail)
      : std::invalid_argument(key + ": " + detail), key_(key), detail_(detail) {}
  const std::string& key() const { return key_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string key_, detail_;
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

/// Where bending hinges rest (ModelOptions::bend_rest).
enum class BendRest { Flat, AsIs, Angle, List };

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

/// One value a SheetCalibrator computes for an element (a bar's cross-section area, a hinge's
/// stiffness per unit length): its derivative in the triangulation's coordinates (dof = 3 node +
/// component) at a fixed Model::length_scale, and its derivative in that length scale.
struct CalibratedValue {
  double value = 0;
  FactorGradient d;
  double d_scale = 0;
};

/// What a SheetCalibrator computes. Keys are node pairs, smaller id first: a bar's ends, a
/// hinge's axis. Elements without a key keep their family law's own value.
struct SheetCalibration {
  std::map<std::pair<int, int>, CalibratedValue> bar_area;
  std::map<std::pair<int, int>, CalibratedValue> hinge_stiffness;
  /// A length the values depend on (e.g. a default computed from the fold lengths) and its
  /// derivative in X0; d_scale of each value is taken at fixed length_scale.
  double length_scale = 0;
  FactorGradient length_scale_dX0;
};

struct ModelOptions;
struct Triangulation;

/// A material model calibrated from the sheet: bar areas and hinge stiffnesses computed from the
/// triangulated geometry (MERLIN2's 'auto' model is one: core/src/model/merlin2_auto.h). build_model
/// scales each element's family law by value / BarLaw::area() or value / SpringLaw::stiffness()
/// and keeps the derivatives, so a shape design differentiates them (the values are recomputed
/// whenever the model is rebuilt from a new geometry; Model::reference_sensitivities).
class SheetCalibrator {
 public:
  virtual ~SheetCalibrator() = default;
  virtual std::string name() const = 0;
  /// False, with *error saying why, when `options` do not fit (e.g. it needs N5B8).
  virtual bool check(const ModelOptions& options, std::string* error) const = 0;
  /// Inputs: tri   the triangulated sheet (tri.nodes: #nodes x 3, the model's X0)
  ///         faces the pattern's faces (tri.face_centre is indexed like them)
  /// Throws std::invalid_argument naming a face it cannot calibrate.
  virtual SheetCalibration calibrate(const Triangulation& tri, const std::vector<std::vector<int>>& faces) const = 0;
};

struct ModelOptions {
  PanelScheme panels = PanelScheme::N4B5;
  PanelCentre centre = PanelCentre::DiagonalCrossing;  ///< N5B8 only
  /// Where bending hinges rest: flat (theta0 = pi, MERLIN v1), at their initial angle (MERLIN2's
  /// ZeroBend 'AsIs'), all at bend_rest_angle (MERLIN2's ZeroBend = a value), or each at its
  /// entry of bend_rest_angles (MERLIN2's ZeroBend = a vector).
  BendRest bend_rest = BendRest::Flat;
  double bend_rest_angle = 180;  ///< degrees, with BendRest::Angle
  /// Degrees, with BendRest::List: one per bending hinge of the model, in the order the model
  /// builds them (Model::hinges of family "bend"); a hinge whose pattern sets its rest angle
  /// keeps that one. build_model throws when the count differs.
  std::vector<double> bend_rest_angles;
  BarAreaCalibration bar_areas;
  /// Calibrated bar areas and hinge stiffnesses (SheetCalibrator); exclusive with bar_areas.
  /// Not a declared option: the studio sets it from a calibration preset (model.calibration).
  std::shared_ptr<const SheetCalibrator> calibrator;
  /// Every edge two panels share folds, 'F' and 'J' edges too (MERLIN2 knows no assignments).
  bool fold_every_shared_edge = false;
  /// Added to the diagonal of the free-dof tangent where it is assembled (Model::tangent_shift;
  /// MERLIN2 adds 1e-8 I).
  double tangent_shift = 0;

  static const OptionSpecList<ModelOptions>& Declared();
  /// Checks every declared option, then the calibrator (exclusive with bar_areas, and its own
  /// SheetCalibrator::check); false with "key: why".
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
  Eigen::MatrixXd nodes;          ///< #nodes' x 3 (original nodes first)
  std::vector<BarSpec> bars;      ///< family "bar"
  std::vector<HingeSpec> hinges;  ///< family "fold" (creases) or "bend" (panel diagonals)
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_face;  ///< the pattern face each triangle comes from
  std::vector<int> face_centre;    ///< per pattern face: its N5B8 centre node, -1 if none
};

/// Triangulates the faces of a 3D pattern and creates bars and hinges (see bar-and-hinge.md):
/// every face edge and triangulation diagonal becomes a bar; every interior edge shared by two
/// triangles becomes a hinge (fold if it is a crease M/V/U/C/J of the pattern's edges, bend if
/// it is a diagonal inside a panel or an 'F' edge). Throws std::invalid_argument naming the face
/// on degenerate input, and on a face of more than 1000 vertices (core/src/model/triangulate.cpp,
/// kMaxFaceVertices, says why).
Triangulation triangulate(const Pattern& pattern, PanelScheme scheme,
                          PanelCentre centre = PanelCentre::DiagonalCrossing);

/// Builds the model. `laws` maps each family the pattern uses to its law; a family absent
/// from `laws` or bound to a null law is dropped from assembly (it costs nothing).
/// Throws std::invalid_argument with a message naming the element on degenerate geometry.
Model build_model(const Pattern& pattern, const std::map<std::string, FamilyLaw>& laws, const ModelOptions& options);

/// Families a pattern produces: its declared ones; else, for a face-based pattern, bar and fold,
/// and bend only where panels get bending hinges (a panel with more than three vertices, or an
/// 'F' / 'J' edge between two panels: an all-triangle pattern has no bend family); plus the
/// families of its explicit elements.
std::vector<std::string> pattern_families(const Pattern& pattern);

/// A warning when `options` asks for something that changes nothing on `pattern` (N5B8 on a
/// pattern without quadrilateral panels), else "".
std::string panel_scheme_note(const Pattern& pattern, const ModelOptions& options);

}  // namespace oristudio
