// Exports (docs/outputs.md, "Exports"): a run of MERLIN's Miura folding writes FOLD, OBJ and
// binary STL; each is read back: the FOLD file by the studio's own importer (fold-file, key frame
// and folded frames), the OBJ by obj-file, the STL by a reader of the format written here; the
// thick STL is a closed, consistently oriented solid of the expected volume.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>

#include <nlohmann/json.hpp>

#include "model/elements.h"
#include "model/model_builder.h"

#include "support/cli_util.h"
#include "outputs/export_mesh.h"
#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;
using namespace clitest;
using json = nlohmann::json;

namespace {

struct StlMesh {
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  std::vector<Eigen::Vector3d> normals;
};

// Binary STL as the format defines it (80-byte header, count, 50 bytes per triangle).
StlMesh read_stl(const std::string& bytes) {
  StlMesh m;
  REQUIRE(bytes.size() >= 84);
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  REQUIRE(bytes.size() == 84 + 50 * size_t(n));
  for (uint32_t t = 0; t < n; ++t) {
    float f[12];
    std::memcpy(f, bytes.data() + 84 + 50 * t, 48);
    m.normals.push_back(Eigen::Vector3d(f[0], f[1], f[2]));
    std::array<Eigen::Vector3d, 3> tri;
    for (int v = 0; v < 3; ++v) tri[v] = Eigen::Vector3d(f[3 + 3 * v], f[4 + 3 * v], f[5 + 3 * v]);
    m.tris.push_back(tri);
  }
  return m;
}

// Vertices welded by their float coordinates (STL has no indices).
struct Welded {
  std::vector<std::array<int, 3>> F;
  std::vector<Eigen::Vector3d> V;
};
Welded weld(const StlMesh& m) {
  Welded w;
  std::map<std::array<float, 3>, int> id;
  for (const auto& t : m.tris) {
    std::array<int, 3> f;
    for (int v = 0; v < 3; ++v) {
      const std::array<float, 3> k = {float(t[v].x()), float(t[v].y()), float(t[v].z())};
      auto it = id.emplace(k, int(w.V.size()));
      if (it.second) w.V.push_back(t[v]);
      f[v] = it.first->second;
    }
    w.F.push_back(f);
  }
  return w;
}

// Each undirected edge in exactly two triangles, once in each direction: closed and oriented.
bool closed_and_oriented(const std::vector<std::array<int, 3>>& F) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : F)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& d : directed)
    if (d.second != 1 || directed.count({d.first.second, d.first.first}) == 0 ||
        directed.at({d.first.second, d.first.first}) != 1)
      return false;
  return true;
}

double signed_volume(const StlMesh& m) {
  double v = 0;
  for (const auto& t : m.tris) v += t[0].dot(t[1].cross(t[2])) / 6;
  return v;
}

Pattern import(PluginLoader& loader, const std::string& plugin, const fs::path& file,
               std::map<std::string, ParamValue> extra = {}) {
  ParamSet p;
  p.set("file", file.string());
  for (const auto& kv : extra) p.set(kv.first, kv.second);
  std::string err;
  const bool ok = p.complete(loader.get(PluginKind::Pattern, plugin).params, &err);
  INFO(err);
  REQUIRE(ok);
  return loader.make_pattern(plugin, p)->generate();
}

// The MERLIN Miura folding run, once, with every export and a 0.05 sheet.
const fs::path& folding_run() {
  static const fs::path out = [] {
    const fs::path dir = scratch("exports");
    const fs::path o = dir / "out";
    const int rc = run(args({"run", workflow("merlin-folding.yaml").string(), "-o", o.string(), "--set",
                             "output.fold={every: 5, simulator: true}", "--set", "output.obj=true", "--set",
                             "output.stl=true", "--set", "output.mesh={states: ends, thickness: 0.05}"}),
                       dir);
    REQUIRE(rc == 0);
    return o;
  }();
  return out;
}

}  // namespace

