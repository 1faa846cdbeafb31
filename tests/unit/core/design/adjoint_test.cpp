// The general adjoint (adjoint.h) against central finite differences, on a planar truss where
// the adjoint term does not vanish: the objective depends on free displacements.
#include <catch2/catch.hpp>

#include <memory>

#include "design/adjoint.h"
#include "path/solver.h"

#include "support/test_arch.h"

using namespace oristudio;
using test::arch_bc;
using test::arch_X0;
using test::make_arch;

namespace {

// J = c . u_final (free dofs matter) + the stored energy: exercises both adjoint terms.
struct MixedObjective : Objective {
  Eigen::VectorXd c;
  ObjectiveValue evaluate(const ObjectiveContext& ctx, bool with_gradient) const override {
    ObjectiveValue v;
    StateSensitivity s;
    s.state = ctx.num_states() - 1;
    Eigen::VectorXd g;
    const double E = ctx.energy_gradient(s.state, &g);
    v.value = c.dot(ctx.u(s.state)) + E;
    if (with_gradient) {
      s.dJ_du = c + g;
      ctx.energy_dX0(s.state, &s.dJ_dX0);
    }
    v.terms.push_back(s);
    return v;
  }
};

double objective_at(const Eigen::VectorXd& X0, const MixedObjective& obj, const PathOptions& po) {
  const Model m = make_arch(X0);
  const BoundaryConditions bc = arch_bc();
  const PathResult p = solve_displacement_path(m, bc, po);
  REQUIRE(p.summary.ok());
  return obj.evaluate(ObjectiveContext{m, bc, p}, false).value;
}

}  // namespace

TEST_CASE("adjoint gradient matches central finite differences", "[adjoint][fd]") {
  MixedObjective obj;
  obj.c = Eigen::VectorXd::Zero(10);
  obj.c[2] = 0.7;   // node 1 x
  obj.c[3] = -1.3;  // node 1 y
  obj.c[7] = 0.4;   // node 3 y
  PathOptions po;
  po.increments = 10;
  po.newton.residual_tolerance = 1e-14;
  po.newton.correction_tolerance = 1e-14;
  po.stable_tracking = false;
  const Eigen::VectorXd X0 = arch_X0();
  const Model m = make_arch(X0);
  const BoundaryConditions bc = arch_bc();
  const PathResult path = solve_displacement_path(m, bc, po);
  REQUIRE(path.summary.ok());
  ObjectiveContext ctx{m, bc, path};
  const ObjectiveValue v = obj.evaluate(ctx, true);
  const AdjointResult a = adjoint_gradient(m, path, v);
  REQUIRE(a.ok);
  // The free displacements respond to the design: the adjoint term is not zero here.
  Eigen::VectorXd explicit_only = v.terms[0].dJ_dX0;
  CHECK((a.dJ_dX0 - explicit_only).norm() > 1e-3 * a.dJ_dX0.norm());
  const double h = 1e-6;
  Eigen::VectorXd fd(10);
  for (int i = 0; i < 10; ++i) {
    Eigen::VectorXd Xp = X0, Xm = X0;
    Xp[i] += h;
    Xm[i] -= h;
    fd[i] = (objective_at(Xp, obj, po) - objective_at(Xm, obj, po)) / (2 * h);
  }
  INFO("adjoint " << a.dJ_dX0.transpose() << "\nfd      " << fd.transpose());
  CHECK((a.dJ_dX0 - fd).norm() <= 1e-6 * fd.norm());
}

TEST_CASE("displacement path reports stability and energy split", "[path]") {
  const Model m = make_arch(arch_X0());
  PathOptions po;
  po.increments = 20;
  const PathResult p = solve_displacement_path(m, arch_bc(), po);
  REQUIRE(p.summary.ok());
  REQUIRE(p.states.size() >= 21);
  for (const auto& s : p.states) {
    CHECK(std::isfinite(s.energy.total()));
    CHECK(s.energy.total() == Approx(s.energy.bar + s.energy.spring));
    CHECK_FALSE(s.lowest_eigenvalues.empty());
  }
  // Reaction is dE/d(displacement): check it against the energy profile by the trapezoid rule.
  double work = 0;
  for (size_t k = 1; k < p.states.size(); ++k)
    work += 0.5 * (p.states[k].reaction + p.states[k - 1].reaction) *
            (p.states[k].displacement - p.states[k - 1].displacement);
  CHECK(work == Approx(p.states.back().energy.total()).epsilon(2e-2));
}

TEST_CASE("invalid boundary conditions are rejected with a message", "[path][errors]") {
  const Model m = make_arch(arch_X0());
  BoundaryConditions bc = arch_bc();
  bc.prescribed.push_back({0, 1.0});  // dof 0 is also fixed
  const PathResult p = solve_displacement_path(m, bc, PathOptions{});
  CHECK_FALSE(p.summary.ok());
  CHECK(p.summary.message.find("both supported and prescribed") != std::string::npos);
}
