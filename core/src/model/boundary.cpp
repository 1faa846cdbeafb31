#include "oristudio/boundary.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "base/summary.h"

namespace oristudio {

bool BoundaryConditions::check(int n, std::string* error) const {
  std::set<int> fx;
  for (int d : fixed) {
    if (d < 0 || d >= n) {
      if (error) *error = "support refers to dof " + std::to_string(d) + " outside the model";
      return false;
    }
    fx.insert(d);
  }
  std::set<int> pr;
  for (const auto& p : prescribed) {
    if (p.dof < 0 || p.dof >= n) {
      if (error) *error = "prescribed displacement refers to dof " + std::to_string(p.dof) + " outside the model";
      return false;
    }
    if (fx.count(p.dof)) {
      if (error)
        *error =
            "dof " + std::to_string(p.dof) + " (node " + std::to_string(p.dof) + ") is both supported and prescribed";
      return false;
    }
    if (!pr.insert(p.dof).second) {
      if (error) *error = "dof " + std::to_string(p.dof) + " is prescribed twice";
      return false;
    }
    if (!std::isfinite(p.value)) {
      if (error) *error = "prescribed displacement is not finite";
      return false;
    }
  }
  for (const auto& l : loads)
    if (l.dof < 0 || l.dof >= n) {
      if (error) *error = "load refers to dof " + std::to_string(l.dof) + " outside the model";
      return false;
    }
  return true;
}

std::vector<int> BoundaryConditions::free_dofs(int n) const {
  std::vector<char> c(n, 0);
  for (int d : fixed) c[d] = 1;
  for (const auto& p : prescribed) c[p.dof] = 1;
  std::vector<int> f;
  for (int d = 0; d < n; ++d)
    if (!c[d]) f.push_back(d);
  return f;
}

double BoundaryConditions::prescribed_norm() const {
  double s = 0;
  for (const auto& p : prescribed) s += p.value * p.value;
  return std::sqrt(s);
}

int BoundaryConditions::free_rigid_motions(const Eigen::VectorXd& X0, int dim, std::vector<std::string>* which) const {
  const int n = static_cast<int>(X0.size()) / dim;
  if (n == 0) return 0;
  // Rigid motions about the centroid: translations, then rotations (one in 2D, three in 3D).
  Eigen::VectorXd c = Eigen::VectorXd::Zero(dim);
  for (int i = 0; i < n; ++i) c += X0.segment(i * dim, dim);
  c /= n;
  const int modes = dim == 2 ? 3 : 6;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n * dim, modes);
  double size = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd r = X0.segment(i * dim, dim) - c;
    size = std::max(size, r.norm());
    for (int k = 0; k < dim; ++k) R(i * dim + k, k) = 1;
    if (dim == 2) {
      R(i * 2 + 0, 2) = -r[1];
      R(i * 2 + 1, 2) = r[0];
    } else {
      // rotation about axis a: a x r
      R(i * 3 + 1, 3) = -r[2], R(i * 3 + 2, 3) = r[1];  // about x
      R(i * 3 + 0, 4) = r[2], R(i * 3 + 2, 4) = -r[0];  // about y
      R(i * 3 + 0, 5) = -r[1], R(i * 3 + 1, 5) = r[0];  // about z
    }
  }
  if (size > 0) R.rightCols(modes - dim) /= size;  // rotations scaled like translations
  std::vector<int> held(fixed.begin(), fixed.end());
  for (const auto& p : prescribed) held.push_back(p.dof);
  // Nothing held: every rigid motion is free (an SVD of an empty matrix has no V to read).
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(std::max<size_t>(held.size(), 1), modes);
  for (size_t k = 0; k < held.size(); ++k) B.row(k) = R.row(held[k]);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  int free_motions = modes - static_cast<int>(sv.size());
  for (int k = 0; k < sv.size(); ++k) free_motions += sv[k] < 1e-9;
  if (which && free_motions > 0) {
    static const char* names2[] = {"translation along x", "translation along y", "rotation about z"};
    static const char* names3[] = {"translation along x", "translation along y", "translation along z",
                                   "rotation about x",    "rotation about y",    "rotation about z"};
    const Eigen::MatrixXd V = svd.matrixV();
    for (int k = modes - free_motions; k < modes; ++k) {
      int dominant;
      V.col(k).cwiseAbs().maxCoeff(&dominant);
      which->push_back(dim == 2 ? names2[dominant] : names3[dominant]);
    }
  }
  return free_motions;
}

}  // namespace oristudio