TEST_CASE("exports are listed in summary.json and named by design and increment", "[exports]") {
  const json s = json::parse(slurp(folding_run() / "summary.json"));
  std::vector<std::string> files = s["files"];
  for (const char* f :
       {"export_initial/initial.fold", "export_initial/initial_0000.obj", "export_initial/initial_0020.obj",
        "export_initial/initial_0000.stl", "export_initial/initial_0020.stl"}) {
    INFO(f);
    CHECK(std::find(files.begin(), files.end(), f) != files.end());
    CHECK(fs::exists(folding_run() / f));
  }
  CHECK(s["settings"]["output.mesh.thickness"] == 0.05);
  CHECK(s["settings"]["output.fold.every"] == 5);
}

// Origami Simulator (js/importer.js, js/pattern.js) reads a FOLD file's top level only, needs
// vertices_coords, edges_vertices, edges_assignment and faces_vertices there, folds the given
// coordinates towards edges_foldAngle (degrees, + valley) and makes creases of M, V and F edges
// only (U and B edges hinge freely). scripts/check-origami-simulator.sh opens the file in the app.
TEST_CASE("the Origami Simulator file: the crease pattern folding to the last frame's angles", "[exports]") {
  const json s = json::parse(slurp(folding_run() / "summary.json"));
  std::vector<std::string> files = s["files"];
  CHECK(std::find(files.begin(), files.end(), "export_initial/initial_simulator.fold") != files.end());
  const json d = json::parse(slurp(folding_run() / "export_initial/initial.fold"));
  const json os = json::parse(slurp(folding_run() / "export_initial/initial_simulator.fold"));
  CHECK(!os.contains("file_frames"));
  CHECK(os["frame_classes"] == json{"creasePattern"});
  for (const char* k : {"vertices_coords", "edges_vertices", "faces_vertices"}) {
    INFO(k);
    CHECK(os[k] == d[k]);  // the key frame's: the app folds from the crease pattern
  }
  const json& last = d["file_frames"].back();
  CHECK(os["oristudio:target"]["oristudio:increment"] == last["oristudio:increment"]);
  const std::vector<double> want = last["edges_foldAngle"], got = os["edges_foldAngle"];
  const std::vector<std::string> asg = os["edges_assignment"];
  REQUIRE(got.size() == d["edges_vertices"].size());
  REQUIRE(asg.size() == got.size());
  double largest = 0;
  int creases = 0;
  for (size_t e = 0; e < got.size(); ++e) {
    INFO("edge " << e << ": " << asg[e] << " " << got[e]);
    CHECK(got[e] == want[e]);
    largest = std::max(largest, std::abs(got[e]));
    if (asg[e] == "M") CHECK(got[e] < 0);
    if (asg[e] == "V") CHECK(got[e] > 0);
    if (got[e] != 0) CHECK((asg[e] == "M" || asg[e] == "V" || asg[e] == "F"));  // a crease in the app
    creases += asg[e] == "M" || asg[e] == "V";
  }
  CHECK(creases == 180);
  CHECK(largest > 10);  // degrees: in radians no angle is above pi
  CHECK(largest < 180);
}

TEST_CASE("the FOLD file's key frame reads back as the crease pattern", "[exports]") {
  const fs::path file = folding_run() / "export_initial/initial.fold";
  const json d = json::parse(slurp(file));
  CHECK(d["file_spec"] == 1.2);
  CHECK(d["frame_classes"] == json{"creasePattern"});
  REQUIRE(d["file_frames"].size() == 4);  // increments 5, 10, 15, 20
  PluginLoader loader;
  const Workflow w = load_workflow(workflow("merlin-folding.yaml").string(), {}, loader);
  const Pattern original = SceneBuilder(loader, w.scene).pattern();
  const Pattern back = import(loader, "fold-file", file, {{"frame", 0L}});
  REQUIRE(back.num_nodes() == original.num_nodes());
  CHECK((back.nodes - original.nodes).cwiseAbs().maxCoeff() == 0);  // JSON keeps every digit
  CHECK(back.faces == original.faces);
  std::map<std::pair<int, int>, char> asg;
  for (const auto& e : original.edges) asg[{std::min(e.a, e.b), std::max(e.a, e.b)}] = e.assignment;
  int creases = 0;
  for (const auto& e : back.edges) {
    const auto k = std::make_pair(std::min(e.a, e.b), std::max(e.a, e.b));
    if (asg.count(k)) CHECK(e.assignment == asg[k]);
    creases += e.assignment == 'M' || e.assignment == 'V';
  }
  CHECK(creases == 180);  // 10 x 10 panels: 2 x 10 x 9 interior edges
}

