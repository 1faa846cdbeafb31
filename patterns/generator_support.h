#pragma once
// Shared pieces of the parametric generators (kresling, yoshimura, waterbomb, square-twist,
// eggbox, miura): edge lists, ring and grid node sets, and exact pattern Jacobians by
// forward-mode automatic differentiation of one templated node placement.
//
// A generator writes its geometry once as
//   template <class T> Eigen::Matrix<T, Eigen::Dynamic, 3> place(const std::vector<T>& p) const;
// over its real parameters p (in declaration order); generate() calls it with T = double and
// jacobian() with T = Dual, seeded with one derivative direction per requested parameter. The
// derivatives are exact (no step size), and tests/unit/patterns/generators_test.cpp checks them
// against central finite differences of generate().
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "oristudio/pattern.h"

namespace oristudio {
namespace patterns {

using Dual = Eigen::AutoDiffScalar<Eigen::VectorXd>;
template <class T>
using NodeMatrix = Eigen::Matrix<T, Eigen::Dynamic, 3>;

/// Appends edge a-b with a FOLD assignment and an optional target fold angle (degrees,
/// valley positive; NaN: the hinge rests at its initial angle).
inline void add_edge(Pattern& pat, int a, int b, char assignment,
                     double fold_angle_deg = std::numeric_limits<double>::quiet_NaN()) {
  EdgeSpec e;
  e.a = a;
  e.b = b;
  e.assignment = assignment;
  e.fold_angle_deg = fold_angle_deg;
  pat.edges.push_back(e);
}

/// Exact d(nodes)/d(parameter) for the requested parameters, by forward-mode AD.
/// Inputs: params, the requested names; names / values, the generator's real parameters in the
/// order place() takes them; place(const std::vector<Dual>&) -> NodeMatrix<Dual>.
/// Output: out[name] = #nodes x 3. Returns false (out untouched) if a requested name is not a
/// real parameter of the generator: the core then differentiates numerically and says so.
template <class Place>
bool ad_jacobian(const std::vector<std::string>& params, const std::vector<std::string>& names,
                 const std::vector<double>& values, const Place& place, PatternJacobian* out) {
  std::vector<int> seed;
  for (const auto& q : params) {
    const auto it = std::find(names.begin(), names.end(), q);
    if (it == names.end()) return false;
    seed.push_back(static_cast<int>(it - names.begin()));
  }
  const int m = static_cast<int>(seed.size());
  std::vector<Dual> p(values.size());
  for (size_t i = 0; i < values.size(); ++i) p[i] = Dual(values[i], Eigen::VectorXd::Zero(m));
  for (int d = 0; d < m; ++d) p[seed[d]].derivatives()[d] = 1.0;
  const NodeMatrix<Dual> X = place(p);
  for (int d = 0; d < m; ++d) {
    Eigen::MatrixXd J(X.rows(), 3);
    for (int r = 0; r < X.rows(); ++r)
      for (int c = 0; c < 3; ++c) J(r, c) = X(r, c).derivatives().size() ? X(r, c).derivatives()[d] : 0.0;
    (*out)[params[d]] = J;
  }
  return true;
}

/// Ring node sets of a tube of `rings` rings of `n` nodes (node id ring * n + i):
/// bottom (ring 0), top (last ring), ring<k> for every ring.
inline void add_ring_sets(Pattern& pat, int rings, int n) {
  for (int k = 0; k < rings; ++k) {
    std::vector<int> ids(n);
    for (int i = 0; i < n; ++i) ids[i] = k * n + i;
    pat.node_sets["ring" + std::to_string(k)] = ids;
    if (k == 0) pat.node_sets["bottom"] = ids;
    if (k == rings - 1) pat.node_sets["top"] = ids;
  }
}

/// Node sets of a (numx + 1) x (numy + 1) grid whose node (i, j) has id i (numy + 1) + j:
/// boundary (the outer nodes, in id order), centre (the middle node), corners.
inline void add_grid_sets(Pattern& pat, int numx, int numy) {
  auto id = [numy](int i, int j) { return i * (numy + 1) + j; };
  std::vector<int> boundary;
  for (int i = 0; i <= numx; ++i)
    for (int j = 0; j <= numy; ++j)
      if (i == 0 || i == numx || j == 0 || j == numy) boundary.push_back(id(i, j));
  pat.node_sets["boundary"] = boundary;
  pat.node_sets["centre"] = {id(numx / 2, numy / 2)};
  pat.node_sets["corners"] = {id(0, 0), id(0, numy), id(numx, 0), id(numx, numy)};
}

}  // namespace patterns
}  // namespace oristudio
