// Tests of the obj-file pattern (patterns/obj_file.cpp) on tests/data/obj/: a folded Miura of
// MERLIN2's freeform example's size (81 vertices, 64 quads; make_miura_obj.py), assignments from
// line groups and a companion file, every problem named; and the safe file reading every
// importer shares (patterns/import_file.cpp): FIFOs, devices, directories and the size limit.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "import_file.h"
#include "import_test_util.h"

namespace {

using namespace oristudio;
using namespace oristudio::test;
using Catch::Matchers::Contains;

Pattern obj(const std::string& file, const Values& extra = {}) {
  return import_pattern("obj-file", "obj/" + file, extra);
}

char assignment_of(const Pattern& p, int a, int b) {
  for (const auto& e : p.edges)
    if ((e.a == a && e.b == b) || (e.a == b && e.b == a)) return e.assignment;
  FAIL("no edge " << a << "-" << b);
  return 0;
}

}  // namespace

TEST_CASE("obj-file: a folded Miura of 81 vertices and 64 quads (MERLIN2's freeform layout)", "[obj-file]") {
  const Pattern p = obj("miura_8x8.obj");
  CHECK(p.num_nodes() == 81);
  REQUIRE(p.faces.size() == 64);
  for (const auto& f : p.faces) CHECK(f.size() == 4);
  CHECK(p.faces[0] == std::vector<int>{0, 9, 10, 1});  // OBJ vertex k is node k - 1
  CHECK(p.nodes(1, 2) > 0);
  // Interior edges are creases (U), the others the boundary.
  std::map<char, int> n;
  for (const auto& e : p.edges) n[e.assignment]++;
  CHECK(n['B'] == 32);
  CHECK(n['U'] == 2 * 8 * 7);
  CHECK(figure(p, "vertices") == 81);
  CHECK(figure(p, "faces") == 64);
  CHECK(figure(p, "edges.U") == 112);
  CHECK(p.node_sets.at("corners").size() >= 4);
  // Folded rest state: no energy at u = 0 (panels planar, bends flat, folds as the geometry).
  const Model m = linear_model(p, PanelScheme::N5B8);
  CHECK(m.energy(Eigen::VectorXd::Zero(m.num_dofs())).total() < 1e-18);
  // N5B8: one centre per quad; a short push of a middle vertex converges.
  CHECK(m.num_nodes() == 81 + 64);
  const PathResult r = push_a_little(p, 40, 0.5, PanelScheme::N5B8);
  INFO(r.summary.message);
  CHECK(r.summary.ok());
  CHECK(r.states.back().energy.total() > 0);
  // scale multiplies every coordinate.
  CHECK((obj("miura_8x8.obj", {{"scale", 2.0}}).nodes - 2 * p.nodes).norm() < 1e-12);
}

TEST_CASE("obj-file: Freeform Origami's format (v, vt, f v/vt, #e comments)", "[obj-file]") {
  const Pattern p = obj("freeform_style.obj");
  CHECK(p.num_nodes() == 6);
  CHECK(p.faces == std::vector<std::vector<int>>{{0, 1, 4, 3}, {1, 2, 5, 4}});
  CHECK(assignment_of(p, 1, 4) == 'U');
  CHECK(p.nodes(2, 2) == 0.5);
  const Model m = linear_model(p);
  CHECK(m.energy(Eigen::VectorXd::Zero(m.num_dofs())).total() < 1e-20);  // the fold rests as it is
}

