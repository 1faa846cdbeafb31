// Ensembles through the CLI (studio/ensemble/ensemble.h, docs/ensembles.md): `oristudio sweep`
// runs every case as a full run in cases/NNNN/, records a failing case and goes on, resumes an
// interrupted ensemble, multi-starts an optimization (the three-crease structure's distinct
// optima), reports P(bistable) of imperfect copies, and writes the same ensemble.csv, byte for
// byte, serially and on 1, 2 and 3 MPI ranks.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "support/cli_util.h"
#include "support/png_pixels.h"

using namespace clitest;
using json = nlohmann::json;
using Catch::Matchers::Contains;

namespace {

// The one-crease truss (planar, cheap) pushed through its flat state: bistable when the spring
// is soft, monostable when it is stiff.
const char* kMap = R"(name: one-crease-map
pattern: {name: one-crease, params: {l0: 2.0, h0: 0.7}}
materials:
  bar: {law: linear-bar, k: 1.0}
  spring: {law: linear-spring, k: 0.025}
supports: [{nodes: supports, fix: [x, y]}]
displacements: [{nodes: joint, value: {y: -1.5}}]
analysis: {increments: 30}
ensemble:
  parameters:
    - {key: pattern.params.h0, values: [0.5, 0.7, -3]}
    - {key: materials.spring.k, from: 0.01, to: 1.0, count: 2, scale: log}
output: {dir: out/map}
)";

// kMap with its ensemble block and output folder replaced by `rest` (YAML from "ensemble:" on).
std::string map_with(const std::string& rest) {
  const std::string y = kMap;
  return y.substr(0, y.find("ensemble:")) + rest;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> v;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) v.push_back(c);
  return v;
}
// The cell of `column` in row `row` (1-based after the header) of a CSV table.
std::string cell(const std::string& table, size_t row, const std::string& column) {
  const auto l = lines(table);
  const auto h = cells(l.at(0));
  const auto c = cells(l.at(row));
  for (size_t k = 0; k < h.size(); ++k)
    if (h[k] == column) return k < c.size() ? c[k] : "";
  FAIL("no column " << column);
  return "";
}
std::string text17(double v) {
  char b[40];
  std::snprintf(b, sizeof(b), "%.17g", v);
  return b;
}

}  // namespace

TEST_CASE("sweep: each case is a full run, the table agrees with single runs, a bad case is recorded",
          "[cli][ensemble]") {
  const fs::path dir = scratch("ensemble_map");
  spit(dir / "map.yaml", kMap);
  REQUIRE(run({"sweep", "map.yaml", "-q"}, dir) == 0);
  const fs::path out = dir / "out/map";
  const std::string table = slurp(out / "ensemble.csv");
  const auto rows = lines(table);
  REQUIRE(rows.size() == 7);  // header + 3 x 2 cases
  CHECK(rows[0].rfind("case,pattern.params.h0,materials.spring.k,status,exit_code,objective,bistable,barrier,", 0) ==
        0);
  const json s = json::parse(slurp(out / "summary.json"));
  CHECK(s["kind"] == "sweep");
  CHECK(s["cases"]["total"] == 6);
  CHECK(s["cases"]["failed"] == 2);  // h0 = -3 (twice): outside the pattern's range
  CHECK(s["exit_code"] == 0);
  CHECK(std::find(s["files"].begin(), s["files"].end(), "ensemble.csv") != s["files"].end());
#if ORISTUDIO_HAVE_RENDER
  // Two numeric parameters: the verdict map, a PNG listed in the summary.
  CHECK(slurp(out / "ensemble_map.png").substr(0, 4) == "\x89PNG");
  CHECK(std::find(s["files"].begin(), s["files"].end(), "ensemble_map.png") != s["files"].end());
#endif
  for (int r = 5; r <= 6; ++r) {
    CHECK(cell(table, r, "status") == "invalid");
    CHECK(cell(table, r, "exit_code") == "2");
    CHECK_THAT(rows[r], Contains("h0"));
  }
  // Soft spring: bistable; stiff spring: monostable (the verdict differs across the map).
  CHECK(cell(table, 1, "bistable") == "1");
  CHECK(cell(table, 2, "bistable") == "0");
  // Every case that ran has its own complete run folder; case 3 equals a single run of its values.
  for (int k = 0; k < 4; ++k) CHECK(fs::exists(out / "cases" / ("000" + std::to_string(k)) / "summary.json"));
  const std::string h0 = cell(table, 4, "pattern.params.h0"), k = cell(table, 4, "materials.spring.k");
  REQUIRE(run(args({"run", "map.yaml", "-o", "single", "--set", "ensemble=~", "--set", "pattern.params.h0=" + h0,
                    "--set", "materials.spring.k=" + k}),
              dir) == 0);
  const json one = json::parse(slurp(dir / "single/summary.json"));
  CHECK(text17(one["energy_barrier"].get<double>()) == cell(table, 4, "barrier"));
  CHECK((one["bistable"].get<bool>() ? "1" : "0") == cell(table, 4, "bistable"));
  if (one["bistable"].get<bool>())
    CHECK(text17(one["second_state"]["energy"].get<double>()) == cell(table, 4, "second_energy"));
}

