// The `displacement` columns, plot axes and frame titles show the prescribed displacement as the
// workflow writes it (studio/workflow/controls.h): per control, signed, t times the
// value; under load control the monitored node and component.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "support/cli_util.h"

using namespace clitest;
using json = nlohmann::json;

namespace {

struct Profile {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  size_t col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    REQUIRE(it != header.end());
    return static_cast<size_t>(it - header.begin());
  }
};

Profile read_profile(const fs::path& p) {
  Profile r;
  std::istringstream in(slurp(p));
  std::string line, cell;
  std::getline(in, line);
  std::istringstream hs(line);
  while (std::getline(hs, cell, ',')) r.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) row.push_back(cell.empty() ? 0.0 : std::stod(cell));
    r.rows.push_back(row);
  }
  return r;
}

const std::vector<std::string> kCsvOnly = {"--set", "output.png=false",   "--set", "output.vtu=false",
                                           "--set", "output.plots=false", "-q"};

std::vector<std::string> with(std::vector<std::string> a) {
  a.insert(a.end(), kCsvOnly.begin(), kCsvOnly.end());
  return a;
}

}  // namespace

TEST_CASE("controls: an entry moving two nodes reads as the value written, signed", "[cli][controls]") {
  // The 3D three-crease strip prescribes z = -22 at both nodes of joint 2: the column used to
  // read t * 22 * sqrt(2) (31.1 at the end), the norm of the whole prescribed vector.
  const fs::path dir = scratch("controls-two-nodes");
  REQUIRE(run(with({"run", workflow("three-crease-3d.yaml").string(), "-o", "out"}), dir) == 0);
  const Profile p = read_profile(dir / "out" / "profile_initial.csv");
  const size_t t = p.col("load_factor"), d = p.col("displacement");
  REQUIRE(p.rows.size() > 2);
  for (const auto& r : p.rows) CHECK(r[d] == r[t] * -22.0);
  CHECK(p.rows.back()[d] == Approx(-22.0).margin(1e-12));
  CHECK(p.header.size() == 12);  // one control: no extra columns
  const json s = json::parse(slurp(dir / "out" / "summary.json"));
  REQUIRE(s["controls"].size() == 1);
  CHECK(s["controls"][0]["label"] == "joint2 z");
  CHECK(s["controls"][0]["value"] == -22.0);
  CHECK(s["controls"][0]["entry"] == 0);
  CHECK(s["analysis"]["initial"]["final"]["displacement"].get<double>() == Approx(-22.0).margin(1e-12));
}

TEST_CASE("controls: several controls have a column each", "[cli][controls]") {
  // One-crease with the joint moved in x as well as y: two controls.
  const fs::path dir = scratch("controls-two");
  REQUIRE(run(with({"run", workflow("one-crease.yaml").string(), "-o", "out", "--unset", "design", "--set",
                    "displacements=[{nodes: joint, value: {x: 0.1, y: -1.5}}]"}),
              dir) == 0);
  const Profile p = read_profile(dir / "out" / "profile_initial.csv");
  const size_t t = p.col("load_factor"), d = p.col("displacement"), dx = p.col("displacement.0.x"),
               dy = p.col("displacement.0.y");
  CHECK(dx == 12);  // after the columns of a single control, which keep their places
  CHECK(dy == 13);
  for (const auto& r : p.rows) {
    CHECK(r[dx] == r[t] * 0.1);
    CHECK(r[dy] == r[t] * -1.5);
    CHECK(r[d] == r[dx]);  // the axis is the first control (x before y)
  }
  const json s = json::parse(slurp(dir / "out" / "summary.json"));
  REQUIRE(s["controls"].size() == 2);
  CHECK(s["controls"][0]["columns"] == json({"displacement", "displacement.0.x"}));
  CHECK(s["controls"][1]["columns"] == json({"displacement.0.y"}));
  CHECK(s["controls"][1]["label"] == "joint y");
}

TEST_CASE("controls: under load control the axis is the monitored node and component", "[cli][controls]") {
  const fs::path dir = scratch("controls-load");
  REQUIRE(run(with({"run", workflow("merlin-miura5x5.yaml").string(), "-o", "out"}), dir) == 0);
  const json s = json::parse(slurp(dir / "out" / "summary.json"));
  REQUIRE(s["controls"].size() == 1);
  CHECK(s["controls"][0]["node"] == 60);  // analysis.load.monitor: {node: 60, component: z}
  CHECK(s["controls"][0]["component"] == "z");
  CHECK(s["controls"][0]["monitored"] == true);
  CHECK(s["controls"][0]["label"] == "node 60 z");
  // The same workflow without its monitor: the solver's choice, the dof of the largest load
  // (the same node: the only load), recognised from the states.
  const fs::path dir2 = scratch("controls-load-default");
  REQUIRE(run(with({"run", workflow("merlin-miura5x5.yaml").string(), "-o", "out", "--unset", "analysis.load.monitor"}),
              dir2) == 0);
  const json s2 = json::parse(slurp(dir2 / "out" / "summary.json"));
  CHECK(s2["controls"][0]["label"] == "node 60 z");
}
