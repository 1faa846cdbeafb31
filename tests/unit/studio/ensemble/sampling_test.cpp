// Seeded random numbers and samples of ensembles (studio/common/sampling.h), and the cases an ensemble
// block plans (studio/ensemble/ensemble.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <set>

#include "ensemble/ensemble.h"
#include "common/sampling.h"

using namespace oristudio::studio;

TEST_CASE("sampling: SplitMix64 matches its reference output, gaussians have mean 0 and variance 1", "[sampling]") {
  // The reference values of SplitMix64 seeded 0 (Vigna's splitmix64.c).
  Rng r(0);
  CHECK(r.next() == 0xE220A8397B1DCDAFull);
  CHECK(r.next() == 0x6E789E6AA1B965F4ull);
  Rng a(7), b(7);
  for (int k = 0; k < 10; ++k) CHECK(a.gaussian() == b.gaussian());
  Rng g(3);
  const int n = 200000;
  double m = 0, v = 0;
  for (int k = 0; k < n; ++k) {
    const double x = g.gaussian();
    m += x;
    v += x * x;
  }
  m /= n;
  v = v / n - m * m;
  CHECK(std::abs(m) < 5.0 / std::sqrt(n));  // 5 standard errors
  CHECK(std::abs(v - 1) < 5 * std::sqrt(2.0 / n));
  CHECK(case_seed(1, 0) != case_seed(1, 1));
  CHECK(case_seed(1, 5) == case_seed(1, 5));
  CHECK(case_seed(1, 5) >= 0);
}

TEST_CASE("sampling: a Latin hypercube has one point in each stratum of each dimension", "[sampling]") {
  const int n = 37, dim = 4;
  const auto p = latin_hypercube(n, dim, 11);
  REQUIRE(p.size() == static_cast<size_t>(n));
  for (int d = 0; d < dim; ++d) {
    std::set<int> strata;
    for (const auto& x : p) {
      CHECK(x[d] >= 0);
      CHECK(x[d] < 1);
      strata.insert(static_cast<int>(x[d] * n));
    }
    CHECK(strata.size() == static_cast<size_t>(n));
  }
  CHECK(latin_hypercube(n, dim, 11) == p);
  CHECK(latin_hypercube(n, dim, 12) != p);
}

TEST_CASE("sampling: Halton points are the radical inverses, rotated by the seed's offset", "[sampling]") {
  const auto p = halton(8, 3, 5);
  // Unrotated base-2 / base-3 points 1..8: 1/2, 1/4, 3/4, ... and 1/3, 2/3, 1/9, ...
  const double h2[8] = {0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875, 0.0625};
  const double h3[8] = {1. / 3, 2. / 3, 1. / 9, 4. / 9, 7. / 9, 2. / 9, 5. / 9, 8. / 9};
  for (int i = 1; i < 8; ++i) {
    const double d2 = std::fmod(p[i][0] - p[0][0] + 2, 1.0), e2 = std::fmod(h2[i] - h2[0] + 2, 1.0);
    const double d3 = std::fmod(p[i][1] - p[0][1] + 2, 1.0), e3 = std::fmod(h3[i] - h3[0] + 2, 1.0);
    CHECK(std::min(std::abs(d2 - e2), 1 - std::abs(d2 - e2)) < 1e-12);
    CHECK(std::min(std::abs(d3 - e3), 1 - std::abs(d3 - e3)) < 1e-12);
  }
}

TEST_CASE("sampling: Sobol points are Joe and Kuo's, digitally shifted by the seed", "[sampling]") {
  const auto p = sobol(8, 3, 9);
  // Joe and Kuo's unshifted points 0..7 in dimensions 1..3 (the point 0 first).
  const double ref[8][3] = {{0, 0, 0},
                            {0.5, 0.5, 0.5},
                            {0.75, 0.25, 0.25},
                            {0.25, 0.75, 0.75},
                            {0.375, 0.375, 0.625},
                            {0.875, 0.875, 0.125},
                            {0.625, 0.125, 0.875},
                            {0.125, 0.625, 0.375}};
  const auto bits = [](double x) { return static_cast<std::uint32_t>(x * 0x1.0p32); };
  for (int i = 0; i < 8; ++i)
    for (int d = 0; d < 3; ++d) CHECK((bits(p[i][d]) ^ bits(p[0][d])) == bits(ref[i][d]));
  CHECK(sobol(8, 3, 9) == p);
  CHECK(sobol(8, 3, 10) != p);
  CHECK_THROWS(sobol(4, kSobolMaxDim + 1, 1));
}

