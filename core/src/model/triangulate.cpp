// Panel triangulation of face-based 3D patterns: bars and hinges from polygonal faces
// (bar-and-hinge.md, "Panels: triangulation"; MERLIN v1 N4B5 and MERLIN2 N5B8 panel models).
//
// Conventions (shared with model_builder.h and elements.h):
//  * Faces are counter-clockwise seen from the side their normal points to; every triangle
//    keeps the orientation of its face.
//  * A hinge [j, k, i, l] is written so that triangle (j, k, i) and triangle (j, l, k) are
//    both counter-clockwise, i.e. wing i lies to the left of the axis j->k seen from the
//    normal side. With dihedral_angle's sign rule this makes a flat pair theta = pi, a valley
//    (wings folded towards the normal side) theta < pi and a mountain theta > pi, so
//    theta = pi - rho for the FOLD fold angle rho (valley positive). MERLIN's own listings sort
//    the node ids of fold hinges instead (an orientation that varies from hinge to hinge);
//    a hinge listed in the reversed orientation has angle 2pi - theta, the same physical fold.
//  * Edges: a face edge gets its assignment from pattern.edges (unlisted: 'U'). Interior
//    edges with M, V, U, C become fold hinges (rest angle pi - foldAngle when the edge has
//    one, else NaN = from geometry); 'F' and 'J' edges and the diagonals/spokes made here become
//    bend hinges; 'B' edges and edges of a single triangle are bars only. pattern.edges entries
//    that are not face edges are validated but otherwise ignored (explicit elements belong in
//    pattern.bars / pattern.hinges).
//  * N5B8 needs the crossing of a quad's diagonals inside the quad; triangles, polygons with
//    more than 4 vertices and non-convex quads are split as in N4B5 instead. With MERLIN2's
//    centre (PanelCentre::ShorterDiagonal) every quad gets one, as MERLIN2 does.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "model/elements.h"
#include "model/model_builder.h"

namespace oristudio {

namespace {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

// The most vertices one face (panel) may have. Splitting a face along its shortest admissible
// diagonals costs about the cube of its vertex count (measured in a Release build: 0.29 s for
// a convex 800-gon, 3.0 s for 1600); beyond this a face is refused before any work, so that no
// file (an SVG arc flattened into a face of 12 291 vertices, found by fuzz_svg) can make the
// triangulation run for about an hour (extrapolated from the figures above).
constexpr int kMaxFaceVertices = 1000;

std::string face_name(size_t f) { return "face " + std::to_string(f); }

[[noreturn]] void fail_face(size_t f, const std::string& why) {
  throw std::invalid_argument("triangulate: " + face_name(f) + ": " + why);
}

// Area vector of a polygon (Newell): |N| is twice the area of a planar polygon, and N is
// normal to it with the polygon counter-clockwise about N. For a non-planar polygon it is
// the best-fit normal, which is what the 2D projection below needs.
Vec3 newell_normal(const std::vector<Vec3>& p) {
  Vec3 n = Vec3::Zero();
  for (size_t v = 0; v < p.size(); ++v) n += p[v].cross(p[(v + 1) % p.size()]);
  return n;
}

// Planar geometry of one face, projected on its Newell plane (counter-clockwise there).
class FacePlane {
 public:
  FacePlane(const std::vector<Vec3>& p, const Vec3& normal) {
    const Vec3 nz = normal.normalized();
    // Any unit vector orthogonal to nz; (t1, t2, nz) right-handed keeps the orientation.
    Vec3 t1 = std::abs(nz.x()) < 0.9 ? Vec3::UnitX().cross(nz) : Vec3::UnitY().cross(nz);
    t1.normalize();
    const Vec3 t2 = nz.cross(t1);
    double extent = 0;
    for (const auto& x : p) {
      q_.emplace_back((x - p[0]).dot(t1), (x - p[0]).dot(t2));
      extent = std::max(extent, q_.back().norm());
    }
    // Orientation tests treat |twice signed area| below this as collinear, so vertices lying
    // on a straight edge (common in FOLD files) never produce sliver triangles.
    eps_ = 1e-12 * extent * extent;
  }
  const Vec2& q(int v) const { return q_[v]; }
  double area2(int a, int b, int c) const {
    const Vec2 u = q_[b] - q_[a], w = q_[c] - q_[a];
    return u.x() * w.y() - u.y() * w.x();
  }
  bool left(int a, int b, int c) const { return area2(a, b, c) > eps_; }
  bool left_on(int a, int b, int c) const { return area2(a, b, c) > -eps_; }
  bool collinear(int a, int b, int c) const { return std::abs(area2(a, b, c)) <= eps_; }

