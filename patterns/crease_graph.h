#pragma once
// From drawn crease lines to a planar crease graph with faces (the svg-file pattern; usable by any
// importer of line drawings): vertices merged within a tolerance, lines ending near another line
// joined to it, crossings split exactly (CGAL's 2D arrangement, exact predicates and
// constructions), the paper told from the holes by the boundary lines, every problem reported
// naming the drawn element. docs/import.md, "SVG: from lines to faces", states the rules.
#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "face_sheet.h"

namespace oristudio::patterns {

/// One drawn straight piece of a crease line.
struct CreaseSegment {
  Eigen::Vector2d a, b;
  char assignment = 'U';  ///< B (boundary), M, V, F, U, C
  double fold_angle_deg = std::numeric_limits<double>::quiet_NaN();
  int source = 0;                         ///< index into the sources' names (for messages)
  bool a_curve = false, b_curve = false;  ///< the end lies on a curve (never removed as redundant)
};

struct CreaseGraphInput {
  std::string file;                     ///< for messages
  std::vector<CreaseSegment> segments;  ///< in the order their end points win a merge
  std::vector<std::string> sources;     ///< names of the drawn elements
  double merge_tolerance = 0;           ///< vertices closer than this are one (same units)
  /// Formats a point of these coordinates as the user knows it (e.g. SVG's, y down).
  std::function<std::string(const Eigen::Vector2d&)> show;
};

/// The graph: faces counter-clockwise in the input coordinates.
struct CreaseGraph {
  std::vector<Eigen::Vector2d> vertices;
  std::vector<std::vector<int>> faces;
  std::vector<SheetEdge> edges;  ///< every face edge once, sorted by vertex ids
  int merged_vertices = 0;       ///< distinct end points merged into another
  int crossings = 0;             ///< vertices made where lines cross or overlap
  int joined_ends = 0;           ///< line ends moved onto a line passing within the tolerance
  int straightened = 0;          ///< redundant vertices removed (Origami Simulator's rule)
  int dropped_segments = 0;      ///< pieces dropped: dangling or outside the paper
  std::vector<std::string> warnings;
};

/// Builds the graph. Throws std::invalid_argument "<file>: ..." on an error (no boundary, an
/// open or inconsistent boundary, a face with a hole or touching itself, no face).
CreaseGraph build_crease_graph(const CreaseGraphInput& in);

}  // namespace oristudio::patterns
