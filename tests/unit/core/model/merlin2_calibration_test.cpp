// MERLIN2's 'auto' calibration (core/src/model/merlin2_auto.h, a SheetCalibrator of the core's model builder):
//  * areas and stiffnesses against the formulas of MERLIN2's PrepareData.m: a rectangle (where
//    they equal Filipov's closed form and the minimum-norm areas), a general non-planar quad with
//    its centre on the shorter diagonal, a triangle, and a slim panel the minimum-norm
//    calibration refuses (MERLIN2's absolute values never refuse);
//  * MERLIN2's sorted pairing of values and elements (merlin2_order) against the pairing by
//    panel position, for spokes and for a panel whose four edges fold;
//  * the length scale Ls, given and by default 2 mean(L_F);
//  * the tangent shift on K_ff;
//  * every factor's derivative in the undeformed coordinates, through dE/dX0 and dR/dX0 of the
//    model, against central differences of rebuilt models (Ls given and by default).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>

#include "model/model_builder.h"
#include "support/test_laws.h"
#include "model/merlin2_auto.h"

using namespace oristudio;
using oristudio::Merlin2Auto;
using oristudio::Merlin2AutoOptions;

namespace {

constexpr double kE = 1e3, kNu = 0.3, kT = 0.25;
constexpr double kLawA = 0.5, kLawK = 2.0;  // the laws' own area and stiffness (factors divide)

ModelOptions merlin2(double length_scale = 2.0, bool merlin2_order = true) {
  ModelOptions o;
  o.panels = PanelScheme::N5B8;
  o.centre = PanelCentre::ShorterDiagonal;
  o.bend_rest = BendRest::AsIs;
  o.fold_every_shared_edge = true;
  o.calibrator = std::make_shared<Merlin2Auto>(Merlin2AutoOptions{kE, kNu, kT, length_scale, merlin2_order});
  return o;
}

std::map<std::string, FamilyLaw> laws() {
  std::map<std::string, FamilyLaw> l;
  l["bar"] = FamilyLaw{"area-bar", std::make_shared<test::TestAreaBar>(1.0, kLawA), nullptr};
  l["fold"] = FamilyLaw{"linear", nullptr, std::make_shared<test::TestLinearSpring>(kLawK)};
  l["bend"] = FamilyLaw{"linear", nullptr, std::make_shared<test::TestLinearSpring>(kLawK)};
  return l;
}

Pattern faces(const std::vector<Eigen::Vector3d>& nodes, const std::vector<std::vector<int>>& f) {
  Pattern p;
  p.dim = 3;
  p.nodes.resize(nodes.size(), 3);
  for (size_t k = 0; k < nodes.size(); ++k) p.nodes.row(k) = nodes[k].transpose();
  p.faces = f;
  return p;
}

// An (nx x ny)-panel grid, node (i, j) with id i (ny + 1) + j (MERLIN's ConfigMiura numbering),
// panels [n1, n2, n2 + 1, n1 + 1]; `jitter` moves every node randomly (fixed seed).
Pattern grid(int nx, int ny, double W, double H, double jitter) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<Eigen::Vector3d> n;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) n.emplace_back(W * i + jitter * U(rng), H * j + jitter * U(rng), jitter * U(rng));
  std::vector<std::vector<int>> f;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n1 = i * (ny + 1) + j, n2 = (i + 1) * (ny + 1) + j;
      f.push_back({n1, n2, n2 + 1, n1 + 1});
    }
  return faces(n, f);
}

double area(const Model& m, int a, int b) {
  for (const auto& bar : m.bars)
    if ((bar.n[0] == a && bar.n[1] == b) || (bar.n[0] == b && bar.n[1] == a)) return bar.area_factor * kLawA;
  FAIL("no bar " << a << "-" << b);
  return 0;
}

double stiffness(const Model& m, int a, int b) {
  for (const auto& h : m.hinges)
    if ((h.n[0] == a && h.n[1] == b) || (h.n[0] == b && h.n[1] == a)) return h.stiffness_factor * kLawK;
  FAIL("no hinge " << a << "-" << b);
  return 0;
}

Eigen::Vector3d node(const Model& m, int n) { return m.X0.segment<3>(3 * n); }

const double kG = kE * kT * kT * kT / (12 * (1 - kNu * kNu));
double bend_k(double D) { return kG * std::cbrt(D / kT) / D; }
double fold_k(double L, double Ls) { return 1 / (Ls / kG + 1 / (0.55 * kG * std::cbrt(L / kT))) / L; }
// MERLIN2's quad areas from W = (L1 + L3)/2, H = (L2 + L4)/2.
double edge13(double W, double H) { return kT * std::abs(H * H - kNu * W * W) / (2 * H * (1 - kNu * kNu)); }
double edge24(double W, double H) { return kT * std::abs(W * W - kNu * H * H) / (2 * W * (1 - kNu * kNu)); }
double spoke(double W, double H) { return kT * kNu * std::pow(H * H + W * W, 1.5) / (2 * H * W * (1 - kNu * kNu)); }

}  // namespace

