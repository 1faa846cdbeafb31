// Tests of the pattern plugin patterns/three_crease.cpp ("three-crease"), the paper's Section 3,
// created through its registered factory with the registered linear laws:
//  * energies equal eq. (15)-(16) evaluated here independently (bar angles from the horizontal,
//    atan2), for random symmetric deformations, in both the half (symmetric: true) and the full
//    model; the full model also equals the element-wise sum for asymmetric deformations;
//  * jacobian() equals central differences of generate(), also for the 3D strip "three-crease-3d";
//  * bifurcation diagrams (core/src/path/bifurcation.h) with the paper's Fig. 7(a)
//    parameters: the branch structure observed (docs/three-crease.md), stability labels against
//    eigenvalues of a finite-difference Hessian of Model::energy (dense Eigen solver), and the
//    effect of K_spr2 and K_b (the paper's Fig. 7 claim, as it holds in this model).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "path/bifurcation.h"
#include "model/model_builder.h"
#include "oristudio/plugin.h"
#include "pattern_test_util.h"

using namespace oristudio;

namespace {

using oristudio::test::completed;
using oristudio::test::find_plugin;

std::unique_ptr<PatternGenerator> make_pattern(const std::map<std::string, ParamValue>& v,
                                               const std::string& plugin = "three-crease") {
  const auto& e = find_plugin(plugin, PluginKind::Pattern);
  return reinterpret_cast<PatternFactory>(e.factory)(completed(e, v));
}

struct Stiffness {
  double kb = 1.2162, ks1 = 0.8, ks2 = 0.7865;
};

std::map<std::string, FamilyLaw> laws(const Stiffness& s) {
  std::map<std::string, FamilyLaw> m;
  const auto& bar = find_plugin("linear-bar", PluginKind::BarLaw);
  const auto& spr = find_plugin("linear-spring", PluginKind::SpringLaw);
  FamilyLaw fb;
  fb.law_name = "linear-bar";
  fb.bar_law =
      std::shared_ptr<const BarLaw>(reinterpret_cast<BarLawFactory>(bar.factory)(completed(bar, {{"k", s.kb}})));
  m["bar"] = fb;
  for (const auto& [fam, k] :
       {std::make_pair(std::string("spring1"), s.ks1), std::make_pair(std::string("spring2"), s.ks2)}) {
    FamilyLaw fs;
    fs.law_name = "linear-spring";
    fs.spring_law =
        std::shared_ptr<const SpringLaw>(reinterpret_cast<SpringLawFactory>(spr.factory)(completed(spr, {{"k", k}})));
    m[fam] = fs;
  }
  return m;
}

struct Scene {
  Pattern pattern;
  Model model;
  BoundaryConditions bc;
};

// The paper's boundary conditions: pinned supports, joint 2 moved down by u_total; the half
// model also holds its auxiliary node and joint 2's x (the symmetry condition).
Scene make_scene(bool symmetric, const Stiffness& s, double u_total = 22, std::map<std::string, ParamValue> geo = {}) {
  Scene sc;
  geo["symmetric"] = symmetric;
  sc.pattern = make_pattern(geo)->generate();
  sc.model = build_model(sc.pattern, laws(s), ModelOptions());
  auto fix_node = [&](int n) {
    sc.bc.fixed.push_back(2 * n);
    sc.bc.fixed.push_back(2 * n + 1);
  };
  for (int n : sc.pattern.node_sets.at("supports")) fix_node(n);
  const int j2 = sc.pattern.node_sets.at("joint2").at(0);
  if (symmetric) {
    fix_node(sc.pattern.node_sets.at("auxiliary").at(0));
    sc.bc.fixed.push_back(2 * j2);
  }
  std::sort(sc.bc.fixed.begin(), sc.bc.fixed.end());
  sc.bc.prescribed.push_back({2 * j2 + 1, -u_total});
  return sc;
}

// ---- the paper's eq. (15)-(16), independently --------------------------------------------------

struct Geometry {
  double th10 = 0.5236, th20 = 0.6236, l1 = 8, l2 = 8;
  double x1() const { return l1 * std::cos(th10); }
  double y1() const { return l1 * std::sin(th10); }
  double x2() const { return x1() + l2 * std::cos(th20); }
  double y2() const { return y1() + l2 * std::sin(th20); }
};

// Joint 1 at (x1 + a, y1 + b), joint 2 at (x2, y2 - u): the paper's symmetric deformation.
struct PaperEnergy {
  double bar, spr1, spr2;
  double total() const { return bar + spr1 + spr2; }
};
PaperEnergy paper_energy(const Geometry& g, const Stiffness& s, double a, double b, double u) {
  const double X1 = g.x1() + a, Y1 = g.y1() + b, X2 = g.x2(), Y2 = g.y2() - u;
  const double l1p = std::hypot(X1, Y1), l2p = std::hypot(X2 - X1, Y2 - Y1);
  const double th1 = std::atan2(Y1, X1), th2 = std::atan2(Y2 - Y1, X2 - X1);
  PaperEnergy e;
  e.bar = s.kb * (l1p - g.l1) * (l1p - g.l1) + s.kb * (l2p - g.l2) * (l2p - g.l2);  // eq. (15)
  e.spr1 = s.ks1 * std::pow(th1 - g.th10 - th2 + g.th20, 2);                        // eq. (16)
  e.spr2 = 2 * s.ks2 * std::pow(th2 - g.th20, 2);
  return e;
}

// The full structure, element by element, for any deformation: bar directions from atan2, the
// right half measured in mirrored coordinates. J1L, J2, J1R current positions (supports fixed).
double full_energy(const Geometry& g, const Stiffness& s, const Eigen::Vector2d& J1L, const Eigen::Vector2d& J2,
                   const Eigen::Vector2d& J1R) {
  const double span = 2 * g.x2();
  auto mirror = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(span - p.x(), p.y()); };
  double E = 0;
  double th2sum = 0;
  // Left half.
  {
    const double l1p = J1L.norm(), l2p = (J2 - J1L).norm();
    const double th1 = std::atan2(J1L.y(), J1L.x()), th2 = std::atan2(J2.y() - J1L.y(), J2.x() - J1L.x());
    E += 0.5 * s.kb * (std::pow(l1p - g.l1, 2) + std::pow(l2p - g.l2, 2));
    E += 0.5 * s.ks1 * std::pow(th1 - g.th10 - th2 + g.th20, 2);
    th2sum += th2;
  }
  // Right half, mirrored.
  {
    const Eigen::Vector2d R1 = mirror(J1R), R2 = mirror(J2);
    const double l1p = R1.norm(), l2p = (R2 - R1).norm();
    const double th1 = std::atan2(R1.y(), R1.x()), th2 = std::atan2(R2.y() - R1.y(), R2.x() - R1.x());
    E += 0.5 * s.kb * (std::pow(l1p - g.l1, 2) + std::pow(l2p - g.l2, 2));
    E += 0.5 * s.ks1 * std::pow(th1 - g.th10 - th2 + g.th20, 2);
    th2sum += th2;
  }
  // Joint 2: the angle between the two bar 2s is pi - th2L - th2R.
  E += 0.5 * s.ks2 * std::pow(th2sum - 2 * g.th20, 2);
  return E;
}