TEST_CASE("sweep: a rerun skips the finished cases and ends with the same table", "[cli][ensemble]") {
  const fs::path dir = scratch("ensemble_resume");
  spit(dir / "map.yaml", kMap);
  REQUIRE(run({"sweep", "map.yaml", "-q"}, dir) == 0);
  const fs::path out = dir / "out/map";
  const std::string table = slurp(out / "ensemble.csv");
  const std::string kept = slurp(out / "cases/0000/summary.json");
  // As a killed ensemble leaves it: case 1 never finished, case 2 has no summary yet.
  fs::remove_all(out / "cases/0001");
  fs::remove(out / "cases/0002/summary.json");
  fs::remove(out / "summary.json");
  REQUIRE(run({"sweep", "map.yaml"}, dir) == 0);
  CHECK_THAT(slurp(dir / "child.stderr"), Contains("resuming: 2 of 6 cases finished in an earlier run"));
  CHECK(slurp(out / "cases/0000/summary.json") == kept);  // not run again
  CHECK(fs::exists(out / "cases/0001/summary.json"));
  CHECK(slurp(out / "ensemble.csv") == table);
  const json s = json::parse(slurp(out / "summary.json"));
  CHECK(s["cases"]["from_earlier_run"] == 2);
  // --restart runs every case again; another plan (an edit) starts afresh too.
  REQUIRE(run({"sweep", "map.yaml", "--restart", "-q"}, dir) == 0);
  CHECK(slurp(out / "cases/0000/summary.json") != kept);
  CHECK(slurp(out / "ensemble.csv") == table);
  REQUIRE(run({"sweep", "map.yaml", "--set", "analysis.increments=20"}, dir) == 0);
  CHECK_THAT(slurp(dir / "child.stderr"), !Contains("resuming"));
}

