#pragma once
// Exports a designer takes to other tools (docs/outputs.md, "Exports"): the sheet of a state as a
// triangle mesh (optionally thickened into a closed solid for 3D printing) written as OBJ with one
// group per panel or as binary STL, and the crease pattern with its folded states as a FOLD 1.2
// file with file_frames. Pure geometry and text: no VTK, no files (the writer writes them).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "model/model_builder.h"
#include "model/scene.h"
#include "path/solver.h"

namespace oristudio::studio {

/// The panels of a scene as the model discretises them: the triangles of triangulate() (model
/// node ids, counter-clockwise as their pattern face) and the face each comes from.
struct SheetSurface {
  Triangulation triangulation;
  int num_nodes = 0;  ///< model nodes (pattern nodes first, then N5B8 centres)
};

/// The sheet of `scene` under `scheme` (the workflow's model.panels). nullopt with *why set when
/// the scene has no panels to export (a truss pattern) or its model does not use the
/// triangulation's nodes.
std::optional<SheetSurface> sheet_surface(const SceneInstance& scene, PanelScheme scheme, std::string* why);

/// Deformed node coordinates of a state: X0 + u, #model nodes x 3 (z = 0 for a planar model).
Eigen::MatrixXd deformed_nodes(const Model& model, const PathState& state);

/// A triangle mesh with named groups (OBJ `g`).
struct TriangleMesh {
  Eigen::MatrixXd V;                  ///< #vertices x 3
  std::vector<std::array<int, 3>> F;  ///< counter-clockwise seen from outside / the normal side
  std::vector<int> group;             ///< per triangle, an index into group_names
  std::vector<std::string> group_names;
};

/// The sheet at coordinates X (#model nodes x 3). thickness = 0: the mid-surface, one group per
/// pattern face ("panel_K", K the face index). thickness t > 0: a closed solid, the mid-surface
/// offset by +t/2 and -t/2 (top and bottom of each panel in its group) joined by side walls along
/// the sheet's boundary (group "side"). A vertex moves along the direction that keeps every
/// panel at it t thick (least squares where the panels' offset planes do not meet in a point;
/// at most 2 x t/2, so folds beyond 120 degrees are thinner at the crease). Outward normals when
/// the faces are oriented consistently (counter-clockwise seen from the normal side).
TriangleMesh sheet_mesh(const SheetSurface& sheet, const Eigen::MatrixXd& X, double thickness);

/// Wavefront OBJ text: `header` as comment lines, then v, g and f lines (1-based indices).
std::string obj_text(const TriangleMesh& mesh, const std::string& header);

/// Binary STL: an 80-byte header (`header`, truncated), the triangle count and per triangle its
/// unit normal, three vertices (float32, little-endian) and a zero attribute word.
std::string stl_binary(const TriangleMesh& mesh, const std::string& header);

/// The edges a FOLD file lists for `pattern`: pattern.edges that are face edges, in order, then
/// the face edges it does not list ('B' if one face uses them, else 'U'), as fold-file reads them.
std::vector<EdgeSpec> fold_edges(const Pattern& pattern);

/// Fold angle of every edge of `edges` at coordinates X (#model nodes x 3), in degrees, FOLD's
/// sign (+ valley, - mountain: 180 - the hinge's dihedral angle, core/src/model/triangulate.cpp);
/// 0 on edges without a hinge (boundary edges).
std::vector<double> fold_angles_deg(const SheetSurface& sheet, const std::vector<EdgeSpec>& edges,
                                    const Eigen::MatrixXd& X);

/// One exported state of a FOLD file: its coordinates and what its frame title says.
struct FoldFrame {
  Eigen::MatrixXd X;  ///< #model nodes x 3
  std::string title;
  nlohmann::json extra;  ///< custom "oristudio:..." fields of the frame (an object)
};

/// A FOLD 1.2 document: the key frame is the crease pattern (the pattern's undeformed coordinates,
/// edges with assignment and fold angle, faces), each of `frames` a folded form that inherits it
/// (frame_inherit: true, frame_parent: 0) and gives vertices_coords and edges_foldAngle; a frame
/// where a mountain or valley crease folds against its assignment also gives edges_assignment
/// (that crease's actual direction), so that its angles and assignments agree as the spec asks.
nlohmann::json fold_document(const SceneInstance& scene, const SheetSurface& sheet, const std::string& title,
                             const std::vector<FoldFrame>& frames);

/// A one-frame FOLD document for Origami Simulator, which reads a file's top level only (no
/// file_frames) and folds its vertices_coords towards edges_foldAngle (scaled by its Fold Percent):
/// fold_document's key frame (the crease pattern, the undeformed coordinates) with the fold
/// angles of `target` (a state of the same scene) as edges_foldAngle and assignments that agree
/// with them; target.extra and its title as "oristudio:target". At 100% the app folds the
/// pattern to the target's crease angles.
nlohmann::json fold_simulator_document(const SceneInstance& scene, const SheetSurface& sheet, const std::string& title,
                                       const FoldFrame& target);

}  // namespace oristudio::studio
