// Extremes of scale: stiffness ratios 1e-8..1e8, the scene scaled by 1e-6 and 1e6, prescribed
// displacements from 1e-9 to the size of the structure, a family of zero stiffness.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "design/design.h"
#include "path/solver.h"

#include "support/one_crease_closed_form.h"
#include "extremes_common.h"

using namespace oristudio;
using namespace oristudio::extremes;

namespace {

PathResult run_workflow_path(LoadedWorkflow& L) {
  SceneBuilder sb(L.loader, L.w.scene);
  const SceneInstance sc = sb.build();
  return solve_path(sc.model, sc.bc, L.w.path);
}

using oristudio::test::one_crease_energy;  // the closed form of one_crease_test.cpp

}  // namespace

TEST_CASE("extremes: Miura unit at bar/hinge stiffness ratios 1e-8..1e8", "[extremes][stiffness]") {
  // rho = E0 A / k_fold with A = 0.1, k_fold = 0.1 (bend 1.0): E0 = rho.
  std::map<double, EnergySplit> final_energy;
  for (double rho : {1e-8, 1e-4, 1.0, 1e4, 1e8}) {
    LoadedWorkflow L("merlin-unitcell.yaml",
                     {"materials.bar.E0=" + num(rho), "analysis.increments=30", "analysis.stability=false"});
    const PathResult r = run_workflow_path(L);
    INFO("rho = " << rho << ": " << to_string(r.summary.termination) << ": " << r.summary.message);
    CHECK(clean(r.summary));
    CHECK(all_finite(r));
    for (const auto& s : r.states) {
      CHECK(s.energy.bar >= 0);
      CHECK(s.energy.fold >= 0);
      CHECK(s.energy.bend >= 0);
    }
    CHECK(r.summary.ok());
    if (r.summary.ok()) final_energy[rho] = r.states.back().energy;
  }
  REQUIRE(final_energy.size() == 5);
  auto hinge = [](const EnergySplit& e) { return e.fold + e.bend; };
  // Very stiff bars: near-rigid folding, the bars store a vanishing share.
  CHECK(final_energy[1e8].bar <= 1e-4 * hinge(final_energy[1e8]));
  CHECK(final_energy[1e8].bar / hinge(final_energy[1e8]) < final_energy[1e4].bar / hinge(final_energy[1e4]));
  // Very soft bars: the bars take the whole imposed displacement and the hinges barely turn,
  // so the energy is proportional to E0 (bar energy / E0 the same at 1e-8 and 1e-4).
  CHECK(hinge(final_energy[1e-8]) <= 1e-8 * final_energy[1e-8].bar);
  CHECK(final_energy[1e-8].total() / 1e-8 == Approx(final_energy[1e-4].total() / 1e-4).epsilon(1e-3));
}

TEST_CASE("extremes: Miura unit scaled by 1e-6 and 1e6 (energy ~ s, u ~ s, reaction invariant)", "[extremes][scale]") {
  // Ogden bars U = A L W(l/L) with A fixed and hinges U = L k phi(theta): every energy is
  // proportional to a length, so E(s x) = s E(x): the equilibrium shapes are similar, the
  // displacements scale with s, the energies with s and the reaction dE/dd is scale-free.
  auto run = [](double s) {
    LoadedWorkflow L("merlin-unitcell.yaml", {"pattern.params.a=" + num(2 * s), "pattern.params.b=" + num(2 * s),
                                              "displacements.0.value.z=" + num(-0.75 * s), "analysis.increments=30"});
    return run_workflow_path(L);
  };
  const PathResult ref = run(1.0);
  REQUIRE(ref.summary.ok());
  for (double s : {1e-6, 1e6}) {
    const PathResult r = run(s);
    INFO("s = " << s << ": " << to_string(r.summary.termination) << ": " << r.summary.message);
    REQUIRE(r.summary.ok());
    REQUIRE(all_finite(r));
    REQUIRE(r.states.size() == ref.states.size());
    double worst_e = 0, worst_u = 0, worst_r = 0;
    for (size_t k = 1; k < r.states.size(); ++k) {
      const auto &a = r.states[k], &b = ref.states[k];
      worst_e = std::max(worst_e, std::abs(a.energy.total() / s - b.energy.total()) / b.energy.total());
      worst_u = std::max(worst_u, (a.u / s - b.u).norm() / b.u.norm());
      worst_r = std::max(worst_r, std::abs(a.reaction - b.reaction) /
                                      std::max(std::abs(b.reaction), 1e-3 * std::abs(ref.states.back().reaction)));
    }
    INFO("worst relative deviation: energy " << worst_e << " u " << worst_u << " reaction " << worst_r);
    CHECK(worst_e <= 1e-8);
    CHECK(worst_u <= 1e-8);
    CHECK(worst_r <= 1e-8);
  }
}

