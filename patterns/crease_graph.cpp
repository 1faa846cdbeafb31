// Drawn crease lines -> planar crease graph with faces (crease_graph.h). The geometry that must
// not go wrong (where segments cross or overlap, which side of a line a face is on, which
// regions the lines bound) is CGAL's 2D arrangement with exact predicates and constructions;
// the tolerances (merging, joining a line end to a line) are Origami Simulator's and are
// applied before it, in double precision, on the drawn coordinates.
#include "crease_graph.h"

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace oristudio::patterns {

namespace {

using Vec2 = Eigen::Vector2d;
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using SegmentTraits = CGAL::Arr_segment_traits_2<K>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegmentTraits, int>;  // data: segment index
using Arrangement = CGAL::Arrangement_2<Traits>;
using Key = std::pair<int, int>;

Key key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

std::string assignment_name(char c) {
  switch (c) {
    case 'B':
      return "boundary";
    case 'M':
      return "mountain";
    case 'V':
      return "valley";
    case 'F':
      return "facet";
    case 'U':
      return "undriven crease";
    case 'C':
      return "cut";
  }
  return std::string(1, c);
}

// Points within `tol` of a query, on a grid of cells of size tol (Origami Simulator's
// RepeatedPointsDS: the first point inserted within the tolerance represents the others).
class PointGrid {
 public:
  explicit PointGrid(double tol) : tol_(tol) {}
  // Index of a stored point closer than tol to p, or -1.
  int find(const std::vector<Vec2>& pts, const Vec2& p) const {
    if (!(tol_ > 0)) {
      auto it = exact_.find({p.x(), p.y()});
      return it == exact_.end() ? -1 : it->second;
    }
    const long long cx = cell(p.x()), cy = cell(p.y());
    for (long long x = cx - 1; x <= cx + 1; ++x)
      for (long long y = cy - 1; y <= cy + 1; ++y) {
        auto it = cells_.find(hash(x, y));
        if (it == cells_.end()) continue;
        for (int v : it->second)
          if ((pts[v] - p).norm() < tol_) return v;
      }
    return -1;
  }
  void insert(const Vec2& p, int v) {
    if (!(tol_ > 0))
      exact_.emplace(std::make_pair(p.x(), p.y()), v);
    else
      cells_[hash(cell(p.x()), cell(p.y()))].push_back(v);
  }

 private:
  // The cell of a coordinate, clamped to +-2^62 so that llround is defined and the neighbours
  // (cell +- 1) cannot overflow: points that far out (x / tol beyond 2^62, found by fuzz_svg) or
  // not finite share a cell, which costs only distance checks in find, never a wrong merge.
  long long cell(double x) const {
    constexpr double kMax = 4611686018427387904.0;  // 2^62
    const double c = x / tol_;
    if (!(c > -kMax)) return -(1LL << 62);
    if (!(c < kMax)) return 1LL << 62;
    return std::llround(c);
  }
  // Unsigned, so that the products wrap (a signed overflow is undefined behaviour).
  static unsigned long long hash(long long x, long long y) {
    return static_cast<unsigned long long>(x) * 73856093ULL ^ static_cast<unsigned long long>(y) * 19349663ULL;
  }
  double tol_;
  std::unordered_map<unsigned long long, std::vector<int>> cells_;
  std::map<std::pair<double, double>, int> exact_;
};

// A piece between two graph vertices, from input segment `seg`.
struct Piece {
  int a, b, seg;
};

class GraphBuilder {
 public:
  explicit GraphBuilder(const CreaseGraphInput& in) : in_(in), tol_(std::max(0.0, in.merge_tolerance)) {}

  CreaseGraph build() {
    bool has_boundary = false;
    for (const auto& s : in_.segments) has_boundary |= s.assignment == 'B';
    if (!has_boundary)
      fail(
          "no boundary: the paper's outline (and its holes) must be drawn in black (#000000); "
          "Origami Simulator's colours: black boundary, red mountain, blue valley, yellow facet, "
          "magenta undriven crease, green cut");
    merge_points();
    join_ends();
    num_drawn_ = static_cast<int>(pos_.size());
    std::vector<Piece> pieces = unique_pieces(pieces_, true);
    for (int round = 0;; ++round) {
      Arrangement arr;
      insert(arr, pieces);
      if (round < 3 && merge_arrangement_vertices(arr, &pieces)) continue;
      classify(arr);
      break;
    }
    straighten();
    return output();
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw std::invalid_argument(in_.file + ": " + why); }
  std::string show(const Vec2& p) const { return in_.show(p); }
  const std::string& source(int seg) const { return in_.sources[in_.segments[seg].source]; }
  char assignment(int seg) const { return in_.segments[seg].assignment; }

  // ---- 1. merge end points within the tolerance ------------------------------------------

  void merge_points() {
    PointGrid grid(tol_);
    std::set<std::pair<double, double>> merged;
    auto vertex = [&](const Vec2& p, bool curve) {
      int v = grid.find(pos_, p);
      if (v < 0) {
        v = static_cast<int>(pos_.size());
        pos_.push_back(p);
        curve_.push_back(curve);
        grid.insert(p, v);
      } else {
        if (pos_[v] != p) merged.insert({p.x(), p.y()});
        curve_[v] = curve_[v] && curve;
      }
      return v;
    };
    for (size_t s = 0; s < in_.segments.size(); ++s) {
      const auto& seg = in_.segments[s];
      pieces_.push_back(Piece{vertex(seg.a, seg.a_curve), vertex(seg.b, seg.b_curve), static_cast<int>(s)});
    }
    merged_ = static_cast<int>(merged.size());
  }

  // ---- 2. a line end within the tolerance of another line joins it there ------------------

  void join_ends() {
    if (!(tol_ > 0) || pieces_.empty()) return;
    Eigen::AlignedBox2d box;
    for (const auto& p : pos_) box.extend(p);
    const double cell =
        std::max(2 * tol_, box.diagonal().norm() / std::sqrt(static_cast<double>(pieces_.size())) + 1e-300);
    auto cx = [&](double x) { return static_cast<long long>(std::floor((x - box.min().x()) / cell)); };
    auto cy = [&](double y) { return static_cast<long long>(std::floor((y - box.min().y()) / cell)); };
    std::unordered_map<long long, std::vector<int>> cells;
    auto hash = [](long long x, long long y) { return x * 73856093LL ^ y * 19349663LL; };
    for (size_t k = 0; k < pieces_.size(); ++k) {
      const Vec2 &a = pos_[pieces_[k].a], &b = pos_[pieces_[k].b];
      for (long long x = cx(std::min(a.x(), b.x()) - tol_); x <= cx(std::max(a.x(), b.x()) + tol_); ++x)
        for (long long y = cy(std::min(a.y(), b.y()) - tol_); y <= cy(std::max(a.y(), b.y()) + tol_); ++y)
          cells[hash(x, y)].push_back(static_cast<int>(k));
    }
    // Per piece, the vertices to pass through (parameter along it, vertex).
    std::map<int, std::vector<std::pair<double, int>>> splits;
    std::vector<int> seen(pieces_.size(), -1);
    for (int v = 0; v < static_cast<int>(pos_.size()); ++v) {
      auto it = cells.find(hash(cx(pos_[v].x()), cy(pos_[v].y())));
      if (it == cells.end()) continue;
      for (int k : it->second) {
        if (seen[k] == v) continue;
        seen[k] = v;
        const Piece& pc = pieces_[k];
        if (pc.a == v || pc.b == v || pc.a == pc.b) continue;
        const Vec2 a = pos_[pc.a], d = pos_[pc.b] - a;
        const double t = (pos_[v] - a).dot(d) / d.squaredNorm();
        if (!(t > 0 && t < 1)) continue;
        if ((a + t * d - pos_[v]).norm() >= tol_) continue;
        if ((pos_[v] - a).norm() < tol_ || (pos_[v] - pos_[pc.b]).norm() < tol_) continue;
        splits[k].emplace_back(t, v);
      }
    }
    std::vector<Piece> out;
    for (size_t k = 0; k < pieces_.size(); ++k) {
      auto it = splits.find(static_cast<int>(k));
      if (it == splits.end()) {
        out.push_back(pieces_[k]);
        continue;
      }
      auto& list = it->second;
      std::sort(list.begin(), list.end());
      joined_ += static_cast<int>(list.size());
      int from = pieces_[k].a;
      for (const auto& tv : list) {
        out.push_back(Piece{from, tv.second, pieces_[k].seg});
        from = tv.second;
      }
      out.push_back(Piece{from, pieces_[k].b, pieces_[k].seg});
    }
    pieces_ = std::move(out);
  }

  // Drops zero-length pieces and repeats (the first, i.e. the higher-priority line, wins).
  std::vector<Piece> unique_pieces(const std::vector<Piece>& in, bool warn) {
    std::map<Key, int> first;
    std::vector<Piece> out;
    for (const auto& p : in) {
      if (p.a == p.b) continue;
      auto ins = first.emplace(key(p.a, p.b), p.seg);
      if (ins.second)
        out.push_back(p);
      else if (warn)
        note_overlap(ins.first->second, p.seg, pos_[p.a], pos_[p.b]);
    }
    return out;
  }

  void note_overlap(int kept, int other, const Vec2& a, const Vec2& b) {
    if (assignment(kept) == assignment(other)) return;
    const auto k = std::make_pair(in_.segments[kept].source, in_.segments[other].source);
    if (!overlaps_.insert(k).second) return;
    warnings_.push_back(source(kept) + " (" + assignment_name(assignment(kept)) + ") and " + source(other) + " (" +
                        assignment_name(assignment(other)) + ") overlap from " + show(a) + " to " + show(b) + ": the " +
                        assignment_name(assignment(kept)) +
                        " is kept (Origami Simulator's order: "
                        "boundary, mountain, valley, cut, facet, undriven)");
  }

  // ---- 3. the exact arrangement ------------------------------------------------------------

  void insert(Arrangement& arr, const std::vector<Piece>& pieces) const {
    std::vector<Traits::Curve_2> curves;
    curves.reserve(pieces.size());
    for (const auto& p : pieces)
      curves.emplace_back(
          K::Segment_2(K::Point_2(pos_[p.a].x(), pos_[p.a].y()), K::Point_2(pos_[p.b].x(), pos_[p.b].y())), p.seg);
    CGAL::insert(arr, curves.begin(), curves.end());
  }

  static Vec2 point(Arrangement::Vertex_const_handle v) {
    return {CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y())};
  }
  // The line an arrangement edge belongs to: the highest-priority one of those overlapping there.
  static int winner(Arrangement::Halfedge_const_handle e) {
    const auto& d = e->curve().data();
    return *std::min_element(d.begin(), d.end());
  }

  // Crossings closer than the tolerance to another vertex: merge and redo the arrangement.
  bool merge_arrangement_vertices(const Arrangement& arr, std::vector<Piece>* pieces) {
    std::map<Arrangement::Vertex_const_handle, int> id;
    std::vector<Vec2> pts;
    PointGrid grid(tol_);
    bool merged = false;
    for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
      const Vec2 p = point(v);
      const int near = tol_ > 0 ? grid.find(pts, p) : -1;
      if (near >= 0) {
        id[v] = near;
        merged = true;
        continue;
      }
      id[v] = static_cast<int>(pts.size());
      pts.push_back(p);
      grid.insert(p, id[v]);
    }
    if (!merged) return false;
    // Positions of the new vertex set; input vertices keep their index (and curve flag).
    std::map<std::pair<double, double>, int> input;
    for (size_t v = 0; v < pos_.size(); ++v)
      input.emplace(std::make_pair(pos_[v].x(), pos_[v].y()), static_cast<int>(v));
    std::vector<int> vertex_of(pts.size());
    for (size_t k = 0; k < pts.size(); ++k) {
      auto it = input.find({pts[k].x(), pts[k].y()});
      if (it != input.end()) {
        vertex_of[k] = it->second;
        continue;
      }
      vertex_of[k] = static_cast<int>(pos_.size());
      pos_.push_back(pts[k]);
      curve_.push_back(false);
    }
    std::vector<Piece> out;
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e)
      out.push_back(Piece{vertex_of[id[e->source()]], vertex_of[id[e->target()]], winner(e)});
    *pieces = unique_pieces(out, false);
    merged_ += static_cast<int>(arr.number_of_vertices() - pts.size());
    return true;
  }

  // ---- 4. dangling lines, the paper, the faces ----------------------------------------------

  void classify(Arrangement& arr) {
    note_conflicts(arr);
    check_open_boundary(arr);
    // Inside the paper or not, by crossing boundary lines from the unbounded face.
    std::map<Arrangement::Face_const_handle, int> inside;
    std::vector<Arrangement::Face_const_handle> queue{arr.unbounded_face()};
    inside[arr.unbounded_face()] = 0;
    while (!queue.empty()) {
      const auto f = queue.back();
      queue.pop_back();
      auto visit = [&](Arrangement::Ccb_halfedge_const_circulator c) {
        auto cur = c;
        do {
          const auto g = cur->twin()->face();
          const int want = inside[f] ^ (assignment(winner(cur)) == 'B' ? 1 : 0);
          auto ins = inside.emplace(g, want);
          if (ins.second)
            queue.push_back(g);
          else if (ins.first->second != want)
            fail("the boundary is inconsistent near " + show(point(cur->source())) + ": " + source(winner(cur)) +
                 " has paper on both sides or on neither (a boundary line must separate the paper from the "
                 "outside or from a hole)");
        } while (++cur != c);
      };
      if (!f->is_unbounded()) visit(f->outer_ccb());
      for (auto h = f->holes_begin(); h != f->holes_end(); ++h) visit(*h);
    }
    drop_dangling(arr, inside);
    std::map<Arrangement::Vertex_const_handle, int> id;
    auto vid = [&](Arrangement::Vertex_const_handle v) {
      auto it = id.find(v);
      if (it != id.end()) return it->second;
      const int k = static_cast<int>(out_pos_.size());
      out_pos_.push_back(point(v));
      id.emplace(v, k);
      return k;
    };
    std::map<int, std::pair<int, Vec2>> outside;  // source -> count, a point
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
      const int seg = winner(e);
      if (inside.at(e->face()) || inside.at(e->twin()->face())) {
        const int a = vid(e->source()), b = vid(e->target());
        const auto& s = in_.segments[seg];
        edges_[key(a, b)] = SheetEdge{a, b, s.assignment, s.fold_angle_deg};
        continue;
      }
      auto& o = outside[in_.segments[seg].source];
      if (o.first++ == 0) o.second = point(e->source());
    }
    for (const auto& [k, o] : outside) {
      dropped_ += o.first;
      warnings_.push_back(in_.sources[k] + ": " + std::to_string(o.first) + " piece(s) outside the paper (near " +
                          show(o.second) + ") dropped: the boundary does not enclose them");
    }
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
      if (!inside.at(f)) continue;
      if (f->holes_begin() != f->holes_end()) {
        const auto h = *f->holes_begin();
        fail("the face around " + show(point(f->outer_ccb()->source())) + " has a hole (the lines through " +
             show(point(h->source())) + ", " + source(winner(h)) +
             "): a panel must be a simple polygon; connect the hole to the outline with at least two creases or "
             "facet lines (yellow)");
      }
      std::vector<int> face;
      auto c = f->outer_ccb(), cur = c;
      do face.push_back(vid(cur->source()));
      while (++cur != c);
      if (std::set<int>(face.begin(), face.end()).size() != face.size())
        fail("the face around " + show(point(c->source())) + " touches itself at a vertex (" + source(winner(c)) +
             "): a panel must be a simple polygon");
      faces_.push_back(face);
    }
    if (faces_.empty()) fail("no face: the boundary lines enclose no paper");
  }

  // Overlaps of lines of different kinds that the arrangement found (collinear, partly).
  void note_conflicts(const Arrangement& arr) {
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
      const int w = winner(e);
      for (int s : e->curve().data())
        if (s != w) note_overlap(w, s, point(e->source()), point(e->target()));
    }
  }

  static bool dangling(Arrangement::Halfedge_const_handle e) { return e->face() == e->twin()->face(); }
  static Vec2 free_end(Arrangement::Halfedge_const_handle e) {
    return point(e->source()->degree() == 1 ? e->source() : e->target());
  }

  // A boundary line with the same face on both sides: the outline is open.
  void check_open_boundary(const Arrangement& arr) const {
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e)
      if (dangling(e) && assignment(winner(e)) == 'B')
        fail("the boundary is open: " + source(winner(e)) + " ends at " + show(free_end(e)) +
             " without closing (the black outline must be closed; a line end within the merge tolerance of "
             "another line joins it)");
  }

  // A crease with the same face on both sides ends inside a face (or is a bridge into a hole):
  // it cannot fold there, so it is dropped with a warning.
  void drop_dangling(Arrangement& arr, const std::map<Arrangement::Face_const_handle, int>& inside) {
    std::map<std::pair<int, int>, std::pair<int, Vec2>> dropped;  // (source, inside) -> count, a free end
    std::vector<Arrangement::Halfedge_handle> drop;
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
      if (!dangling(e)) continue;
      auto& d = dropped[{in_.segments[winner(e)].source, inside.at(e->face())}];
      if (d.first++ == 0) d.second = free_end(e);
      drop.push_back(e);
    }
    for (auto& h : drop) arr.remove_edge(h);
    for (const auto& [k, d] : dropped) {
      dropped_ += d.first;
      warnings_.push_back(in_.sources[k.first] + ": " + std::to_string(d.first) + " piece(s) dropped: " +
                          (k.second ? "the line ends inside a face (near " + show(d.second) +
                                          "), where it cannot fold; a crease must run from the boundary or a "
                                          "crease to the boundary or a crease"
                                    : "outside the paper (near " + show(d.second) + ")"));
    }
  }

  // ---- 5. Origami Simulator's redundant vertices -------------------------------------------

  // A vertex joining exactly two edges of the same kind and fold angle that continue each other
  // (|cos + 1| < 0.01, removeRedundantVertices) is removed, unless a flattened curve put it
  // there (Origami Simulator reads no curves; removing their points would break the curve
  // tolerance) or removing it would leave a face with two vertices or repeat an edge.
  void straighten() {
    std::vector<std::vector<int>> nbrs(out_pos_.size());
    for (const auto& kv : edges_) {
      nbrs[kv.first.first].push_back(kv.first.second);
      nbrs[kv.first.second].push_back(kv.first.first);
    }
    std::map<std::pair<double, double>, bool> curve_at;
    for (size_t v = 0; v < pos_.size(); ++v) curve_at[{pos_[v].x(), pos_[v].y()}] = curve_[v];
    std::vector<std::vector<int>> faces_of(out_pos_.size());
    for (size_t f = 0; f < faces_.size(); ++f)
      for (int v : faces_[f]) faces_of[v].push_back(static_cast<int>(f));
    for (int v = 0; v < static_cast<int>(out_pos_.size()); ++v) {
      if (nbrs[v].size() != 2) continue;
      const int a = nbrs[v][0], b = nbrs[v][1];
      auto c = curve_at.find({out_pos_[v].x(), out_pos_[v].y()});
      if (c != curve_at.end() && c->second) continue;
      const SheetEdge &ea = edges_.at(key(a, v)), &eb = edges_.at(key(v, b));
      if (ea.assignment != eb.assignment) continue;
      if (!(ea.fold_angle_deg == eb.fold_angle_deg || (std::isnan(ea.fold_angle_deg) && std::isnan(eb.fold_angle_deg))))
        continue;
      const Vec2 u = out_pos_[a] - out_pos_[v], w = out_pos_[b] - out_pos_[v];
      if (!(std::abs(u.dot(w) / (u.norm() * w.norm()) + 1) < 0.01)) continue;
      if (edges_.count(key(a, b))) continue;
      bool ok = true;
      for (int f : faces_of[v]) ok = ok && faces_[f].size() > 3;
      if (!ok) continue;
      for (int f : faces_of[v]) faces_[f].erase(std::find(faces_[f].begin(), faces_[f].end(), v));
      SheetEdge merged = ea;
      merged.a = a;
      merged.b = b;
      edges_.erase(key(a, v));
      edges_.erase(key(v, b));
      edges_[key(a, b)] = merged;
      std::replace(nbrs[a].begin(), nbrs[a].end(), v, b);
      std::replace(nbrs[b].begin(), nbrs[b].end(), v, a);
      nbrs[v].clear();
      ++straightened_;
    }
  }

  // ---- 6. numbering: vertices by rows (descending y, then x), faces by their first vertex ----

  CreaseGraph output() const {
    std::vector<int> used;
    std::vector<bool> in_face(out_pos_.size(), false);
    for (const auto& f : faces_)
      for (int v : f) in_face[v] = true;
    for (int v = 0; v < static_cast<int>(out_pos_.size()); ++v)
      if (in_face[v]) used.push_back(v);
    std::stable_sort(used.begin(), used.end(), [&](int p, int q) {
      const Vec2 &a = out_pos_[p], &b = out_pos_[q];
      return a.y() != b.y() ? a.y() > b.y() : a.x() < b.x();
    });
    std::vector<int> renum(out_pos_.size(), -1);
    CreaseGraph g;
    for (int v : used) {
      renum[v] = static_cast<int>(g.vertices.size());
      g.vertices.push_back(out_pos_[v]);
    }
    for (auto f : faces_) {
      for (int& v : f) v = renum[v];
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
      g.faces.push_back(f);
    }
    std::sort(g.faces.begin(), g.faces.end());
    for (const auto& kv : edges_) {
      SheetEdge e = kv.second;
      e.a = renum[kv.first.first];
      e.b = renum[kv.first.second];
      if (e.a < 0 || e.b < 0) continue;
      if (e.a > e.b) std::swap(e.a, e.b);
      g.edges.push_back(e);
    }
    std::sort(g.edges.begin(), g.edges.end(), [](const SheetEdge& p, const SheetEdge& q) {
      return std::make_pair(p.a, p.b) < std::make_pair(q.a, q.b);
    });
    g.merged_vertices = merged_;
    std::set<std::pair<double, double>> drawn;
    for (int v = 0; v < num_drawn_; ++v) drawn.insert({pos_[v].x(), pos_[v].y()});
    for (const auto& p : g.vertices) g.crossings += drawn.count({p.x(), p.y()}) ? 0 : 1;
    g.joined_ends = joined_;
    g.straightened = straightened_;
    g.dropped_segments = dropped_;
    g.warnings = warnings_;
    return g;
  }

  const CreaseGraphInput& in_;
  double tol_;
  std::vector<Vec2> pos_;    // vertices of the drawn lines (after merging; crossings appended)
  std::vector<bool> curve_;  // per vertex: only points on curves merged here
  std::vector<Piece> pieces_;
  std::vector<Vec2> out_pos_;  // arrangement vertices, in order of first use
  std::map<Key, SheetEdge> edges_;
  std::vector<std::vector<int>> faces_;
  std::set<std::pair<int, int>> overlaps_;
  std::vector<std::string> warnings_;
  int num_drawn_ = 0;  // pos_[0, num_drawn_): drawn end points (after merging)
  int merged_ = 0, joined_ = 0, straightened_ = 0, dropped_ = 0;
};

}  // namespace

CreaseGraph build_crease_graph(const CreaseGraphInput& in) { return GraphBuilder(in).build(); }

}  // namespace oristudio::patterns
