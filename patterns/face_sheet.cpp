#include "face_sheet.h"

#include <algorithm>
#include <functional>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>

namespace oristudio::patterns {

namespace {

using Vec3 = Eigen::Vector3d;
using Key = std::pair<int, int>;

Key key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

class SheetBuilder {
 public:
  SheetBuilder(std::vector<Vec3> vertices, const std::vector<std::vector<int>>& faces,
               const std::vector<SheetEdge>& edges, bool keep_fold_angles)
      : pos_(std::move(vertices)), faces_(faces), listed_(edges), keep_(keep_fold_angles), fe_(face_edges(faces)) {}

  Pattern build() {
    split_cuts();
    build_edges();
    return make_pattern();
  }

 private:
  // ---- cuts (C edges between two faces): duplicate the vertices the slits separate --------

  void split_cuts() {
    std::set<Key> cuts;
    for (const auto& e : listed_)
      if (e.assignment == 'C' && fe_.uses.at(key(e.a, e.b)).size() == 2) cuts.insert(key(e.a, e.b));
    // Per face and corner, the node the corner uses after splitting (initially the vertex).
    corner_node_ = faces_;
    if (cuts.empty()) return;
    const int nv = static_cast<int>(pos_.size());
    // For every vertex, the face corners around it, grouped by union-find over the faces
    // that share a non-cut edge at that vertex.
    std::vector<std::vector<std::pair<int, int>>> corners(nv);  // (face, position)
    for (size_t fi = 0; fi < faces_.size(); ++fi)
      for (size_t k = 0; k < faces_[fi].size(); ++k)
        corners[faces_[fi][k]].push_back({static_cast<int>(fi), static_cast<int>(k)});
    for (int v = 0; v < nv; ++v) {
      const auto& cs = corners[v];
      std::vector<int> parent(cs.size());
      std::iota(parent.begin(), parent.end(), 0);
      std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
      for (size_t p = 0; p < cs.size(); ++p)
        for (size_t q = p + 1; q < cs.size(); ++q) {
          // Faces cs[p] and cs[q] share an edge v-w with w a neighbour of v in both faces?
          const auto& f1 = faces_[cs[p].first];
          const auto& f2 = faces_[cs[q].first];
          const int n1 = static_cast<int>(f1.size()), n2 = static_cast<int>(f2.size());
          const int k1 = cs[p].second, k2 = cs[q].second;
          for (int w1 : {f1[(k1 + 1) % n1], f1[(k1 + n1 - 1) % n1]})
            for (int w2 : {f2[(k2 + 1) % n2], f2[(k2 + n2 - 1) % n2]})
              if (w1 == w2 && !cuts.count(key(v, w1))) parent[find(static_cast<int>(p))] = find(static_cast<int>(q));
        }
      std::map<int, int> node_of_group;
      for (size_t p = 0; p < cs.size(); ++p) {
        const int g = find(static_cast<int>(p));
        auto it = node_of_group.find(g);
        if (it == node_of_group.end()) {
          const int node = node_of_group.empty() ? v : static_cast<int>(pos_.size());
          if (node != v) {
            const Vec3 x = pos_[v];  // a copy: push_back may reallocate
            pos_.push_back(x);
          }
          it = node_of_group.emplace(g, node).first;
        }
        corner_node_[cs[p].first][cs[p].second] = it->second;
      }
    }
  }

  // Node used by face f at vertex v (after splitting).
  int node_in_face(int f, int v) const {
    const auto& fv = faces_[f];
    for (size_t k = 0; k < fv.size(); ++k)
      if (fv[k] == v) return corner_node_[f][k];
    return v;
  }

  // ---- the pattern's edge list -------------------------------------------------------------

  void build_edges() {
    std::set<Key> listed;
    std::vector<EdgeSpec> extra;  // second sides of slits
    for (const auto& se : listed_) {
      const Key k = key(se.a, se.b);
      listed.insert(k);
      const auto& uses = fe_.uses.at(k);
      EdgeSpec es;
      es.assignment = se.assignment;
      // Only creases between two faces carry a hinge; a border edge's angle means nothing.
      if (keep_ && uses.size() == 2) es.fold_angle_deg = se.fold_angle_deg;
      if (se.assignment == 'C' && uses.size() == 2) {
        // A slit: one border edge per face, with that face's copies of the vertices.
        for (size_t u = 0; u < 2; ++u) {
          EdgeSpec b;
          b.a = node_in_face(uses[u].face, se.a);
          b.b = node_in_face(uses[u].face, se.b);
          b.assignment = 'B';
          (u == 0 ? edges_ : extra).push_back(b);
        }
        continue;
      }
      if (se.assignment == 'C') es.assignment = 'B';  // a cut on the border is just border
      es.a = node_in_face(uses[0].face, se.a);
      es.b = node_in_face(uses[0].face, se.b);
      edges_.push_back(es);
    }
    edges_.insert(edges_.end(), extra.begin(), extra.end());
    // Face edges the source does not list.
    for (const auto& k : fe_.order) {
      if (listed.count(k)) continue;
      const auto& uses = fe_.uses.at(k);
      EdgeSpec es;
      es.a = node_in_face(uses[0].face, k.first);
      es.b = node_in_face(uses[0].face, k.second);
      es.assignment = uses.size() == 1 ? 'B' : 'U';
      edges_.push_back(es);
    }
  }