TEST_CASE("sweep: bad ensemble blocks are bad input with their location; nothing is written", "[cli][ensemble]") {
  const fs::path dir = scratch("ensemble_bad");
  spit(dir / "map.yaml", kMap);
  SECTION("a swept key that is not a workflow key") {
    CHECK(run({"sweep", "map.yaml", "--set", "ensemble.parameters.0.key=pattern.params.nope"}, dir) == 2);
    CHECK_THAT(slurp(dir / "child.stderr"),
               Contains("pattern.params") && Contains("nope") && Contains("no case of the ensemble"));
  }
  SECTION("a sample over a list") {
    CHECK(run({"sweep", "map.yaml", "--set", "ensemble.sample=lhs"}, dir) == 2);
    CHECK_THAT(slurp(dir / "child.stderr"),
               Contains("map.yaml:11:7: ensemble.parameters[0]: a sample (lhs) needs a range"));
  }
  SECTION("an unknown key of the block") {
    CHECK(run({"sweep", "map.yaml", "--set", "ensemble.sead=3"}, dir) == 2);
    CHECK_THAT(slurp(dir / "child.stderr"), Contains("ensemble.sead") && Contains("seed"));
  }
  SECTION("no ensemble block") {
    CHECK(run({"sweep", "map.yaml", "--unset", "ensemble"}, dir) == 2);
    CHECK_THAT(slurp(dir / "child.stderr"), Contains("no ensemble block"));
  }
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("sweep: a multi-start of the three-crease optimization reaches one optimum from every start",
          "[cli][ensemble][multistart]") {
  const fs::path dir = scratch("ensemble_multistart");
  REQUIRE(run({"sweep", workflow("three-crease-multistart.yaml").string(), "-o", "ms", "-q", "--set",
               "ensemble.multistart.starts=6"},
              dir) == 0);
  const json m = json::parse(slurp(dir / "ms/summary.json"))["multistart"];
  CHECK(m["starts"] == 6);
  CHECK(m["converged"] == 6);
  REQUIRE(m["distinct_optima"] == 1);
  const json& o = m["optima"][0];
  CHECK(o["starts"] == 6);
  CHECK(o["objective"].get<double>() == Approx(2.617330).epsilon(1e-6));
  CHECK(o["design"]["theta10"].get<double>() == Approx(0.98924).margin(1e-4));
  CHECK(o["design"]["theta20"].get<double>() == Approx(0.55004).margin(1e-4));
  // The starts differ: the table's initial designs are a Latin hypercube of the bounds.
  const std::string table = slurp(dir / "ms/ensemble.csv");
  CHECK(cell(table, 1, "design.0.initial") != cell(table, 2, "design.0.initial"));
#if ORISTUDIO_HAVE_RENDER
  CHECK(slurp(dir / "ms/ensemble_optima.png").substr(0, 4) == "\x89PNG");
#endif
}

TEST_CASE("sweep: a multi-start of a two-storey Kresling design finds both of its optima",
          "[cli][ensemble][multistart]") {
  // Pressed from 3.0 to 2.1, the tower stores least when one storey snaps to s = 0.6 or both to
  // s = 1.05 (workflows/kresling-multistart.yaml): two basins of the second height s.
  const fs::path dir = scratch("ensemble_multistart_kresling");
  REQUIRE(run({"sweep", workflow("kresling-multistart.yaml").string(), "-o", "ms", "-q"}, dir) == 0);
  const json m = json::parse(slurp(dir / "ms/summary.json"))["multistart"];
  CHECK(m["converged"] == 6);
  REQUIRE(m["distinct_optima"] == 2);
  const json &best = m["optima"][0], &other = m["optima"][1];
  CHECK(best["design"]["second_height"].get<double>() == Approx(1.05).margin(0.01));
  CHECK(other["design"]["second_height"].get<double>() == Approx(0.6).margin(0.01));
  // Measured (6 starts, seed 2): 1.0519253 (0.2551358, 2 starts) and 0.6035425 (0.3569028, 4).
  CHECK(best["objective"].get<double>() == Approx(0.2551358).epsilon(1e-6));
  CHECK(other["objective"].get<double>() == Approx(0.3569028).epsilon(1e-6));
  CHECK(best["starts"].get<int>() + other["starts"].get<int>() == 6);
  CHECK(best["starts"].get<int>() >= 1);
  CHECK(other["starts"].get<int>() >= 1);
}

TEST_CASE("sweep: imperfect copies near the bistability boundary give P(bistable) with its sample size",
          "[cli][ensemble][imperfections]") {
  const fs::path dir = scratch("ensemble_imperfections");
  const std::string y =
      map_with("ensemble:\n  seed: 3\n  imperfections: {copies: 16, amplitude: 0.01}\noutput: {dir: out/imp}\n");
  spit(dir / "imp.yaml", y);
  // At k = 0.031 the nominal truss is near its bistability boundary (bistable at 0.030, not at 0.035).
  REQUIRE(run({"sweep", "imp.yaml", "-q", "--set", "materials.spring.k=0.031"}, dir) == 0);
  const json s = json::parse(slurp(dir / "out/imp/summary.json"));
  const json& im = s["imperfections"];
  CHECK(im["copies"] == 16);
  CHECK(im["sample_size"] == 16);
  const std::string table = slurp(dir / "out/imp/ensemble.csv");
  int bistable = 0;
  for (size_t r = 1; r <= 16; ++r) bistable += cell(table, r, "bistable") == "1";
  CHECK(im["bistable"] == bistable);
  CHECK(bistable > 0);   // the imperfections decide the verdict: some copies are bistable ...
  CHECK(bistable < 16);  // ... and some are not
  CHECK(im["p_bistable"].get<double>() == Approx(bistable / 16.0));
  CHECK(im["p_bistable_95"][0].get<double>() < im["p_bistable"].get<double>());
  CHECK(im["barrier"]["std"].get<double>() > 0);
#if ORISTUDIO_HAVE_RENDER
  // The barriers of the bistable copies, P(bistable) in the title: a PNG listed in the summary.
  CHECK(std::find(s["files"].begin(), s["files"].end(), "ensemble_imperfections.png") != s["files"].end());
  {
    REQUIRE(have_ffmpeg());  // a dependency (scripts/setup-deps.sh)
    const Pixels px = pixels(dir / "out/imp/ensemble_imperfections.png");
    CHECK(px.count(26, 153, 51, 30) > 100);  // the bistable copies' distribution, green
  }
#endif
  // A copy is reproducible from its seed alone, by a single run.
  size_t r = 1;
  while (cell(table, r, "bistable") != "1") ++r;
  REQUIRE(
      run(args({"run", "imp.yaml", "-o", "single", "--set", "ensemble=~", "--set", "materials.spring.k=0.031", "--set",
                "imperfection.amplitude=0.01", "--set", "imperfection.seed=" + cell(table, r, "imperfection.seed")}),
          dir) == 0);
  const json one = json::parse(slurp(dir / "single/summary.json"));
  CHECK(one["bistable"] == true);
  CHECK(text17(one["energy_barrier"].get<double>()) == cell(table, r, "barrier"));
}

// Two swept parameters with imperfect copies: a robustness map, each cell classed by its share
// of bistable copies (>= 95 %, <= 5 %, in between), the class colours where the cells are.
TEST_CASE("sweep: two parameters with imperfect copies give a robustness map of P(bistable)",
          "[cli][ensemble][imperfections]") {
  const fs::path dir = scratch("ensemble_robustness_map");
  const std::string y = map_with(
      "ensemble:\n  seed: 5\n  parameters:\n    - {key: materials.spring.k, values: [0.02, 0.031, 0.05]}\n"
      "    - {key: pattern.params.h0, values: [0.7, 0.72]}\n"
      "  imperfections: {copies: 4, amplitude: 0.01}\noutput: {dir: out/map2}\n");
  spit(dir / "map2.yaml", y);
  REQUIRE(run({"sweep", "map2.yaml", "-q"}, dir) == 0);
  const fs::path out = dir / "out/map2";
  const json s = json::parse(slurp(out / "summary.json"));
  CHECK(s["cases"]["total"] == 24);
  const json& list = s["sweep"]["cells"];
  REQUIRE(list.size() == 6);
  REQUIRE(lines(slurp(out / "cells.csv")).size() == 7);
  const std::string table = slurp(out / "ensemble.csv");
  int classes[3] = {0, 0, 0};  // robust, sensitive, never
  for (int c = 0; c < 6; ++c) {
    int bistable = 0;
    for (int j = 0; j < 4; ++j) bistable += cell(table, 1 + c * 4 + j, "bistable") == "1";
    CHECK(list[c]["bistable"] == bistable);
    const double p = list[c]["p_bistable"].get<double>();
    CHECK(p == Approx(bistable / 4.0));
    ++classes[p >= 0.95 ? 0 : p <= 0.05 ? 2 : 1];
  }
  CHECK(classes[0] > 0);  // soft springs: every copy bistable
  CHECK(classes[2] > 0);  // stiff springs: none
#if ORISTUDIO_HAVE_RENDER
  CHECK(std::find(s["files"].begin(), s["files"].end(), "ensemble_robustness_map.png") != s["files"].end());
  {
    REQUIRE(have_ffmpeg());  // a dependency (scripts/setup-deps.sh)
    const Pixels px = pixels(out / "ensemble_robustness_map.png");
    const int colour[3][3] = {{26, 153, 51}, {230, 153, 13}, {38, 89, 217}};
    for (int k = 0; k < 3; ++k) {
      INFO("class " << k << ": " << classes[k] << " cells");
      // A class with cells has its markers (and a legend entry); one without has neither.
      if (classes[k] > 0) CHECK(px.count(colour[k][0], colour[k][1], colour[k][2], 30) > 30);
      if (classes[k] == 0) CHECK(px.count(colour[k][0], colour[k][1], colour[k][2], 30) < 5);
    }
  }
#endif
}

#ifdef ORISTUDIO_MPIEXEC
TEST_CASE("sweep: imperfect copies of every cell give P(bistable) per cell, with the same draws in each",
          "[cli][ensemble][imperfections]") {
  const fs::path dir = scratch("ensemble_robustness");
  const std::string y = map_with(
      "ensemble:\n  seed: 5\n  parameters:\n    - {key: materials.spring.k, values: [0.02, 0.031, 0.05]}\n"
      "  imperfections: {copies: 8, amplitude: 0.01}\noutput: {dir: out/rob}\n");
  spit(dir / "rob.yaml", y);
  REQUIRE(run({"sweep", "rob.yaml", "-q"}, dir) == 0);
  const fs::path out = dir / "out/rob";
  const json s = json::parse(slurp(out / "summary.json"));
  CHECK(s["kind"] == "sweep");
  CHECK(s["cases"]["total"] == 24);
  const std::string table = slurp(out / "ensemble.csv"), cells_csv = slurp(out / "cells.csv");
  REQUIRE(lines(table).size() == 25);
  REQUIRE(lines(cells_csv).size() == 4);
  CHECK(lines(cells_csv)[0].rfind("cell,materials.spring.k,copies,finished,sample_size,bistable,p_bistable,", 0) == 0);
  const json& list = s["sweep"]["cells"];
  REQUIRE(list.size() == 3);
  std::vector<double> p;
  for (int c = 0; c < 3; ++c) {
    int bistable = 0;
    for (int j = 0; j < 8; ++j) {
      const size_t row = 1 + c * 8 + j;
      CHECK(cell(table, row, "materials.spring.k") == list[c]["values"]["materials.spring.k"].get<std::string>());
      // Copy j has one seed in every cell (common random numbers).
      CHECK(cell(table, row, "imperfection.seed") == cell(table, 1 + j, "imperfection.seed"));
      bistable += cell(table, row, "bistable") == "1";
    }
    CHECK(list[c]["bistable"] == bistable);
    CHECK(list[c]["sample_size"] == 8);
    CHECK(cell(cells_csv, 1 + c, "bistable") == std::to_string(bistable));
    p.push_back(list[c]["p_bistable"].get<double>());
  }
  // Soft springs keep the truss bistable whatever the imperfection, stiff ones never; near the
  // nominal boundary (0.030 .. 0.035) the draws decide.
  CHECK(p[0] == 1.0);
  CHECK(p[2] == 0.0);
  CHECK(p[1] > 0.0);
  CHECK(p[1] < 1.0);
#if ORISTUDIO_HAVE_RENDER
  CHECK(std::find(s["files"].begin(), s["files"].end(), "cells.csv") != s["files"].end());
  REQUIRE(have_ffmpeg());
  CHECK(pixels(out / "ensemble_robustness.png").count(128, 128, 128, 12) > 50);  // the 95 % band
#endif
  // multistart combines with nothing.
  CHECK(run({"sweep", "rob.yaml", "--set", "ensemble.multistart=true"}, dir) == 2);
  CHECK_THAT(slurp(dir / "child.stderr"), Contains("multistart combines with neither"));
}

TEST_CASE("sweep: on 1, 2 and 3 MPI ranks the table is the serial one, byte for byte", "[cli][ensemble][mpi]") {
  const fs::path dir = scratch("ensemble_mpi");
  spit(dir / "map.yaml", kMap);
  REQUIRE(run({"sweep", "map.yaml", "-q", "-o", "serial"}, dir) == 0);
  const std::string serial = slurp(dir / "serial/ensemble.csv");
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  for (int n : {1, 2, 3}) {
    const std::string out = "mpi" + std::to_string(n);
    const std::string cmd = "cd '" + dir.string() + "' && " + ORISTUDIO_MPIEXEC + " -n " + std::to_string(n) +
                            " --oversubscribe '" + ORISTUDIO_CLI + "' sweep map.yaml -q -o " + out + " > " + out +
                            ".log 2>&1";
    INFO(cmd << "\n" << slurp(dir / (out + ".log")));
    REQUIRE(std::system(cmd.c_str()) == 0);
    CHECK(slurp(dir / out / "ensemble.csv") == serial);
    const json s = json::parse(slurp(dir / out / "summary.json"));
    CHECK(s["ranks"] == n);
    // Every rank ran cases (dynamic assignment: rank 0 too, in its main thread).
    if (n > 1) CHECK_THAT(slurp(dir / out / "timings.csv"), Contains(",1,"));
  }
}
#endif

TEST_CASE("sweep: the Kresling map's corners: no storey, and cells equal to single runs", "[cli][ensemble]") {
  const fs::path dir = scratch("ensemble_kresling");
  // The shipped map, reduced to its four corners.
  REQUIRE(run({"sweep", workflow("kresling-bistability-map.yaml").string(), "-o", "map", "-q", "--set",
               "ensemble.parameters.0.count=2", "--set", "ensemble.parameters.1.count=2"},
              dir) == 0);
  const std::string table = slurp(dir / "map/ensemble.csv");
  REQUIRE(lines(table).size() == 5);
  // second_height 0.1 at radius 0.8: no twist makes the storey compatible at both heights.
  CHECK(cell(table, 1, "status") == "invalid");
  CHECK_THAT(cell(table, 1, "reason"), Contains("no storey of radius 0.8"));
  for (size_t r = 2; r <= 4; ++r) {
    INFO("row " << r);
    CHECK(cell(table, r, "status") == "converged");
    REQUIRE(run(args({"run", workflow("kresling-bistability-map.yaml").string(), "-o", "one" + std::to_string(r),
                      "--set", "ensemble=~", "--set",
                      "pattern.params.second_height=" + cell(table, r, "pattern.params.second_height"), "--set",
                      "pattern.params.radius=" + cell(table, r, "pattern.params.radius")}),
                dir) == 0);
    const json one = json::parse(slurp(dir / ("one" + std::to_string(r)) / "summary.json"));
    CHECK((one["bistable"].get<bool>() ? "1" : "0") == cell(table, r, "bistable"));
    CHECK(text17(one["energy_barrier"].get<double>()) == cell(table, r, "barrier"));
  }
}
