// Tests of the pattern plugin patterns/fold_file.cpp ("fold-file"), created through its
// registered factory, on the hand-written FOLD files of tests/data/fold/:
//  * counts of nodes, faces, edges, node sets; triangulate(N4B5) and build_model with tiny
//    linear laws give the expected bars and hinges;
//  * flat files: every fold rest angle is pi; the folded square twist: rest angles from the
//    geometry and from edges_foldAngle agree, M above pi, V below, zero energy at u = 0;
//  * non-convex panels, frames (inheritance chain, complete frames), cut edges (slits);
//  * one broken file per problem: the message names the file, the field and the index;
//  * workflows/fold-square-twist.yaml through the CLI (skipped if oristudio is not built).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/test_laws.h"
#include "model/elements.h"
#include "model/model.h"
#include "model/model_builder.h"
#include "oristudio/plugin.h"

#include <nlohmann/json.hpp>

#ifndef ORISTUDIO_SOURCE_DIR
#error "ORISTUDIO_SOURCE_DIR must point at the repository"
#endif

namespace {

using oristudio::ParamValue;
using oristudio::Pattern;
using Values = std::map<std::string, ParamValue>;

std::string fold_path(const std::string& name) {
  return std::string(ORISTUDIO_SOURCE_DIR) + "/tests/data/fold/" + name;
}

const oristudio::PluginEntry& fold_entry() {
  for (const auto& e : oristudio::detail::local_plugin_registry())
    if (std::string(e.name) == "fold-file" && e.kind == oristudio::PluginKind::Pattern) return e;
  FAIL("pattern fold-file is not registered");
  throw std::logic_error("unreachable");
}

// Constructs the plugin as the host does (parameters completed against its declaration).
std::unique_ptr<oristudio::PatternGenerator> make(const std::string& file, const Values& extra = {}) {
  const auto& e = fold_entry();
  oristudio::ParamSet p;
  p.set("file", fold_path(file));
  for (const auto& kv : extra) p.set(kv.first, kv.second);
  std::string err;
  const bool ok = p.complete(e.params(), &err);
  INFO(err);
  REQUIRE(ok);
  return reinterpret_cast<oristudio::PatternFactory>(e.factory)(p);
}

Pattern load(const std::string& file, const Values& extra = {}) { return make(file, extra)->generate(); }

// The message of the std::invalid_argument that loading `file` throws.
std::string load_error(const std::string& file, const Values& extra = {}) {
  try {
    load(file, extra);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  FAIL("loading " << file << " did not throw std::invalid_argument");
  return "";
}

// Tiny linear laws (k = 1): U = 1/2 (l - L)^2 and U = 1/2 L (th - th0)^2.
oristudio::Model model_of(const Pattern& p) {
  std::map<std::string, oristudio::FamilyLaw> laws;
  laws["bar"] = oristudio::FamilyLaw{"test-bar", std::make_shared<oristudio::test::TestLinearBar>(1.0), nullptr};
  laws["fold"] = oristudio::FamilyLaw{"test-spring", nullptr, std::make_shared<oristudio::test::TestLinearSpring>(1.0)};
  laws["bend"] = oristudio::FamilyLaw{"test-spring", nullptr, std::make_shared<oristudio::test::TestLinearSpring>(1.0)};
  return oristudio::build_model(p, laws, oristudio::ModelOptions{});
}

std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

struct Counts {
  int bars = 0, fold = 0, bend = 0;
};
Counts count(const oristudio::Model& m) {
  Counts c;
  c.bars = static_cast<int>(m.bars.size());
  for (const auto& h : m.hinges) (m.families[h.family].name == "fold" ? c.fold : c.bend)++;
  return c;
}

// Fold rest angles of a model, by crease (unordered axis node pair).
std::map<std::pair<int, int>, double> fold_rest_angles(const oristudio::Model& m) {
  std::map<std::pair<int, int>, double> out;
  for (const auto& h : m.hinges)
    if (m.families[h.family].name == "fold") out[key(h.n[0], h.n[1])] = h.theta0;
  return out;
}

double energy_at_rest(const oristudio::Model& m) { return m.energy(Eigen::VectorXd::Zero(m.num_dofs())).total(); }

std::vector<int> set_of(const Pattern& p, const std::string& name) {
  REQUIRE(p.node_sets.count(name));
  return p.node_sets.at(name);
}

std::map<std::pair<int, int>, char> assignments(const Pattern& p) {
  std::map<std::pair<int, int>, char> out;
  for (const auto& e : p.edges) out[key(e.a, e.b)] = e.assignment;
  return out;
}

// Same pattern topology, and every face edge appears once in the edge list.
void check_edges_cover_faces(const Pattern& p) {
  std::set<std::pair<int, int>> face_edges, listed;
  for (const auto& f : p.faces)
    for (size_t k = 0; k < f.size(); ++k) face_edges.insert(key(f[k], f[(k + 1) % f.size()]));
  for (const auto& e : p.edges) CHECK(listed.insert(key(e.a, e.b)).second);
  CHECK(listed == face_edges);
}

}  // namespace

TEST_CASE("fold-file: declared parameters", "[fold-file]") {
  const auto specs = fold_entry().params();
  REQUIRE(specs.find("file"));
  CHECK(specs.find("file")->required());
  CHECK(specs.find("file")->type == oristudio::ParamType::String);
  REQUIRE(specs.find("frame"));
  CHECK(std::get<long>(*specs.find("frame")->default_value) == -1);
  REQUIRE(specs.find("rest_angles"));
  CHECK(std::get<std::string>(*specs.find("rest_angles")->default_value) == "geometry");
  CHECK(specs.find("rest_angles")->choices == std::vector<std::string>{"geometry", "fold-angle"});
  REQUIRE(specs.find("scale"));
  CHECK(std::get<double>(*specs.find("scale")->default_value) == 1.0);

  std::string err;
  oristudio::ParamSet none;
  CHECK_FALSE(none.complete(specs, &err));  // file is required
  CHECK(err.find("file") != std::string::npos);
  oristudio::ParamSet bad;
  bad.set("file", std::string("x.fold"));
  bad.set("scale", 0.0);
  CHECK_FALSE(bad.complete(specs, &err));
  oristudio::ParamSet mode;
  mode.set("file", std::string("x.fold"));
  mode.set("rest_angles", std::string("angles"));
  CHECK_FALSE(mode.complete(specs, &err));
}

TEST_CASE("fold-file: a flat degree-4 vertex (2D coordinates, M/V/B, faces_edges)", "[fold-file]") {
  const Pattern p = load("degree4_flat.fold");
  CHECK(p.dim == 3);
  REQUIRE(p.num_nodes() == 9);
  REQUIRE(p.nodes.cols() == 3);
  CHECK(p.nodes.col(2).cwiseAbs().maxCoeff() == 0.0);
  CHECK(p.nodes(0, 0) == Approx(0.2));
  CHECK(p.nodes(0, 1) == Approx(0.1));
  CHECK(p.faces.size() == 4);
  REQUIRE(p.edges.size() == 12);
  const std::string letters = "MVMMBBBBBBBB";
  for (size_t e = 0; e < p.edges.size(); ++e) {
    CHECK(p.edges[e].assignment == letters[e]);
    CHECK(std::isnan(p.edges[e].fold_angle_deg));
  }
  CHECK(p.edges[0].a == 0);
  CHECK(p.edges[0].b == 5);
  check_edges_cover_faces(p);
  CHECK(oristudio::pattern_families(p) == std::vector<std::string>{"bar", "fold", "bend"});  // derived from the quads
  CHECK(set_of(p, "all").size() == 9);
  CHECK(set_of(p, "interior") == std::vector<int>{0});
  CHECK(set_of(p, "boundary") == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(set_of(p, "corners") == std::vector<int>{1, 2, 3, 4});

  const auto tri = oristudio::triangulate(p, oristudio::PanelScheme::N4B5);
  CHECK(tri.triangles.size() == 8);
  CHECK(tri.bars.size() == 16);  // 12 edges + 4 panel diagonals
  CHECK(tri.hinges.size() == 8);

  const auto m = model_of(p);
  const Counts c = count(m);
  CHECK(c.bars == 16);
  CHECK(c.fold == 4);
  CHECK(c.bend == 4);
  const auto rest = fold_rest_angles(m);
  REQUIRE(rest.size() == 4);
  for (const auto& kv : rest) {
    INFO("crease " << kv.first.first << "-" << kv.first.second);
    CHECK(kv.first.first == 0);  // the four creases meet at vertex 0
    CHECK(std::abs(kv.second - M_PI) <= 1e-12);
  }
  CHECK(std::abs(energy_at_rest(m)) <= 1e-24);
  // N5B8 also works on these (convex) quads: one centre node each.
  CHECK(oristudio::triangulate(p, oristudio::PanelScheme::N5B8).nodes.rows() == 13);
}

TEST_CASE("fold-file: the flat square twist", "[fold-file]") {
  const Pattern p = load("square_twist_flat.fold");
  REQUIRE(p.num_nodes() == 16);
  CHECK(p.nodes.col(2).cwiseAbs().maxCoeff() == 0.0);
  CHECK(p.faces.size() == 9);
  REQUIRE(p.edges.size() == 24);
  check_edges_cover_faces(p);
  int m_count = 0, v_count = 0, b_count = 0;
  for (const auto& e : p.edges) (e.assignment == 'M' ? m_count : e.assignment == 'V' ? v_count : b_count)++;
  CHECK(m_count == 4);
  CHECK(v_count == 8);
  CHECK(b_count == 12);
  CHECK(set_of(p, "interior") == std::vector<int>{0, 1, 2, 3});
  CHECK(set_of(p, "corners") == std::vector<int>{12, 13, 14, 15});
  CHECK(set_of(p, "boundary").size() == 12);

  const auto tri = oristudio::triangulate(p, oristudio::PanelScheme::N4B5);
  CHECK(tri.triangles.size() == 18);
  for (const char* mode : {"geometry", "fold-angle"}) {  // edges_foldAngle is all 0 here
    INFO("rest_angles = " << mode);
    const auto m = model_of(load("square_twist_flat.fold", {{"rest_angles", std::string(mode)}}));
    const Counts c = count(m);
    CHECK(c.bars == 33);  // 24 edges + 9 diagonals
    CHECK(c.fold == 12);
    CHECK(c.bend == 9);
    for (const auto& kv : fold_rest_angles(m)) CHECK(std::abs(kv.second - M_PI) <= 1e-12);
    CHECK(std::abs(energy_at_rest(m)) <= 1e-24);
  }
}

TEST_CASE("fold-file: the folded square twist: rest angles from geometry and fold angles agree", "[fold-file]") {
  const Pattern flat = load("square_twist_flat.fold");
  const Pattern geo = load("square_twist_folded.fold");
  const Pattern ang = load("square_twist_folded.fold", {{"rest_angles", std::string("fold-angle")}});
  REQUIRE(geo.num_nodes() == 16);
  CHECK(geo.nodes.col(2).cwiseAbs().maxCoeff() > 0.1);
  // Same crease pattern, lifted: x and y are the flat file's.
  CHECK((geo.nodes.leftCols(2) - flat.nodes.leftCols(2)).cwiseAbs().maxCoeff() == 0.0);
  CHECK(geo.faces == flat.faces);
  REQUIRE(geo.edges.size() == flat.edges.size());
  for (size_t e = 0; e < geo.edges.size(); ++e) {
    CHECK(geo.edges[e].a == flat.edges[e].a);
    CHECK(geo.edges[e].b == flat.edges[e].b);
    CHECK(std::isnan(geo.edges[e].fold_angle_deg));  // geometry: ignored
    // fold-angle: passed on for the creases (border edges have no hinge).
    CHECK(std::isnan(ang.edges[e].fold_angle_deg) == (ang.edges[e].assignment == 'B'));
  }

  const auto mg = model_of(geo);
  const auto ma = model_of(ang);
  CHECK(count(mg).fold == 12);
  CHECK(count(mg).bend == 9);
  CHECK(count(mg).bars == 33);
  const auto rg = fold_rest_angles(mg);
  const auto ra = fold_rest_angles(ma);
  REQUIRE(rg.size() == 12);
  REQUIRE(ra.size() == 12);
  const auto asg = assignments(geo);
  int mountains = 0;
  for (const auto& kv : rg) {
    INFO("crease " << kv.first.first << "-" << kv.first.second << " '" << asg.at(kv.first) << "'");
    REQUIRE(ra.count(kv.first));
    CHECK(std::abs(kv.second - ra.at(kv.first)) <= 1e-9);
    if (asg.at(kv.first) == 'M') {
      CHECK(kv.second > M_PI + 1e-3);
      ++mountains;
    } else {
      CHECK(asg.at(kv.first) == 'V');
      CHECK(kv.second < M_PI - 1e-3);
    }
  }
  CHECK(mountains == 2);
  // Hinges built from the fold angles are fixed; from geometry they follow X0.
  for (const auto& h : ma.hinges)
    if (ma.families[h.family].name == "fold") CHECK_FALSE(h.rest_from_geometry);
  // Panels are planar: zero energy at u = 0 for both (bend hinges rest flat).
  CHECK(std::abs(energy_at_rest(mg)) <= 1e-20);
  CHECK(std::abs(energy_at_rest(ma)) <= 1e-20);

  // scale multiplies the coordinates and leaves the angles alone.
  const Pattern big = load("square_twist_folded.fold", {{"scale", 2.5}});
  CHECK((big.nodes - 2.5 * geo.nodes).cwiseAbs().maxCoeff() <= 1e-15);
  const auto rb = fold_rest_angles(model_of(big));
  for (const auto& kv : rg) CHECK(std::abs(rb.at(kv.first) - kv.second) <= 1e-12);
}

TEST_CASE("fold-file: a non-convex (L-shaped) panel and unlisted face edges", "[fold-file]") {
  const Pattern p = load("l_shape.fold");
  REQUIRE(p.num_nodes() == 8);
  REQUIRE(p.faces.size() == 2);
  CHECK(p.faces[0].size() == 6);
  // The listed crease first, then the 8 face edges the file does not list (all border).
  REQUIRE(p.edges.size() == 9);
  CHECK(p.edges[0].assignment == 'V');
  CHECK(key(p.edges[0].a, p.edges[0].b) == key(1, 2));
  for (size_t e = 1; e < p.edges.size(); ++e) CHECK(p.edges[e].assignment == 'B');
  check_edges_cover_faces(p);
  CHECK(set_of(p, "interior").empty());
  CHECK(set_of(p, "corners") == std::vector<int>{0, 3, 4, 5, 6, 7});  // 1 and 2 lie on straight sides

  const auto tri = oristudio::triangulate(p, oristudio::PanelScheme::N4B5);
  REQUIRE(tri.triangles.size() == 6);
  double area = 0;
  for (const auto& t : tri.triangles) {
    const Eigen::Vector3d a = tri.nodes.row(t[0]), b = tri.nodes.row(t[1]), c = tri.nodes.row(t[2]);
    const double z = (b - a).cross(c - a).z() / 2;
    CHECK(z > 0);  // counter-clockwise like the face
    area += z;
  }
  CHECK(area == Approx(4.0).epsilon(1e-12));  // L (3) + square (1): no triangle outside
  const auto m = model_of(p);
  const Counts c = count(m);
  CHECK(c.bars == 13);  // 9 edges + 3 + 1 diagonals
  CHECK(c.fold == 1);
  CHECK(c.bend == 4);
  for (const auto& kv : fold_rest_angles(m)) CHECK(std::abs(kv.second - M_PI) <= 1e-12);
  CHECK(std::abs(energy_at_rest(m)) <= 1e-24);
}

TEST_CASE("fold-file: frames (key frame, inheritance, complete frames)", "[fold-file]") {
  // Key frame: no edges in the file, derived from the faces.
  for (long k : {-1L, 0L}) {
    const Pattern p = load("frames.fold", {{"frame", k}});
    REQUIRE(p.num_nodes() == 6);
    CHECK(p.nodes.col(2).cwiseAbs().maxCoeff() == 0.0);
    REQUIRE(p.edges.size() == 7);
    const std::string letters = "BUBBBBB";  // order of first appearance in the faces
    for (size_t e = 0; e < 7; ++e) CHECK(p.edges[e].assignment == letters[e]);
    CHECK(key(p.edges[1].a, p.edges[1].b) == key(1, 2));
  }
  // Frame 1 overrides the coordinates and the edges, inherits the faces (and the key frame's
  // "2D" attribute, which is checked against the key frame's own coordinates only).
  const Pattern f1 = load("frames.fold", {{"frame", 1L}});
  REQUIRE(f1.num_nodes() == 6);
  CHECK(f1.nodes(4, 2) == 0.5);
  CHECK(f1.faces.size() == 2);
  REQUIRE(f1.edges.size() == 7);
  CHECK(f1.edges[0].assignment == 'V');
  for (const char* mode : {"geometry", "fold-angle"}) {
    INFO("rest_angles = " << mode);
    const auto m = model_of(load("frames.fold", {{"frame", 1L}, {"rest_angles", std::string(mode)}}));
    const auto r = fold_rest_angles(m);
    REQUIRE(r.size() == 1);
    CHECK(std::abs(r.at(key(1, 2)) - (M_PI - M_PI / 6)) <= 1e-12);
    CHECK(std::abs(energy_at_rest(m)) <= 1e-24);
  }
  // Frame 4 inherits frame 1 (coordinates, edges), which inherits the key frame (faces).
  const Pattern f4 = load("frames.fold", {{"frame", 4L}, {"rest_angles", std::string("fold-angle")}});
  CHECK((f4.nodes - f1.nodes).cwiseAbs().maxCoeff() == 0.0);
  CHECK(f4.edges[0].fold_angle_deg == 20.0);
  CHECK(std::abs(fold_rest_angles(model_of(f4)).at(key(1, 2)) - (M_PI - M_PI / 9)) <= 1e-12);
  // Frame 2 is complete on its own.
  const Pattern f2 = load("frames.fold", {{"frame", 2L}});
  CHECK(f2.num_nodes() == 3);
  CHECK(f2.faces.size() == 1);
  CHECK(f2.edges.size() == 3);
  // Frame 3 does not inherit and lacks faces; frame 5 does not exist.
  const std::string e3 = load_error("frames.fold", {{"frame", 3L}});
  CHECK_THAT(e3, Catch::Contains("frames.fold: file_frames[2].faces_vertices is missing"));
  CHECK_THAT(e3, Catch::Contains("frame_inherit"));
  CHECK_THAT(load_error("frames.fold", {{"frame", 5L}}),
             Catch::Contains("frame = 5 but the file has file_frames with 4 entries"));
  CHECK_THAT(load_error("degree4_flat.fold", {{"frame", 1L}}),
             Catch::Contains("frame = 1 but the file has no file_frames"));
}

TEST_CASE("fold-file: a cut ('C') edge becomes a slit", "[fold-file]") {
  const Pattern p = load("slit.fold");
  // The slit separates vertex 1 (on the sheet's edge) into two nodes; the centre is its end.
  REQUIRE(p.num_nodes() == 10);
  CHECK((p.nodes.row(9) - p.nodes.row(1)).norm() == 0.0);
  CHECK(p.faces[0] == std::vector<int>{0, 7, 8, 1});
  CHECK(p.faces[1] == std::vector<int>{0, 9, 2, 3});
  REQUIRE(p.edges.size() == 13);
  for (const auto& e : p.edges) CHECK(e.assignment != 'C');
  const auto asg = assignments(p);
  CHECK(asg.at(key(0, 1)) == 'B');
  CHECK(asg.at(key(0, 9)) == 'B');
  CHECK(asg.at(key(9, 2)) == 'B');
  check_edges_cover_faces(p);
  CHECK(set_of(p, "interior").empty());
  const auto boundary = set_of(p, "boundary");
  CHECK(std::find(boundary.begin(), boundary.end(), 0) != boundary.end());

  const auto m = model_of(p);
  const Counts c = count(m);
  CHECK(c.bars == 17);  // 13 edges + 4 diagonals
  CHECK(c.fold == 3);   // M 0-3, V 0-5, V 0-7; no hinge across the slit
  CHECK(c.bend == 4);
  const auto r = fold_rest_angles(m);
  CHECK(r.count(key(0, 3)));
  CHECK(r.count(key(0, 5)));
  CHECK(r.count(key(0, 7)));
  CHECK(std::abs(energy_at_rest(m)) <= 1e-24);
}

TEST_CASE("fold-file: every problem names the file, the field and the index", "[fold-file]") {
  struct Case {
    const char* file;
    std::vector<std::string> expect;
    Values extra;
  };
  const std::vector<Case> cases = {
      {"missing_vertices_coords.fold", {"vertices_coords is missing"}, {}},
      {"missing_faces.fold", {"faces_vertices is missing", "panels"}, {}},
      {"bad_face_index.fold", {"faces_vertices[1][2] = 7 is not a vertex (vertices_coords has 6 entries)"}, {}},
      {"assignment_length.fold", {"edges_assignment has 6 entries but edges_vertices has 7"}, {}},
      {"bad_assignment.fold", {"edges_assignment[1] = 'X' is not one of M, V, F, B, U, C, J"}, {}},
      {"lowercase_assignment.fold", {"edges_assignment[1] = 'm' is not one of M, V, F, B, U, C, J", "upper-case"}, {}},
      {"bad_coord_count.fold", {"vertices_coords[2] has 1 coordinate (need 2 or 3)"}, {}},
      {"invalid_json.fold", {"not valid JSON at line 4 column "}, {}},
      {"edge_not_in_face.fold", {"edges_vertices[7] = [0, 2] is not an edge of any face"}, {}},
      {"duplicate_vertex_face.fold", {"faces_vertices[0] repeats vertex 1 (at positions 1 and 3)"}, {}},
      {"zero_length_edge.fold", {"faces_vertices[0]: its edge 2-3 has zero length"}, {}},
      {"fold_angle_sign.fold", {"edges_foldAngle[0] = 30 is positive (a valley) but edges_assignment[0] = 'M'"}, {}},
      {"interior_border.fold", {"edges_assignment[1] = 'B' but edge 1-2 is shared by faces 0 and 1"}, {}},
      {"inconsistent_orientation.fold",
       {"faces_vertices[0] and faces_vertices[1] run along edge 1-2 (edges_vertices[0]) in the same direction"},
       {{"rest_angles", std::string("fold-angle")}}},
      {"degree4_flat.fold",
       {"rest_angles = fold-angle but the frame has no edges_foldAngle"},
       {{"rest_angles", std::string("fold-angle")}}},
      {"z_in_2d.fold", {"vertices_coords[2] has z = 0.25 but frame_attributes says \"2D\""}, {}},
      {"bad_faces_edges.fold", {"faces_edges[1][2] = 1 is edge 1-2, but side 2 of faces_vertices[1] joins 5-2"}, {}},
      {"does_not_exist.fold", {"cannot open"}, {}},
      // A number too large for a double names its field (no bare
      // "[json.exception.out_of_range.406]"); a bow-tie face is called self-intersecting.
      {"number_overflow.fold", {"vertices_coords[2][1]: the number 1e999 is too large for a double"}, {}},
      {"bowtie_face.fold", {"faces_vertices[0] is self-intersecting", "bow-tie"}, {}},
      {"crossing_face.fold", {"faces_vertices[0] is self-intersecting: its edges 0-1 and 2-3 cross"}, {}},
      {"collinear_face.fold", {"faces_vertices[0] has zero area (its vertices are collinear)"}, {}},
      {"deep_nesting.fold", {"vertices_coords", "nests deeper than 64 levels"}, {}},
  };
  for (const auto& c : cases) {
    const std::string msg = load_error(c.file, c.extra);
    INFO(c.file << ": " << msg);
    CHECK(msg.rfind(fold_path(c.file) + ": ", 0) == 0);  // starts with the file's path
    for (const auto& s : c.expect) CHECK_THAT(msg, Catch::Contains(s));
    CHECK_THAT(msg, !Catch::Contains("json.exception"));
  }
  // No path at all.
  {
    const auto& e = fold_entry();
    oristudio::ParamSet p;
    p.set("file", std::string());
    std::string err;
    REQUIRE(p.complete(e.params(), &err));
    CHECK_THROWS_WITH(reinterpret_cast<oristudio::PatternFactory>(e.factory)(p),
                      Catch::Contains("fold-file: file is empty"));
  }
  // A folder is not a file.
  CHECK_THAT(load_error(""), Catch::Contains("is a directory"));
  // The inconsistently oriented file is fine when rest angles come from the geometry.
  CHECK(count(model_of(load("inconsistent_orientation.fold"))).fold == 1);
}

TEST_CASE("fold-file: JSON errors report line and column", "[fold-file]") {
  // invalid_json.fold: line 3 ends without the comma; the parser stops on line 4's string.
  const std::string msg = load_error("invalid_json.fold");
  INFO(msg);
  CHECK_THAT(msg, Catch::Contains("line 4 column 18"));
}

TEST_CASE("fold-file: workflows/fold-square-twist.yaml runs end to end (CLI, from the repo root)", "[fold-file][cli]") {
  namespace fs = std::filesystem;
  const fs::path cli = ORISTUDIO_CLI;
  if (!fs::exists(cli)) {
    WARN("oristudio is not built (" << cli.string() << "): skipping the end-to-end run");
    return;
  }
  const fs::path out = fs::path(ORISTUDIO_BINARY_DIR) / "test-tmp" / ("fold_file_" + std::to_string(getpid()));
  fs::remove_all(out);
  // The workflow's `file:` is relative to the current directory: run from the repository root.
  const std::string cmd = "cd '" + std::string(ORISTUDIO_SOURCE_DIR) + "' && env -u ORISTUDIO_PLUGIN_PATH '" +
                          cli.string() + "' run workflows/fold-square-twist.yaml -o '" + out.string() +
                          "' --set output.png=false --set output.vtu=false --set output.plots=false" +
                          " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  REQUIRE(status != -1);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  std::ifstream in(out / "summary.json");
  REQUIRE(in.good());
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s.at("status") == "converged");
  const auto& fin = s.at("analysis").at("initial").at("final");
  // The prescribed displacement as written (vertex 0, z: -0.4), signed; it was the norm 0.4.
  CHECK(fin.at("displacement").get<double>() == Approx(-0.4));
  CHECK(fin.at("E_total").get<double>() > 0);
  CHECK(fin.at("E_fold").get<double>() > 0);
  in.close();
  fs::remove_all(out);
}