TEST_CASE("sampling: each block of 2^m Sobol points has one point per dyadic interval", "[sampling]") {
  const int m = 6, n = 1 << m;
  const auto p = sobol(2 * n, kSobolMaxDim, 3);
  for (int block = 0; block < 2; ++block)
    for (int d = 0; d < kSobolMaxDim; ++d) {
      std::set<int> cells;
      for (int i = block * n; i < (block + 1) * n; ++i) {
        CHECK(p[i][d] >= 0);
        CHECK(p[i][d] < 1);
        cells.insert(static_cast<int>(p[i][d] * n));
      }
      CHECK(cells.size() == static_cast<size_t>(n));
    }
  // The first two dimensions form a (0, m, 2)-net: one point in every 2^-a x 2^-(m-a) box.
  for (int a = 0; a <= m; ++a) {
    std::set<std::pair<int, int>> boxes;
    for (int i = 0; i < n; ++i) boxes.insert({int(p[i][0] * (1 << a)), int(p[i][1] * (1 << (m - a)))});
    CHECK(boxes.size() == static_cast<size_t>(n));
  }
}

TEST_CASE("ensemble plan: a grid, the last parameter fastest, log ranges with exact end points", "[ensemble]") {
  Workflow w;
  w.has_ensemble = true;
  EnsembleParameter a;
  a.key = "pattern.params.h0";
  a.values = {"0.5", "0.7"};
  EnsembleParameter b;
  b.key = "materials.spring.k";
  b.range = true;
  b.from = 0.01;
  b.to = 1;
  b.count = 3;
  b.log = true;
  w.ensemble.parameters = {a, b};
  const EnsemblePlan p = make_plan(w);
  REQUIRE(p.cases.size() == 6);
  CHECK(p.kind == "sweep");
  CHECK(p.columns == std::vector<std::string>{"pattern.params.h0", "materials.spring.k"});
  CHECK(p.cases[0].values[0].second == "0.5");
  CHECK(p.cases[0].values[1].second == "0.01");
  CHECK(std::abs(std::stod(p.cases[1].values[1].second) - 0.1) < 1e-15);
  CHECK(p.cases[2].values[1].second == "1");
  CHECK(p.cases[3].values[0].second == "0.7");
  const auto o = case_overrides(w, p.cases[4], {"analysis.increments=20"});
  CHECK(o.front() == "analysis.increments=20");
  CHECK(o[1] == "pattern.params.h0=0.7");
  CHECK(o.back() == "ensemble=~");
  CHECK(case_name(7, 6) == "0007");
  CHECK(case_name(7, 20000) == "00007");
}

TEST_CASE("ensemble statistics: distinct optima are clustered by the tolerance, best first", "[ensemble]") {
  Workflow w;
  oristudio::DesignVariable a, b;
  a.name = "a";
  a.lower = 0;
  a.upper = 10;
  b.name = "b";
  b.lower = -1;
  b.upper = 1;
  w.design = {a, b};
  w.optimize = true;
  w.ensemble.tolerance = 1e-3;
  EnsemblePlan plan;
  plan.kind = "multistart";
  std::vector<CaseResult> rs;
  auto add = [&](double obj, double x, double y, int code = 0) {
    CaseResult r;
    r.id = static_cast<int>(rs.size());
    r.exit_code = code;
    r.objective = obj;
    r.design = {x, y};
    rs.push_back(r);
  };
  add(2.0, 5.0, 0.5);
  add(1.0, 1.0, -0.5);
  add(2.0 + 1e-9, 5.0 + 0.005, 0.5 + 0.001);  // within 1e-3 of each range: the first optimum
  add(1.0, 1.0, -0.5 + 0.01);                 // 0.01 > 1e-3 * 2: another optimum
  add(0.5, 3.0, 0.0, 3);                      // failed: not counted
  const auto j = ensemble_statistics(w, plan, rs);
  CHECK(j["starts"] == 5);
  CHECK(j["converged"] == 4);
  REQUIRE(j["distinct_optima"] == 3);
  CHECK(j["optima"][0]["objective"] == 1.0);
  CHECK(j["optima"][0]["cases"] == nlohmann::json::array({1}));
  CHECK(j["optima"][1]["cases"] == nlohmann::json::array({3}));
  CHECK(j["optima"][2]["starts"] == 2);
  CHECK(j["optima"][2]["cases"] == nlohmann::json::array({0, 2}));
}
