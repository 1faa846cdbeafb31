// Tests of oristudio::triangulate and pattern_families (core/src/model/triangulate.cpp):
//  * the Miura 5 x 5 sheet (nodes from MERLIN's own run) gives MERLIN's bars and hinges one to
//    one as sets: bars as unordered node pairs with L0 (1e-9), hinges as axis pair + wing pair
//    with theta0 within 1e-9 (after accounting for the orientation MERLIN lists them in);
//  * N5B8 on the unit cell (counts, centres, flat bends);
//  * non-convex polygons split along admissible diagonals only;
//  * FOLD assignments and fold angles, and the sign convention valley < pi;
//  * degenerate faces rejected with the face index in the message.
#include <catch2/catch.hpp>

#include "support/reference_csv.h"

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/elements.h"
#include "model/model_builder.h"

#ifndef ORISTUDIO_REFERENCE_DIR
#error "ORISTUDIO_REFERENCE_DIR must point at shared/reference"
#endif

using oristudio::PanelScheme;
using oristudio::Pattern;
using oristudio::Triangulation;

namespace {

using Vec3 = Eigen::Vector3d;

using oristudio::test::read_csv;

// Faces of MERLIN's ConfigMiura grid, [n1, n2, n2+1, n1+1] (bar-and-hinge.md), 0-based.
std::vector<std::vector<int>> miura_faces(int numx, int numy) {
  std::vector<std::vector<int>> faces;
  for (int i = 1; i <= numx; ++i)
    for (int j = 0; j < numy; ++j) {
      const int n1 = (i - 1) * (numy + 1) + j, n2 = i * (numy + 1) + j;
      faces.push_back({n1, n2, n2 + 1, n1 + 1});
    }
  return faces;
}

// A Miura grid of numx x numy panels read from a reference file (1-based node id, x, y, z
// columns), no edge list (all 'U').
Pattern miura_from_reference(const std::string& file, int numx, int numy) {
  const auto rows = read_csv(file);
  const int n = (numx + 1) * (numy + 1);
  REQUIRE(rows.size() == static_cast<size_t>(n));
  Pattern p;
  p.dim = 3;
  p.nodes.resize(n, 3);
  for (const auto& r : rows) p.nodes.row(static_cast<int>(r[0]) - 1) << r[1], r[2], r[3];
  p.faces = miura_faces(numx, numy);
  return p;
}

// The initial geometry of MERLIN's 5 x 5 run (x0, y0, z0 columns).
Pattern miura5x5_from_reference() { return miura_from_reference("m1_miura5x5_bistable_final_nodes.csv", 10, 10); }

Pattern unit_cell_from_reference() { return miura_from_reference("unitcell_geometry.csv", 2, 2); }

Vec3 node(const Eigen::MatrixXd& X, int n) { return X.row(n).transpose(); }

double hinge_angle(const Eigen::MatrixXd& X, int j, int k, int i, int l) {
  return oristudio::dihedral_angle(node(X, j), node(X, k), node(X, i), node(X, l), nullptr, nullptr);
}

std::pair<int, int> upair(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "<no exception>";
}

// Twice the signed area of a planar polygon (shoelace), xy components.
double area2_xy(const std::vector<Eigen::Vector2d>& q) {
  double s = 0;
  for (size_t v = 0; v < q.size(); ++v) {
    const auto& a = q[v];
    const auto& b = q[(v + 1) % q.size()];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return s;
}

bool point_in_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& q) {
  bool inside = false;
  for (size_t v = 0, w = q.size() - 1; v < q.size(); w = v++) {
    if ((q[v].y() > p.y()) != (q[w].y() > p.y()) &&
        p.x() < (q[w].x() - q[v].x()) * (p.y() - q[v].y()) / (q[w].y() - q[v].y()) + q[v].x())
      inside = !inside;
  }
  return inside;
}

// Proper crossing of open segments (touching at endpoints excluded).
bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  auto o = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
  };
  return o(a, b, c) * o(a, b, d) < 0 && o(c, d, a) * o(c, d, b) < 0;
}