TEST_CASE("the FOLD file's folded frames read back with fold angles that are their geometry's", "[exports]") {
  const fs::path file = folding_run() / "export_initial/initial.fold";
  const json d = json::parse(slurp(file));
  PluginLoader loader;
  const Workflow w = load_workflow(workflow("merlin-folding.yaml").string(), {}, loader);
  const Pattern original = SceneBuilder(loader, w.scene).pattern();
  for (long frame : {1L, 4L}) {
    INFO("frame " << frame);
    const json& f = d["file_frames"][frame - 1];
    CHECK(f["frame_inherit"] == true);
    CHECK(f["frame_parent"] == 0);
    CHECK(f["oristudio:increment"] == 5 * frame);
    // The importer's fold-angle rest angles (theta0 = pi - foldAngle on its own hinges) are the
    // dihedral angles of the frame's coordinates: the sign convention is the core's.
    const Pattern p = import(loader, "fold-file", file, {{"frame", frame}, {"rest_angles", std::string("fold-angle")}});
    CHECK((p.nodes.row(120).transpose() -
           Eigen::Vector3d(f["vertices_coords"][120][0], f["vertices_coords"][120][1], f["vertices_coords"][120][2]))
              .norm() == 0);
    const Triangulation t = triangulate(p, PanelScheme::N4B5);
    std::map<std::pair<int, int>, char> asg;
    for (const auto& e : original.edges) asg[{std::min(e.a, e.b), std::max(e.a, e.b)}] = e.assignment;
    int folds = 0, agree = 0;
    for (const auto& h : t.hinges) {
      if (std::isnan(h.rest_angle)) continue;
      const auto x = [&](int i) -> Eigen::Vector3d { return p.nodes.row(i).transpose(); };
      const double theta = dihedral_angle(x(h.j), x(h.k), x(h.i), x(h.l), nullptr, nullptr);
      CHECK(std::remainder(theta - h.rest_angle, 2 * M_PI) == Approx(0).margin(1e-9));
      if (h.family != "fold") continue;
      ++folds;
      // The Miura folds as assigned: valleys below pi (towards the normal), mountains above.
      const char a = asg.at({std::min(h.j, h.k), std::max(h.j, h.k)});
      agree += (a == 'V' && theta < M_PI - 0.05) || (a == 'M' && theta > M_PI + 0.05);
    }
    CHECK(folds == 180);
    CHECK(agree == 180);
    CHECK(!f.contains("edges_assignment"));  // no crease folds against its assignment
  }
}

TEST_CASE("the OBJ reads back through obj-file with one group per panel", "[exports]") {
  const fs::path file = folding_run() / "export_initial/initial_0020.obj";
  const std::string text = slurp(file);
  size_t groups = 0;
  for (size_t at = text.find("\ng panel_"); at != std::string::npos; at = text.find("\ng panel_", at + 1)) ++groups;
  CHECK(groups == 100);  // 10 x 10 panels
  CHECK(text.find("\ng side\n") != std::string::npos);
  PluginLoader loader;
  const Pattern back = import(loader, "obj-file", file);
  // The solid: top and bottom copies of the 121 nodes; 2 x 200 panel triangles + 2 per boundary edge (40).
  CHECK(back.num_nodes() == 242);
  CHECK(back.faces.size() == 400 + 80);
  // The final state's far corner, offset by t/2: read from the FOLD file's last frame.
  const json d = json::parse(slurp(folding_run() / "export_initial/initial.fold"));
  const json& c = d["file_frames"][3]["vertices_coords"][120];
  const Eigen::Vector3d mid(c[0], c[1], c[2]);
  const Eigen::Vector3d top = back.nodes.row(120).transpose(), bottom = back.nodes.row(241).transpose();
  CHECK((0.5 * (top + bottom) - mid).norm() == Approx(0).margin(1e-12));
  // t, up to 1/cos(half the corner panel's bend along its diagonal), which is tiny.
  CHECK((top - bottom).norm() == Approx(0.05).epsilon(1e-6));
  CHECK((top - bottom).norm() >= 0.05 * (1 - 1e-15));
}

