// Tests of the pattern plugins patterns/miura.cpp ("miura") and patterns/miura_unit.cpp
// ("miura-unit"), created through their registered factories:
//  * geometry equals MERLIN's ConfigMiura output (unitcell_geometry.csv, and the x0, y0, z0
//    columns of the 5 x 5 run) to 1e-10;
//  * jacobian() equals central finite differences of generate() (1e-7);
//  * the mountain/valley labels agree with the geometry (valley: dihedral < pi, with the
//    hinge orientation triangulate() uses), and the two generators agree.
#include <catch2/catch.hpp>

#include "support/reference_csv.h"
#include "pattern_test_util.h"

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/elements.h"
#include "model/model_builder.h"
#include "oristudio/plugin.h"

#ifndef ORISTUDIO_REFERENCE_DIR
#error "ORISTUDIO_REFERENCE_DIR must point at shared/reference"
#endif

namespace {

using oristudio::test::read_csv;

using oristudio::test::check_mountain_valley;
using oristudio::test::find_pattern;
using oristudio::test::Params;

std::unique_ptr<oristudio::PatternGenerator> make(const std::string& name, const Params& v) {
  return oristudio::test::make_pattern(name, v);
}

void check_jacobian(const std::string& name, const Params& p) {
  oristudio::test::check_jacobian(name, p, {"theta", "a", "b", "gamma"});
}

}  // namespace

TEST_CASE("miura-unit equals MERLIN's ConfigMiura(1,1,60,2,2,30)", "[miura]") {
  const auto ref = read_csv("unitcell_geometry.csv");
  REQUIRE(ref.size() == 9);
  for (const char* name : {"miura-unit", "miura"}) {
    INFO(name);
    const auto pat = make(name, {})->generate();  // defaults are the reference cell
    CHECK(pat.dim == 3);
    REQUIRE(pat.num_nodes() == 9);
    for (const auto& r : ref)
      for (int c = 0; c < 3; ++c) CHECK(std::abs(pat.nodes(int(r[0]) - 1, c) - r[1 + c]) <= 1e-10);
    CHECK(pat.faces.size() == 4);
    CHECK(pat.node_sets.at("centre") == std::vector<int>{4});
    CHECK(pat.node_sets.at("corners") == std::vector<int>{0, 2, 6, 8});
    CHECK(pat.node_sets.at("boundary").size() == 8);
    CHECK(pat.edges.size() == 12);
    check_mountain_valley(pat);
  }
}

TEST_CASE("miura 5x5 equals the initial geometry of MERLIN's pop-through run", "[miura]") {
  const auto pat = make("miura", {{"x_divs", 5L}, {"y_divs", 5L}})->generate();
  REQUIRE(pat.num_nodes() == 121);
  CHECK(pat.faces.size() == 100);
  const auto ref = read_csv("m1_miura5x5_bistable_final_nodes.csv");
  REQUIRE(ref.size() == 121);
  for (const auto& r : ref)
    for (int c = 0; c < 3; ++c) CHECK(std::abs(pat.nodes(int(r[0]) - 1, c) - r[1 + c]) <= 1e-10);
  // MERLIN loads node 61 (1-based), the middle vertex.
  CHECK(pat.node_sets.at("centre") == std::vector<int>{60});
  CHECK(pat.node_sets.at("corners") == std::vector<int>{0, 10, 110, 120});
  CHECK(pat.node_sets.at("boundary").size() == 40);
  // 10 x 10 panels: 220 edges, 40 on the boundary, 180 creases.
  CHECK(pat.edges.size() == 220);
  int b = 0;
  for (const auto& e : pat.edges) b += e.assignment == 'B';
  CHECK(b == 40);
  check_mountain_valley(pat);
}

TEST_CASE("miura mountain/valley labels hold across parameters, also when flat", "[miura]") {
  const std::vector<Params> cases = {
      {{"x_divs", 2L}, {"y_divs", 3L}, {"theta", 45.0}, {"gamma", 10.0}},
      {{"x_divs", 3L}, {"y_divs", 1L}, {"theta", 75.0}, {"a", 1.0}, {"b", 3.0}, {"gamma", 80.0}},
      {{"x_divs", 1L}, {"y_divs", 2L}, {"theta", 30.0}, {"gamma", 55.0}},
  };
  for (const auto& c : cases) check_mountain_valley(make("miura", c)->generate());
  // gamma = 0 is flat; the labels are those of folding it a little.
  Params flat = cases[0];
  flat["gamma"] = 0.0;
  Params slight = cases[0];
  slight["gamma"] = 1.0;
  const auto pf = make("miura", flat)->generate(), ps = make("miura", slight)->generate();
  CHECK(pf.nodes.col(2).cwiseAbs().maxCoeff() == 0.0);
  REQUIRE(pf.edges.size() == ps.edges.size());
  for (size_t e = 0; e < pf.edges.size(); ++e) CHECK(pf.edges[e].assignment == ps.edges[e].assignment);
}

