// The eggbox generator (patterns/eggbox.cpp), MERLIN2's ConfigEggbox, through its registered
// factory: MERLIN2's node coordinates (its meshgrid formulas, written out independently here),
// planar parallelogram panels with sides a and b and sector angle theta, the node sets, its
// exact Jacobian against central differences, and the parameters it refuses.
#include <catch2/catch.hpp>

#include <cmath>

#include "pattern_test_util.h"

using namespace oristudio;
using oristudio::test::check_jacobian;
using oristudio::test::make_pattern;

TEST_CASE("eggbox: ConfigEggbox's nodes, parallelogram panels, node sets", "[generators][eggbox]") {
  const double theta = 60, a = 2, b = 1.5, gamma = 30;
  const auto pat =
      make_pattern("eggbox", {{"x_divs", 2L}, {"y_divs", 1L}, {"theta", theta}, {"a", a}, {"b", b}, {"gamma", gamma}})
          ->generate();
  const int numx = 4, numy = 2;
  REQUIRE(pat.num_nodes() == (numx + 1) * (numy + 1));
  REQUIRE(pat.faces.size() == static_cast<size_t>(numx * numy));
  // ConfigEggbox: cosb = cos(theta)/cos(gmma), h1 = a cos(gmma), h2 = b cosb, s = b sqrt(1 - cosb^2),
  // l = a sin(gmma); X, Y from meshgrid(linspace(0, s numx), linspace(0, l numy)); Z(2:2:end, 1:2:end)
  // = h1, Z(1:2:end, 2:2:end) = h2, Z(2:2:end, 2:2:end) = h1 + h2; nodes column-major.
  const double th = theta * M_PI / 180, g = gamma * M_PI / 180, cosb = std::cos(th) / std::cos(g);
  const double h1 = a * std::cos(g), h2 = b * cosb, s = b * std::sqrt(1 - cosb * cosb), l = a * std::sin(g);
  for (int col = 1; col <= numx + 1; ++col)
    for (int row = 1; row <= numy + 1; ++row) {
      const int n = (col - 1) * (numy + 1) + row - 1;
      const double z = (row % 2 == 0 && col % 2 == 1)   ? h1
                       : (row % 2 == 1 && col % 2 == 0) ? h2
                       : (row % 2 == 0)                 ? h1 + h2
                                                        : 0;
      CHECK(pat.nodes(n, 0) == Approx(s * (col - 1)).margin(1e-14));
      CHECK(pat.nodes(n, 1) == Approx(l * (row - 1)).margin(1e-14));
      CHECK(pat.nodes(n, 2) == Approx(z).margin(1e-14));
    }
  CHECK(pat.faces[0] == std::vector<int>{0, 3, 4, 1});  // [n1 n2 n2+1 n1+1], MERLIN's first panel
  for (const auto& f : pat.faces) {
    auto P = [&](int k) { return Eigen::Vector3d(pat.nodes.row(f[k]).transpose()); };
    CHECK((P(1) - P(0)).norm() == Approx(b).epsilon(1e-13));
    CHECK((P(3) - P(0)).norm() == Approx(a).epsilon(1e-13));
    CHECK(((P(2) - P(1)) - (P(3) - P(0))).norm() < 1e-13);  // a parallelogram, hence planar
    CHECK(std::abs((P(1) - P(0)).normalized().dot((P(3) - P(0)).normalized())) == Approx(std::cos(th)).epsilon(1e-13));
  }
  CHECK(pat.node_sets.at("centre") == std::vector<int>{2 * (numy + 1) + 1});
  CHECK(pat.node_sets.at("corners").size() == 4);
  CHECK(pat.node_sets.at("boundary").size() == 2 * (numx + numy));
  int boundary = 0;
  for (const auto& e : pat.edges) boundary += e.assignment == 'B';
  CHECK(boundary == 2 * (numx + numy));
  CHECK(pat.edges.size() == static_cast<size_t>(numx * (numy + 1) + numy * (numx + 1)));
}

TEST_CASE("eggbox: exact Jacobian equals central differences; impossible configurations refused",
          "[generators][eggbox]") {
  check_jacobian("eggbox", {{"x_divs", 2L}, {"y_divs", 2L}, {"theta", 55.0}, {"a", 1.3}, {"b", 2.1}, {"gamma", 25.0}},
                 {"theta", "a", "b", "gamma"});
  CHECK_THROWS_WITH(make_pattern("eggbox", {{"theta", 30.0}, {"gamma", 40.0}}), Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(make_pattern("eggbox", {{"theta", 30.0}, {"gamma", 30.0}}), Catch::Contains("gamma"));
}