TEST_CASE("extremes: one-crease scaled by 1e-6 and 1e6 (bar energy ~ s^2, planar springs scale-free)",
          "[extremes][scale]") {
  // Linear bars U = 1/2 k (l - L)^2 give U_bar(s x) = s^2 U_bar(x); planar springs measure angles:
  // U_spring is scale-free. So the scaled scene with K_spr -> s^2 K_spr is the unscaled one
  // times s^2: energies ~ s^2 (every bucket), displacements ~ s, reactions ~ s.
  // (Without rescaling K_spr the spring dominates at s = 1e-6 and the joint leaves the symmetric
  // path for the spring's zero-energy mechanism: a different problem, checked only for finiteness.)
  auto run = [](double s, bool rescale) {
    LoadedWorkflow L("one-crease.yaml", {"pattern.params.l0=" + num(2 * s), "pattern.params.h0=" + num(1 * s),
                                         "displacements.0.value.y=" + num(-1.5 * s), "analysis.increments=20",
                                         "design.0.lower=" + num(0.01 * s), "design.0.upper=" + num(1.99 * s),
                                         "materials.spring.k=" + num(0.025 * (rescale ? s * s : 1.0))});
    return run_workflow_path(L);
  };
  const PathResult ref = run(1.0, true);
  REQUIRE(ref.summary.ok());
  for (double s : {1e-6, 1e6}) {
    const PathResult r = run(s, true);
    INFO("s = " << s << ": " << r.summary.message);
    REQUIRE(r.summary.ok());
    REQUIRE(all_finite(r));
    REQUIRE(r.states.size() == ref.states.size());
    for (size_t k = 1; k < r.states.size(); ++k) {
      const auto &a = r.states[k], &b = ref.states[k];
      CHECK(a.energy.bar / (s * s) == Approx(b.energy.bar).epsilon(1e-8));
      CHECK(a.energy.spring / (s * s) == Approx(b.energy.spring).epsilon(1e-8));
      CHECK(a.reaction / s == Approx(b.reaction).epsilon(1e-8));
      CHECK((a.u / s - b.u).norm() <= 1e-8 * b.u.norm());
    }
    const PathResult raw = run(s, false);
    INFO("unscaled K_spr: " << raw.summary.message);
    CHECK(clean(raw.summary));
    CHECK(all_finite(raw));
  }
}

TEST_CASE("extremes: prescribed displacement 1e-9 .. size of the structure (one-crease closed form)",
          "[extremes][displacement]") {
  const double l0 = 2, h0 = 1, kb = 1, ks = 0.025, span = 2 * std::sqrt(l0 * l0 - h0 * h0);
  // Linear stiffness at u = 0: d2E/du2 = 2 kb (h0/l0)^2 + 4 ks s^2/l0^4 with s = span/2.
  const double K0 = 2 * kb * std::pow(h0 / l0, 2) + 4 * ks * (l0 * l0 - h0 * h0) / std::pow(l0, 4);
  for (double ubar : {1e-9, 1e-6, 1e-3, 1.0, 2.0, span}) {
    LoadedWorkflow L("one-crease.yaml", {"displacements.0.value.y=" + num(-ubar), "analysis.increments=20"});
    const PathResult r = run_workflow_path(L);
    INFO("u = " << ubar << ": " << to_string(r.summary.termination) << ": " << r.summary.message);
    REQUIRE(r.summary.ok());
    REQUIRE(all_finite(r));
    for (const auto& s : r.states) {
      const double Ec = one_crease_energy(h0, l0, s.displacement, kb, ks);
      INFO("state " << s.step << " d = " << s.displacement << " E = " << s.energy.total() << " closed form " << Ec);
      // Relative 1e-8, plus the closed form's own rounding: l - L cancels to ~4e-16 absolute,
      // an energy error 2 kb |l - L| 4e-16 ~ 1e-15 sqrt(kb E).
      CHECK(s.energy.total() == Approx(Ec).epsilon(1e-8).margin(2e-15 * std::sqrt(kb * std::abs(Ec)) + 1e-30));
    }
    if (ubar <= 1e-6) {
      const auto& s = r.states.back();
      CHECK(s.reaction / s.displacement == Approx(K0).epsilon(1e-5));
    }
  }
}