TEST_CASE("miura and miura-unit agree for one cell", "[miura]") {
  for (const auto& p : std::vector<Params>{{{"theta", 50.0}, {"a", 1.5}, {"b", 2.5}, {"gamma", 40.0}},
                                           {{"theta", 80.0}, {"gamma", 0.0}}}) {
    const auto u = make("miura-unit", p)->generate();
    Params pm = p;
    pm["x_divs"] = 1L;
    pm["y_divs"] = 1L;
    const auto m = make("miura", pm)->generate();
    CHECK((u.nodes - m.nodes).cwiseAbs().maxCoeff() == 0.0);
    CHECK(u.faces == m.faces);
    std::map<std::pair<int, int>, char> am, au;
    for (const auto& e : m.edges) am[{std::min(e.a, e.b), std::max(e.a, e.b)}] = e.assignment;
    for (const auto& e : u.edges) au[{std::min(e.a, e.b), std::max(e.a, e.b)}] = e.assignment;
    CHECK(am == au);
  }
}

TEST_CASE("miura jacobians equal central differences of generate()", "[miura]") {
  check_jacobian("miura", {{"x_divs", 2L}, {"y_divs", 3L}, {"theta", 55.0}, {"a", 1.7}, {"b", 2.3}, {"gamma", 35.0}});
  check_jacobian("miura", {{"x_divs", 1L}, {"y_divs", 1L}, {"theta", 70.0}, {"a", 2.0}, {"b", 1.0}, {"gamma", 75.0}});
  check_jacobian("miura-unit", {{"theta", 60.0}, {"a", 2.0}, {"b", 2.0}, {"gamma", 30.0}});
  check_jacobian("miura-unit", {{"theta", 20.0}, {"a", 0.5}, {"b", 3.0}, {"gamma", 5.0}});
}

TEST_CASE("miura-unit coordinates override", "[miura]") {
  std::vector<double> xyz;
  for (int n = 0; n < 9; ++n) {
    xyz.push_back(n / 3 * 1.1);
    xyz.push_back(n % 3 * 0.9 + 0.01 * n);
    xyz.push_back(n == 4 ? 0.3 : 0.0);
  }
  const auto gen = make("miura-unit", {{"coordinates", xyz}});
  const auto pat = gen->generate();
  for (int n = 0; n < 9; ++n)
    for (int c = 0; c < 3; ++c) CHECK(pat.nodes(n, c) == xyz[3 * n + c]);
  oristudio::PatternJacobian J;
  REQUIRE(gen->jacobian({"theta", "gamma"}, &J));
  CHECK(J["theta"].cwiseAbs().maxCoeff() == 0.0);  // the geometry no longer depends on it
  CHECK(pat.node_sets.at("centre") == std::vector<int>{4});

  const auto& e = find_pattern("miura-unit");
  oristudio::ParamSet p;
  p.set("coordinates", std::vector<double>(26, 0.0));
  std::string err;
  REQUIRE(p.complete(e.params(), &err));
  CHECK_THROWS_AS(reinterpret_cast<oristudio::PatternFactory>(e.factory)(p), std::invalid_argument);
}

TEST_CASE("miura parameters are declared with their ranges", "[miura]") {
  const auto& e = find_pattern("miura");
  for (const auto& bad :
       std::vector<Params>{{{"theta", 90.0}}, {{"gamma", 90.0}}, {{"a", 0.0}}, {{"x_divs", 0L}}, {{"gamma", -1.0}}}) {
    oristudio::ParamSet p;
    for (const auto& kv : bad) p.set(kv.first, kv.second);
    std::string err;
    CHECK_FALSE(p.complete(e.params(), &err));
    CHECK_THAT(err, Catch::Contains(bad.begin()->first));
  }
}
