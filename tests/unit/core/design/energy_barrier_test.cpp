// The energy barrier's definition (find_energy_barrier, objective.h) on hand-made profiles.
#include <catch2/catch.hpp>

#include <oristudio/objective.h>

using namespace oristudio;

TEST_CASE("energy barrier: a peak and a later interior local minimum", "[barrier]") {
  //                       0    1    2    3    4    5    6
  const std::vector<double> E = {0.0, 1.0, 3.0, 2.0, 0.5, 1.0, 4.0};
  const std::vector<double> R = {0.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0};
  const EnergyBarrier b = find_energy_barrier(E, R, 1);
  REQUIRE(b.exists);
  CHECK(b.peak == 2);
  CHECK(b.valley == 4);
  CHECK(b.value == 2.5);
  // With the peak excluded the next candidate peak (state 3) is lower.
  const EnergyBarrier c = find_energy_barrier(E, R, 3);
  REQUIRE(c.exists);
  CHECK(c.peak == 3);
  CHECK(c.value == 1.5);
}

TEST_CASE("energy barrier: the last state is a valley only where the energy stopped falling", "[barrier]") {
  // A profile that rises, then falls to the end of the path with no interior minimum.
  const std::vector<double> E = {0.0, 2.0, 5.0, 4.0, 3.0};
  SECTION("still falling at the end (reaction < 0): no barrier, and the message says so") {
    const EnergyBarrier b = find_energy_barrier(E, {0, 1, 1, -1, -0.5}, 1);
    CHECK_FALSE(b.exists);
    CHECK(b.value == 0);
    CHECK(b.peak == -1);
    CHECK_THAT(b.message, Catch::Contains("no local minimum after a peak"));
    CHECK_THAT(b.message, Catch::Contains("still falls at the end"));
  }
  SECTION("the reaction has turned (>= 0): the zero lies in the last increment, a valley") {
    const EnergyBarrier b = find_energy_barrier(E, {0, 1, 1, -1, 0.2}, 1);
    REQUIRE(b.exists);
    CHECK(b.peak == 2);
    CHECK(b.valley == 4);
    CHECK(b.value == 2.0);
  }
}

TEST_CASE("energy barrier: monotone, flat and too short profiles have none", "[barrier]") {
  CHECK_FALSE(find_energy_barrier({0, 1, 2, 3}, {1, 1, 1, 1}, 1).exists);
  // A flat stretch is no valley (no fall into it) and round-off ripples are no barrier.
  CHECK_FALSE(find_energy_barrier({0, 1, 1, 1}, {1, 0, 0, 0}, 1).exists);
  CHECK_FALSE(find_energy_barrier({0, 1, 1 - 1e-15, 1}, {1, 0, 0, 1}, 1).exists);
  // The undeformed state is not a peak with skip >= 1, even if the energy falls from it.
  CHECK_FALSE(find_energy_barrier({1, 0, 1, 2}, {-1, 0, 1, 1}, 1).exists);
  CHECK(find_energy_barrier({1, 0, 1, 2}, {-1, 0, 1, 1}, 0).exists);
  const EnergyBarrier s = find_energy_barrier({0, 1, 0.5, 1}, {1, 0, 0, 1}, 3);
  CHECK_FALSE(s.exists);
  CHECK_THAT(s.message, Catch::Contains("4 states"));
}
