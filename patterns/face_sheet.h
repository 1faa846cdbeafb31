#pragma once
// The face-based sheet every importer makes (fold-file, svg-file, obj-file): one builder, so
// N4B5/N5B8, node selectors, loads and shape design see the same kind of pattern whatever the
// file format (docs/import.md, "The pattern an importer makes").
#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <string>
#include <map>
#include <utility>
#include <vector>

#include <oristudio/pattern.h>

namespace oristudio::patterns {

/// One side of a face: face index and whether it runs from the smaller to the larger vertex id.
struct FaceUse {
  int face;
  bool forward;
};

/// Every edge of a list of faces (unordered vertex pair), the faces using it (in face order),
/// and the edges in order of first appearance. No checks.
struct FaceEdges {
  std::map<std::pair<int, int>, std::vector<FaceUse>> uses;
  std::vector<std::pair<int, int>> order;
};
FaceEdges face_edges(const std::vector<std::vector<int>>& faces);

/// How a source names its faces and vertices in messages.
struct FaceNaming {
  std::function<std::string(size_t)> face;  ///< face f, e.g. "faces_vertices[3]" or "face 4 (line 90)"
  std::string faces;                        ///< all faces, e.g. "faces_vertices"
  std::function<std::string(int)> vertex;   ///< vertex v as the source writes its id ("3"; OBJ: "4")
  std::function<std::string(int)> unused;   ///< vertex v standing alone, e.g. "vertices_coords[3] (vertex 3)"
  std::string repeat_hint;                  ///< appended to the repeated-vertex message
};

/// Checks the faces every importer needs: distinct vertices, edges of non-zero length, non-zero
/// area, no two sides crossing (a self-intersecting face, such as a bow-tie, is named as such),
/// at most two faces per edge, every vertex used by a face (a free node would make the
/// model singular). Returns face_edges(faces). Throws std::invalid_argument(prefix + message).
FaceEdges check_faces(const std::vector<Eigen::Vector3d>& pos, const std::vector<std::vector<int>>& faces,
                      const FaceNaming& naming, const std::string& prefix);

/// An edge the source lists, with its FOLD assignment and fold angle (degrees, + valley).
struct SheetEdge {
  int a = 0, b = 0;
  char assignment = 'U';
  double fold_angle_deg = std::numeric_limits<double>::quiet_NaN();
};

/// Builds the face-based 3D pattern.
/// Inputs:
///   vertices  #V positions (node i = vertex i; copies for slits are appended);
///   faces     counter-clockwise panels (vertex ids), each >= 3 distinct vertices, every edge
///             shared by at most two faces (the caller checks, naming its own elements);
///   edges     the edges the source lists, each an edge of some face, none twice;
///   keep_fold_angles  copy fold_angle_deg into Pattern.edges for creases between two faces
///             (triangulate() then sets their rest angle to pi - angle); else NaN (geometry).
/// Output: Pattern with dim 3, nodes, faces, edges = the listed edges in order, then the face
///   edges not listed ('B' if one face uses them, else 'U'); a 'C' edge between two faces is a
///   slit: the vertices it separates are duplicated and it becomes one 'B' edge per face (the
///   second appended after the listed edges); a 'C' edge of one face is 'B'. Node sets all,
///   boundary, interior, corners; no declared families (the core derives bar, fold, and bend
///   where panels get bending hinges: pattern_families).
Pattern make_sheet(std::vector<Eigen::Vector3d> vertices, const std::vector<std::vector<int>>& faces,
                   const std::vector<SheetEdge>& edges, bool keep_fold_angles);

}  // namespace oristudio::patterns
