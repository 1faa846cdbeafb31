// Tests of the parametric generators kresling, yoshimura, waterbomb and square-twist
// (patterns/*.cpp), through their registered factories:
//  * jacobian() of every real parameter equals central differences of generate() (1e-7);
//  * crease labels agree with the folded geometry (valley: dihedral < pi seen from the normals);
//  * node sets, counts and the closed-form geometry each file states: the Kresling storey is
//    compatible at its two heights (every bar length equal to 1e-12), a one-column waterbomb is
//    an isometric folding of the flat sheet, the square twist's vertices are flat-foldable.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "pattern_test_util.h"

using namespace oristudio;
using oristudio::test::check_jacobian;
using oristudio::test::check_mountain_valley;
using oristudio::test::make_pattern;
using oristudio::test::Params;

namespace {

double length(const Eigen::MatrixXd& X, int a, int b) { return (X.row(a) - X.row(b)).norm(); }

// Every edge of the pattern has the same length in X and Y.
double max_edge_length_change(const Pattern& pat, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  double d = 0;
  for (const auto& e : pat.edges) d = std::max(d, std::abs(length(X, e.a, e.b) - length(Y, e.a, e.b)));
  return d;
}

// Every face edge is listed exactly once in pat.edges.
void check_edges_cover_faces(const Pattern& pat) {
  std::set<std::pair<int, int>> listed, used;
  for (const auto& e : pat.edges) CHECK(listed.insert({std::min(e.a, e.b), std::max(e.a, e.b)}).second);
  for (const auto& f : pat.faces)
    for (size_t v = 0; v < f.size(); ++v) {
      const int a = f[v], b = f[(v + 1) % f.size()];
      used.insert({std::min(a, b), std::max(a, b)});
    }
  CHECK(listed == used);
}

// Sector angles around vertex v of a planar pattern, in counter-clockwise order of its creases.
std::vector<double> sector_angles(const Pattern& pat, int v) {
  std::vector<double> dirs;
  for (const auto& e : pat.edges) {
    if (e.a != v && e.b != v) continue;
    const int o = e.a == v ? e.b : e.a;
    dirs.push_back(std::atan2(pat.nodes(o, 1) - pat.nodes(v, 1), pat.nodes(o, 0) - pat.nodes(v, 0)));
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<double> s;
  for (size_t k = 0; k < dirs.size(); ++k)
    s.push_back(k + 1 < dirs.size() ? dirs[k + 1] - dirs[k] : dirs[0] + 2 * M_PI - dirs[k]);
  return s;
}

}  // namespace

TEST_CASE("kresling: nodes, faces, node sets and labels", "[generators][kresling]") {
  const auto pat = make_pattern("kresling", {{"n", 6L}, {"storeys", 3L}})->generate();
  REQUIRE(pat.num_nodes() == 24);
  CHECK(pat.faces.size() == 36);
  CHECK(pat.edges.size() == 3 * 12 + 4 * 6);
  check_edges_cover_faces(pat);
  for (int k = 0; k <= 3; ++k) {
    const auto& ring = pat.node_sets.at("ring" + std::to_string(k));
    REQUIRE(ring.size() == 6);
    for (int id : ring) {
      CHECK(pat.nodes(id, 2) == Approx(1.5 * k));
      CHECK(pat.nodes.row(id).head<2>().norm() == Approx(1.0));
    }
  }
  CHECK(pat.node_sets.at("bottom") == pat.node_sets.at("ring0"));
  CHECK(pat.node_sets.at("top") == pat.node_sets.at("ring3"));
  check_mountain_valley(pat);
  check_mountain_valley(
      make_pattern("kresling", {{"n", 5L}, {"storeys", 2L}, {"alternate", true}, {"twist", 40.0}})->generate());
}

TEST_CASE("kresling: a storey designed for two heights is compatible at both", "[generators][kresling]") {
  for (long n : {4L, 6L, 9L}) {
    const double R = 1.2, h = 1.4, h2 = 0.6;
    const auto pat =
        make_pattern("kresling", {{"n", n}, {"radius", R}, {"height", h}, {"second_height", h2}})->generate();
    // The twist follows from the top ring: node n sits at angle phi.
    const double phi = std::atan2(pat.nodes(n, 1), pat.nodes(n, 0));
    const double phi2 = M_PI - 2 * M_PI / n - phi;
    INFO("n " << n << " phi " << phi * 180 / M_PI << " phi2 " << phi2 * 180 / M_PI);
    CHECK(phi > 0);
    CHECK(phi2 > phi);
    // The second state: the top ring turned to phi2 and lowered to h2.
    Eigen::MatrixXd Y = pat.nodes;
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * i / n + phi2;
      Y.row(n + i) << R * std::cos(th), R * std::sin(th), h2;
    }
    CHECK(max_edge_length_change(pat, pat.nodes, Y) <= 1e-12);
    // Halfway between, the bars must stretch (the barrier).
    Eigen::MatrixXd Z = pat.nodes;
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * i / n + 0.5 * (phi + phi2);
      Z.row(n + i) << R * std::cos(th), R * std::sin(th), 0.5 * (h + h2);
    }
    CHECK(max_edge_length_change(pat, pat.nodes, Z) > 1e-3);
  }
  // Both parameterisations give the same tower.
  const auto by_height = make_pattern("kresling", {{"second_height", 0.513}})->generate();
  const double phi = std::atan2(by_height.nodes(6, 1), by_height.nodes(6, 0)) * 180 / M_PI;
  const auto by_twist = make_pattern("kresling", {{"twist", phi}})->generate();
  CHECK((by_height.nodes - by_twist.nodes).cwiseAbs().maxCoeff() <= 1e-12);
}