// Triangulates one planar polygon (xy coordinates, placed in 3D by the rigid motion R, t) and
// checks every property an admissible split must have. Returns the diagonals used.
std::set<std::pair<int, int>> check_polygon_split(const std::vector<Eigen::Vector2d>& q, const Eigen::Matrix3d& R,
                                                  const Vec3& t) {
  const int n = static_cast<int>(q.size());
  Pattern p;
  p.dim = 3;
  p.nodes.resize(n, 3);
  std::vector<int> face(n);
  for (int v = 0; v < n; ++v) {
    p.nodes.row(v) = (R * Vec3(q[v].x(), q[v].y(), 0) + t).transpose();
    face[v] = v;
  }
  p.faces = {face};
  const Triangulation tr = oristudio::triangulate(p, PanelScheme::N4B5);
  REQUIRE(static_cast<int>(tr.triangles.size()) == n - 2);
  const Vec3 normal = R * Vec3::UnitZ();
  double area_sum = 0;
  for (const auto& tri : tr.triangles) {
    const Vec3 a = node(tr.nodes, tri[0]), b = node(tr.nodes, tri[1]), c = node(tr.nodes, tri[2]);
    const double signed_area2 = (b - a).cross(c - a).dot(normal);
    CHECK(signed_area2 > 1e-9);  // positive area, with the face's orientation
    area_sum += signed_area2;
  }
  CHECK(area_sum == Approx(area2_xy(q)).epsilon(1e-12));
  // Bars: the n edges plus n - 3 diagonals; each diagonal inside the polygon.
  REQUIRE(static_cast<int>(tr.bars.size()) == 2 * n - 3);
  std::set<std::pair<int, int>> diagonals;
  for (const auto& b : tr.bars) {
    const bool is_edge = std::abs(b.a - b.b) == 1 || std::abs(b.a - b.b) == n - 1;
    if (is_edge) continue;
    diagonals.insert(upair(b.a, b.b));
    const Eigen::Vector2d mid = 0.5 * (q[b.a] + q[b.b]);
    INFO("diagonal " << b.a << "-" << b.b);
    CHECK(point_in_polygon(mid, q));
    for (int v = 0; v < n; ++v) CHECK_FALSE(segments_cross(q[b.a], q[b.b], q[v], q[(v + 1) % n]));
  }
  CHECK(static_cast<int>(diagonals.size()) == n - 3);
  // One bending hinge per diagonal, flat.
  REQUIRE(static_cast<int>(tr.hinges.size()) == n - 3);
  for (const auto& h : tr.hinges) {
    CHECK(h.family == "bend");
    CHECK(hinge_angle(tr.nodes, h.j, h.k, h.i, h.l) == Approx(M_PI).margin(1e-12));
  }
  return diagonals;
}

}  // namespace

TEST_CASE("N4B5 Miura 5x5 reproduces MERLIN's bars one to one", "[triangulate]") {
  const Pattern p = miura5x5_from_reference();
  const Triangulation tr = oristudio::triangulate(p, PanelScheme::N4B5);
  CHECK(tr.nodes.rows() == 121);
  CHECK(tr.triangles.size() == 200);

  const auto ref = read_csv("m1_miura5x5_topology_bars.csv");
  REQUIRE(ref.size() == 320);
  std::map<std::pair<int, int>, double> merlin;
  for (const auto& r : ref) REQUIRE(merlin.emplace(upair(int(r[1]) - 1, int(r[2]) - 1), r[3]).second);

  REQUIRE(tr.bars.size() == 320);
  std::set<std::pair<int, int>> ours;
  for (const auto& b : tr.bars) {
    CHECK(b.family == "bar");
    const auto key = upair(b.a, b.b);
    INFO("bar " << b.a << "-" << b.b);
    REQUIRE(ours.insert(key).second);  // no duplicates
    auto it = merlin.find(key);
    REQUIRE(it != merlin.end());
    const double L0 = (node(tr.nodes, b.a) - node(tr.nodes, b.b)).norm();
    CHECK(std::abs(L0 - it->second) <= 1e-9 * it->second);
  }
  CHECK(ours.size() == merlin.size());
}