TEST_CASE("merlin2: a rectangle has Filipov's areas, the minimum-norm areas, and MERLIN2's bending stiffness",
          "[merlin2-calibration]") {
  const double W = 3, H = 2;
  const Pattern p = faces({{0, 0, 0}, {W, 0, 0}, {W, H, 0}, {0, H, 0}}, {{0, 1, 2, 3}});
  const Model m = build_model(p, laws(), merlin2());
  REQUIRE(m.num_nodes() == 5);
  ModelOptions mn;
  mn.panels = PanelScheme::N5B8;
  mn.bar_areas = {true, kT, kNu};
  const Model n = build_model(p, laws(), mn);
  for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}})
    CHECK(area(m, a, b) == Approx(area(n, a, b)).epsilon(1e-12));
  CHECK(area(m, 0, 1) == Approx(edge13(W, H)).epsilon(1e-14));
  CHECK(area(m, 1, 2) == Approx(edge24(W, H)).epsilon(1e-14));
  CHECK(area(m, 2, 4) == Approx(spoke(W, H)).epsilon(1e-14));
  for (int c = 0; c < 4; ++c) CHECK(stiffness(m, c, 4) == Approx(bend_k(std::hypot(W, H))).epsilon(1e-14));
  CHECK(m.tangent_shift == 0);
}

TEST_CASE("merlin2: a slim panel the minimum-norm calibration refuses gets MERLIN2's absolute values",
          "[merlin2-calibration]") {
  const double W = 3, H = 1;  // H^2 - nu W^2 = -1.7
  const Pattern p = faces({{0, 0, 0}, {W, 0, 0}, {W, H, 0}, {0, H, 0}}, {{0, 1, 2, 3}});
  ModelOptions mn;
  mn.panels = PanelScheme::N5B8;
  mn.bar_areas = {true, kT, kNu};
  CHECK_THROWS_WITH(build_model(p, laws(), mn), Catch::Contains("not positive"));
  const Model m = build_model(p, laws(), merlin2());
  CHECK(area(m, 0, 1) == Approx(kT * 1.7 / (2 * H * (1 - kNu * kNu))).epsilon(1e-14));
  CHECK(area(m, 0, 1) > 0);
}

TEST_CASE("merlin2: a non-planar quad bends along its shorter diagonal and gets MERLIN2's values",
          "[merlin2-calibration]") {
  const std::vector<Eigen::Vector3d> c = {{0, 0, 0}, {4, 0.2, 0}, {3.8, 2.8, 0.6}, {0.5, 3, 0}};
  const Model m = build_model(faces(c, {{0, 1, 2, 3}}), laws(), merlin2());
  const Eigen::Vector3d ctr = node(m, 4);
  // The shorter diagonal is 1-3: the centre lies on it.
  REQUIRE((c[3] - c[1]).norm() < (c[2] - c[0]).norm());
  const Eigen::Vector3d d = (c[3] - c[1]).normalized();
  CHECK(((ctr - c[1]) - (ctr - c[1]).dot(d) * d).norm() < 1e-13);
  CHECK(((ctr - c[0]).cross(c[2] - c[0])).norm() > 1e-3);  // and not on the other (skew) one
  double L[4];
  for (int k = 0; k < 4; ++k) L[k] = (c[(k + 1) % 4] - c[k]).norm();
  const double W = (L[0] + L[2]) / 2, H = (L[1] + L[3]) / 2;
  CHECK(area(m, 0, 1) == Approx(edge13(W, H)).epsilon(1e-14));
  CHECK(area(m, 2, 3) == Approx(edge13(W, H)).epsilon(1e-14));
  CHECK(area(m, 1, 2) == Approx(edge24(W, H)).epsilon(1e-14));
  CHECK(area(m, 3, 0) == Approx(edge24(W, H)).epsilon(1e-14));
  CHECK(area(m, 1, 4) == Approx(spoke(W, H)).epsilon(1e-14));
  // Ids ascend around the face, so MERLIN2's sorted pairing is the panel's own.
  for (int k = 0; k < 4; ++k)
    CHECK(stiffness(m, k, 4) ==
          Approx(bend_k((node(m, k) - ctr).norm() + (node(m, (k + 2) % 4) - ctr).norm())).epsilon(1e-14));
}