TEST_CASE("kresling: inconsistent or impossible parameters are refused", "[generators][kresling]") {
  CHECK_THROWS_WITH(make_pattern("kresling", {{"twist", 30.0}, {"second_height", 0.5}}),
                    Catch::Contains("either twist or second_height"));
  CHECK_THROWS_WITH(make_pattern("kresling", {{"radius", 0.3}, {"second_height", 0.2}}), Catch::Contains("compatible"));
  CHECK_THROWS_WITH(make_pattern("kresling", {{"n", 3L}, {"twist", 70.0}}), Catch::Contains("twist must lie"));
}

TEST_CASE("yoshimura: diamond tube geometry and labels", "[generators][yoshimura]") {
  const double R = 2.0, psi = 50.0;
  const auto pat = make_pattern("yoshimura", {{"n", 8L}, {"storeys", 3L}, {"radius", R}, {"fold", psi}})->generate();
  REQUIRE(pat.num_nodes() == 32);
  CHECK(pat.faces.size() == 48);
  check_edges_cover_faces(pat);
  const double h = R * (1 - std::cos(M_PI / 8)) * std::tan(psi * M_PI / 180);
  CHECK(pat.nodes(8, 2) == Approx(h));
  // Isosceles panels: both diagonals of every triangle have the same length.
  for (const auto& f : pat.faces) {
    const double a = length(pat.nodes, f[0], f[1]), b = length(pat.nodes, f[1], f[2]),
                 c = length(pat.nodes, f[2], f[0]);
    const double base = 2 * R * std::sin(M_PI / 8);
    const int bases = (std::abs(a - base) < 1e-12) + (std::abs(b - base) < 1e-12) + (std::abs(c - base) < 1e-12);
    CHECK(bases == 1);
  }
  CHECK(pat.node_sets.at("top").size() == 8);
  check_mountain_valley(pat);
  // The polygon creases fold by 180 - 2 psi.
  const auto tr = triangulate(pat, PanelScheme::N4B5);
  int polygon_hinges = 0;
  for (const auto& hg : tr.hinges) {
    if (std::abs(tr.nodes(hg.j, 2) - tr.nodes(hg.k, 2)) > 1e-12) continue;  // a diagonal
    CHECK(M_PI - oristudio::test::hinge_angle(tr, hg) == Approx((180 - 2 * psi) * M_PI / 180).epsilon(1e-12));
    ++polygon_hinges;
  }
  CHECK(polygon_hinges == 16);
}