  // Closed segments a-b and c-d share a point.
  bool intersect(int a, int b, int c, int d) const {
    const double d1 = area2(a, b, c), d2 = area2(a, b, d), d3 = area2(c, d, a), d4 = area2(c, d, b);
    auto sgn = [this](double x) { return x > eps_ ? 1 : (x < -eps_ ? -1 : 0); };
    const int s1 = sgn(d1), s2 = sgn(d2), s3 = sgn(d3), s4 = sgn(d4);
    if (s1 * s2 < 0 && s3 * s4 < 0) return true;
    if (s1 == 0 && between(a, b, c)) return true;
    if (s2 == 0 && between(a, b, d)) return true;
    if (s3 == 0 && between(c, d, a)) return true;
    if (s4 == 0 && between(c, d, b)) return true;
    return false;
  }

 private:
  // c (collinear with a-b) lies on the closed segment a-b.
  bool between(int a, int b, int c) const {
    const Vec2 ab = q_[b] - q_[a], ac = q_[c] - q_[a];
    const double t = ac.dot(ab);
    return t >= -eps_ && t <= ab.squaredNorm() + eps_;
  }
  std::vector<Vec2> q_;
  double eps_ = 0;
};

// Output of one face: triangles (global node ids, face orientation) and the face-internal
// edges created (diagonals or N5B8 spokes), each of which becomes a bar and a bending hinge.
struct FacePieces {
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::pair<int, int>> internal_edges;
};

// Diagonal (poly[a], poly[b]) of the simple counter-clockwise polygon `poly` (local vertex
// indices into `plane`) lies inside it: it starts into the interior at both ends (cone test)
// and meets no edge other than those at its ends (O'Rourke, Computational Geometry in C, 1.6).
bool admissible(const FacePlane& plane, const std::vector<int>& poly, int a, int b) {
  const int n = static_cast<int>(poly.size());
  auto in_cone = [&](int s, int t) {
    const int v = poly[s], v0 = poly[(s + n - 1) % n], v1 = poly[(s + 1) % n], w = poly[t];
    if (plane.left_on(v, v1, v0))  // convex corner
      return plane.left(v, w, v0) && plane.left(w, v, v1);
    return !(plane.left_on(v, w, v1) && plane.left_on(w, v, v0));  // reflex corner
  };
  if (!in_cone(a, b) || !in_cone(b, a)) return false;
  for (int c = 0; c < n; ++c) {
    const int d = (c + 1) % n;
    if (c == a || c == b || d == a || d == b) continue;
    if (plane.intersect(poly[a], poly[b], poly[c], poly[d])) return false;
  }
  return true;
}

// N4B5 splitting (MERLIN v1, generalised): split along the shortest admissible diagonal and
// recurse; for a quad this is the shorter diagonal, ties going to the first candidate, which
// for a quad is p1-p3 (local vertices 0-2). `poly` holds local indices into `pos`/`plane`.
void split_polygon(size_t face, const std::vector<Vec3>& pos, const FacePlane& plane, const std::vector<int>& poly,
                   std::vector<std::array<int, 3>>* tris, std::vector<std::pair<int, int>>* diagonals) {
  const int n = static_cast<int>(poly.size());
  if (n == 3) {
    if (plane.collinear(poly[0], poly[1], poly[2])) fail_face(face, "splitting produced a zero-area triangle");
    tris->push_back({poly[0], poly[1], poly[2]});
    return;
  }
  int best_a = -1, best_b = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < n; ++a)
    for (int b = a + 2; b < n; ++b) {
      if (a == 0 && b == n - 1) continue;  // that is an edge
      const double len = (pos[poly[a]] - pos[poly[b]]).norm();
      // Relative margin: a tie up to rounding keeps the earlier candidate (deterministic).
      if (!(len < best * (1 - 1e-12))) continue;
      if (!admissible(plane, poly, a, b)) continue;
      best = len;
      best_a = a;
      best_b = b;
    }
  if (best_a < 0) fail_face(face, "no admissible diagonal (self-intersecting or degenerate polygon)");
  diagonals->emplace_back(poly[best_a], poly[best_b]);
  std::vector<int> p1(poly.begin() + best_a, poly.begin() + best_b + 1);
  std::vector<int> p2(poly.begin() + best_b, poly.end());
  p2.insert(p2.end(), poly.begin(), poly.begin() + best_a + 1);
  split_polygon(face, pos, plane, p1, tris, diagonals);
  split_polygon(face, pos, plane, p2, tris, diagonals);
}

// N5B8 centre of quad p0..p3: the point where its diagonals cross (the midpoint of their
// common perpendicular when a non-planar quad's diagonals are skew). Returns false when the
// crossing is not strictly inside both diagonals (non-convex quad): the caller falls back to
// N4B5 for that face, since spokes to an outside point would overlap other panels.
bool diagonal_crossing(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, Vec3* c) {
  const Vec3 d1 = p2 - p0, d2 = p3 - p1, r = p1 - p0;
  // Minimise |p0 + s d1 - (p1 + t d2)|^2 over s, t.
  const double a11 = d1.dot(d1), a12 = -d1.dot(d2), a22 = d2.dot(d2);
  const double b1 = d1.dot(r), b2 = -d2.dot(r);
  const double det = a11 * a22 - a12 * a12;
  if (!(det > 1e-12 * a11 * a22)) return false;  // (nearly) parallel diagonals
  const double s = (b1 * a22 - a12 * b2) / det;
  const double t = (a11 * b2 - a12 * b1) / det;
  const double margin = 1e-9;
  if (s <= margin || s >= 1 - margin || t <= margin || t >= 1 - margin) return false;
  *c = 0.5 * ((p0 + s * d1) + (p1 + t * d2));
  return true;
}

// MERLIN2's N5B8 centre (PrepareData.m, findbend): with m, n the unit diagonals p0->p2 and
// p1->p3, [m, -n] [a; b] = p1 - p0 in least squares; the centre is p0 + a m on the first
// diagonal if it is the shorter one, else p1 + b n. Inside or not, every quad gets it; only
// parallel diagonals (a degenerate quad) have none.
bool shorter_diagonal_point(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, Vec3* c) {
  const Vec3 d1 = p2 - p0, d2 = p3 - p1, r = p1 - p0;
  const double a11 = d1.dot(d1), a12 = -d1.dot(d2), a22 = d2.dot(d2);
  const double b1 = d1.dot(r), b2 = -d2.dot(r);
  const double det = a11 * a22 - a12 * a12;
  if (!(det > 1e-12 * a11 * a22)) return false;
  const double s = (b1 * a22 - a12 * b2) / det;
  const double t = (a11 * b2 - a12 * b1) / det;
  *c = a11 < a22 ? Vec3(p0 + s * d1) : Vec3(p1 + t * d2);
  return true;
}

// FOLD 'J' (join) marks an edge inside one physical panel, like 'F': a bending hinge.
bool is_fold_assignment(char c) { return c == 'M' || c == 'V' || c == 'U' || c == 'C'; }

std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The pattern's edges by unordered node pair, each checked (ids, assignment, fold angle, listed once).
std::map<std::pair<int, int>, const EdgeSpec*> checked_assignments(const Pattern& pattern) {
  const int num_nodes = pattern.num_nodes();
  std::map<std::pair<int, int>, const EdgeSpec*> assigned;
  for (size_t e = 0; e < pattern.edges.size(); ++e) {
    const EdgeSpec& es = pattern.edges[e];
    const std::string name = "triangulate: edge " + std::to_string(e);
    if (es.a < 0 || es.a >= num_nodes || es.b < 0 || es.b >= num_nodes)
      throw std::invalid_argument(name + ": node id out of range [0, " + std::to_string(num_nodes) + ")");
    if (es.a == es.b) throw std::invalid_argument(name + ": both ends are node " + std::to_string(es.a));
    if (std::string("MVFBUCJ").find(es.assignment) == std::string::npos)
      throw std::invalid_argument(name + ": unknown assignment '" + std::string(1, es.assignment) +
                                  "' (expected one of M, V, F, B, U, C, J)");
    if (!std::isnan(es.fold_angle_deg) && !(std::abs(es.fold_angle_deg) < 180))
      throw std::invalid_argument(name + ": fold angle " + std::to_string(es.fold_angle_deg) +
                                  " deg is outside (-180, 180)");
    if (!assigned.emplace(key(es.a, es.b), &es).second)
      throw std::invalid_argument(name + ": nodes " + std::to_string(es.a) + "-" + std::to_string(es.b) +
                                  " are listed twice");
  }
  return assigned;
}

}  // namespace

