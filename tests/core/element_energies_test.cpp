// element_energies(): the energy per element sums to the model's energy (1e-12 relative)
// and each entry is the energy of that element alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "oristudio/element_energies.h"
#include "oristudio/model_builder.h"
#include "test_laws.h"

using namespace oristudio;

TEST_CASE("element energies sum to the total energy", "[model][energy]") {
  // Two unit quads sharing the crease x = 1 (a valley), bars, fold and bending hinges (N4B5).
  Pattern p;
  p.dim = 3;
  p.nodes.resize(6, 3);
  p.nodes << 0, 0, 0, 1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 0, 1, 0;
  p.faces = {{0, 1, 4, 5}, {1, 2, 3, 4}};
  p.edges.push_back({1, 4, 'V'});
  std::map<std::string, FamilyLaw> laws;
  laws["bar"] = FamilyLaw{"test-bar", std::make_shared<test::TestLinearBar>(3.0), nullptr};
  laws["fold"] = FamilyLaw{"test-fold", nullptr, std::make_shared<test::TestLinearSpring>(0.7)};
  laws["bend"] = FamilyLaw{"test-bend", nullptr, std::make_shared<test::TestLinearSpring>(5.0)};
  const Model m = build_model(p, laws, ModelOptions{});
  REQUIRE(m.bars.size() == 9);  // 7 edges and 2 diagonals
  REQUIRE(m.hinges.size() == 3);

  // A deformation that stretches bars, folds the crease and bends both panels.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.num_dofs());
  for (int n = 0; n < m.num_nodes(); ++n) {
    const double x = m.X0[3 * n], y = m.X0[3 * n + 1];
    u[3 * n] = 0.03 * x * y;
    u[3 * n + 2] = 0.4 * std::abs(x - 1) + 0.05 * (x * y - 0.5 * x);
  }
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
