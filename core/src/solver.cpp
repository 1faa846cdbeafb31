// The solver's options and small helpers of solver.h. The parts live in their own units
// (docs/solver.md): newton.cpp (the Newton iteration), stability.cpp (eigenpairs and the
// stability rule), path_method.cpp (the registry of path methods, solve_path),
// displacement_path.cpp, load_path.cpp (MGDCM), stable_tracking.cpp and critical_point.cpp.
#include "oristudio/solver.h"

#include <algorithm>
#include <cmath>

namespace oristudio {

bool NewtonOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) { if (error) *error = m; return false; };
  if (max_iterations < 1) return fail("newton.max_iterations must be >= 1");
  if (!(residual_tolerance > 0)) return fail("newton.residual_tolerance must be > 0");
  if (!(correction_tolerance > 0)) return fail("newton.correction_tolerance must be > 0");
  if (max_line_search < 0) return fail("newton.max_line_search must be >= 0");
  if (threads < 0) return fail("newton.threads must be >= 0");
  return true;
}

bool PathOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) { if (error) *error = m; return false; };
  if (increments < 1) return fail("increments must be >= 1");
  if (max_cuts < 0) return fail("max_cuts must be >= 0");
  if (num_eigenvalues < 1) return fail("num_eigenvalues must be >= 1");
  if (!(stability_tolerance >= 0)) return fail("stability_tolerance must be >= 0");
  if (!(perturbation > 0)) return fail("perturbation must be > 0");
  if (!(critical_point_tolerance > 0) || !(critical_point_tolerance < 1))
    return fail("critical_point_tolerance must be in (0, 1)");
  if (dense_eigen_max_dofs < 0) return fail("dense_eigen_max_dofs must be >= 0");
  return newton.IsValid(error);
}

bool LoadPathOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) { if (error) *error = m; return false; };
  if (max_increments < 1) return fail("max_increments must be >= 1");
  if (!(initial_load_factor != 0) || !std::isfinite(initial_load_factor)) return fail("initial_load_factor must be non-zero");
  if (!(correction_tolerance > 0) || !(residual_tolerance > 0)) return fail("tolerances must be > 0");
  if (max_iterations < 2) return fail("max_iterations must be >= 2");
  if (!(growth >= 1)) return fail("growth must be >= 1");
  if (threads < 0) return fail("threads must be >= 0");
  if (dense_eigen_max_dofs < 0) return fail("dense_eigen_max_dofs must be >= 0");
  return true;
}

Eigen::SparseMatrix<double> restrict_to(const Eigen::SparseMatrix<double>& K,
                                        const std::vector<int>& free_dofs) {
  std::vector<int> map(K.rows(), -1);
  for (size_t k = 0; k < free_dofs.size(); ++k) map[free_dofs[k]] = static_cast<int>(k);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(K.nonZeros());
  for (int c = 0; c < K.outerSize(); ++c) {
    if (map[c] < 0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (map[it.row()] >= 0) t.emplace_back(map[it.row()], map[c], it.value());
  }
  const int n = static_cast<int>(free_dofs.size());
  Eigen::SparseMatrix<double> R(n, n);
  R.setFromTriplets(t.begin(), t.end());
  return R;
}

Eigen::VectorXd gather(const Eigen::VectorXd& v, const std::vector<int>& idx) {
  Eigen::VectorXd r(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) r[k] = v[idx[k]];
  return r;
}

double structure_size(const Model& m) {
  const int nn = m.num_nodes();
  double s = 0;
  for (int c = 0; c < m.dim && nn > 0; ++c) {
    double lo = m.X0[c], hi = m.X0[c];
    for (int k = 0; k < nn; ++k) { lo = std::min(lo, m.X0[k * m.dim + c]); hi = std::max(hi, m.X0[k * m.dim + c]); }
    s = std::max(s, hi - lo);
  }
  return s > 0 ? s : 1.0;
}

}  // namespace oristudio
