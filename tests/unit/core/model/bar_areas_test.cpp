// Bar areas calibrated from the sheet (ModelOptions::bar_areas, core/src/model/model_builder.cpp):
//  * a W x H rectangle under N5B8 gets Filipov et al.'s closed-form areas (1e-12);
//  * a calibrated panel stretched by a small strain has the plate's Young's modulus and
//    Poisson's ratio (N5B8 rectangles exactly; other panels to the tolerance stated);
//  * laws without an area, panels too elongated for nu and patterns without faces are rejected.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "model/model_builder.h"
#include "path/solver.h"
#include "support/test_laws.h"

using namespace oristudio;

namespace {

using AreaBar = test::TestAreaBar;

Pattern panel(const std::vector<Eigen::Vector3d>& corners) {
  Pattern p;
  p.dim = 3;
  p.nodes.resize(corners.size(), 3);
  for (size_t k = 0; k < corners.size(); ++k) p.nodes.row(k) = corners[k].transpose();
  std::vector<int> f;
  for (size_t k = 0; k < corners.size(); ++k) f.push_back(static_cast<int>(k));
  p.faces.push_back(f);
  return p;
}

std::map<std::string, FamilyLaw> laws(double E, double A) {
  std::map<std::string, FamilyLaw> l;
  l["bar"] = FamilyLaw{"area-bar", std::make_shared<AreaBar>(E, A), nullptr};
  return l;
}

double area_of(const Model& m, int a, int b, double A) {
  for (const auto& bar : m.bars)
    if ((bar.n[0] == a && bar.n[1] == b) || (bar.n[0] == b && bar.n[1] == a)) return bar.area_factor * A;
  FAIL("no bar " << a << "-" << b);
  return 0;
}

// Uniaxial stretch of a W x H rectangle (corners 0..3 counter-clockwise from the origin) by a
// strain eps along x: edge x = 0 held in x (node 0 pinned in y), edge x = W moved, every node
// held in z. Returns the effective Young's modulus F W / (eps W t H) and Poisson's ratio.
std::pair<double, double> stretch(const Model& m, double W, double H, double t, double eps) {
  BoundaryConditions bc;
  const int nn = m.num_nodes();
  for (int n = 0; n < nn; ++n) bc.fixed.push_back(3 * n + 2);
  bc.fixed.push_back(0);
  bc.fixed.push_back(1);
  bc.fixed.push_back(3 * 3 + 0);
  bc.prescribed.push_back({3 * 1 + 0, eps * W});
  bc.prescribed.push_back({3 * 2 + 0, eps * W});
  PathOptions o;
  o.increments = 1;
  o.stability = false;
  o.newton.residual_tolerance = 1e-13;
  o.newton.correction_tolerance = 1e-13;
  const PathResult r = solve_path(m, bc, o);
  REQUIRE(r.summary.ok());
  const auto& s = r.states.back();
  // reaction is dE/d(|prescribed|) along the prescribed direction: total force / sqrt(2)
  const double F = s.reaction * std::sqrt(2.0);
  const double E_eff = F / (eps * t * H);
  const double nu_eff = -(s.u[3 * 3 + 1] / H) / eps;
  return {E_eff, nu_eff};
}

}  // namespace

TEST_CASE("N5B8 rectangle: Filipov's closed-form bar areas", "[bar-areas]") {
  const double W = 3, H = 2, t = 0.1, nu = 0.3, A = 0.01;
  ModelOptions o;
  o.panels = PanelScheme::N5B8;
  o.bar_areas = {true, t, nu};
  const Model m = build_model(panel({{0, 0, 0}, {W, 0, 0}, {W, H, 0}, {0, H, 0}}), laws(1.0, A), o);
  REQUIRE(m.num_nodes() == 5);  // the centre node is appended
  const double D = std::sqrt(W * W + H * H), q = 1 - nu * nu;
  const double AX = t * (H * H - nu * W * W) / (2 * H * q);
  const double AY = t * (W * W - nu * H * H) / (2 * W * q);
  const double AD = t * nu * D * D * D / (2 * W * H * q);
  CHECK(area_of(m, 0, 1, A) == Approx(AX).epsilon(1e-12));
  CHECK(area_of(m, 2, 3, A) == Approx(AX).epsilon(1e-12));
  CHECK(area_of(m, 1, 2, A) == Approx(AY).epsilon(1e-12));
  CHECK(area_of(m, 3, 0, A) == Approx(AY).epsilon(1e-12));
  for (int c = 0; c < 4; ++c) CHECK(area_of(m, c, 4, A) == Approx(AD).epsilon(1e-12));
}

TEST_CASE("a calibrated panel has the plate's modulus and Poisson's ratio", "[bar-areas]") {
  const double E = 7.0, t = 0.05, nu = 0.3, eps = 1e-7;
  for (double W : {1.0, 1.5}) {
    const double H = 1.0;
    const std::vector<Eigen::Vector3d> c = {{0, 0, 0}, {W, 0, 0}, {W, H, 0}, {0, H, 0}};
    ModelOptions o;
    o.bar_areas = {true, t, nu};
    o.panels = PanelScheme::N5B8;
    const auto [E5, nu5] = stretch(build_model(panel(c), laws(E, 0.01), o), W, H, t, eps);
    INFO("N5B8 W = " << W << ": E " << E5 << ", nu " << nu5);
    CHECK(E5 == Approx(E).epsilon(1e-5));  // exact up to the geometric nonlinearity (eps)
    CHECK(nu5 == Approx(nu).epsilon(1e-5));
    o.panels = PanelScheme::N4B5;
    const auto [E4, nu4] = stretch(build_model(panel(c), laws(E, 0.01), o), W, H, t, eps);
    INFO("N4B5 W = " << W << ": E " << E4 << ", nu " << nu4);
    // N4B5's two triangles match the plate's tensor as a whole, but the single-diagonal panel
    // is statically determinate: it relaxes (shears) and comes out softer (measured: E 1.1 % low
    // for the square, 10 % for 1.5 : 1, no Poisson contraction).
    CHECK(E4 <= E * (1 + 1e-6));
    CHECK(E4 >= 0.5 * E);
  }
}

TEST_CASE("bar-area calibration rejects what it cannot calibrate", "[bar-areas]") {
  ModelOptions o;
  o.bar_areas = {true, 0.1, 0.3};
  o.panels = PanelScheme::N5B8;
  // a spring constant is no area
  std::map<std::string, FamilyLaw> lin;
  lin["bar"] = FamilyLaw{"test-linear", std::make_shared<test::TestLinearBar>(1.0), nullptr};
  const Pattern sq = panel({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  CHECK_THROWS_WITH(build_model(sq, lin, o), Catch::Contains("has no cross-section area"));
  // aspect 3 with nu = 0.3: A_X = t (H^2 - nu W^2) / ... < 0
  const Pattern slim = panel({{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {0, 1, 0}});
  CHECK_THROWS_WITH(build_model(slim, laws(1, 0.1), o), Catch::Contains("not positive"));
  // a planar truss has no panels
  Pattern truss;
  truss.dim = 2;
  truss.nodes.resize(2, 2);
  truss.nodes << 0, 0, 1, 0;
  truss.bars.push_back({0, 1, "bar"});
  CHECK_THROWS_WITH(build_model(truss, laws(1, 0.1), o), Catch::Contains("need a pattern with faces"));
  o.bar_areas.thickness = -1;
  CHECK_THROWS_WITH(build_model(sq, laws(1, 0.1), o), Catch::Contains("thickness"));
}