TEST_CASE("N4B5 Miura 5x5 reproduces MERLIN's hinges one to one", "[triangulate]") {
  const Pattern p = miura5x5_from_reference();
  const Triangulation tr = oristudio::triangulate(p, PanelScheme::N4B5);
  const auto ref = read_csv("m1_miura5x5_topology_hinges.csv");
  REQUIRE(ref.size() == 280);

  struct Ref {
    int j, k, i, l;
    double theta0;
    int type;
  };
  std::map<std::pair<std::pair<int, int>, std::pair<int, int>>, Ref> merlin;
  for (const auto& r : ref) {
    const Ref h{int(r[1]) - 1, int(r[2]) - 1, int(r[3]) - 1, int(r[4]) - 1, r[5], int(r[6])};
    REQUIRE(merlin.emplace(std::make_pair(upair(h.j, h.k), upair(h.i, h.l)), h).second);
    // MERLIN's theta0 is the angle of its own node order under dihedral_angle's convention.
    INFO("MERLIN hinge " << r[0]);
    CHECK(std::abs(hinge_angle(tr.nodes, h.j, h.k, h.i, h.l) - h.theta0) <= 1e-9);
  }

  REQUIRE(tr.hinges.size() == 280);
  int folds = 0, bends = 0, reversed = 0;
  std::set<std::pair<std::pair<int, int>, std::pair<int, int>>> seen;
  for (const auto& h : tr.hinges) {
    const auto key = std::make_pair(upair(h.j, h.k), upair(h.i, h.l));
    INFO("hinge [" << h.j << " " << h.k << " " << h.i << " " << h.l << "] " << h.family);
    REQUIRE(seen.insert(key).second);
    auto it = merlin.find(key);
    REQUIRE(it != merlin.end());
    const Ref& m = it->second;
    CHECK(h.family == (m.type == 2 ? "fold" : "bend"));
    CHECK(std::isnan(h.rest_angle));  // no fold angles given: from geometry
    (h.family == "fold" ? folds : bends)++;
    // Our orientation (triangulate.cpp): triangles (j, k, i) and (j, l, k) counter-clockwise
    // like the faces, whose normals point to +z in this sheet.
    const Vec3 xj = node(tr.nodes, h.j), xk = node(tr.nodes, h.k);
    CHECK((xk - xj).cross(node(tr.nodes, h.i) - xj).z() > 0);
    CHECK((node(tr.nodes, h.l) - xj).cross(xk - xj).z() > 0);
    // Reversing the axis or swapping the wings (one, not both) reverses the orientation:
    // the same fold then reads 2pi - theta.
    const bool same_orientation = (h.j == m.j) == (h.i == m.i);
    if (!same_orientation) ++reversed;
    const double expected = same_orientation ? m.theta0 : 2 * M_PI - m.theta0;
    CHECK(std::abs(hinge_angle(tr.nodes, h.j, h.k, h.i, h.l) - expected) <= 1e-9);
  }
  CHECK(folds == 180);
  CHECK(bends == 100);
  // MERLIN sorts fold-hinge node ids, so part of its list runs against the faces' orientation.
  CHECK(reversed > 0);
}

TEST_CASE("hinge orientation follows the faces: valley < pi, fold angle sign as FOLD", "[triangulate]") {
  // Two triangles sharing edge 0-1 (along x), face normals +z when flat. Lifting node 3 by
  // rho about the x axis towards +z folds the pair as a valley seen from +z.
  for (double rho_deg : {-150.0, -30.0, 0.0, 10.0, 90.0, 170.0}) {
    const double rho = rho_deg * M_PI / 180;
    Pattern p;
    p.dim = 3;
    p.nodes.resize(4, 3);
    p.nodes << 0, 0, 0, 2, 0, 0, 0.5, 1, 0, 1.2, -std::cos(rho), std::sin(rho);
    p.faces = {{0, 1, 2}, {1, 0, 3}};
    oristudio::EdgeSpec e;
    e.a = 1;
    e.b = 0;
    e.assignment = rho_deg >= 0 ? 'V' : 'M';
    e.fold_angle_deg = rho_deg;
    p.edges = {e};
    const Triangulation tr = oristudio::triangulate(p, PanelScheme::N4B5);
    REQUIRE(tr.hinges.size() == 1);
    const auto& h = tr.hinges[0];
    INFO("rho = " << rho_deg);
    CHECK(h.family == "fold");
    const double th = hinge_angle(tr.nodes, h.j, h.k, h.i, h.l);
    CHECK(th == Approx(M_PI - rho).margin(1e-12));
    CHECK(h.rest_angle == Approx(M_PI - rho).margin(1e-12));
    if (rho_deg > 0) CHECK(th < M_PI);
    if (rho_deg < 0) CHECK(th > M_PI);
  }
}