TEST_CASE("merlin2: a triangle's edges get 2 t S / (perimeter (1 - nu)); no bending hinge", "[merlin2-calibration]") {
  const std::vector<Eigen::Vector3d> c = {{0, 0, 0}, {2, 0, 0.3}, {0.4, 1.7, 0}};
  const Model m = build_model(faces(c, {{0, 1, 2}}), laws(), merlin2());
  CHECK(m.num_nodes() == 3);
  CHECK(m.hinges.empty());
  const double S = 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
  const double P = (c[1] - c[0]).norm() + (c[2] - c[1]).norm() + (c[0] - c[2]).norm();
  for (int k = 0; k < 3; ++k) CHECK(area(m, k, (k + 1) % 3) == Approx(2 * kT * S / (P * (1 - kNu))).epsilon(1e-14));
}

TEST_CASE("merlin2: MERLIN2's sorted pairing of values with spokes and with the edges of an all-fold panel",
          "[merlin2-calibration]") {
  // One quad listed [0, 2, 3, 1]: the stiffness computed for its k-th corner goes to the spoke
  // of its k-th smallest id, so nodes 2 and 3 (positions 1 and 2) swap diagonals.
  const std::vector<Eigen::Vector3d> c = {{0, 0, 0}, {0.5, 3, 0}, {4, 0, 0}, {3.5, 2.0, 0}};
  const Pattern q = faces(c, {{0, 2, 3, 1}});
  const Model sorted = build_model(q, laws(), merlin2(2.0, true)), own = build_model(q, laws(), merlin2(2.0, false));
  const Eigen::Vector3d ctr = node(own, 4);
  const double D03 = (c[0] - ctr).norm() + (c[3] - ctr).norm(), D21 = (c[2] - ctr).norm() + (c[1] - ctr).norm();
  REQUIRE(std::abs(D03 - D21) > 0.1);
  CHECK(stiffness(own, 0, 4) == Approx(bend_k(D03)).epsilon(1e-14));
  CHECK(stiffness(own, 2, 4) == Approx(bend_k(D21)).epsilon(1e-14));
  CHECK(stiffness(own, 3, 4) == Approx(bend_k(D03)).epsilon(1e-14));
  CHECK(stiffness(sorted, 0, 4) == Approx(bend_k(D03)).epsilon(1e-14));
  CHECK(stiffness(sorted, 1, 4) == Approx(bend_k(D21)).epsilon(1e-14));
  CHECK(stiffness(sorted, 2, 4) == Approx(bend_k(D03)).epsilon(1e-14));
  CHECK(stiffness(sorted, 3, 4) == Approx(bend_k(D21)).epsilon(1e-14));
  // A 3 x 3 grid of W x H rectangles: the middle panel [5, 9, 10, 6] is the only one whose four
  // edges fold; sorted, its edge values go to (5,6), (5,9), (6,10), (9,10), so (5,9) along x and
  // (5,6) along y each get the other direction's area. Every other panel pairs by position.
  const double W = 3, H = 2;
  const Pattern g = grid(3, 3, W, H, 0);
  const Model gs = build_model(g, laws(), merlin2(2.0, true)), go = build_model(g, laws(), merlin2(2.0, false));
  const double Ax = edge13(W, H), Ay = edge24(W, H);
  CHECK(area(go, 5, 9) == Approx(2 * Ax).epsilon(1e-14));
  CHECK(area(go, 5, 6) == Approx(2 * Ay).epsilon(1e-14));
  CHECK(area(gs, 5, 9) == Approx(Ax + Ay).epsilon(1e-14));
  CHECK(area(gs, 5, 6) == Approx(Ax + Ay).epsilon(1e-14));
  for (const auto& m : {&gs, &go}) {
    CHECK(area(*m, 6, 10) == Approx(2 * Ax).epsilon(1e-14));
    CHECK(area(*m, 9, 10) == Approx(2 * Ay).epsilon(1e-14));
    CHECK(area(*m, 0, 4) == Approx(Ax).epsilon(1e-14));  // boundary: one panel
  }
}

TEST_CASE("merlin2: fold stiffness from Kl and Km with Ls given or 2 mean(L_F)", "[merlin2-calibration]") {
  const Pattern g = grid(3, 3, 3, 2, 0.2);
  const Model given = build_model(g, laws(), merlin2(2.0)), dflt = build_model(g, laws(), merlin2(0.0));
  double sum = 0;
  int folds = 0;
  for (const auto& h : dflt.hinges)
    if (dflt.families[h.family].name == "fold") {
      sum += h.L0;
      ++folds;
    }
  REQUIRE(folds == 12);
  CHECK(dflt.length_scale == Approx(2 * sum / folds).epsilon(1e-14));
  CHECK(given.length_scale == 2.0);
  CHECK(given.length_scale_dX0.empty());
  CHECK_FALSE(dflt.length_scale_dX0.empty());
  for (size_t k = 0; k < given.hinges.size(); ++k) {
    const Hinge& h = given.hinges[k];
    if (given.families[h.family].name != "fold") continue;
    CHECK(h.stiffness_factor * kLawK == Approx(fold_k(h.L0, 2.0)).epsilon(1e-14));
    CHECK(dflt.hinges[k].stiffness_factor * kLawK == Approx(fold_k(h.L0, dflt.length_scale)).epsilon(1e-14));
  }
}