TEST_CASE("the thick STL is a closed, outward-oriented solid of the sheet's volume", "[exports]") {
  for (const char* name : {"initial_0000.stl", "initial_0020.stl"}) {
    INFO(name);
    const StlMesh m = read_stl(slurp(folding_run() / "export_initial" / name));
    CHECK(m.tris.size() == 480);
    const Welded w = weld(m);
    CHECK(w.V.size() == 242);
    CHECK(closed_and_oriented(w.F));
    // Volume: about thickness x the mid-surface's area, which is half the area of top and bottom
    // (the side walls, 0.05 x the perimeter, are under 1 % of it).
    double surfaces = 0;
    for (const auto& t : m.tris) surfaces += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
    const double V = signed_volume(m);
    CHECK(V > 0);
    CHECK(V == Approx(0.05 * surfaces / 2).epsilon(0.02));
    // ... and t times the sheet's area, 100 parallelograms 2 x 2 at 60 degrees (MERLIN's
    // ConfigMiura(5, 5, 60, 2, 2, 15)): the bars barely stretch, the offset keeps the panels t thick.
    CHECK(V == Approx(0.05 * 100 * 4 * std::sin(M_PI / 3)).epsilon(1e-4));
    // The normals written are the triangles' own (outward).
    for (size_t t = 0; t < m.tris.size(); ++t)
      CHECK(m.normals[t].dot((m.tris[t][1] - m.tris[t][0]).cross(m.tris[t][2] - m.tris[t][0]).normalized()) ==
            Approx(1).margin(1e-5));
  }
}

TEST_CASE("a thick sheet of one square is a closed box of volume area x t", "[exports]") {
  SheetSurface s;
  s.num_nodes = 4;
  s.triangulation.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.triangulation.triangle_face = {0, 0};
  Eigen::MatrixXd X(4, 3);
  X << 0, 0, 0, 2, 0, 0, 2, 3, 0, 0, 3, 0;
  const TriangleMesh m = sheet_mesh(s, X, 0.1);
  CHECK(m.F.size() == 4 + 8);
  CHECK(closed_and_oriented(m.F));
  double v = 0;
  const auto x = [&](int i) -> Eigen::Vector3d { return m.V.row(i).transpose(); };
  for (const auto& t : m.F) v += x(t[0]).dot(x(t[1]).cross(x(t[2]))) / 6;
  CHECK(v == Approx(0.6).epsilon(1e-12));
  CHECK(m.V.row(0).z() == Approx(0.05));
  CHECK(m.group_names == std::vector<std::string>{"panel_0", "side"});
  const StlMesh stl = read_stl(stl_binary(m, "solid header"));
  CHECK(stl_binary(m, "solid header").substr(0, 5) != "solid");  // never mistaken for ASCII STL
  CHECK(stl.tris.size() == 12);
  CHECK(signed_volume(stl) == Approx(0.6).epsilon(1e-6));
  // Thickness 0: the mid-surface itself, open.
  const TriangleMesh mid = sheet_mesh(s, X, 0);
  CHECK(mid.F.size() == 2);
  CHECK(!closed_and_oriented(mid.F));
}