  // ---- output -----------------------------------------------------------------------------

  Pattern make_pattern() const {
    Pattern p;
    p.dim = 3;
    const int nn = static_cast<int>(pos_.size());
    p.nodes.resize(nn, 3);
    for (int v = 0; v < nn; ++v) p.nodes.row(v) = pos_[v].transpose();
    p.faces = corner_node_;
    p.edges = edges_;
    // No p.families: the core derives them from the faces (pattern_families: no bend family
    // for a sheet of triangles).

    // Boundary: nodes on 'B' edges or on edges of one face (after splitting cuts).
    std::set<Key> boundary_edges;
    for (const auto& kv : face_edges(p.faces).uses)
      if (kv.second.size() == 1) boundary_edges.insert(kv.first);
    for (const auto& e : p.edges)
      if (e.assignment == 'B') boundary_edges.insert(key(e.a, e.b));
    std::vector<std::vector<int>> boundary_nbrs(nn);
    for (const auto& k : boundary_edges) {
      boundary_nbrs[k.first].push_back(k.second);
      boundary_nbrs[k.second].push_back(k.first);
    }
    std::vector<int> all, boundary, interior, corners;
    for (int v = 0; v < nn; ++v) {
      all.push_back(v);
      const auto& nb = boundary_nbrs[v];
      if (nb.empty()) {
        interior.push_back(v);
        continue;
      }
      boundary.push_back(v);
      bool straight = false;
      if (nb.size() == 2) {
        const Vec3 e1 = pos_[nb[0]] - pos_[v], e2 = pos_[nb[1]] - pos_[v];
        straight = e1.cross(e2).norm() <= 1e-9 * e1.norm() * e2.norm() && e1.dot(e2) < 0;
      }
      if (!straight) corners.push_back(v);
    }
    p.node_sets["all"] = all;
    p.node_sets["boundary"] = boundary;
    p.node_sets["interior"] = interior;
    p.node_sets["corners"] = corners;  // may be empty (e.g. "interior" of a strip)
    return p;
  }

