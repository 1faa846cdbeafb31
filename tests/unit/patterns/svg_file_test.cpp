// Tests of the svg-file pattern (patterns/svg_file.cpp, svg_reader.cpp, crease_graph.cpp) on the
// SVG files of tests/data/svg/ (written for these tests; each says what it expects) and on
// Origami Simulator's examples (tests/data/svg/origami-simulator/, MIT):
//  * every element type, crossings, transforms, colour syntaxes and opacities, curves within
//    the stated tolerance, holes, a slit, the merge and join tolerances, the import report;
//  * every problem: the message or warning names the file and the element;
//  * each pattern triangulates and a short push converges; SVG -> pattern -> FOLD (a writer in
//    this test) -> fold-file gives the same graph.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "import_test_util.h"

namespace {

using namespace oristudio;
using namespace oristudio::test;
using Catch::Matchers::Contains;

Pattern svg(const std::string& file, const Values& extra = {}) {
  return import_pattern("svg-file", "svg/" + file, extra);
}
std::string svg_error(const std::string& file, const Values& extra = {}) {
  return import_error("svg-file", "svg/" + file, extra);
}

std::map<char, int> edges_by_assignment(const Pattern& p) {
  std::map<char, int> n;
  for (const auto& e : p.edges) n[e.assignment]++;
  return n;
}

// Node id of SVG point (x, y) (model (x, -y, 0) at scale 1); fails if there is none.
int node_at(const Pattern& p, double x, double y, double tol = 1e-9) {
  const int v = nearest_node(p, Eigen::Vector3d(x, -y, 0));
  INFO("SVG point (" << x << ", " << y << ")");
  REQUIRE((p.nodes.row(v).transpose() - Eigen::Vector3d(x, -y, 0)).norm() <= tol);
  return v;
}

const EdgeSpec& edge_between(const Pattern& p, int a, int b) {
  for (const auto& e : p.edges)
    if ((e.a == a && e.b == b) || (e.a == b && e.b == a)) return e;
  FAIL("no edge " << a << "-" << b);
  throw std::logic_error("unreachable");
}

double signed_area(const Pattern& p, const std::vector<int>& f) {
  double a = 0;
  for (size_t k = 0; k < f.size(); ++k) {
    const auto u = p.nodes.row(f[k]), w = p.nodes.row(f[(k + 1) % f.size()]);
    a += u.x() * w.y() - u.y() * w.x();
  }
  return 0.5 * a;
}

bool any_warning(const Pattern& p, const std::string& a, const std::string& b = "") {
  for (const auto& w : p.report.warnings)
    if (w.find(a) != std::string::npos && w.find(b) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("svg-file: every element type (rect, path, line, polyline) meeting at a vertex", "[svg-file]") {
  const Pattern p = svg("elements.svg");
  CHECK(p.dim == 3);
  CHECK(p.num_nodes() == 9);
  CHECK(p.faces.size() == 4);
  const auto n = edges_by_assignment(p);
  CHECK(n.at('B') == 8);
  CHECK(n.at('M') == 1);  // the path's inner vertex (25, 50) continues it straight: removed
  CHECK(n.at('V') == 1);
  CHECK(n.at('U') == 1);
  CHECK(n.at('F') == 1);
  CHECK(figure(p, "straightened_vertices") == 1);
  CHECK(figure(p, "elements") == 5);
  CHECK(figure(p, "segments") == 9);
  CHECK(figure(p, "faces") == 4);
  CHECK(figure(p, "vertices") == 9);
  CHECK(figure(p, "edges.B") == 8);
  CHECK(figure(p, "dropped_elements") == 0);
  CHECK(p.report.warnings.empty());
  // SVG (x, y) is model (x, -y): node 0 is the top-left corner, faces are counter-clockwise.
  CHECK(p.nodes.row(0).norm() == 0);
  for (const auto& f : p.faces) CHECK(signed_area(p, f) == Approx(2500));
  const int c = node_at(p, 50, 50);
  CHECK(edge_between(p, c, node_at(p, 0, 50)).assignment == 'M');
  CHECK(edge_between(p, c, node_at(p, 100, 50)).assignment == 'V');
  CHECK(edge_between(p, c, node_at(p, 50, 0)).assignment == 'U');
  CHECK(edge_between(p, c, node_at(p, 50, 100)).assignment == 'F');
  CHECK(std::isnan(edge_between(p, c, node_at(p, 100, 50)).fold_angle_deg));  // rest_angles: geometry
  // Target angles from the opacity: mountain -0.9 x 180, valley (opacity 0.5) 90, facet 0.
  const Pattern q = svg("elements.svg", {{"rest_angles", std::string("fold-angle")}});
  CHECK(edge_between(q, c, node_at(q, 0, 50)).fold_angle_deg == Approx(-162));
  CHECK(edge_between(q, c, node_at(q, 100, 50)).fold_angle_deg == Approx(90));
  CHECK(edge_between(q, c, node_at(q, 50, 100)).fold_angle_deg == 0);
  CHECK(std::isnan(edge_between(q, c, node_at(q, 50, 0)).fold_angle_deg));
  // Through the core: N4B5 gives one diagonal per square; M, V, U are folds, F and diagonals bends.
  const Model m = linear_model(p);
  int fold = 0, bend = 0;
  for (const auto& h : m.hinges) (m.families[h.family].name == "fold" ? fold : bend)++;
  CHECK(fold == 3);
  CHECK(bend == 5);
  CHECK(m.bars.size() == 16);
}

TEST_CASE("svg-file: lines crossing are split at the crossing (exact arrangement)", "[svg-file]") {
  const Pattern p = svg("crossing.svg");
  CHECK(p.num_nodes() == 5);
  CHECK(p.faces.size() == 4);
  CHECK(figure(p, "crossings") == 1);
  const auto n = edges_by_assignment(p);
  CHECK(n.at('B') == 4);
  CHECK(n.at('M') == 2);
  CHECK(n.at('V') == 2);
  for (const auto& f : p.faces) CHECK(f.size() == 3);
  node_at(p, 50, 50);
  // The mountain has opacity 1: a target of 180 degrees cannot be a rest angle.
  CHECK_THAT(svg_error("crossing.svg", {{"rest_angles", std::string("fold-angle")}}),
             Contains("crossing.svg: <line> no. 1 (line 7)") && Contains("180 degrees"));
}

TEST_CASE("svg-file: transforms of groups and elements compose as SVG says", "[svg-file]") {
  const Pattern p = svg("transforms.svg");
  CHECK(p.num_nodes() == 10);
  CHECK(p.faces.size() == 3);
  for (auto [x, y] : std::vector<std::pair<double, double>>{
           {100, 200}, {120, 200}, {120, 220}, {100, 220}, {110, 200}, {110, 220}, {500, 500}, {510, 510}})
    node_at(p, x, y, 1e-9);
  CHECK(edge_between(p, node_at(p, 110, 200), node_at(p, 110, 220)).assignment == 'M');
  // scale: model length per SVG unit.
  const Pattern q = svg("transforms.svg", {{"scale", 0.01}});
  CHECK((q.nodes - 0.01 * p.nodes).norm() < 1e-12);
}

TEST_CASE("svg-file: colour syntaxes, style, inheritance and opacities", "[svg-file]") {
  const Pattern p = svg("colours.svg", {{"rest_angles", std::string("fold-angle")}});
  struct Expect {
    double x;
    char a;
    double angle;
  };
  for (const auto& e : std::vector<Expect>{{10, 'M', -144},
                                           {20, 'V', 90},
                                           {30, 'M', -45},
                                           {40, 'V', 108},
                                           {50, 'U', NAN},
                                           {60, 'V', 54},
                                           {70, 'F', 0}}) {
    INFO("crease at x = " << e.x);
    const EdgeSpec& s = edge_between(p, node_at(p, e.x, 0), node_at(p, e.x, 10));
    CHECK(s.assignment == e.a);
    if (std::isnan(e.angle))
      CHECK(std::isnan(s.fold_angle_deg));
    else
      CHECK(s.fold_angle_deg == Approx(e.angle));
  }
  CHECK(figure(p, "dropped_elements") == 2);
  CHECK(any_warning(p, "colours.svg: 1 element(s) with stroke #808080 dropped", "<line id=\"grey\"> (line 18)"));
  CHECK(any_warning(p, "stroke none dropped", "<line id=\"no-stroke\">"));
}

TEST_CASE("svg-file: curves become polylines within the curve tolerance", "[svg-file]") {
  for (double tol : {1.0, 0.1}) {
    INFO("curve_tolerance " << tol);
    const Pattern p = svg("curves.svg", {{"curve_tolerance", tol}});
    int on_circle = 0;
    for (int v = 0; v < p.num_nodes(); ++v) {
      const Eigen::Vector3d x = p.nodes.row(v).transpose();
      if (x.y() < -100) continue;  // the lens
      ++on_circle;
      const double r = (x - Eigen::Vector3d(50, -50, 0)).norm();
      CHECK(r <= 50 + 1e-9);
      CHECK(r >= 50 - tol - 50 * 3e-4);
    }
    CHECK(on_circle >= (tol < 1 ? 40 : 12));
    CHECK(p.faces.size() == 3);  // two half discs and the lens
    CHECK(figure(p, "straightened_vertices") == 0);
  }
  CHECK(svg("curves.svg", {{"curve_tolerance", 0.1}}).num_nodes() > svg("curves.svg").num_nodes());
}

TEST_CASE("svg-file: flattening is bounded by a budget of points for the whole drawing, naming the element",
          "[svg-file]") {
  // The circle of radius 50 at 1e-9 would take its four cubic pieces to the depth limit (2^18
  // points); the budget is 1e5, so the circle is refused by name before its points are made.
  CHECK_THAT(svg_error("curves.svg", {{"curve_tolerance", 1e-9}}),
             Contains("curves.svg: <path id=\"circle\"> (line 7): its curves need more than 100000 polyline points") &&
                 Contains("curve_tolerance 1e-09") && Contains("larger curve_tolerance"));
  // Well inside the budget, the same curves import (both pieces of paper, three faces).
  CHECK(svg("curves.svg", {{"curve_tolerance", 1e-4}}).faces.size() == 3);
  // Hundreds of arcs drawn to far ends (scaled up to reach them, SVG 1.1 F.6.6), thousands of
  // points each, are refused at the budget, not after millions of polyline points.
  CHECK_THAT(svg_error("far_arcs.svg"), Contains("<path id=\"far\"> (line 6): its curves need more than 100000"));
}

TEST_CASE("svg-file: a hole joined to the outline by creases is not a face", "[svg-file]") {
  const Pattern p = svg("hole.svg");
  CHECK(p.num_nodes() == 8);
  CHECK(p.faces.size() == 4);
  double area = 0;
  for (const auto& f : p.faces) area += signed_area(p, f);
  CHECK(area == Approx(90 * 90 - 30 * 30));
  CHECK(edges_by_assignment(p).at('B') == 8);
  CHECK(edges_by_assignment(p).at('V') == 4);
  CHECK(p.node_sets.at("interior").empty());
}

TEST_CASE("svg-file: a cut between two faces is a slit", "[svg-file]") {
  const Pattern p = svg("cut.svg");
  CHECK(figure(p, "edges.C") == 1);
  CHECK(figure(p, "vertices") == 9);
  CHECK(p.num_nodes() == 10);  // the right edge's midpoint is two nodes
  CHECK(p.faces.size() == 4);
  CHECK(edges_by_assignment(p).count('C') == 0);
  const Model m = linear_model(p);
  int fold = 0;
  for (const auto& h : m.hinges) fold += m.families[h.family].name == "fold";
  CHECK(fold == 3);  // the mountain and the two valley halves; the slit has none
}

TEST_CASE("svg-file: vertices merge and line ends join within merge_tolerance", "[svg-file]") {
  const Pattern p = svg("merge.svg");
  CHECK(p.num_nodes() == 7);
  CHECK(p.faces.size() == 2);
  CHECK(figure(p, "merged_vertices") == 3);
  CHECK(figure(p, "joined_ends") == 2);
  node_at(p, 2, 100);    // the first end drawn stays
  node_at(p, 98.5, 50);  // the valley's end stays; the right edge passes through it
  // Without tolerance the outline does not close.
  CHECK_THAT(svg_error("merge.svg", {{"merge_tolerance", 0.0}}), Contains("the boundary is open"));
}

TEST_CASE("svg-file: every problem names the file and the element", "[svg-file]") {
  CHECK_THAT(svg_error("no_boundary.svg"), Contains("no_boundary.svg: no boundary") && Contains("black (#000000)"));
  CHECK_THAT(svg_error("open_boundary.svg"),
             Contains("open_boundary.svg: the boundary is open: <polyline id=\"outline\"> (line 4) ends at (0, "));
  CHECK_THAT(svg_error("hole_not_joined.svg"), Contains("has a hole") && Contains("<rect"));
  CHECK_THAT(svg_error("not_xml.svg"), Contains("not_xml.svg: line 3 column") && Contains("not valid XML"));
  CHECK_THAT(svg_error("no_namespace.svg"), Contains("not in the SVG namespace") && Contains("xmlns="));
  CHECK_THAT(svg_error("bad_path.svg"), Contains("bad_path.svg: <path id=\"bad\"> (line 4)"));
  CHECK_THAT(svg_error("missing.svg"), Contains("missing.svg: cannot open"));
  // Nesting deep enough to overflow the recursive XML and SVG readers is refused first, naming where.
  CHECK_THAT(svg_error("deep_nesting.svg"),
             Contains("deep_nesting.svg: line 3 column 766: elements nest deeper than 256 levels"));

  const Pattern d = svg("dangling.svg");
  CHECK(any_warning(d, "dangling.svg: <line id=\"stub\"> (line 6): 1 piece(s) dropped", "ends inside a face"));
  CHECK(any_warning(d, "<line id=\"outside\"> (line 7): 1 piece(s) dropped", "outside the paper"));
  CHECK(figure(d, "dropped_segments") == 2);
  CHECK(d.faces.size() == 2);

  const Pattern o = svg("overlap.svg");
  CHECK(any_warning(o, "<line id=\"m\"> (line 6) (mountain) and <line id=\"v\"> (line 7) (valley) overlap",
                    "mountain is kept"));
  CHECK(any_warning(o, "(boundary) and <line id=\"on-edge\"> (line 8) (valley) overlap"));
  CHECK(edges_by_assignment(o).count('V') == 0);

  const Pattern n = svg("not_read.svg");
  CHECK(any_warning(n, "<circle id=\"dot\"> (line 9) is not read"));
  CHECK(any_warning(n, "<text> no. 1 (line 10) is not read"));
  CHECK(any_warning(n, "<use> no. 1 (line 11) is not read", "not followed"));
  CHECK(figure(n, "dropped_elements") == 3);
  CHECK(n.faces.size() == 2);  // the path inside defs is not drawn
}

TEST_CASE("svg-file: Origami Simulator's examples load, triangulate and fold a little", "[svg-file]") {
  struct Case {
    std::string file;
    int vertices, faces;
  };
  for (const auto& c : std::vector<Case>{{"simpleVertex.svg", 9, 4},
                                         {"waterbombBase.svg", 9, 8},
                                         {"birdBase.svg", -1, -1},
                                         {"singlesquaretwist.svg", -1, -1},
                                         {"miura-ori.svg", -1, -1}}) {
    INFO(c.file);
    const Pattern raw = svg("origami-simulator/" + c.file);
    if (c.vertices >= 0) CHECK(raw.num_nodes() == c.vertices);
    if (c.faces >= 0) CHECK(raw.faces.size() == static_cast<size_t>(c.faces));
    // Unit size, then push the node nearest the centre out of plane by 2 % of the size.
    const Eigen::Vector3d lo = raw.nodes.colwise().minCoeff(), hi = raw.nodes.colwise().maxCoeff();
    const double size = (hi - lo).maxCoeff();
    const Pattern p = svg("origami-simulator/" + c.file, {{"scale", 1.0 / size}});
    CHECK(p.num_nodes() == raw.num_nodes());
    const int centre = nearest_node(p, 0.5 * (lo + hi) / size);
    for (auto scheme : {PanelScheme::N4B5, PanelScheme::N5B8}) {
      const PathResult r = push_a_little(p, centre, 0.02, scheme);
      INFO(r.summary.message);
      CHECK(r.summary.ok());
      REQUIRE(!r.states.empty());
      CHECK(r.states.back().load_factor == Approx(1));
      CHECK(r.states.back().energy.total() > 0);
    }
  }
}

TEST_CASE("svg-file: SVG -> pattern -> FOLD -> fold-file gives the same graph", "[svg-file]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(ORISTUDIO_BINARY_DIR) / "test-tmp" / ("svg_round_trip_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const std::string file : {"elements.svg", "hole.svg", "cut.svg", "origami-simulator/miura-ori.svg"}) {
    INFO(file);
    const Pattern p = svg(file);
    // A minimal FOLD writer: the plugin tests do not link the studio (its export, output.fold, is
    // checked in tests/unit/studio/outputs/export_test.cpp).
    nlohmann::json j;
    j["file_spec"] = 1.1;
    for (int v = 0; v < p.num_nodes(); ++v)
      j["vertices_coords"].push_back({p.nodes(v, 0), p.nodes(v, 1), p.nodes(v, 2)});
    j["faces_vertices"] = p.faces;
    for (const auto& e : p.edges) {
      j["edges_vertices"].push_back({e.a, e.b});
      j["edges_assignment"].push_back(std::string(1, e.assignment));
    }
    const fs::path out = dir / "round_trip.fold";
    std::ofstream(out) << j.dump();
    const Pattern q = import_pattern("fold-file", out.string());
    CHECK(q.nodes == p.nodes);
    CHECK(q.faces == p.faces);
    REQUIRE(q.edges.size() == p.edges.size());
    for (size_t k = 0; k < p.edges.size(); ++k) {
      CHECK(q.edges[k].a == p.edges[k].a);
      CHECK(q.edges[k].b == p.edges[k].b);
      CHECK(q.edges[k].assignment == p.edges[k].assignment);
    }
    CHECK(q.node_sets == p.node_sets);
  }
  fs::remove_all(dir);
}

TEST_CASE("svg-file: degenerate elliptical arcs follow SVG's rules (coincident ends: omitted; a zero radius: a line)",
          "[svg-file]") {
  const Pattern p = svg("degenerate_arcs.svg");
  for (int v = 0; v < p.num_nodes(); ++v) REQUIRE(p.nodes.row(v).allFinite());
  node_at(p, 0, 0);
  node_at(p, 100, 0);
  node_at(p, 0, 100);
  node_at(p, 100, 100);
  CHECK(p.faces.size() == 3);
  int below = 0;  // the half circle of radius 50 about (50, 100), on the side y > 100
  for (int v = 0; v < p.num_nodes(); ++v) {
    const Eigen::Vector3d x = p.nodes.row(v).transpose();
    if (x.y() >= -100 - 1e-9) continue;
    ++below;
    CHECK((x - Eigen::Vector3d(50, -100, 0)).norm() == Approx(50).margin(0.5));
  }
  CHECK(below >= 4);
  const auto n = edges_by_assignment(p);
  CHECK(n.at('V') == 1);
  CHECK(n.at('M') == 1);
}
