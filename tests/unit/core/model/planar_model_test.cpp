// Planar bars and angle springs: energy, gradient, Hessian and the X0 sensitivities of the
// assembled model against Eigen's forward-over-forward AutoDiff of an independent templated
// energy (no shared code with the kernels under test).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <memory>
#include <random>

#include <oristudio/boundary.h>
#include "model/elements.h"
#include "model/model.h"

#include "support/test_arch.h"
#include "support/test_laws.h"

using namespace oristudio;

namespace {

using Inner = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, Eigen::Dynamic, 1>>;

const double kBar = 1.7, kSpring = 0.31;

double oristudio_value(double v) { return v; }
double oristudio_value(const Inner& v) { return v.value(); }
double oristudio_value(const Outer& v) { return v.value().value(); }

// A small planar truss: 5 nodes, 5 bars, 3 springs.
Model make_truss() {
  Model m;
  m.dim = 2;
  m.X0.resize(10);
  m.X0 << 0, 0, 1.1, 0.7, 2.0, 0.1, 2.9, 0.9, 3.7, -0.2;
  m.families = test::planar_families(kBar, kSpring);
  for (int k = 0; k < 4; ++k) m.bars.push_back(Bar{{k, k + 1}, 0, 0});
  m.bars.push_back(Bar{{0, 2}, 0, 0});
  for (int k = 1; k < 4; ++k) m.springs.push_back(PlanarSpring{{k - 1, k, k + 1}, 1, 0});
  m.update_rest_state();
  return m;
}

// Independent energy E(x, X) with x current and X undeformed coordinates, templated.
template <class T>
T energy(const Model& m, const Eigen::Matrix<T, Eigen::Dynamic, 1>& x, const Eigen::Matrix<T, Eigen::Dynamic, 1>& X) {
  using std::atan2;
  using std::sqrt;
  T E = T(0);
  for (const auto& b : m.bars) {
    const T dx = x[2 * b.n[1]] - x[2 * b.n[0]], dy = x[2 * b.n[1] + 1] - x[2 * b.n[0] + 1];
    const T DX = X[2 * b.n[1]] - X[2 * b.n[0]], DY = X[2 * b.n[1] + 1] - X[2 * b.n[0] + 1];
    const T d = sqrt(dx * dx + dy * dy) - sqrt(DX * DX + DY * DY);
    E += 0.5 * kBar * d * d;
  }
  auto angle = [](const auto& v, int a, int b, int c) {
    const auto rax = v[2 * a] - v[2 * b], ray = v[2 * a + 1] - v[2 * b + 1];
    const auto rcx = v[2 * c] - v[2 * b], rcy = v[2 * c + 1] - v[2 * b + 1];
    return atan2(rax * rcy - ray * rcx, rax * rcx + ray * rcy);
  };
  for (const auto& s : m.springs) {
    T phi0 = angle(X, s.n[0], s.n[1], s.n[2]);
    if (oristudio_value(phi0) < 0) phi0 += 2 * M_PI;
    T phi = angle(x, s.n[0], s.n[1], s.n[2]);
    // Same branch as the model: nearest to the rest angle (a constant shift by 2 pi k).
    phi += 2 * M_PI * std::round(double((s.theta0 - oristudio_value(phi)) / (2 * M_PI)));
    E += 0.5 * kSpring * (phi - phi0) * (phi - phi0);
  }
  return E;
}

}  // namespace