// The model's angle is continued within +/- pi of the rest angle (stateless), the paper's formula
// has no wrap: compare where no spring turned by pi or more.
bool within_wrap(const Geometry& g, double a, double b, double u) {
  const double X1 = g.x1() + a, Y1 = g.y1() + b, X2 = g.x2(), Y2 = g.y2() - u;
  const double th1 = std::atan2(Y1, X1), th2 = std::atan2(Y2 - Y1, X2 - X1);
  return std::abs(2 * (th2 - g.th20)) < 0.9 * M_PI && std::abs(th1 - g.th10 - th2 + g.th20) < 0.9 * M_PI;
}

// ---- finite-difference Hessian and eigenvalues (independent of the library's routines) ---------

Eigen::VectorXd fd_eigenvalues(const Model& m, const std::vector<int>& free, const Eigen::VectorXd& u, double h) {
  const int n = static_cast<int>(free.size());
  Eigen::MatrixXd H(n, n);
  auto E = [&](int i, double di, int j, double dj) {
    Eigen::VectorXd v = u;
    if (i >= 0) v[free[i]] += di;
    if (j >= 0) v[free[j]] += dj;
    return m.energy(v).total();
  };
  const double e0 = E(-1, 0, -1, 0);
  for (int i = 0; i < n; ++i) {
    H(i, i) = (E(i, h, -1, 0) - 2 * e0 + E(i, -h, -1, 0)) / (h * h);
    for (int j = 0; j < i; ++j) {
      H(i, j) = H(j, i) = (E(i, h, j, h) - E(i, h, j, -h) - E(i, -h, j, h) + E(i, -h, j, -h)) / (4 * h * h);
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H, Eigen::EigenvaluesOnly);
  return es.eigenvalues();
}

// ---- diagram helpers ---------------------------------------------------------------------------

BifurcationOptions diagram_options() {
  BifurcationOptions o;
  o.steps = 220;  // du = 0.1
  o.max_branches = 30;
  o.max_energy = 15;  // leaves out states with crossed bars / springs turned through their wrap
  return o;
}

struct Interval {
  double lo = 1e300, hi = -1e300;
  double length() const { return hi > lo ? hi - lo : 0; }
};

// Displacement range over which branch 0 is unstable (the pitchfork bubble).
Interval primary_unstable(const BifurcationDiagram& d) {
  Interval r;
  for (const auto& p : d.branches[0].points)
    if (!p.stable) {
      r.lo = std::min(r.lo, p.displacement);
      r.hi = std::max(r.hi, p.displacement);
    }
  return r;
}

// Branches not connected to branch 0 (neither joined nor merged into it) whose points are all
// unstable: the isolated loop of snapped-joint-1 states.
std::vector<const Branch*> unstable_isolated(const BifurcationDiagram& d) {
  std::vector<const Branch*> r;
  for (const auto& b : d.branches)
    if (b.id != 0 && !b.joined && b.end != "merged" && b.num_stable() == 0) r.push_back(&b);
  return r;
}

Interval span(const std::vector<const Branch*>& bs) {
  Interval r;
  for (const Branch* b : bs) {
    r.lo = std::min(r.lo, b->points.front().displacement);
    r.hi = std::max(r.hi, b->points.back().displacement);
  }
  return r;
}

const BifurcationDiagram& diagram_fig7a_full() {
  static const BifurcationDiagram d = [] {
    const Scene sc = make_scene(false, Stiffness());
    return trace_bifurcation(sc.model, sc.bc, diagram_options());
  }();
  return d;
}

}  // namespace