TEST_CASE("edge assignments select fold, bend or no hinge", "[triangulate]") {
  Pattern p = unit_cell_from_reference();
  auto set_edge = [&p](int a, int b, char asg, double fold_deg) {
    oristudio::EdgeSpec e;
    e.a = a;
    e.b = b;
    e.assignment = asg;
    e.fold_angle_deg = fold_deg;
    p.edges.push_back(e);
  };
  set_edge(1, 4, 'M', -60);  // fold with a target angle
  set_edge(4, 3, 'F', NAN);  // flat crease: bending hinge
  set_edge(4, 5, 'B', NAN);  // declared cut: bar, no hinge
  set_edge(0, 1, 'B', NAN);  // a real boundary edge
  // 4-7 not listed: unassigned, a fold.
  const Triangulation tr = oristudio::triangulate(p, PanelScheme::N4B5);
  std::map<std::pair<int, int>, oristudio::HingeSpec> by_axis;
  for (const auto& h : tr.hinges) by_axis[upair(h.j, h.k)] = h;
  REQUIRE(by_axis.count({1, 4}));
  CHECK(by_axis[{1, 4}].family == "fold");
  CHECK(by_axis[{1, 4}].rest_angle == Approx(M_PI + M_PI / 3).margin(1e-12));
  REQUIRE(by_axis.count({3, 4}));
  CHECK(by_axis[{3, 4}].family == "bend");
  CHECK(by_axis.count({4, 5}) == 0);
  REQUIRE(by_axis.count({4, 7}));
  CHECK(by_axis[{4, 7}].family == "fold");
  CHECK(std::isnan(by_axis[{4, 7}].rest_angle));
  CHECK(tr.bars.size() == 16);       // every edge and diagonal is still a bar
  CHECK(tr.hinges.size() == 3 + 4);  // 3 crease hinges + 4 panel diagonals

  // Unknown letters and bad node ids in the edge list are rejected, naming the edge.
  Pattern bad = unit_cell_from_reference();
  oristudio::EdgeSpec e;
  e.a = 1;
  e.b = 4;
  e.assignment = 'X';
  bad.edges = {e};
  CHECK_THAT(message_of([&] { oristudio::triangulate(bad, PanelScheme::N4B5); }), Catch::Contains("edge 0"));
  bad.edges[0].assignment = 'M';
  bad.edges[0].b = 40;
  CHECK_THAT(message_of([&] { oristudio::triangulate(bad, PanelScheme::N4B5); }), Catch::Contains("edge 0"));
}

// The bars of the N4B5 triangulation of the one quad 0-1-2-3 on p's nodes, as node pairs.
static std::set<std::pair<int, int>> quad_bars(Pattern& p) {
  p.faces = {{0, 1, 2, 3}};
  const Triangulation tr = oristudio::triangulate(p, PanelScheme::N4B5);
  std::set<std::pair<int, int>> bars;
  for (const auto& b : tr.bars) bars.insert(upair(b.a, b.b));
  return bars;
}

TEST_CASE("N4B5 quads use the shorter diagonal, ties p1-p3", "[triangulate]") {
  Pattern p;
  p.dim = 3;
  p.nodes.resize(4, 3);
  SECTION("square: tie, diagonal 0-2") {
    // Rotated so the two diagonal lengths are computed from different rounded numbers.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const std::vector<Vec3> sq = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (int v = 0; v < 4; ++v) p.nodes.row(v) = (R * sq[v] + Vec3(0.3, -2, 5)).transpose();
    const auto bars = quad_bars(p);
    CHECK(bars.count({0, 2}) == 1);
    CHECK(bars.count({1, 3}) == 0);
  }
  SECTION("rhombus: the short diagonal 1-3") {
    p.nodes << 0, 0, 0, 2, 0, 0, 3, 1, 0, 1, 1, 0;
    const auto bars = quad_bars(p);
    CHECK(bars.count({1, 3}) == 1);
    CHECK(bars.count({0, 2}) == 0);
  }
  SECTION("non-convex quad: the only admissible diagonal, even though longer") {
    // Polygon 0 (0,0), 1 (3,0), 2 (0.6,1.6), 3 (1,0.5): vertex 3 is reflex, and the shorter
    // diagonal 0-2 (1.71 vs 2.06) leaves vertex 0 outside its interior wedge.
    p.nodes << 0, 0, 0, 3, 0, 0, 0.6, 1.6, 0, 1, 0.5, 0;
    const auto bars = quad_bars(p);
    CHECK(bars.count({1, 3}) == 1);
    CHECK(bars.count({0, 2}) == 0);
  }
}

