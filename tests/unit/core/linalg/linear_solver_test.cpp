// SymmetricSolver (oristudio/linear_solver.h): every backend solves symmetric indefinite systems
// and reports their inertia (Sylvester's law), checked against analytic eigenvalues.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "linalg/linear_solver.h"

using namespace oristudio;

namespace {

// The 5-point Laplacian of an m x m grid minus sigma I. Its eigenvalues are
// 4 - 2 cos(pi i / (m + 1)) - 2 cos(pi j / (m + 1)) - sigma, i, j = 1..m.
Eigen::SparseMatrix<double> shifted_laplacian(int m, double sigma) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      t.emplace_back(id(i, j), id(i, j), 4.0 - sigma);
      if (i + 1 < m) t.emplace_back(id(i, j), id(i + 1, j), -1.0), t.emplace_back(id(i + 1, j), id(i, j), -1.0);
      if (j + 1 < m) t.emplace_back(id(i, j), id(i, j + 1), -1.0), t.emplace_back(id(i, j + 1), id(i, j), -1.0);
    }
  Eigen::SparseMatrix<double> A(m * m, m * m);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

int eigenvalues_below(int m, double sigma) {
  const double pi = std::acos(-1.0);
  int count = 0;
  for (int i = 1; i <= m; ++i)
    for (int j = 1; j <= m; ++j)
      if (4 - 2 * std::cos(pi * i / (m + 1)) - 2 * std::cos(pi * j / (m + 1)) < sigma) ++count;
  return count;
}

double relative_residual(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (A * x - b).norm() / b.norm();
}

std::vector<LinearSolverKind> backends() {
  std::vector<LinearSolverKind> k = {LinearSolverKind::DenseLDLT, LinearSolverKind::SimplicialLDLT};
  if (cholmod_available()) k.push_back(LinearSolverKind::Cholmod);
  if (mumps_available()) k.push_back(LinearSolverKind::Mumps);
  return k;
}

}  // namespace

TEST_CASE("linear solvers: the inertia of an indefinite matrix from the pivots, every backend", "[linear-solver]") {
  const int m = 20;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(m * m, -1.0, 2.0);
  // sigma between eigenvalues (none within 1e-3 of it): 0 (definite), 2.05 and 5.1 negative ones.
  for (double sigma : {-0.5, 2.05, 5.1}) {
    const Eigen::SparseMatrix<double> A = shifted_laplacian(m, sigma);
    const int expected = eigenvalues_below(m, sigma);
    for (LinearSolverKind kind : backends()) {
      INFO("backend " << to_string(kind) << ", sigma " << sigma << ", " << expected << " negative eigenvalues");
      SymmetricSolver S(kind);
      REQUIRE(S.factorize(A));
      CHECK(S.negative_pivots() == expected);
      CHECK(S.indefinite() == (expected > 0));
      Eigen::VectorXd x;
      REQUIRE(S.solve(b, x));
      CHECK(relative_residual(A, x, b) < 1e-10);
      CHECK(S.stats().indefinite_factorizations == (expected > 0 ? 1 : 0));
    }
  }
}

TEST_CASE("linear solvers: Auto factorizes indefinite matrices by MUMPS from mumps_min_dofs",
          "[linear-solver][mumps]") {
  if (!cholmod_available() || !mumps_available()) return;
  const Eigen::SparseMatrix<double> definite = shifted_laplacian(12, -0.5), indefinite = shifted_laplacian(12, 3.3);
  LinearSolverPolicy policy;
  policy.cholmod_min_dofs = 0;
  policy.mumps_min_dofs = 100;  // 144 dofs
  SymmetricSolver S(LinearSolverKind::Auto, policy);
  REQUIRE(S.factorize(definite));
  CHECK(S.backend() == "cholmod-supernodal-llt");
  CHECK(S.negative_pivots() == 0);
  REQUIRE(S.factorize(indefinite));
  CHECK(S.backend() == "mumps-ldlt");
  CHECK(S.negative_pivots() == eigenvalues_below(12, 3.3));
  // An explicit Cholmod stays CHOLMOD's.
  SymmetricSolver C(LinearSolverKind::Cholmod, policy);
  REQUIRE(C.factorize(indefinite));
  CHECK(C.backend() == "cholmod-simplicial-ldl");
  CHECK(C.negative_pivots() == S.negative_pivots());
  // A definite-only request on an indefinite matrix fails without the LDL' (descent steps).
  SymmetricSolver D(LinearSolverKind::Mumps);
  CHECK_FALSE(D.factorize(indefinite, true));
  CHECK(D.negative_pivots() == -1);
}

TEST_CASE("linear solvers: MUMPS takes 2x2 pivots where the diagonal vanishes (saddle point)",
          "[linear-solver][mumps]") {
  if (!mumps_available()) return;
  // [L B'; B 0] with L positive definite (n x n) and B = I: n positive and n negative eigenvalues.
  const int m = 8, n = m * m;
  const Eigen::SparseMatrix<double> L = shifted_laplacian(m, -1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < L.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
  for (int i = 0; i < n; ++i) t.emplace_back(n + i, i, 1.0), t.emplace_back(i, n + i, 1.0);
  Eigen::SparseMatrix<double> K(2 * n, 2 * n);
  K.setFromTriplets(t.begin(), t.end());
  SymmetricSolver S(LinearSolverKind::Mumps);
  REQUIRE(S.factorize(K));
  CHECK(S.negative_pivots() == n);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(2 * n, 1.0, -3.0);
  Eigen::VectorXd x;
  REQUIRE(S.solve(b, x));
  CHECK(relative_residual(K, x, b) < 1e-10);
}

TEST_CASE("linear solvers: the factorization flop count of a dense SPD matrix is about n^3/3", "[linear-solver]") {
  // A dense n x n SPD matrix has no ordering to save fill: LLT / LDL' take n^3/3 + O(n^2)
  // flops (LAPACK's count, n^3/3 + n^2/2 + n/6 for dpotrf); every counting backend must say
  // so within 30 %, an indefinite shift of it too (the LDL' paths), and sum over calls.
  const int n = 120;
  Eigen::MatrixXd M = Eigen::MatrixXd::Constant(n, n, 1.0);
  M.diagonal().array() += n;  // diagonally dominant: positive definite
  const Eigen::SparseMatrix<double> A = M.sparseView();
  Eigen::MatrixXd Mi = M;
  Mi(0, 0) = -1.0;  // one negative eigenvalue
  const Eigen::SparseMatrix<double> Ai = Mi.sparseView();
  const double expected = std::pow(n, 3) / 3.0;
  std::vector<LinearSolverKind> counting = {LinearSolverKind::DenseLDLT};
  if (cholmod_available()) counting.push_back(LinearSolverKind::Cholmod);
  if (mumps_available()) counting.push_back(LinearSolverKind::Mumps);
  for (LinearSolverKind kind : counting) {
    INFO("backend " << to_string(kind));
    SymmetricSolver S(kind);
    REQUIRE(S.factorize(A));
    const double one = S.stats().factorization_flops;
    CHECK(one > 0.7 * expected);
    CHECK(one < 1.3 * expected);
    CHECK(S.stats().indefinite_flops == 0);
    REQUIRE(S.factorize(Ai));
    REQUIRE(S.negative_pivots() == 1);
    CHECK(S.stats().indefinite_flops > 0.7 * expected);
    CHECK(S.stats().indefinite_flops < 1.3 * expected);
    CHECK(S.stats().factorization_flops == Approx(one + S.stats().indefinite_flops));
  }
}