TEST_CASE("three-crease: parameters, geometry, node sets and families", "[three-crease]") {
  const auto& e = find_plugin("three-crease", PluginKind::Pattern);
  const ParamSpecList specs = e.params();
  for (const char* n : {"theta10", "theta20", "l1", "l2", "symmetric"}) CHECK(specs.find(n) != nullptr);
  CHECK(std::get<double>(*specs.find("theta10")->default_value) == 0.5236);
  CHECK(std::get<double>(*specs.find("theta20")->default_value) == 0.6236);
  CHECK(std::get<bool>(*specs.find("symmetric")->default_value) == true);
  const Geometry g;
  {
    const Pattern p = make_pattern({{"symmetric", false}})->generate();
    CHECK(p.dim == 2);
    REQUIRE(p.num_nodes() == 5);
    CHECK(p.nodes(1, 0) == Approx(g.x1()).margin(1e-14));
    CHECK(p.nodes(1, 1) == Approx(g.y1()).margin(1e-14));
    CHECK(p.nodes(2, 0) == Approx(g.x2()).margin(1e-14));
    CHECK(p.nodes(2, 1) == Approx(g.y2()).margin(1e-14));
    CHECK(p.nodes(3, 0) == Approx(2 * g.x2() - g.x1()).margin(1e-14));
    CHECK(p.nodes(4, 0) == Approx(2 * g.x2()).margin(1e-14));
    CHECK(p.nodes(4, 1) == 0);
    CHECK(p.bars.size() == 4);
    CHECK(p.springs.size() == 3);
    CHECK(p.node_sets.at("supports") == std::vector<int>{0, 4});
    CHECK(p.node_sets.at("joint1") == std::vector<int>{1, 3});
    CHECK(p.node_sets.at("joint2") == std::vector<int>{2});
    CHECK(p.families == std::vector<std::string>{"bar", "spring1", "spring2"});
  }
  {
    const Pattern p = make_pattern({})->generate();
    REQUIRE(p.num_nodes() == 4);
    CHECK(p.nodes(3, 0) == Approx(g.x2()).margin(1e-14));         // the auxiliary node: on the axis,
    CHECK(p.nodes(3, 1) == Approx(g.y2() + g.l2).margin(1e-14));  // l2 above joint 2
    CHECK(p.node_sets.at("supports") == std::vector<int>{0});
    CHECK(p.node_sets.at("auxiliary") == std::vector<int>{3});
    CHECK(p.families == std::vector<std::string>{"bar", "spring1", "spring2"});
  }
  // Rest angles: joint 1 pi + th20 - th10 (both models), joint 2 pi - 2 th20 (full) or
  // pi/2 + th20 (half: bar 2 against the axis).
  const Model full = build_model(make_pattern({{"symmetric", false}})->generate(), laws(Stiffness()), ModelOptions());
  CHECK(full.springs[0].theta0 == Approx(M_PI + g.th20 - g.th10).margin(1e-12));
  CHECK(full.springs[1].theta0 == Approx(M_PI + g.th20 - g.th10).margin(1e-12));
  CHECK(full.springs[2].theta0 == Approx(M_PI - 2 * g.th20).margin(1e-12));
  const Model half = build_model(make_pattern({})->generate(), laws(Stiffness()), ModelOptions());
  CHECK(half.springs.back().theta0 == Approx(M_PI / 2 + g.th20).margin(1e-12));
  // Angles outside (-pi/2, pi/2) are refused by the declaration.
  ParamSet bad;
  bad.set("theta10", 1.6);
  std::string err;
  CHECK_FALSE(bad.complete(specs, &err));
  CHECK(err.find("theta10") != std::string::npos);
}