TEST_CASE("obj-file: edge assignments from line groups and from a companion file", "[obj-file]") {
  const Pattern p = obj("square_groups.obj");
  CHECK(p.num_nodes() == 9);
  CHECK(assignment_of(p, 3, 4) == 'M');
  CHECK(assignment_of(p, 4, 5) == 'M');
  CHECK(assignment_of(p, 4, 7) == 'V');
  CHECK(assignment_of(p, 1, 4) == 'U');
  CHECK(assignment_of(p, 0, 1) == 'B');
  CHECK(figure(p, "assigned_edges") == 3);
  bool warned = false;
  for (const auto& w : p.report.warnings)
    warned |= w.find("square_groups.obj:25: the lines (l) of group 'notes' are ignored") != std::string::npos;
  CHECK(warned);
  // The companion file overrides the groups.
  const Pattern q = obj("square_groups.obj", {{"assignments", data_path("obj/square_groups.assign")}});
  CHECK(assignment_of(q, 1, 4) == 'F');
  CHECK(assignment_of(q, 4, 7) == 'V');
  CHECK(assignment_of(q, 3, 4) == 'M');
}

TEST_CASE("obj-file: every problem names the file, the line and the element", "[obj-file]") {
  CHECK_THAT(import_error("obj-file", "obj/bad_index.obj"),
             Contains("bad_index.obj: face 2 (line 5) uses vertex 7, but the file has 3 vertices"));
  CHECK_THAT(import_error("obj-file", "obj/free_vertex.obj"),
             Contains("free_vertex.obj: vertex 4 (line 4) is not used by any face"));
  CHECK_THAT(
      import_error("obj-file", "obj/non_manifold.obj"),
      Contains("non_manifold.obj: the faces: edge 1-2 is shared by face 1 (line 6), face 2 (line 7) and face 3"));
  CHECK_THAT(import_error("obj-file", "obj/square_groups.obj", {{"assignments", data_path("obj/bad_assign.assign")}}),
             Contains("bad_assign.assign:2: 1-9 is not an edge of any face"));
  CHECK_THAT(
      import_error("obj-file", "obj/square_groups.obj", {{"assignments", data_path("obj/boundary_inside.assign")}}),
      Contains("boundary_inside.assign:1: edge 4-5 is 'B' but is shared by face 1 (line 16) and face 3 (line 18)"));
  CHECK_THAT(import_error("obj-file", "obj/missing.obj"), Contains("missing.obj: cannot open"));
  // Ids beyond 32 bits are refused, not wrapped (tinyobjloader's atoi made 4294967299 vertex 3).
  CHECK_THAT(import_error("obj-file", "obj/huge_index.obj"),
             Contains("huge_index.obj: face 1 (line 4) uses vertex 4294967299, but the file has 3 vertices"));
  CHECK_THAT(import_error("obj-file", "obj/huge_line_index.obj"),
             Contains("huge_line_index.obj: line 7 (group 'mountain'): vertex 4294967300 does not exist (the file has "
                      "4 vertices)"));
  CHECK_THAT(import_error("obj-file", "obj/fractional_index.obj"),
             Contains("fractional_index.obj: face 1 (line 4): '3.5' is not a vertex id"));
}

TEST_CASE("importers read regular files only, up to a stated size", "[obj-file][svg-file][fold-file]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(ORISTUDIO_BINARY_DIR) / "test-tmp" / ("import_safety_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string fifo = (dir / "pipe.obj").string();
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  // A FIFO without a writer would block a plain open(); /dev/zero would never end.
  for (const std::string name : {"obj-file", "svg-file", "fold-file"}) {
    INFO(name);
    CHECK_THAT(import_error(name, fifo), Contains("pipe.obj: cannot import it: it is a FIFO (named pipe)"));
    CHECK_THAT(import_error(name, "/dev/zero"), Contains("/dev/zero: cannot import it: it is a character device"));
    CHECK_THAT(import_error(name, dir.string()), Contains("it is a directory"));
  }
  const std::string big = (dir / "big.obj").string();
  std::ofstream(big) << std::string(3 << 20, '#');
  CHECK_THROWS_WITH(oristudio::patterns::read_import_file(big, 1 << 20),
                    Contains("big.obj: the file has 3.0 MiB, more than the import limit of 1.0 MiB"));
  CHECK(oristudio::patterns::read_import_file(big).size() == (3u << 20));
  CHECK(oristudio::patterns::kMaxImportBytes == (64ull << 20));
  fs::remove_all(dir);
}