TEST_CASE("non-convex polygons are split along admissible diagonals only", "[triangulate]") {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Vec3(0.3, -1, 0.4).normalized()).toRotationMatrix();
  SECTION("pentagon with a deep notch") {
    // Shortest candidate 2-4 (top, length 4) and 1-4 cross outside; only fans from 3 work.
    const std::vector<Eigen::Vector2d> q = {{0, 0}, {4, 0}, {4, 3}, {2, 0.5}, {0, 3}};
    for (const auto* Rm : {&I, &R}) {
      const auto d = check_polygon_split(q, *Rm, Vec3(1, 2, 3));
      CHECK(d.count({2, 4}) == 0);
      CHECK(d == std::set<std::pair<int, int>>{{0, 3}, {1, 3}});
    }
  }
  SECTION("L-shaped hexagon") {
    const std::vector<Eigen::Vector2d> q = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    for (const auto* Rm : {&I, &R}) {
      const auto d = check_polygon_split(q, *Rm, Vec3(-1, 0, 2));
      CHECK(d.count({2, 4}) == 0);  // through the missing square
    }
  }
  SECTION("U-shaped octagon: the globally shortest diagonal closes the U, outside") {
    const std::vector<Eigen::Vector2d> q = {{0, 0}, {5, 0}, {5, 4}, {3, 4}, {3, 1}, {2, 1}, {2, 4}, {0, 4}};
    for (const auto* Rm : {&I, &R}) {
      const auto d = check_polygon_split(q, *Rm, Vec3(0, 0, 0));
      CHECK(d.count({3, 6}) == 0);
    }
  }
  SECTION("convex hexagon with a vertex on a straight edge: no sliver triangles") {
    const std::vector<Eigen::Vector2d> q = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 1}};
    check_polygon_split(q, R, Vec3(0.5, 0.5, 0.5));
  }
}

TEST_CASE("N5B8 unit cell: centre nodes, spokes and bending hinges", "[triangulate]") {
  const Pattern p = unit_cell_from_reference();
  const Triangulation t4 = oristudio::triangulate(p, PanelScheme::N4B5);
  const Triangulation t8 = oristudio::triangulate(p, PanelScheme::N5B8);
  CHECK(t4.nodes.rows() == 9);
  CHECK(t4.bars.size() == 16);   // MERLIN2 N4B5: 12 edges + 4 diagonals
  CHECK(t4.hinges.size() == 8);  // 4 folds + 4 bends
  CHECK(t4.triangles.size() == 8);

  REQUIRE(t8.nodes.rows() == 9 + 4);
  CHECK(t8.bars.size() == 12 + 16);  // 12 edges + 4 spokes per panel
  CHECK(t8.triangles.size() == 16);
  int folds = 0, bends = 0;
  for (const auto& h : t8.hinges) (h.family == "fold" ? folds : bends)++;
  CHECK(folds == 4);
  CHECK(bends == 16);
  // Original nodes unchanged and first; the centre of a parallelogram is its vertex mean.
  CHECK((t8.nodes.topRows(9) - p.nodes).cwiseAbs().maxCoeff() == 0.0);
  for (size_t f = 0; f < p.faces.size(); ++f) {
    Vec3 mean = Vec3::Zero();
    for (int v : p.faces[f]) mean += node(p.nodes, v) / 4;
    CHECK((node(t8.nodes, 9 + static_cast<int>(f)) - mean).norm() <= 1e-12);
  }
  // Spoke hinges of planar panels are flat; fold hinges agree with N4B5's.
  std::map<std::pair<int, int>, double> fold4;
  for (const auto& h : t4.hinges)
    if (h.family == "fold") fold4[upair(h.j, h.k)] = hinge_angle(t4.nodes, h.j, h.k, h.i, h.l);
  for (const auto& h : t8.hinges) {
    const double th = hinge_angle(t8.nodes, h.j, h.k, h.i, h.l);
    if (h.family == "bend") {
      CHECK(th == Approx(M_PI).margin(1e-12));
      CHECK((h.j >= 9) != (h.k >= 9));  // a spoke: one end is a centre
    } else {
      REQUIRE(fold4.count(upair(h.j, h.k)));
      CHECK(th == Approx(fold4[upair(h.j, h.k)]).margin(1e-12));
    }
  }
  // Triangles keep the face orientation (normals up, z component > 0 for this cell).
  for (const auto& t : t8.triangles) {
    const Vec3 a = node(t8.nodes, t[0]), b = node(t8.nodes, t[1]), c = node(t8.nodes, t[2]);
    CHECK((b - a).cross(c - a).z() > 0);
  }
}