TEST_CASE("three-crease: energies equal the paper's eq. (15)-(16) for symmetric deformations", "[three-crease]") {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> da(-3, 3), du(0, 22);
  for (const auto& geo :
       {std::map<std::string, ParamValue>{},
        std::map<std::string, ParamValue>{{"theta10", 0.3}, {"theta20", 0.9}, {"l1", 7.0}, {"l2", 9.5}}}) {
    Geometry g;
    if (!geo.empty()) {
      g.th10 = 0.3;
      g.th20 = 0.9;
      g.l1 = 7.0;
      g.l2 = 9.5;
    }
    const Stiffness s{1.2162, 0.43, 0.7865};  // distinct values, so a swapped family shows
    const Scene half = make_scene(true, s, 22, geo);
    const Scene full = make_scene(false, s, 22, geo);
    int compared = 0;
    for (int trial = 0; trial < 400 && compared < 100; ++trial) {
      const double a = da(rng), b = da(rng), u = du(rng);
      if (!within_wrap(g, a, b, u)) continue;
      ++compared;
      const PaperEnergy ref = paper_energy(g, s, a, b, u);
      const double tol = 1e-12 * std::max(1.0, ref.total());
      Eigen::VectorXd uh = Eigen::VectorXd::Zero(half.model.num_dofs());
      uh[2] = a;
      uh[3] = b;
      uh[5] = -u;
      const EnergySplit eh = half.model.energy(uh);
      CHECK(eh.bar == Approx(ref.bar).margin(tol));
      CHECK(eh.spring == Approx(ref.spr1 + ref.spr2).margin(tol));
      Eigen::VectorXd uf = Eigen::VectorXd::Zero(full.model.num_dofs());
      uf[2] = a;
      uf[3] = b;
      uf[5] = -u;
      uf[6] = -a;
      uf[7] = b;
      const EnergySplit ef = full.model.energy(uf);
      CHECK(ef.bar == Approx(ref.bar).margin(tol));
      CHECK(ef.spring == Approx(ref.spr1 + ref.spr2).margin(tol));
      // Family by family: spring2 alone (spring1 switched off) is eq. (16b).
      Stiffness only2 = s;
      only2.ks1 = 0;
      const PaperEnergy r2 = paper_energy(g, only2, a, b, u);
      CHECK(make_scene(true, only2, 22, geo).model.energy(uh).spring == Approx(r2.spr2).margin(tol));
      CHECK(make_scene(false, only2, 22, geo).model.energy(uf).spring == Approx(r2.spr2).margin(tol));
    }
    CHECK(compared == 100);
  }
}

