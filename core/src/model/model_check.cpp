// The Model's own topology and geometry: its stiffness pattern and the check of its elements
// (nodes that exist, no zero lengths or zero-area hinge wings).
#include <algorithm>
#include <cmath>
#include <string>

#include "model/model.h"

namespace oristudio {

std::vector<Eigen::Triplet<double>> Model::stiffness_pattern() const {
  std::vector<Eigen::Triplet<double>> t;
  auto add = [&](const int* nodes, int nn) {
    for (int a = 0; a < nn; ++a)
      for (int b = 0; b < nn; ++b)
        for (int c = 0; c < dim; ++c)
          for (int d = 0; d < dim; ++d) t.emplace_back(nodes[a] * dim + c, nodes[b] * dim + d, 0.0);
  };
  for (const auto& b : bars)
    if (!families[b.family].is_null()) add(b.n, 2);
  for (const auto& s : springs)
    if (!families[s.family].is_null()) add(s.n, 3);
  for (const auto& h : hinges)
    if (!families[h.family].is_null()) add(h.n, 4);
  return t;
}

bool Model::check(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (dim != 2 && dim != 3) return fail("model dimension must be 2 or 3");
  const int nn = num_nodes();
  if (!X0.allFinite()) return fail("undeformed coordinates contain NaN or infinity");
  // Scale for "zero" lengths: the size of the structure.
  double size = 0;
  for (int c = 0; c < dim && nn > 0; ++c) {
    Eigen::VectorXd col(nn);
    for (int k = 0; k < nn; ++k) col[k] = X0[k * dim + c];
    size = std::max(size, col.maxCoeff() - col.minCoeff());
  }
  const double tiny = 1e-12 * std::max(size, 1e-300);
  auto node_ok = [&](int v) { return v >= 0 && v < nn; };
  for (size_t k = 0; k < bars.size(); ++k) {
    const auto& b = bars[k];
    if (!node_ok(b.n[0]) || !node_ok(b.n[1]))
      return fail("bar " + std::to_string(k) + " refers to a node that does not exist");
    if (b.n[0] == b.n[1] || !(b.L0 > tiny))
      return fail("bar " + std::to_string(k) + " (nodes " + std::to_string(b.n[0]) + ", " + std::to_string(b.n[1]) +
                  ") has zero length");
  }
  for (size_t k = 0; k < springs.size(); ++k) {
    const auto& s = springs[k];
    if (dim != 2) return fail("planar spring " + std::to_string(k) + " in a 3D model");
    for (int a = 0; a < 3; ++a)
      if (!node_ok(s.n[a])) return fail("spring " + std::to_string(k) + " refers to a node that does not exist");
    for (int a : {0, 2}) {
      double d = std::hypot(X0[2 * s.n[a]] - X0[2 * s.n[1]], X0[2 * s.n[a] + 1] - X0[2 * s.n[1] + 1]);
      if (!(d > tiny))
        return fail("spring " + std::to_string(k) + " at node " + std::to_string(s.n[1]) + " has a zero-length arm");
    }
  }
  for (size_t k = 0; k < hinges.size(); ++k) {
    const auto& h = hinges[k];
    if (dim != 3) return fail("dihedral hinge " + std::to_string(k) + " in a planar model");
    for (int a = 0; a < 4; ++a)
      if (!node_ok(h.n[a])) return fail("hinge " + std::to_string(k) + " refers to a node that does not exist");
    auto P = [&](int n) { return Eigen::Vector3d(X0[3 * n], X0[3 * n + 1], X0[3 * n + 2]); };
    const Eigen::Vector3d rkj = P(h.n[1]) - P(h.n[0]);
    const double m = (P(h.n[2]) - P(h.n[0])).cross(rkj).norm();
    const double nn2 = rkj.cross(P(h.n[1]) - P(h.n[3])).norm();
    const double area_tol = 1e-10 * std::max(size * size, 1e-300);
    if (!(rkj.norm() > tiny)) return fail("hinge " + std::to_string(k) + " has a zero-length axis");
    if (!(m > area_tol) || !(nn2 > area_tol))
      return fail("hinge " + std::to_string(k) + " (axis " + std::to_string(h.n[0]) + "-" + std::to_string(h.n[1]) +
                  ") has a zero-area wing: its dihedral angle is undefined");
  }
  return true;
}

}  // namespace oristudio