Triangulation triangulate(const Pattern& pattern, PanelScheme scheme, PanelCentre centre) {
  if (pattern.dim != 3 || pattern.nodes.cols() != 3)
    throw std::invalid_argument("triangulate: needs a 3D pattern (#nodes x 3 coordinates)");
  const int num_nodes = pattern.num_nodes();

  const std::map<std::pair<int, int>, const EdgeSpec*> assigned = checked_assignments(pattern);

  Triangulation out;
  std::vector<Vec3> pos(num_nodes);
  for (int v = 0; v < num_nodes; ++v) pos[v] = pattern.nodes.row(v).transpose();
  std::vector<Vec3> centres;  // N5B8 nodes appended after the original ones

  // Every edge once, in order of first appearance; whether it is face-internal; and the
  // triangles using it with the direction they traverse it (true: as a->b of the key order).
  struct EdgeUse {
    bool internal = false;
    std::vector<std::pair<int, bool>> tris;
  };
  std::vector<std::pair<int, int>> edge_order;
  std::map<std::pair<int, int>, EdgeUse> uses;
  auto note_edge = [&](int a, int b, bool internal) {
    auto k = key(a, b);
    auto it = uses.find(k);
    if (it == uses.end()) {
      edge_order.push_back(k);
      it = uses.emplace(k, EdgeUse{}).first;
    }
    it->second.internal = it->second.internal || internal;
  };

  for (size_t f = 0; f < pattern.faces.size(); ++f) {
    const std::vector<int>& face = pattern.faces[f];
    const int n = static_cast<int>(face.size());
    if (n < 3) fail_face(f, "has " + std::to_string(n) + " vertices (needs at least 3)");
    if (n > kMaxFaceVertices)
      fail_face(f, "has " + std::to_string(n) + " vertices, more than the " + std::to_string(kMaxFaceVertices) +
                       " a panel may have (its triangulation's cost grows with the cube of the count): split it "
                       "into smaller panels (from an SVG file's curves: a larger curve_tolerance gives fewer)");
    for (int v : face)
      if (v < 0 || v >= num_nodes)
        fail_face(f, "node id " + std::to_string(v) + " out of range [0, " + std::to_string(num_nodes) + ")");
    {
      std::set<int> seen(face.begin(), face.end());
      if (static_cast<int>(seen.size()) != n) fail_face(f, "repeats a vertex");
    }
    std::vector<Vec3> p(n);
    double max_edge = 0;
    for (int v = 0; v < n; ++v) {
      p[v] = pos[face[v]];
      max_edge = std::max(max_edge, (pos[face[(v + 1) % n]] - p[v]).norm());
    }
    const Vec3 normal = newell_normal(p);
    if (!(0.5 * normal.norm() > 1e-12 * max_edge * max_edge))
      fail_face(
          f,
          "has zero area (its vertices are collinear, or its sides cross, a bow-tie, so that its signed area cancels)");

    for (int v = 0; v < n; ++v) note_edge(face[v], face[(v + 1) % n], false);

    FacePieces pieces;
    Vec3 c;
    out.face_centre.push_back(-1);
    bool has_centre = false;
    if (scheme == PanelScheme::N5B8 && n == 4) {
      if (centre == PanelCentre::ShorterDiagonal) {
        has_centre = shorter_diagonal_point(p[0], p[1], p[2], p[3], &c);
        if (!has_centre) fail_face(f, "its diagonals are parallel: a degenerate quad has no N5B8 centre");
      } else {
        has_centre = diagonal_crossing(p[0], p[1], p[2], p[3], &c);
      }
    }
    if (has_centre) {
      const int cid = num_nodes + static_cast<int>(centres.size());
      out.face_centre.back() = cid;
      centres.push_back(c);
      for (int v = 0; v < 4; ++v) {
        pieces.triangles.push_back({face[v], face[(v + 1) % 4], cid});
        pieces.internal_edges.emplace_back(face[v], cid);
      }
    } else {
      // N4B5, and N5B8's fallback for triangles, non-convex quads and other polygons.
      const FacePlane plane(p, normal);
      std::vector<int> local(n);
      for (int v = 0; v < n; ++v) local[v] = v;
      std::vector<std::array<int, 3>> tris;
      std::vector<std::pair<int, int>> diags;
      split_polygon(f, p, plane, local, &tris, &diags);
      for (const auto& t : tris) pieces.triangles.push_back({face[t[0]], face[t[1]], face[t[2]]});
      for (const auto& d : diags) pieces.internal_edges.emplace_back(face[d.first], face[d.second]);
    }
    for (const auto& e : pieces.internal_edges) note_edge(e.first, e.second, true);
    for (const auto& t : pieces.triangles) {
      const int tid = static_cast<int>(out.triangles.size());
      out.triangles.push_back(t);
      out.triangle_face.push_back(static_cast<int>(f));
      for (int s = 0; s < 3; ++s) {
        const int a = t[s], b = t[(s + 1) % 3];
        uses[key(a, b)].tris.emplace_back(tid, a < b);
      }
    }
  }

  out.nodes.resize(num_nodes + static_cast<int>(centres.size()), 3);
  out.nodes.topRows(num_nodes) = pattern.nodes;
  for (size_t c = 0; c < centres.size(); ++c) out.nodes.row(num_nodes + c) = centres[c].transpose();

  for (const auto& k : edge_order) {
    const EdgeUse& use = uses.at(k);
    BarSpec bar;
    bar.a = k.first;
    bar.b = k.second;
    bar.family = "bar";
    out.bars.push_back(bar);

    if (use.tris.size() == 1) continue;  // boundary of the sheet: bar only
    if (use.tris.size() > 2)
      throw std::invalid_argument("triangulate: edge " + std::to_string(k.first) + "-" + std::to_string(k.second) +
                                  " is shared by " + std::to_string(use.tris.size()) +
                                  " triangles (non-manifold edges are not supported)");
    const EdgeSpec* es = nullptr;
    if (!use.internal) {
      auto it = assigned.find(k);
      if (it != assigned.end()) es = it->second;
    }
    const char assignment = use.internal ? 'F' : (es ? es->assignment : 'U');
    if (assignment == 'B') continue;  // declared boundary (a cut): no hinge

    // Orientation from the first triangle: it traverses the axis j->k with wing i on its
    // left. If the second triangle traverses the edge the same way, the two faces are
    // oriented inconsistently and the first one decides the sign of the angle.
    const auto& t1 = out.triangles[use.tris[0].first];
    const auto& t2 = out.triangles[use.tris[1].first];
    HingeSpec h;
    h.j = use.tris[0].second ? k.first : k.second;
    h.k = use.tris[0].second ? k.second : k.first;
    for (int v : t1)
      if (v != k.first && v != k.second) h.i = v;
    for (int v : t2)
      if (v != k.first && v != k.second) h.l = v;
    h.family = is_fold_assignment(assignment) ? "fold" : "bend";
    if (es && !std::isnan(es->fold_angle_deg)) h.rest_angle = M_PI - es->fold_angle_deg * M_PI / 180;
    out.hinges.push_back(h);
  }
  return out;
}