TEST_CASE("three-crease: the full model is the element-wise sum for asymmetric deformations", "[three-crease]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-2.5, 2.5), du(0, 18);
  const Geometry g;
  const Stiffness s{1.1, 0.6, 0.9};
  const Scene full = make_scene(false, s);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(full.model.num_dofs());
    for (int k = 2; k <= 7; ++k) u[k] = d(rng);
    u[5] = -du(rng);
    const Eigen::Vector2d J1L(g.x1() + u[2], g.y1() + u[3]), J2(g.x2() + u[4], g.y2() + u[5]),
        J1R(2 * g.x2() - g.x1() + u[6], g.y1() + u[7]);
    // Stay inside the angle continuation range of every spring.
    const double thL = std::atan2(J2.y() - J1L.y(), J2.x() - J1L.x());
    const double thR = std::atan2(J2.y() - J1R.y(), J1R.x() - J2.x());
    if (std::abs(thL + thR - 2 * g.th20) > 0.9 * M_PI) continue;
    ++compared;
    const double ref = full_energy(g, s, J1L, J2, J1R);
    CHECK(full.model.energy(u).total() == Approx(ref).margin(1e-12 * std::max(1.0, ref)));
  }
  CHECK(compared > 50);
}

TEST_CASE("three-crease, three-crease-3d: jacobian() equals central differences", "[three-crease]") {
  for (const std::string plugin : {"three-crease", "three-crease-3d"})
    for (bool sym : {true, false}) {
      const bool d3 = plugin == "three-crease-3d";
      std::map<std::string, ParamValue> base = {
          {"theta10", 0.41}, {"theta20", 0.77}, {"l1", 7.5}, {"l2", 8.7}, {"symmetric", sym}};
      std::vector<std::string> names = {"theta10", "theta20", "l1", "l2"};
      if (d3) {
        base["width"] = 0.3;
        names.push_back("width");
      }
      const auto gen = make_pattern(base, plugin);
      PatternJacobian J;
      REQUIRE(gen->jacobian(names, &J));
      const int n = gen->generate().num_nodes();
      for (const auto& q : names) {
        INFO(plugin << " symmetric " << sym << " d/d" << q);
        REQUIRE(J.count(q));
        REQUIRE(J[q].rows() == n);
        REQUIRE(J[q].cols() == (d3 ? 3 : 2));
        const double h = 1e-6;
        auto p = base;
        p[q] = std::get<double>(base.at(q)) + h;
        const Eigen::MatrixXd Xp = make_pattern(p, plugin)->generate().nodes;
        p[q] = std::get<double>(base.at(q)) - h;
        const Eigen::MatrixXd Xm = make_pattern(p, plugin)->generate().nodes;
        const Eigen::MatrixXd fd = (Xp - Xm) / (2 * h);
        CHECK((J[q] - fd).cwiseAbs().maxCoeff() <= 1e-7 * std::max(1.0, fd.cwiseAbs().maxCoeff()));
      }
      PatternJacobian none;
      CHECK_FALSE(gen->jacobian({"symmetric"}, &none));
    }
}

