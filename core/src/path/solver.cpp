// Small helpers of solver.h; the options are declared in path_options.cpp. The parts live in
// their own units (docs/solver.md): newton.cpp (the Newton iteration), stability.cpp (eigenpairs and the
// stability rule), path_method.cpp (the registry of path methods, solve_path),
// displacement_path.cpp, load_path.cpp (MGDCM), stable_tracking.cpp and critical_point.cpp.
#include "path/solver.h"

#include <algorithm>
#include <cmath>

namespace oristudio {

Eigen::SparseMatrix<double> restrict_to(const Eigen::SparseMatrix<double>& K, const std::vector<int>& free_dofs) {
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
    for (int k = 0; k < nn; ++k) {
      lo = std::min(lo, m.X0[k * m.dim + c]);
      hi = std::max(hi, m.X0[k * m.dim + c]);
    }
    s = std::max(s, hi - lo);
  }
  return s > 0 ? s : 1.0;
}

}  // namespace oristudio