TEST_CASE("merlin2: the tangent shift is added to K_ff where it is assembled", "[merlin2-calibration]") {
  ModelOptions o = merlin2();
  o.tangent_shift = 1e-8;
  const Model m = build_model(grid(2, 1, 3, 2, 0.1), laws(), o);
  CHECK(m.tangent_shift == 1e-8);
  std::vector<int> free;
  for (int d = 0; d < m.num_dofs(); ++d) free.push_back(d);
  Assembler a(m, free, 1), b(m, free, 1);
  b.set_tangent_shift(0);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(m.num_dofs(), 0.01);
  a.evaluate(u, nullptr, true);
  b.evaluate(u, nullptr, true);
  const Eigen::MatrixXd d = Eigen::MatrixXd(a.Kff()) - Eigen::MatrixXd(b.Kff());
  // Equal up to the rounding of K_ii + 1e-8 (K_ii ~ 1e2 here: 1e-14).
  CHECK((d - 1e-8 * Eigen::MatrixXd::Identity(d.rows(), d.cols())).lpNorm<Eigen::Infinity>() <=
        1e-15 * Eigen::MatrixXd(b.Kff()).lpNorm<Eigen::Infinity>() * 4);
  CHECK(a.K().isApprox(b.K()));  // the full tangent and the energies do not see it
}

TEST_CASE("merlin2: dE/dX0 and dR/dX0 differentiate the calibrated factors (central differences)",
          "[merlin2-calibration]") {
  // A non-planar, irregular 3 x 2 grid, a deformed state u; every pattern coordinate moved.
  const Pattern base = grid(3, 2, 3, 2, 0.3);
  for (double Ls : {2.0, 0.0}) {
    const ModelOptions o = merlin2(Ls);
    const Model m = build_model(base, laws(), o);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-0.05, 0.05);
    Eigen::VectorXd u(m.num_dofs());
    for (int d = 0; d < u.size(); ++d) u[d] = U(rng);
    Eigen::VectorXd gX;
    Eigen::SparseMatrix<double> KuX;
    m.reference_sensitivities(u, &gX, &KuX);
    double worst_E = 0, worst_R = 0;
    for (int n = 0; n < base.num_nodes(); ++n)
      for (int c = 0; c < 3; ++c) {
        const double h = 1e-6;
        Pattern pp = base, pm = base;
        pp.nodes(n, c) += h;
        pm.nodes(n, c) -= h;
        const Model mp = build_model(pp, laws(), o), mm = build_model(pm, laws(), o);
        const Eigen::VectorXd dX = (mp.X0 - mm.X0) / (2 * h);  // the centres move too
        Eigen::VectorXd gp, gm;
        const double Ep = mp.energy_gradient_hessian(u, &gp, nullptr), Em = mm.energy_gradient_hessian(u, &gm, nullptr);
        const double fdE = (Ep - Em) / (2 * h);
        const Eigen::VectorXd fdR = (gp - gm) / (2 * h);
        worst_E = std::max(worst_E, std::abs(fdE - gX.dot(dX)) / std::max(1.0, gX.norm()));
        worst_R = std::max(worst_R, (fdR - KuX * dX).norm() / std::max(1.0, fdR.norm()));
      }
    INFO("Ls = " << Ls);
    CHECK(worst_E < 1e-7);
    CHECK(worst_R < 1e-7);
    WARN("merlin2 factors, Ls = " << Ls << ": dE/dX0 vs FD " << worst_E << ", dR/dX0 vs FD " << worst_R);
  }
}

TEST_CASE("merlin2: what it needs", "[merlin2-calibration]") {
  const Pattern sq = faces({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 3}});
  ModelOptions o = merlin2();
  o.panels = PanelScheme::N4B5;
  CHECK_THROWS_WITH(build_model(sq, laws(), o), Catch::Contains("N5B8"));
  o = merlin2();
  o.bar_areas = {true, kT, kNu};
  CHECK_THROWS_WITH(build_model(sq, laws(), o), Catch::Contains("choose one"));
  o = merlin2();
  auto l = laws();
  l["bar"] = FamilyLaw{"linear", std::make_shared<test::TestLinearBar>(1.0), nullptr};
  CHECK_THROWS_WITH(build_model(sq, l, o), Catch::Contains("no cross-section area"));
  const Pattern pent = faces({{0, 0, 0}, {1, 0, 0}, {1.5, 1, 0}, {0.5, 1.6, 0}, {-0.5, 1, 0}}, {{0, 1, 2, 3, 4}});
  CHECK_THROWS_WITH(build_model(pent, laws(), o), Catch::Contains("face 0 has 5 vertices"));
}
