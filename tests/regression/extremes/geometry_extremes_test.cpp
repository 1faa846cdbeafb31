// Extremes of the geometry: hinges folded to within 1e-6 of 0 and 2pi, exactly flat hinges,
// zero-area wings, sliver triangles and zero-length bars.
#include <catch2/catch.hpp>

#include <cmath>

#include "model/elements.h"
#include "model/model_builder.h"
#include "path/solver.h"

#include "extremes_common.h"

using namespace oristudio;
using namespace oristudio::extremes;
using Catch::Matchers::Contains;

namespace {

// Hinge [j, k, i, l] with axis j(0,0,0) -> k(1,0,0), wing tip i = (0.5, 1, 0) and wing tip l
// rotated by beta about the axis away from i: l = (0.5, cos beta, sin beta).
Eigen::Vector3d tip(double beta) { return Eigen::Vector3d(0.5, std::cos(beta), std::sin(beta)); }
const Eigen::Vector3d Xj(0, 0, 0), Xk(1, 0, 0), Xi(0.5, 1, 0);

// The dihedral angle of the hinge with tip(beta): beta or 2pi - beta (the convention's side).
double side_angle(double beta) { return dihedral_angle(Xj, Xk, Xi, tip(beta), nullptr, nullptr); }

// Model: the four nodes, bars j-k, j-i, k-i, j-l, k-l, one hinge with rest angle theta0 (explicit).
Model hinge_model(double beta, double theta0) {
  Model m;
  m.dim = 3;
  m.X0.resize(12);
  m.X0 << Xj, Xk, Xi, tip(beta);
  m.families = {bar_family("bar", 1.0), spring_family("fold", ElementKind::Hinge, 1.0, "fold")};
  for (auto [a, b] : {std::pair{0, 1}, {0, 2}, {1, 2}, {0, 3}, {1, 3}}) m.bars.push_back(Bar{{a, b}, 0, 0});
  m.hinges.push_back(Hinge{{0, 1, 2, 3}, 1, theta0, 0, false});
  m.update_rest_state();
  return m;
}

}  // namespace

TEST_CASE("extremes: dihedral angle within 1e-6 (and 1e-12) of 0 and 2pi is accurate", "[extremes][hinge]") {
  // Which side of the convention tip(+beta) lands on.
  const bool plus_is_small = side_angle(0.1) < M_PI;
  for (double beta : {1e-6, 1e-9, 1e-12}) {
    for (int side = 0; side < 2; ++side) {
      const double b = (side == 0) == plus_is_small ? beta : -beta;  // side 0: near 0, side 1: near 2pi
      const double expected = side == 0 ? beta : 2 * M_PI - beta;
      Eigen::Matrix<double, 12, 1> g;
      Eigen::Matrix<double, 12, 12> H;
      const double th = dihedral_angle(Xj, Xk, Xi, tip(b), &g, &H);
      INFO("beta = " << beta << " side " << side << " theta = " << th);
      // Near 0: full relative precision; near 2pi: absolute precision of 2pi.
      if (side == 0)
        CHECK(std::abs(th - expected) <= 1e-12 * beta);
      else
        CHECK(std::abs(th - expected) <= 4 * 2 * M_PI * 1e-16);
      CHECK(g.allFinite());
      CHECK(H.allFinite());
      CHECK((H - H.transpose()).norm() <= 1e-12 * std::max(1.0, H.norm()));
      // d theta / d beta = +1 (side 0) or -1 (side 1): the l-gradient along the rotation.
      const Eigen::Vector3d dl(0, -std::sin(b), std::cos(b));
      const double rate = g.segment<3>(9).dot(dl) * (b > 0 ? 1 : -1);
      CHECK(std::abs(std::abs(rate) - 1) <= 1e-9);
    }
  }
}

TEST_CASE("extremes: Newton folds a hinge to 2e-6 from 0 and from 2pi", "[extremes][hinge]") {
  const bool plus_is_small = side_angle(0.1) < M_PI;
  for (int side = 0; side < 2; ++side) {
    const double b = (side == 0) == plus_is_small ? 1e-6 : -1e-6;
    const double target = side == 0 ? 2e-6 : 2 * M_PI - 2e-6;
    Model m = hinge_model(b, target);
    std::string err;
    REQUIRE(m.check(&err));
    BoundaryConditions bc;
    for (int d = 0; d < 9; ++d) bc.fixed.push_back(d);  // j, k, i fixed; l free
    const auto free = bc.free_dofs(m.num_dofs());
    Eigen::VectorXd u = Eigen::VectorXd::Zero(12);
    NewtonOptions no;
    no.residual_tolerance = 1e-14;
    const Summary s = solve_equilibrium(m, bc, free, u, no);
    INFO(to_string(s.termination) << ": " << s.message);
    REQUIRE(s.ok());
    REQUIRE(u.allFinite());
    const Eigen::Vector3d xl = m.X0.segment<3>(9) + u.segment<3>(9);
    const double th = dihedral_angle(Xj, Xk, Xi, xl, nullptr, nullptr);
    CHECK(std::abs(th - target) <= 1e-12);
    CHECK(m.energy(u).total() <= 1e-20);
  }
}