TEST_CASE("three-crease: bifurcation diagram, K_b = 1.2162, K_spr2 = 0.7865 (Fig. 7a), full model",
          "[three-crease][bifurcation]") {
  const BifurcationDiagram& d = diagram_fig7a_full();
  INFO(d.summary.message);
  REQUIRE(d.summary.termination == Termination::Converged);
  const Branch& b0 = d.branches[0];
  REQUIRE(b0.end == "end");
  REQUIRE(b0.points.back().displacement == Approx(22));

  // The symmetric branch loses stability at a critical point u_c1 and regains it at u_c2
  // (observed: unstable from 1.5 to 4.0 with steps of 0.1).
  const Interval bubble = primary_unstable(d);
  CHECK(bubble.lo == Approx(1.5).margin(0.11));
  CHECK(bubble.hi == Approx(4.0).margin(0.11));
  for (const auto& p : b0.points)
    if (p.displacement < bubble.lo || p.displacement > bubble.hi) CHECK(p.stable);

  // Several branches stem from the critical point: two asymmetric branches (mirror images of
  // each other) join branch 0 there, stay stable, store less energy than the unstable
  // symmetric state and merge back into branch 0 at u_c2.
  std::vector<const Branch*> asym;
  for (const auto& b : d.branches)
    if (b.joined && b.parent == 0) asym.push_back(&b);
  REQUIRE(asym.size() == 2);
  for (const Branch* b : asym) {
    INFO("branch " << b->id);
    CHECK(b->points.front().displacement == Approx(bubble.lo - 0.1).margin(0.01));
    CHECK(b->end == "merged");
    CHECK(b->merged_into == 0);
    CHECK(b->points.back().displacement == Approx(bubble.hi + 0.1).margin(0.01));
    for (size_t k = 1; k + 1 < b->points.size(); ++k) {
      const auto& p = b->points[k];
      CHECK(p.stable);
      // Asymmetric: the two joint 1s moved differently (x of joint 2 off the axis).
      CHECK(std::abs(p.u[4]) > 1e-4);
      CHECK(p.energy.total() < b0.points[p.step].energy.total());
    }
  }
  REQUIRE(asym[0]->points.size() == asym[1]->points.size());
  for (size_t k = 0; k < asym[0]->points.size(); ++k) {
    CHECK(asym[0]->points[k].energy.total() == Approx(asym[1]->points[k].energy.total()).epsilon(1e-8));
    CHECK(asym[0]->points[k].u[4] == Approx(-asym[1]->points[k].u[4]).margin(1e-7));
  }

  // An isolated pair of unstable branches (joint 1 snapped through), from a fold at ~2.0 to a
  // fold at ~13.5, above the stable energy.
  const auto iso = unstable_isolated(d);
  REQUIRE(iso.size() == 2);
  const Interval is = span(iso);
  CHECK(is.lo == Approx(2.0).margin(0.11));
  CHECK(is.hi == Approx(13.5).margin(0.11));

  // The unstable states store more energy than the lowest stable one at the same displacement.
  int compared = 0;
  for (int s = 0; s <= d.steps; ++s) {
    double emin_stable = 1e300;
    for (const auto& [b, i] : points_at_step(d, s)) {
      const auto& p = d.branches[b].points[i];
      if (p.stable) emin_stable = std::min(emin_stable, p.energy.total());
    }
    REQUIRE(emin_stable < 1e300);  // a stable state exists at every displacement
    for (const auto& [b, i] : points_at_step(d, s)) {
      const auto& p = d.branches[b].points[i];
      if (p.stable) continue;
      ++compared;
      CHECK(p.energy.total() > emin_stable - 1e-12);
    }
  }
  CHECK(compared > 200);
}

TEST_CASE("three-crease: stability labels agree with eigenvalues of a finite-difference Hessian",
          "[three-crease][bifurcation]") {
  const BifurcationDiagram& d = diagram_fig7a_full();
  REQUIRE(d.summary.termination == Termination::Converged);
  const Scene sc = make_scene(false, Stiffness());
  int checked = 0, stable = 0, unstable = 0;
  for (const auto& b : d.branches)
    for (const auto& p : b.points) {
      const Eigen::VectorXd ev = fd_eigenvalues(sc.model, d.free_dofs, p.u, 1e-4);
      // The library's lowest eigenvalue matches the FD one to FD accuracy.
      CHECK(p.min_eigenvalue == Approx(ev[0]).margin(2e-5 * std::max(1.0, std::abs(ev[0]))));
      if (std::abs(ev[0]) < 1e-4) continue;  // too close to a critical point for FD to decide
      ++checked;
      CHECK(p.stable == (ev[0] > 0));
      (p.stable ? stable : unstable) += 1;
    }
  CHECK(checked > 400);
  CHECK(stable > 100);
  CHECK(unstable > 100);
}