  std::vector<Vec3> pos_;
  const std::vector<std::vector<int>>& faces_;
  const std::vector<SheetEdge>& listed_;
  bool keep_;
  FaceEdges fe_;
  std::vector<std::vector<int>> corner_node_;
  std::vector<EdgeSpec> edges_;
};

// All vertices of face `fv` on one line: every vertex within the area tolerance of the line
// through the first vertex and the one farthest from it.
bool collinear(const std::vector<Vec3>& pos, const std::vector<int>& fv, double tol) {
  const Vec3& o = pos[fv[0]];
  Vec3 far = o;
  for (int v : fv)
    if ((pos[v] - o).squaredNorm() > (far - o).squaredNorm()) far = pos[v];
  for (int v : fv)
    if (0.5 * (pos[v] - o).cross(far - o).norm() > tol) return false;
  return true;
}

// Two sides of face `fv` (positions k, l: side k joins fv[k] and fv[k+1]) that cross properly,
// in the plane normal to the face's Newell normal; none for a simple polygon. O(m^2) in the
// number of sides, which is small for a panel.
std::optional<std::pair<size_t, size_t>> crossing_edges(const std::vector<Vec3>& pos, const std::vector<int>& fv,
                                                        const Vec3& normal, double tol) {
  const size_t m = fv.size();
  if (m < 4) return std::nullopt;
  const Vec3 w = normal.normalized();
  const Vec3 u = (std::abs(w.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(w).normalized();
  const Vec3 v = w.cross(u);
  std::vector<Eigen::Vector2d> q(m);
  for (size_t k = 0; k < m; ++k) q[k] = {pos[fv[k]].dot(u), pos[fv[k]].dot(v)};
  // Twice the signed area of triangle (a, b, c); |.| <= tol counts as on the line.
  auto side = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const double s = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    return s > 2 * tol ? 1 : (s < -2 * tol ? -1 : 0);
  };
  for (size_t k = 0; k < m; ++k)
    for (size_t l = k + 2; l < m; ++l) {
      if (k == 0 && l == m - 1) continue;  // adjacent through the last vertex
      const auto &a = q[k], &b = q[(k + 1) % m], &c = q[l], &d = q[(l + 1) % m];
      const int s1 = side(a, b, c), s2 = side(a, b, d), s3 = side(c, d, a), s4 = side(c, d, b);
      if (s1 * s2 < 0 && s3 * s4 < 0) return std::make_pair(k, l);
    }
  return std::nullopt;
}

}  // namespace

FaceEdges face_edges(const std::vector<std::vector<int>>& faces) {
  FaceEdges out;
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& fv = faces[fi];
    for (size_t k = 0; k < fv.size(); ++k) {
      const int a = fv[k], b = fv[(k + 1) % fv.size()];
      const Key kk = key(a, b);
      auto it = out.uses.find(kk);
      if (it == out.uses.end()) {
        out.order.push_back(kk);
        it = out.uses.emplace(kk, std::vector<FaceUse>{}).first;
      }
      it->second.push_back(FaceUse{static_cast<int>(fi), a == kk.first});
    }
  }
  return out;
}

FaceEdges check_faces(const std::vector<Vec3>& pos, const std::vector<std::vector<int>>& faces, const FaceNaming& n,
                      const std::string& prefix) {
  auto fail = [&](const std::string& why) { throw std::invalid_argument(prefix + why); };
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& fv = faces[fi];
    const size_t m = fv.size();
    std::map<int, size_t> at;
    for (size_t k = 0; k < m; ++k) {
      auto ins = at.emplace(fv[k], k);
      if (!ins.second)
        fail(n.face(fi) + " repeats vertex " + n.vertex(fv[k]) + " (at positions " + std::to_string(ins.first->second) +
             " and " + std::to_string(k) + "): degenerate face" + n.repeat_hint);
    }
    Vec3 normal = Vec3::Zero();
    double max_edge = 0;
    for (size_t k = 0; k < m; ++k) {
      const int a = fv[k], b = fv[(k + 1) % m];
      const double len = (pos[b] - pos[a]).norm();
      if (!(len > 0))
        fail(n.face(fi) + ": its edge " + n.vertex(a) + "-" + n.vertex(b) + " has zero length (vertices " +
             n.vertex(a) + " and " + n.vertex(b) + " coincide)");
      max_edge = std::max(max_edge, len);
      normal += pos[a].cross(pos[b]);
    }
    const double tol = 1e-12 * max_edge * max_edge;
    if (!(0.5 * normal.norm() > tol)) {
      if (collinear(pos, fv, tol)) fail(n.face(fi) + " has zero area (its vertices are collinear)");
      fail(n.face(fi) +
           " is self-intersecting: its edges cross (a bow-tie), so its signed area cancels to zero; "
           "list its vertices in order around the face");
    }
    if (const auto cross = crossing_edges(pos, fv, normal, tol))
      fail(n.face(fi) + " is self-intersecting: its edges " + n.vertex(fv[cross->first]) + "-" +
           n.vertex(fv[(cross->first + 1) % m]) + " and " + n.vertex(fv[cross->second]) + "-" +
           n.vertex(fv[(cross->second + 1) % m]) + " cross; list its vertices in order around the face");
  }
  FaceEdges fe = face_edges(faces);
  for (const auto& k : fe.order) {
    const auto& uses = fe.uses.at(k);
    if (uses.size() <= 2) continue;
    std::string list;
    for (size_t u = 0; u < uses.size(); ++u)
      list += (u == 0 ? "" : (u + 1 == uses.size() ? " and " : ", ")) + n.face(uses[u].face);
    fail(n.faces + ": edge " + n.vertex(k.first) + "-" + n.vertex(k.second) + " is shared by " + list +
         " (non-manifold: at most two faces per edge)");
  }
  std::vector<bool> used(pos.size(), false);
  for (const auto& fv : faces)
    for (int v : fv) used[v] = true;
  for (size_t v = 0; v < used.size(); ++v)
    if (!used[v])
      fail(n.unused(static_cast<int>(v)) + " is not used by any face: a free node would make the model singular");
  return fe;
}

Pattern make_sheet(std::vector<Vec3> vertices, const std::vector<std::vector<int>>& faces,
                   const std::vector<SheetEdge>& edges, bool keep_fold_angles) {
  return SheetBuilder(std::move(vertices), faces, edges, keep_fold_angles).build();
}

}  // namespace oristudio::patterns