TEST_CASE("waterbomb: six-crease units, labels, isometric folding of one column", "[generators][waterbomb]") {
  const auto flat = make_pattern("waterbomb", {{"m", 1L}, {"n", 3L}, {"fold", 0.0}})->generate();
  const auto folded = make_pattern("waterbomb", {{"m", 1L}, {"n", 3L}, {"fold", 35.0}})->generate();
  check_edges_cover_faces(folded);
  CHECK(flat.nodes.col(2).cwiseAbs().maxCoeff() == 0.0);
  // Every centre is a six-crease vertex with sectors 45, 45, 90, 45, 45, 90 and Maekawa M - V = 2.
  for (int c : flat.node_sets.at("centres")) {
    auto s = sector_angles(flat, c);
    REQUIRE(s.size() == 6);
    std::sort(s.begin(), s.end());
    for (int k = 0; k < 4; ++k) CHECK(s[k] == Approx(M_PI / 4));
    CHECK(s[4] == Approx(M_PI / 2));
    int m = 0, v = 0;
    for (const auto& e : flat.edges)
      if (e.a == c || e.b == c) (e.assignment == 'M' ? m : v) += 1;
    CHECK(m - v == 2);
  }
  // One column folds rigidly: every edge keeps its flat length.
  CHECK(max_edge_length_change(folded, flat.nodes, folded.nodes) <= 1e-12);
  check_mountain_valley(folded);
  const auto sheet = make_pattern("waterbomb", {{"m", 3L}, {"n", 2L}, {"fold", 25.0}})->generate();
  check_edges_cover_faces(sheet);
  check_mountain_valley(sheet);
  CHECK(sheet.num_nodes() == 12 + 8 + 6);
  CHECK(sheet.node_sets.at("centres").size() == 6);
  CHECK(sheet.node_sets.at("boundary").size() == 10 + 4);
}

TEST_CASE("square-twist: flat-foldable degree-4 vertices, pleat width, labels", "[generators][square-twist]") {
  const double L = 5, alpha = 25, w = 1.2;
  const auto gen = make_pattern("square-twist", {{"size", L}, {"twist", alpha}, {"width", w}, {"rest_fold", 60.0}});
  const auto pat = gen->generate();
  REQUIRE(pat.num_nodes() == 16);
  CHECK(pat.faces.size() == 9);
  check_edges_cover_faces(pat);
  CHECK(length(pat.nodes, 0, 1) == Approx(w / std::cos(alpha * M_PI / 180)));
  for (int c : pat.node_sets.at("square")) {
    const auto s = sector_angles(pat, c);
    REQUIRE(s.size() == 4);
    CHECK(s[0] + s[2] == Approx(M_PI));  // Kawasaki
    CHECK(s[1] + s[3] == Approx(M_PI));
    int m = 0, v = 0;
    for (const auto& e : pat.edges)
      if (e.a == c || e.b == c) {
        (e.assignment == 'M' ? m : v) += 1;
        CHECK(std::abs(e.fold_angle_deg) == 60.0);
        CHECK(e.fold_angle_deg == (e.assignment == 'M' ? -60.0 : 60.0));
      }
    CHECK(v - m == 2);  // Maekawa
  }
  // Pleat 0 runs along +x with width w; every non-square node lies on the sheet's edge.
  CHECK(pat.nodes(5, 1) - pat.nodes(4, 1) == Approx(w));
  for (int b : pat.node_sets.at("boundary"))
    CHECK(std::max(std::abs(pat.nodes(b, 0)), std::abs(pat.nodes(b, 1))) == Approx(L / 2));
  // The hinges rest at pi - rest_fold (valleys) and pi + rest_fold (mountains).
  const auto tr = triangulate(pat, PanelScheme::N4B5);
  for (const auto& h : tr.hinges)
    if (h.family == "fold") CHECK(std::abs(std::abs(h.rest_angle - M_PI) - M_PI / 3) <= 1e-12);
  CHECK_THROWS_WITH(make_pattern("square-twist", {{"size", 1.0}, {"width", 1.0}}), Catch::Contains("does not fit"));
}