TEST_CASE("extremes: prescribed displacement 1e-9 and 1e-6 on an asymmetric truss follows the linear solution",
          "[extremes][displacement]") {
  // 5-node planar truss (planar_model_test.cpp), pinned at nodes 0 and 4, node 2 moved in y.
  Model m;
  m.dim = 2;
  m.X0.resize(10);
  m.X0 << 0, 0, 1.1, 0.7, 2.0, 0.1, 2.9, 0.9, 3.7, -0.2;
  m.families = {bar_family("bar", 1.7), spring_family("spring", ElementKind::PlanarSpring, 0.31, "spring")};
  for (int k = 0; k < 4; ++k) m.bars.push_back(Bar{{k, k + 1}, 0, 0});
  m.bars.push_back(Bar{{0, 2}, 0, 0});
  for (int k = 1; k < 4; ++k) m.springs.push_back(PlanarSpring{{k - 1, k, k + 1}, 1, 0});
  m.update_rest_state();
  BoundaryConditions bc0;
  bc0.fixed = {0, 1, 8, 9};
  bc0.prescribed = {{5, 1.0}};
  const auto free = bc0.free_dofs(m.num_dofs());
  // Linear response to a unit displacement: x_f = -Kff^-1 K_fp.
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd g;
  m.energy_gradient_hessian(Eigen::VectorXd::Zero(10), &g, &K);
  const Eigen::MatrixXd Kd(K);
  Eigen::MatrixXd Kff(free.size(), free.size());
  Eigen::VectorXd Kfp(free.size());
  for (size_t a = 0; a < free.size(); ++a) {
    Kfp[a] = Kd(free[a], 5);
    for (size_t b = 0; b < free.size(); ++b) Kff(a, b) = Kd(free[a], free[b]);
  }
  REQUIRE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Kff).eigenvalues().minCoeff() > 0);
  const Eigen::VectorXd lin = Kff.ldlt().solve(-Kfp);
  const double Kpp = Kd(5, 5) + Kfp.dot(lin);  // reaction per unit displacement
  for (double ubar : {1e-9, 1e-6}) {
    BoundaryConditions bc = bc0;
    bc.prescribed[0].value = ubar;
    PathOptions po;
    po.increments = 5;
    const PathResult r = solve_displacement_path(m, bc, po);
    INFO("u = " << ubar << ": " << to_string(r.summary.termination) << ": " << r.summary.message);
    REQUIRE(r.summary.ok());
    REQUIRE(all_finite(r));
    const auto& s = r.states.back();
    Eigen::VectorXd uf(free.size());
    for (size_t a = 0; a < free.size(); ++a) uf[a] = s.u[free[a]];
    // Nonlinear corrections are O(u) relative: 1e-4 covers u = 1e-6 with room.
    INFO("computed " << (uf / ubar).transpose() << "\nlinear   " << lin.transpose());
    CHECK((uf / ubar - lin).norm() <= 1e-4 * lin.norm());
    CHECK(s.reaction / ubar == Approx(Kpp).epsilon(1e-4));
  }
}

TEST_CASE("extremes: one-crease with K_spr = 0 gives h0* = u/2 for several u", "[extremes][zero-stiffness]") {
  for (double ubar : {1.0, 1.5, 3.0}) {
    LoadedWorkflow L("one-crease.yaml", {"materials.spring.k=0", "displacements.0.value.y=" + num(-ubar)});
    SceneBuilder sb(L.loader, L.w.scene);
    const auto os = optimize_design(sb, L.w.design, L.objectives, L.w.path, L.w.optimizer);
    INFO("u = " << ubar << ": " << to_string(os.termination) << ": " << os.message);
    CHECK(std::abs(os.design[0] - ubar / 2) <= 1e-6);
    CHECK(os.objective < 1e-10);
    CHECK(std::isfinite(os.objective));
  }
}

TEST_CASE("extremes: one-crease with K_b = 0 (bars of zero stiffness): the zero-energy mechanism",
          "[extremes][zero-stiffness]") {
  // With null bars only the spring at the joint is left: by the inscribed-angle theorem the joint
  // can slide on the circle through the supports and itself at constant spring angle, so the
  // stable equilibrium stores no energy (the symmetric state is a saddle). The circle: centre
  // (0, -1), radius 2 (supports at (+-sqrt 3, 0), joint at (0, 1)), while the joint is above the
  // supports (u < 1). At u = 0 the joint's x has
  // zero stiffness: a singular tangent from the first step.
  LoadedWorkflow L("one-crease.yaml", {"materials.bar.k=0", "analysis.increments=20"});
  SceneBuilder sb(L.loader, L.w.scene);
  const SceneInstance sc = sb.build();
  const PathResult r = solve_path(sc.model, sc.bc, L.w.path);
  INFO(to_string(r.summary.termination) << ": " << r.summary.message);
  CHECK(clean(r.summary));
  REQUIRE(all_finite(r));
  REQUIRE(r.summary.ok());
  for (const auto& s : r.states) {
    INFO("state " << s.step << " d = " << s.displacement << " x = " << s.u[2] << " E = " << s.energy.total()
                  << " stable " << s.stable);
    const Eigen::VectorXd x = sc.model.X0 + s.u;
    if (x[3] > 1e-9) {
      // Above the supports' line: on the zero-energy arc.
      CHECK(s.energy.total() <= 1e-14);
      CHECK(std::hypot(x[2], x[3] + 1) == Approx(2.0).epsilon(1e-6));
    } else {
      // Below it the arc is out of reach (the joint's angle measured counter-clockwise exceeds
      // pi): the symmetric state is a stable minimum with the spring-only closed form.
      CHECK(s.stable);
      CHECK(std::abs(x[2]) <= 1e-9);
      CHECK(s.energy.total() == Approx(one_crease_energy(1.0, 2.0, s.displacement, 0.0, 0.025)).epsilon(1e-8));
    }
  }
}
