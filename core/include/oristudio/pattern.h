#pragma once
// What a pattern generator produces: the undeformed geometry and its crease topology.
//
// Two ways to describe a pattern, which may be combined:
//  * explicit elements (bars, planar angle springs, dihedral hinges), used by planar trusses such
//    as the paper's one- and three-crease models;
//  * polygonal faces with a crease assignment per edge (FOLD's M, V, F, B, U, C, J), from which the
//    core builds bars and hinges by triangulating panels (see model_builder.h).
#include <Eigen/Dense>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace oristudio {

/// A bar between two nodes. `family` names the material family ("bar" by default).
struct BarSpec {
  int a = 0, b = 0;
  std::string family = "bar";
};

/// A planar rotational spring at joint `b` between bars b-a and b-c (planar patterns only).
/// Its angle is measured counter-clockwise from ray b->a to ray b->c (see elements.h).
struct PlanarSpringSpec {
  int a = 0, b = 0, c = 0;
  std::string family = "spring";
};

/// A dihedral hinge [j, k, i, l]: axis j->k, wing tips i and l (3D patterns only).
struct HingeSpec {
  int j = 0, k = 0, i = 0, l = 0;
  std::string family = "fold";
  /// Rest angle in [0, 2pi). NaN: taken from the undeformed geometry.
  double rest_angle = std::numeric_limits<double>::quiet_NaN();
};

/// An edge of the face description, with its FOLD assignment.
struct EdgeSpec {
  int a = 0, b = 0;
  char assignment = 'U';  ///< 'M','V','F','B','U','C','J'
  /// Target fold angle in degrees (FOLD edges_foldAngle: + valley, - mountain); NaN if absent.
  double fold_angle_deg = std::numeric_limits<double>::quiet_NaN();
};

/// What a pattern generator wants a person to know about how it made the pattern (an importer's
/// summary): named figures in the order given, e.g. "vertices", "edges.M", "merged_vertices"
/// (a dot nests: summary.json writes "edges.M" as edges: {M: ...}), and warnings, each one
/// sentence naming the element of the source it is about. The studio prints both on
/// `validate`, lists the warnings with the workflow's and writes the figures to summary.json.
struct PatternReport {
  std::vector<std::pair<std::string, double>> figures;
  std::vector<std::string> warnings;
  bool empty() const { return figures.empty() && warnings.empty(); }
};

/// The complete output of a pattern generator.
struct Pattern {
  int dim = 3;            ///< 2: planar model, 3: spatial model
  Eigen::MatrixXd nodes;  ///< #nodes x dim undeformed coordinates
  std::vector<BarSpec> bars;
  std::vector<PlanarSpringSpec> springs;
  std::vector<HingeSpec> hinges;
  std::vector<std::vector<int>> faces;  ///< polygonal panels, counter-clockwise node lists
  std::vector<EdgeSpec> edges;          ///< may be empty: derived from faces (unassigned = 'U')
  /// Named node sets a workflow can refer to ("supports", "apex", ...).
  std::map<std::string, std::vector<int>> node_sets;
  /// Material families this pattern uses, for validation of the workflow's `materials` block.
  std::vector<std::string> families;
  /// Optional: how an importer read its file (empty for generators).
  PatternReport report;

  int num_nodes() const { return static_cast<int>(nodes.rows()); }
};

/// d(node coordinates)/d(parameter): for each parameter name, a #nodes x dim matrix.
using PatternJacobian = std::map<std::string, Eigen::MatrixXd>;

}  // namespace oristudio