namespace {

// Gradient and Hessian of f over the stacked vector z by nested AutoDiff.
template <class F>
void autodiff_hessian(F f, const Eigen::VectorXd& z, Eigen::VectorXd& g, Eigen::MatrixXd& H) {
  const int n = static_cast<int>(z.size());
  Eigen::Matrix<Outer, Eigen::Dynamic, 1> Z(n);
  for (int i = 0; i < n; ++i) {
    Z[i].value() = Inner(z[i], Eigen::VectorXd::Unit(n, i));
    Z[i].derivatives() = Eigen::Matrix<Inner, Eigen::Dynamic, 1>::Zero(n);
    Z[i].derivatives()[i] = Inner(1.0, Eigen::VectorXd::Zero(n));
  }
  const Outer E = f(Z);
  g.resize(n);
  H.resize(n, n);
  for (int i = 0; i < n; ++i) {
    g[i] = E.derivatives()[i].value();
    H.row(i) = E.derivatives()[i].derivatives().transpose();
  }
}

// Constants with derivative vectors of the right size: nested AutoDiff does not mix sizes.
Eigen::Matrix<Outer, Eigen::Dynamic, 1> constant(const Eigen::VectorXd& X, int n) {
  Eigen::Matrix<Outer, Eigen::Dynamic, 1> c(X.size());
  for (int i = 0; i < X.size(); ++i) {
    c[i].value() = Inner(X[i], Eigen::VectorXd::Zero(n));
    c[i].derivatives() = Eigen::Matrix<Inner, Eigen::Dynamic, 1>::Constant(n, Inner(0.0, Eigen::VectorXd::Zero(n)));
  }
  return c;
}

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

}  // namespace

TEST_CASE("planar model gradient and Hessian match AutoDiff", "[planar][autodiff]") {
  const Model m = make_truss();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-0.4, 0.4);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd u(m.num_dofs());
    for (int i = 0; i < u.size(); ++i) u[i] = U(rng);
    Eigen::VectorXd g;
    Eigen::SparseMatrix<double> K;
    const double E = m.energy_gradient_hessian(u, &g, &K);
    Eigen::VectorXd ga;
    Eigen::MatrixXd Ha;
    const Eigen::VectorXd X = m.X0;
    autodiff_hessian([&](const auto& x) { return energy<Outer>(m, x, constant(X, static_cast<int>(X.size()))); }, X + u,
                     ga, Ha);
    CHECK(std::abs(E - energy<double>(m, X + u, X)) <= 1e-12 * std::max(1.0, std::abs(E)));
    CHECK(rel_err(g, ga) < 1e-10);
    CHECK(rel_err(Eigen::MatrixXd(K), Ha) < 1e-10);
    CHECK(Eigen::MatrixXd(K).isApprox(Eigen::MatrixXd(K).transpose(), 1e-14));
  }
}

TEST_CASE("X0 sensitivities (dE/dX0 and d2E/du dX0) match AutoDiff", "[planar][autodiff][adjoint]") {
  const Model m = make_truss();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  const int n = m.num_dofs();
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd u(n);
    for (int i = 0; i < n; ++i) u[i] = U(rng);
    Eigen::VectorXd gX;
    Eigen::SparseMatrix<double> KuX;
    m.reference_sensitivities(u, &gX, &KuX);
    // Stack z = [u; X0]: E(u, X0) = energy(X0 + u, X0).
    Eigen::VectorXd z(2 * n);
    z << u, m.X0;
    Eigen::VectorXd ga;
    Eigen::MatrixXd Ha;
    autodiff_hessian(
        [&](const auto& zz) {
          using T = typename std::decay_t<decltype(zz)>::Scalar;
          Eigen::Matrix<T, Eigen::Dynamic, 1> uu = zz.head(n), XX = zz.tail(n);
          return energy<T>(m, Eigen::Matrix<T, Eigen::Dynamic, 1>(XX + uu), XX);
        },
        z, ga, Ha);
    CHECK(rel_err(gX, ga.tail(n)) < 1e-10);
    CHECK(rel_err(Eigen::MatrixXd(KuX), Ha.block(0, n, n, n)) < 1e-10);
  }
}

TEST_CASE("planar angle is continuous through pi and beyond", "[planar]") {
  // The joint of a V moves down through the line of its supports: the angle grows through pi.
  const Eigen::Vector2d a(-1, 0), c(1, 0);
  const double ref = planar_angle(a, Eigen::Vector2d(0, 0.8), c, M_PI, nullptr, nullptr);
  CHECK(ref > 0);
  CHECK(ref < M_PI);
  double prev = ref;
  // Stateless branch choice: continuous while |phi - rest| < pi (here down to y = -1.2).
  for (double y = 0.8; y >= -1.2; y -= 0.01) {
    const double phi = planar_angle(a, Eigen::Vector2d(0, y), c, ref, nullptr, nullptr);
    CHECK(std::abs(phi - prev) < 0.05);
    CHECK(std::abs(phi - (M_PI + 2 * std::atan2(-y, 1.0))) < 1e-12);  // closed form
    prev = phi;
  }
  CHECK(prev > M_PI);  // past the straight configuration
}