TEST_CASE("three-crease: bifurcation diagram of the half (symmetric) model", "[three-crease][bifurcation]") {
  const Scene sc = make_scene(true, Stiffness());
  const BifurcationDiagram d = trace_bifurcation(sc.model, sc.bc, diagram_options());
  INFO(d.summary.message);
  REQUIRE(d.summary.termination == Termination::Converged);
  // Symmetric modes only: branch 0 stays stable (no pitchfork), and it equals branch 0 of the
  // full model (the full model's symmetric states).
  const BifurcationDiagram& full = diagram_fig7a_full();
  for (size_t k = 0; k < d.branches[0].points.size(); ++k) {
    CHECK(d.branches[0].points[k].stable);
    CHECK(d.branches[0].points[k].energy.total() == Approx(full.branches[0].points[k].energy.total()).margin(1e-9));
  }
  // The fold pair: one stable, one unstable (the latter with more energy), both above branch 0.
  REQUIRE(d.branches.size() == 3);
  const Branch& a = d.branches[1];
  const Branch& b = d.branches[2];
  const Branch& st = a.num_unstable() == 0 ? a : b;
  const Branch& un = a.num_unstable() == 0 ? b : a;
  CHECK(st.num_unstable() == 0);
  CHECK(un.num_stable() == 0);
  CHECK(un.points.front().displacement == Approx(2.0).margin(0.11));
  CHECK(un.points.back().displacement == Approx(13.5).margin(0.11));
  for (const auto& p : un.points) {
    const auto at = points_at_step(d, p.step);
    for (const auto& [bi, i] : at) {
      if (bi == un.id) continue;
      const auto& q = d.branches[bi].points[i];
      if (bi == st.id && std::abs(q.energy.total() - p.energy.total()) < 1e-2) continue;  // at the folds
      CHECK(p.energy.total() > q.energy.total());
    }
  }
}

TEST_CASE("three-crease: K_spr2 and K_b versus the branches (the paper's Fig. 7 claim)",
          "[three-crease][bifurcation][fig7]") {
  // (a) K_b = 1.2162, K_spr2 = 0.7865; (b) K_spr2 raised to 0.8865; (c) K_b lowered to 1.0162.
  const BifurcationDiagram& da = diagram_fig7a_full();
  const Scene sb = make_scene(false, Stiffness{1.2162, 0.8, 0.8865});
  const Scene sc = make_scene(false, Stiffness{1.0162, 0.8, 0.7865});
  const BifurcationDiagram db = trace_bifurcation(sb.model, sb.bc, diagram_options());
  const BifurcationDiagram dc = trace_bifurcation(sc.model, sc.bc, diagram_options());
  REQUIRE(db.summary.termination == Termination::Converged);
  REQUIRE(dc.summary.termination == Termination::Converged);

  const Interval ia = span(unstable_isolated(da)), ib = span(unstable_isolated(db)), ic = span(unstable_isolated(dc));
  const Interval pa = primary_unstable(da), pb = primary_unstable(db), pc = primary_unstable(dc);
  INFO("isolated unstable branches: (a) " << ia.lo << ".." << ia.hi << " (b) " << ib.lo << ".." << ib.hi << " (c) "
                                          << ic.lo << ".." << ic.hi);
  INFO("branch 0 unstable: (a) " << pa.lo << ".." << pa.hi << " (b) " << pb.lo << ".." << pb.hi << " (c) " << pc.lo
                                 << ".." << pc.hi);
  // Same number of unstable branches in the three cases (below max_energy): the claim that
  // branches vanish does not hold in this range; what changes is their length.
  CHECK(unstable_isolated(da).size() == 2);
  CHECK(unstable_isolated(db).size() == 2);
  CHECK(unstable_isolated(dc).size() == 2);
  // Raising K_spr2 shortens the isolated unstable branches (observed 11.5 -> 11.1) ...
  CHECK(ib.length() < ia.length() - 0.2);
  // ... but widens the unstable stretch of the symmetric branch (observed 2.5 -> 3.1).
  CHECK(pb.length() > pa.length() + 0.3);
  // Lowering K_b shortens both (observed 11.5 -> 10.4 and 2.5 -> 2.0), as the paper says.
  CHECK(ic.length() < ia.length() - 0.8);
  CHECK(pc.length() < pa.length() - 0.3);
}
