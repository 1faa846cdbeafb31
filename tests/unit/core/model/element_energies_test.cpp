// element_energies(): the energy per element sums to the model's energy (1e-12 relative)
// and each entry is the energy of that element alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "model/element_energies.h"
#include "support/two_quads.h"

using namespace oristudio;

TEST_CASE("element energies sum to the total energy", "[model][energy]") {
  const Model m = test::two_quads();
  REQUIRE(m.bars.size() == 9);  // 7 edges and 2 diagonals
  REQUIRE(m.hinges.size() == 3);

  // A deformation that stretches bars, folds the crease and bends both panels.
  const Eigen::VectorXd u = test::two_quads_deformation(m);
  const ElementEnergies e = element_energies(m, u);
  REQUIRE(e.bar.size() == 9);
  REQUIRE(e.spring.size() == 0);
  REQUIRE(e.hinge.size() == 3);
  const double sum = e.bar.sum() + e.spring.sum() + e.hinge.sum();
  const EnergySplit split = m.energy(u);
  CHECK(split.total() > 1e-3);
  CHECK(std::abs(sum - split.total()) <= 1e-12 * split.total());
  CHECK(std::abs(e.bar.sum() - split.bar) <= 1e-12 * split.bar);
  double fold = 0, bend = 0;
  for (size_t k = 0; k < m.hinges.size(); ++k)
    (m.families[m.hinges[k].family].bucket == "fold" ? fold : bend) += e.hinge[k];
  CHECK(fold > 0);
  CHECK(bend > 0);
  CHECK(std::abs(fold - split.fold) <= 1e-12 * split.fold);
  CHECK(std::abs(bend - split.bend) <= 1e-12 * split.bend);

  // Each bar's entry is its own energy 1/2 k (l - L)^2.
  for (size_t k = 0; k < m.bars.size(); ++k) {
    const Bar& b = m.bars[k];
    const Eigen::Vector3d a = (m.X0 + u).segment<3>(3 * b.n[0]), c = (m.X0 + u).segment<3>(3 * b.n[1]);
    const double d = (c - a).norm() - b.L0;
    CHECK(e.bar[k] == Approx(0.5 * 3.0 * d * d).epsilon(1e-12).margin(1e-300));
  }
}