TEST_CASE("extremes: an exactly flat hinge measures pi exactly, with finite derivatives", "[extremes][hinge]") {
  Eigen::Matrix<double, 12, 1> g;
  Eigen::Matrix<double, 12, 12> H;
  const Eigen::Vector3d xl(0.5, -1, 0);
  const double th = dihedral_angle(Xj, Xk, Xi, xl, &g, &H);
  CHECK(th == M_PI);
  CHECK(g.allFinite());
  CHECK(H.allFinite());
  Model m = hinge_model(M_PI, M_PI);
  CHECK(m.energy(Eigen::VectorXd::Zero(12)).total() == 0.0);
}

TEST_CASE("extremes: zero-area wings are rejected at model build with a clear error", "[extremes][hinge]") {
  // A flat hinge whose wing tip i lies on the axis line: its wing has zero area.
  Pattern p;
  p.dim = 3;
  p.nodes.resize(4, 3);
  p.nodes << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0.5, -1, 0;
  p.bars = {{0, 1}, {0, 3}, {1, 3}};
  HingeSpec h;
  h.j = 0;
  h.k = 1;
  h.i = 2;
  h.l = 3;
  p.hinges = {h};
  p.families = {"bar", "fold"};
  REQUIRE_THROWS_WITH(build_model(p, linear_laws(1, 1), ModelOptions{}), Contains("zero-area wing"));
  // Nearly collinear (area 1e-13 of a unit structure) is degenerate too.
  p.nodes(2, 1) = 1e-13;
  REQUIRE_THROWS_WITH(build_model(p, linear_laws(1, 1), ModelOptions{}), Contains("zero-area wing"));
}

TEST_CASE("extremes: zero-length bars are rejected at model build with a clear error", "[extremes][bar]") {
  for (int dim : {2, 3}) {
    Pattern p;
    p.dim = dim;
    p.nodes = Eigen::MatrixXd::Zero(3, dim);
    p.nodes(1, 0) = 1;
    p.nodes.row(2) = p.nodes.row(1);  // node 2 coincides with node 1
    p.bars = {{0, 1}, {1, 2}};
    p.families = {"bar"};
    INFO("dim " << dim);
    REQUIRE_THROWS_WITH(build_model(p, linear_laws(1, 1), ModelOptions{}), Contains("zero length"));
    // 1e-14 of the structure's size is still zero.
    p.nodes(2, 0) += 1e-14;
    REQUIRE_THROWS_WITH(build_model(p, linear_laws(1, 1), ModelOptions{}), Contains("zero length"));
  }
}

TEST_CASE("extremes: a sliver triangle (aspect 1e-7) builds and solves; aspect 1e-13 is rejected",
          "[extremes][sliver]") {
  // Two triangles sharing edge 0-1: a regular one (tip 3) and a sliver of height h (tip 2).
  auto pattern = [](double h) {
    Pattern p;
    p.dim = 3;
    p.nodes.resize(4, 3);
    p.nodes << 0, 0, 0, 1, 0, 0, 0.5, h, 0, 0.5, -1, 0;
    p.faces = {{0, 1, 2}, {0, 3, 1}};
    return p;
  };
  {
    const double h = 1e-7;
    Model m = build_model(pattern(h), linear_laws(1, 1), ModelOptions{});
    REQUIRE(m.hinges.size() == 1);
    BoundaryConditions bc;
    for (int n : {0, 1, 3})
      for (int c = 0; c < 3; ++c) bc.fixed.push_back(3 * n + c);
    bc.prescribed.push_back({3 * 2 + 2, 0.1 * h});  // lift the sliver's tip by a tenth of its height
    PathOptions po;
    po.increments = 10;
    const PathResult r = solve_displacement_path(m, bc, po);
    INFO(to_string(r.summary.termination) << ": " << r.summary.message);
    CHECK(r.summary.ok());
    CHECK(all_finite(r));
    REQUIRE(r.states.size() == 11);
    // The rigid rotation of the sliver (bars unstretched, fold turned by asin(0.1)) is admissible:
    // the equilibrium stores no more energy than it, and some.
    CHECK(r.states.back().energy.total() <= 0.5 * std::pow(std::asin(0.1), 2) * (1 + 1e-9));
    CHECK(r.states.back().energy.total() > 0);
  }
  REQUIRE_THROWS_WITH(build_model(pattern(1e-13), linear_laws(1, 1), ModelOptions{}),
                      Contains("face 0") && Contains("zero area"));
}