TEST_CASE("N5B8 falls back to N4B5 for non-quads and non-convex quads", "[triangulate]") {
  Pattern p;
  p.dim = 3;
  p.nodes.resize(7, 3);
  p.nodes << 0, 0, 0, 3, 0, 0, 0.6, 1.6, 0, 1, 0.5, 0, 4, 1, 0, 4, 3, 0, 2, 2, 0;
  p.faces = {{0, 1, 2, 3}, {1, 4, 5, 6}};  // a non-convex quad; and a convex one
  const Triangulation tr = oristudio::triangulate(p, PanelScheme::N5B8);
  CHECK(tr.nodes.rows() == 8);  // one centre only
  CHECK(tr.triangles.size() == 2 + 4);
  Pattern tri;
  tri.dim = 3;
  tri.nodes.resize(3, 3);
  tri.nodes << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  tri.faces = {{0, 1, 2}};
  const Triangulation t3 = oristudio::triangulate(tri, PanelScheme::N5B8);
  CHECK(t3.nodes.rows() == 3);
  CHECK(t3.bars.size() == 3);
  CHECK(t3.hinges.empty());
}

TEST_CASE("degenerate faces are rejected naming the face", "[triangulate]") {
  Pattern p = unit_cell_from_reference();
  const std::vector<std::pair<std::string, std::vector<int>>> bad = {
      {"repeated vertex", {0, 3, 3, 1}}, {"two vertices", {0, 3}},
      {"zero area", {0, 1, 2}},  // collinear after `flat` below
      {"out of range", {0, 3, 99}},      {"negative id", {0, -1, 4}},
  };
  // Make 0, 1, 2 truly collinear for the zero-area case.
  Pattern flat = p;
  flat.nodes.row(1) = 0.5 * (p.nodes.row(0) + p.nodes.row(2));
  for (const auto& b : bad) {
    Pattern q = b.first == "zero area" ? flat : p;
    q.faces.insert(q.faces.begin() + 2, b.second);  // becomes face 2
    INFO(b.first);
    const std::string msg = message_of([&] { oristudio::triangulate(q, PanelScheme::N4B5); });
    CHECK_THAT(msg, Catch::Contains("face 2"));
    CHECK_THAT(msg, !Catch::Contains("no exception"));
  }
  // A self-intersecting (bow-tie) quad has no admissible diagonal.
  Pattern bow;
  bow.dim = 3;
  bow.nodes.resize(4, 3);
  bow.nodes << 0, 0, 0, 1, 1, 0, 1, 0, 0.0, 0, 1.2, 0;
  bow.faces = {{0, 1, 2, 3}};
  CHECK_THAT(message_of([&] { oristudio::triangulate(bow, PanelScheme::N4B5); }), Catch::Contains("face 0"));
  // Three faces on one edge.
  Pattern fan;
  fan.dim = 3;
  fan.nodes.resize(5, 3);
  fan.nodes << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  fan.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  CHECK_THAT(message_of([&] { oristudio::triangulate(fan, PanelScheme::N4B5); }), Catch::Contains("non-manifold"));
}

TEST_CASE("pattern_families", "[triangulate]") {
  Pattern p = unit_cell_from_reference();
  CHECK(oristudio::pattern_families(p) == std::vector<std::string>{"bar", "fold", "bend"});
  p.families = {"bar", "fold"};
  CHECK(oristudio::pattern_families(p) == std::vector<std::string>{"bar", "fold"});
  Pattern truss;
  truss.dim = 2;
  truss.nodes.resize(3, 2);
  truss.bars = {{0, 1, "bar"}, {1, 2, "bar"}, {0, 2, "tie"}};
  oristudio::PlanarSpringSpec s;
  s.a = 0;
  s.b = 1;
  s.c = 2;
  truss.springs = {s};
  CHECK(oristudio::pattern_families(truss) == std::vector<std::string>{"bar", "tie", "spring"});
}