TEST_CASE("square-twist folded: every panel congruent to the flat one, corners on a square of side L - 2w",
          "[generators][square-twist]") {
  const double L = 5, alpha = 25, w = 1.2;
  const auto flat = make_pattern("square-twist", {{"size", L}, {"twist", alpha}, {"width", w}})->generate();
  const auto folded =
      make_pattern("square-twist", {{"size", L}, {"twist", alpha}, {"width", w}, {"folded", true}, {"gap", 0.0}})
          ->generate();
  // The flat-folded state maps each panel by an isometry: every distance within a panel kept.
  for (const auto& f : flat.faces)
    for (int a : f)
      for (int b : f) CHECK(length(folded.nodes, a, b) == Approx(length(flat.nodes, a, b)).margin(1e-12));
  for (int i = 0; i < folded.num_nodes(); ++i) CHECK(folded.nodes(i, 2) == 0.0);
  // Turned back by 180 - 2 alpha, the sheet corners S_k (12..15) lie on an axis-aligned square.
  const double h = 0.5 * L - w;
  const double corner[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  for (int k = 0; k < 4; ++k) {
    CHECK(folded.nodes(12 + k, 0) == Approx(corner[k][0] * h));
    CHECK(folded.nodes(12 + k, 1) == Approx(corner[k][1] * h));
  }
}

TEST_CASE("generator jacobians equal central differences of generate()", "[generators][jacobian]") {
  check_jacobian("kresling", {{"n", 6L}, {"storeys", 3L}, {"radius", 1.3}, {"height", 1.1}, {"twist", 33.0}},
                 {"radius", "height", "twist"});
  check_jacobian(
      "kresling",
      {{"n", 5L}, {"storeys", 2L}, {"alternate", true}, {"radius", 0.9}, {"height", 1.5}, {"second_height", 0.7}},
      {"radius", "height", "second_height"});
  check_jacobian("yoshimura", {{"n", 7L}, {"storeys", 2L}, {"radius", 1.4}, {"fold", 55.0}}, {"radius", "fold"});
  check_jacobian("waterbomb", {{"m", 2L}, {"n", 3L}, {"a", 1.3}, {"fold", 40.0}}, {"a", "fold"});
  check_jacobian("waterbomb", {{"m", 1L}, {"n", 1L}, {"a", 0.8}, {"fold", 10.0}}, {"a", "fold"});
  check_jacobian("square-twist", {{"size", 4.5}, {"twist", 20.0}, {"width", 0.9}, {"rest_fold", 30.0}},
                 {"size", "twist", "width", "rest_fold"});
  check_jacobian("square-twist",
                 {{"size", 4.5}, {"twist", 20.0}, {"width", 0.9}, {"rest_fold", 30.0}, {"folded", true}, {"gap", 0.03}},
                 {"size", "twist", "width", "gap"});
  // Of twist and second_height, the one not in use moves no node.
  PatternJacobian J;
  REQUIRE(make_pattern("kresling", {{"second_height", 0.6}})->jacobian({"twist"}, &J));
  CHECK(J["twist"].cwiseAbs().maxCoeff() == 0.0);
  REQUIRE(make_pattern("kresling", {})->jacobian({"second_height"}, &J));
  CHECK(J["second_height"].cwiseAbs().maxCoeff() == 0.0);
  // Integer parameters are not differentiable.
  CHECK_FALSE(make_pattern("kresling", {})->jacobian({"n"}, &J));
  CHECK_FALSE(make_pattern("waterbomb", {})->jacobian({"m"}, &J));
}