TEST_CASE("fold angles follow FOLD's sign: a valley folds towards the normal side", "[exports]") {
  // Two triangles about the x axis, faces counter-clockwise seen from +z, the wings lifted.
  Pattern p;
  p.nodes.resize(4, 3);
  p.nodes << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0;
  p.faces = {{0, 1, 2}, {1, 0, 3}};
  p.edges = {{0, 1, 'V'}};
  SheetSurface s;
  s.triangulation = triangulate(p, PanelScheme::N4B5);
  s.num_nodes = 4;
  const auto edges = fold_edges(p);
  REQUIRE(edges.size() == 5);  // the crease, then the four boundary edges
  CHECK(edges[0].assignment == 'V');
  CHECK(edges[1].assignment == 'B');
  const double a = 0.3;  // each wing rotated by a: fold angle 2a
  Eigen::MatrixXd X = p.nodes;
  X.row(2) << 0.5, std::cos(a), std::sin(a);
  X.row(3) << 0.5, -std::cos(a), std::sin(a);
  const auto up = fold_angles_deg(s, edges, X);
  CHECK(up[0] == Approx(2 * a * 180 / M_PI).epsilon(1e-12));
  CHECK(up[1] == 0);
  X(2, 2) = X(3, 2) = -std::sin(a);
  CHECK(fold_angles_deg(s, edges, X)[0] == Approx(-2 * a * 180 / M_PI).epsilon(1e-12));
  CHECK(fold_angles_deg(s, edges, p.nodes)[0] == 0);
}

TEST_CASE("a staged run exports each stage's optimum as the stage ends", "[exports]") {
  const fs::path dir = scratch("exports_staged");
  const fs::path o = dir / "out";
  const int rc =
      run(args({"run", workflow("miura-unit-staged.yaml").string(), "-o", o.string(), "--set", "stages.count=1",
                "--set", "analysis.increments=20", "--set", "output.fold=true", "--set", "output.stl=true"}),
          dir);
  REQUIRE(rc == 0);
  const json s = json::parse(slurp(o / "summary.json"));
  std::vector<std::string> files = s["files"];
  for (const char* f : {"stage_00/export_optimal/optimal.fold", "stage_00/export_optimal/optimal_0020.stl",
                        "stage_01/export_optimal/optimal.fold", "stage_01/export_optimal/optimal_0020.stl",
                        "export_initial/initial.fold", "export_optimal/optimal_0020.stl"}) {
    INFO(f);
    CHECK(std::find(files.begin(), files.end(), f) != files.end());
    CHECK(fs::exists(o / f));
  }
  // The last stage's optimum is the run's optimum: the same sheet.
  CHECK(slurp(o / "stage_01/export_optimal/optimal_0020.stl").substr(84) ==
        slurp(o / "export_optimal/optimal_0020.stl").substr(84));
}

TEST_CASE("a truss pattern has no sheet to export: a warning, and every other output", "[exports]") {
  const fs::path dir = scratch("exports_truss");
  const fs::path o = dir / "out";
  const int rc = run(args({"run", workflow("three-crease.yaml").string(), "-o", o.string(), "--set", "output.fold=true",
                           "--set", "output.stl=true"}),
                     dir);
  REQUIRE(rc == 0);
  const json s = json::parse(slurp(o / "summary.json"));
  REQUIRE(s["warnings"].size() == 1);
  CHECK_THAT(s["warnings"][0].get<std::string>(),
             Catch::Contains("no FOLD, OBJ or STL export: the pattern has no panels"));
  CHECK(fs::exists(o / "profile_initial.csv"));
  CHECK(!fs::exists(o / "export_initial"));
}

TEST_CASE("export options are checked like every other key", "[exports]") {
  const fs::path dir = scratch("exports_bad");
  const Child c =
      spawn({"validate", workflow("merlin-folding.yaml").string(), "--set", "output.mesh.thickness=-1"}, dir);
  CHECK(wait_for(c) == 2);
  CHECK_THAT(c.err(), Catch::Contains("output.mesh.thickness"));
  const Child d =
      spawn({"validate", workflow("merlin-folding.yaml").string(), "--set", "output.mesh.states=some"}, dir);
  CHECK(wait_for(d) == 2);
  CHECK_THAT(d.err(), Catch::Contains("output.mesh.states"));
}