TEST_CASE("pattern_families: all-triangle panels have no bend family, and N5B8 changes nothing there",
          "[triangulate][families]") {
  // A unit square of two triangles with a crease on the diagonal 0-2.
  Pattern p;
  p.dim = 3;
  p.nodes.resize(4, 3);
  p.nodes << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  p.faces = {{0, 1, 2}, {0, 2, 3}};
  auto families_made = [](const Pattern& q) {
    std::set<std::string> f = {"bar"};
    for (const auto& h : oristudio::triangulate(q, PanelScheme::N4B5).hinges) f.insert(h.family);
    return f;
  };
  auto families_listed = [](const Pattern& q) {
    const auto v = oristudio::pattern_families(q);
    return std::set<std::string>(v.begin(), v.end());
  };
  oristudio::EdgeSpec diag;
  diag.a = 0;
  diag.b = 2;
  for (char a : {'V', 'M', 'U'}) {
    diag.assignment = a;
    p.edges = {diag};
    INFO("diagonal " << a);
    CHECK(oristudio::pattern_families(p) == std::vector<std::string>{"bar", "fold"});
    CHECK(families_listed(p) == families_made(p));  // what is required is what is built
  }
  // A flat ('F') or join ('J') edge between two triangles is a bending hinge: bend is needed.
  for (char a : {'F', 'J'}) {
    diag.assignment = a;
    p.edges = {diag};
    INFO("diagonal " << a);
    CHECK(families_listed(p) == std::set<std::string>{"bar", "fold", "bend"});
    CHECK(families_made(p).count("bend") == 1);
  }
  // ... but not on the sheet's boundary (one panel only).
  oristudio::EdgeSpec rim;
  rim.a = 0;
  rim.b = 1;
  rim.assignment = 'F';
  p.edges = {rim};
  CHECK(oristudio::pattern_families(p) == std::vector<std::string>{"bar", "fold"});
  // N5B8 puts centre nodes in quads only: a warning here, none on the Miura cell or under N4B5.
  oristudio::ModelOptions n5b8;
  n5b8.panels = PanelScheme::N5B8;
  CHECK_THAT(oristudio::panel_scheme_note(p, n5b8), Catch::Contains("N5B8 changes nothing"));
  CHECK(oristudio::panel_scheme_note(p, oristudio::ModelOptions{}).empty());
  CHECK(oristudio::panel_scheme_note(unit_cell_from_reference(), n5b8).empty());
  CHECK(oristudio::triangulate(p, PanelScheme::N5B8).nodes.rows() == 4);  // indeed no centre node
}

// A regular n-gon in z = 0, one face.
static Pattern polygon_pattern(int n) {
  Pattern p;
  p.dim = 3;
  p.nodes.resize(n, 3);
  std::vector<int> face(n);
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    p.nodes.row(k) << std::cos(t), std::sin(t), 0;
    face[k] = k;
  }
  p.faces = {face};
  return p;
}

TEST_CASE("a face of more than 1000 vertices is refused before it is split", "[triangulate]") {
  // fuzz_svg found an SVG file (fuzz/regressions/fuzz_svg/huge-arc-face-timeout.svg) whose arc
  // flattened into a face of 12 291 vertices: splitting it ran past the fuzzer's
  // 20 s limit. The limit is checked first, so the refusal itself is immediate.
  const Pattern big = polygon_pattern(1001);  // core/src/model/triangulate.cpp, kMaxFaceVertices
  try {
    oristudio::triangulate(big, PanelScheme::N4B5);
    FAIL("a face of " << big.faces[0].size() << " vertices was triangulated");
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    CHECK(m.find("face 0: has 1001 vertices, more than the 1000 a panel may have") != std::string::npos);
    CHECK(m.find("curve_tolerance") != std::string::npos);
  }
  // Below the limit a polygon is split as before: n - 2 triangles, n - 3 diagonals.
  const Triangulation tr = oristudio::triangulate(polygon_pattern(64), PanelScheme::N4B5);
  CHECK(tr.triangles.size() == 62);
  CHECK(tr.bars.size() == 64 + 61);
}
