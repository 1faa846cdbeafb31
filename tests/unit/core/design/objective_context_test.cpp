// ObjectiveContext (objective_context.h): the view an objective reads of a solved path. It shows
// the path's states as solved and its model evaluations are the Model's, bit for bit, so the
// objectives ported to it (API version 8) return what they returned when they called the Model.
#include <catch2/catch.hpp>

#include <Eigen/Sparse>
#include <cmath>
#include <memory>

#include "model/model_builder.h"
#include "oristudio/objective_context.h"
#include "path/solver.h"
#include "support/test_arch.h"
#include "support/two_quads.h"

using namespace oristudio;

namespace {

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a.array() == b.array()).all();
}

// Two quads folding about x = 1 (two_quads.h), and a path of two made-up states (the context
// does not ask for equilibrium).
struct Folded {
  Model m;
  BoundaryConditions bc;
  PathResult path;
  Folded() {
    m = test::two_quads();
    bc.fixed = {0, 1, 2, 3, 4, 5, 16, 17};
    bc.prescribed = {{6, 0.2}, {8, 0.5}};
    path.free_dofs = bc.free_dofs(m.num_dofs());
    for (int k = 0; k < 2; ++k) {
      PathState s;
      s.step = k;
      s.load_factor = 0.5 * k;
      s.displacement = 0.25 * k;
      s.reaction = 1.5 - k;
      s.stable = k == 0;
      s.negative_eigenvalues = k;
      s.u = test::two_quads_deformation(m, k);
      s.energy = m.energy(s.u);
      s.energy.bar += 1e-3 * k;  // recorded, not recomputed: the context must show this one
      path.states.push_back(s);
    }
  }
};

}  // namespace

TEST_CASE("objective context: the path's states, model and boundary as solved", "[objective][context]") {
  const Folded f;
  const ObjectiveContext ctx(f.m, f.bc, f.path);
  REQUIRE(ctx.num_states() == 2);
  CHECK(ctx.dim() == 3);
  CHECK(ctx.num_dofs() == 18);
  CHECK(&ctx.X0() == &f.m.X0);
  CHECK(&ctx.bc() == &f.bc);
  CHECK(ctx.free_dofs() == f.path.free_dofs);
  for (int k = 0; k < 2; ++k) {
    const PathState& s = f.path.states[k];
    CHECK(&ctx.u(k) == &s.u);
    CHECK(ctx.energy(k).total() == s.energy.total());
    CHECK(ctx.reaction(k) == s.reaction);
    CHECK(ctx.load_factor(k) == s.load_factor);
    CHECK(ctx.displacement(k) == s.displacement);
    CHECK(ctx.stable(k) == s.stable);
    CHECK(ctx.negative_eigenvalues(k) == s.negative_eigenvalues);
  }
  CHECK(ctx.energy(1).total() != ctx.model_energy(1).total());  // recorded vs recomputed
  CHECK_THROWS_AS(ctx.u(2), std::out_of_range);
}

TEST_CASE("objective context: model evaluations are the Model's, bit for bit", "[objective][context]") {
  const Folded f;
  const ObjectiveContext ctx(f.m, f.bc, f.path);
  const int k = 1;
  const Eigen::VectorXd& u = f.path.states[k].u;
  Eigen::VectorXd g, gK, gX;
  Eigen::SparseMatrix<double> K, KuX;
  const double E = f.m.energy_gradient_hessian(u, &g, nullptr);
  f.m.energy_gradient_hessian(u, &gK, &K);
  f.m.reference_sensitivities(u, &gX, &KuX);
  CHECK(E > 1e-3);

  Eigen::VectorXd dE_du, dE_dX0;
  CHECK(ctx.energy_gradient(k, &dE_du) == E);
  CHECK(same_bits(dE_du, g));
  ctx.energy_dX0(k, &dE_dX0);
  CHECK(same_bits(dE_dX0, gX));
  CHECK(ctx.model_energy(k).total() == f.m.energy(u).total());

  // The force along w from the gradient of the plain element loop equals, bit for bit, the one
  // from the assembled tangent's (reaction-at-end took it from there when it had a gradient).
  Eigen::VectorXd w = Eigen::VectorXd::Zero(ctx.num_dofs());
  const double nv = f.bc.prescribed_norm();
  for (const auto& p : f.bc.prescribed) w[p.dof] = p.value / nv;
  CHECK(same_bits(g, gK));
  CHECK(ctx.directional_force(k, w) == w.dot(gK));
  // The scale is folded into the products as the expression scale * (K w) folds it.
  const double scale = 2 * ctx.directional_force(k, w);
  Eigen::VectorXd d_du, d_dX0;
  ctx.directional_force_gradient(k, w, scale, &d_du, &d_dX0);
  const Eigen::VectorXd want_du = scale * (K * w), want_dX0 = scale * (KuX.transpose() * w);
  CHECK(same_bits(d_du, want_du));
  CHECK(same_bits(d_dX0, want_dX0));
  CHECK(d_du.norm() > 0);
  CHECK(d_dX0.norm() > 0);
}

TEST_CASE("objective context: d(w . dE/du) matches central differences", "[objective][context][fd]") {
  // The partial derivatives the context gives an objective, against the Model itself moved by h.
  const Model m = test::make_arch(test::arch_X0());
  const BoundaryConditions bc = test::arch_bc();
  PathResult path;
  PathState s;
  s.u = Eigen::VectorXd::Zero(m.num_dofs());
  s.u << 0, 0, 0.02, -0.05, 0.01, -0.3, -0.04, -0.1, 0, 0;
  path.states.push_back(s);
  const ObjectiveContext ctx(m, bc, path);
  Eigen::VectorXd w(10);
  w << 0.1, -0.2, 0.3, 0.5, -0.7, 1.1, 0.2, 0.4, -0.3, 0.6;
  Eigen::VectorXd d_du, d_dX0;
  ctx.directional_force_gradient(0, w, 1.0, &d_du, &d_dX0);
  const double h = 1e-6;
  for (int i = 0; i < 10; ++i) {
    PathResult pp = path, pm = path;
    pp.states[0].u[i] += h;
    pm.states[0].u[i] -= h;
    const double fd_u =
        (ObjectiveContext(m, bc, pp).directional_force(0, w) - ObjectiveContext(m, bc, pm).directional_force(0, w)) /
        (2 * h);
    Eigen::VectorXd Xp = m.X0, Xm = m.X0;
    Xp[i] += h;
    Xm[i] -= h;
    // The rest measures follow the design (make_arch updates them), as in reference_sensitivities.
    const Model mp = test::make_arch(Xp), mm = test::make_arch(Xm);

    const double fd_X = (ObjectiveContext(mp, bc, path).directional_force(0, w) -
                         ObjectiveContext(mm, bc, path).directional_force(0, w)) /
                        (2 * h);
    CHECK(d_du[i] == Approx(fd_u).epsilon(1e-6).margin(1e-7));
    CHECK(d_dX0[i] == Approx(fd_X).epsilon(1e-6).margin(1e-7));
  }
}