TEST_CASE("bar kernel in 3D matches AutoDiff", "[bar][autodiff]") {
  const double xa[3] = {0.1, -0.3, 0.7}, xb[3] = {1.2, 0.4, -0.5};
  Eigen::VectorXd g;
  Eigen::MatrixXd H;
  const double l = bar_length(xa, xb, 3, &g, &H);
  Eigen::VectorXd z(6);
  z << xa[0], xa[1], xa[2], xb[0], xb[1], xb[2];
  Eigen::VectorXd ga;
  Eigen::MatrixXd Ha;
  autodiff_hessian(
      [](const auto& v) {
        using std::sqrt;
        auto d0 = v[3] - v[0], d1 = v[4] - v[1], d2 = v[5] - v[2];
        return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
      },
      z, ga, Ha);
  CHECK(std::abs(l - (z.tail(3) - z.head(3)).norm()) < 1e-15);
  CHECK(rel_err(g, ga) < 1e-12);
  CHECK(rel_err(H, Ha) < 1e-12);
}

TEST_CASE("rigid motions store no energy and produce no force (planar)", "[planar][invariance]") {
  const Model m = make_truss();
  const int nn = m.num_nodes();
  for (double ang : {0.3, 2.0, -1.1}) {
    Eigen::VectorXd u(m.num_dofs());
    const double c = std::cos(ang), s = std::sin(ang);
    for (int i = 0; i < nn; ++i) {
      const double x = m.X0[2 * i], y = m.X0[2 * i + 1];
      u[2 * i] = c * x - s * y + 5.0 - x;
      u[2 * i + 1] = s * x + c * y - 2.0 - y;
    }
    Eigen::VectorXd g;
    const double E = m.energy_gradient_hessian(u, &g, nullptr);
    CHECK(std::abs(E) < 1e-24);
    CHECK(g.norm() < 1e-12);
  }
}

TEST_CASE("model check rejects zero-length bars", "[planar][degenerate]") {
  Model m = make_truss();
  m.X0[2] = m.X0[0];
  m.X0[3] = m.X0[1];
  m.update_rest_state();
  std::string err;
  CHECK_FALSE(m.check(&err));
  CHECK(err.find("bar 0") != std::string::npos);
  CHECK(err.find("zero length") != std::string::npos);
}

TEST_CASE("free rigid-body motions of the supports are counted and named", "[boundary]") {
  // A planar triangle (3 nodes) and a 3D unit square (4 nodes).
  Eigen::VectorXd X2(6);
  X2 << 0, 0, 2, 0, 1, 1;
  oristudio::BoundaryConditions bc;
  std::vector<std::string> which;
  CHECK(bc.free_rigid_motions(X2, 2, &which) == 3);
  bc.fixed = {0, 1};  // node 0 pinned: the rotation about it is left
  which.clear();
  CHECK(bc.free_rigid_motions(X2, 2, &which) == 1);
  REQUIRE(which.size() == 1);
  CHECK(which[0] == "rotation about z");
  bc.prescribed.push_back({3, -0.5});  // node 1's y prescribed: held too
  CHECK(bc.free_rigid_motions(X2, 2) == 0);
  Eigen::VectorXd X3(12);
  X3 << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  oristudio::BoundaryConditions b3;
  b3.fixed = {0, 1, 2, 4, 5, 8, 11};  // node 0 pinned, node 1 in y and z, nodes 2 and 3 in z
  CHECK(b3.free_rigid_motions(X3, 3) == 0);
  b3.fixed = {0, 1, 2, 5, 8, 11};  // node 1 free in y: the rotation about z is left
  which.clear();
  CHECK(b3.free_rigid_motions(X3, 3, &which) == 1);
  REQUIRE(which.size() == 1);
  CHECK(which[0] == "rotation about z");
}