namespace {

// Whether triangulate() makes bending hinges: the diagonals or spokes of a panel with more
// than three vertices, and 'F' / 'J' edges shared by two panels. All-triangle panels with
// crease (or no) assignments have none.
bool makes_bend_hinges(const Pattern& pattern) {
  std::map<std::pair<int, int>, int> faces_at;
  for (const auto& f : pattern.faces) {
    if (f.size() > 3) return true;
    for (size_t v = 0; v < f.size(); ++v) ++faces_at[key(f[v], f[(v + 1) % f.size()])];
  }
  for (const auto& e : pattern.edges) {
    auto it = faces_at.find(key(e.a, e.b));
    if ((e.assignment == 'F' || e.assignment == 'J') && it != faces_at.end() && it->second >= 2) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> pattern_families(const Pattern& pattern) {
  if (!pattern.families.empty()) return pattern.families;
  std::vector<std::string> fams;
  auto add = [&fams](const std::string& f) {
    if (std::find(fams.begin(), fams.end(), f) == fams.end()) fams.push_back(f);
  };
  // Face-based patterns produce bars and folds, and bending hinges where triangulate() makes
  // them; explicit elements may add more.
  if (!pattern.faces.empty()) {
    add("bar");
    add("fold");
    if (makes_bend_hinges(pattern)) add("bend");
  }
  for (const auto& b : pattern.bars) add(b.family);
  for (const auto& s : pattern.springs) add(s.family);
  for (const auto& h : pattern.hinges) add(h.family);
  return fams;
}

std::string panel_scheme_note(const Pattern& pattern, const ModelOptions& options) {
  if (options.panels != PanelScheme::N5B8) return "";
  for (const auto& f : pattern.faces)
    if (f.size() == 4) return "";
  return "N5B8 changes nothing here: the pattern has no quadrilateral panels (N5B8 puts a centre node in quads "
         "only; triangles and larger polygons are split as under N4B5)";
}

}  // namespace oristudio
