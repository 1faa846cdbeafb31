#include "design/constraints.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace oristudio {

const char* to_string(ConstraintKind k) {
  switch (k) {
    case ConstraintKind::Developability:
      return "developability";
    case ConstraintKind::Kawasaki:
      return "kawasaki";
    case ConstraintKind::Reach:
      return "reach";
  }
  return "?";
}

std::string ConstraintSpec::label() const {
  if (kind == ConstraintKind::Reach) return "reach";
  const std::string base = std::string(to_string(kind)) + "@" + std::to_string(vertex);
  return side > 0 ? base + "<=band" : side < 0 ? base + ">=-band" : base;
}

namespace {

std::string prefix(const std::string& w) { return w.empty() ? "" : w + ": "; }

Eigen::Vector3d node3(const Pattern& p, int n) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int c = 0; c < p.dim; ++c) x[c] = p.nodes(n, c);
  return x;
}

}  // namespace

std::vector<double> sector_angles(const Pattern& p, int v, std::vector<Eigen::VectorXd>* grads) {
  // Faces around v, each contributing (prev, next) neighbours; chain them into the cyclic order
  // (consistently oriented faces: one face's next is the following face's prev).
  struct Corner {
    int prev, next;
  };
  std::vector<Corner> corners;
  for (const auto& f : p.faces)
    for (size_t k = 0; k < f.size(); ++k)
      if (f[k] == v) corners.push_back({f[(k + f.size() - 1) % f.size()], f[(k + 1) % f.size()]});
  if (corners.empty()) throw std::invalid_argument("node " + std::to_string(v) + " belongs to no face");
  std::vector<Corner> ordered{corners[0]};
  std::vector<char> used(corners.size(), 0);
  used[0] = 1;
  for (size_t step = 1; step < corners.size(); ++step) {
    bool found = false;
    for (size_t k = 0; k < corners.size(); ++k)
      if (!used[k] && corners[k].next == ordered.back().prev) {
        ordered.push_back(corners[k]);
        used[k] = 1;
        found = true;
        break;
      }
    if (!found)
      throw std::invalid_argument("node " + std::to_string(v) +
                                  " is not an interior vertex (its faces do not close around it)");
  }
  if (ordered.back().prev != ordered.front().next)
    throw std::invalid_argument("node " + std::to_string(v) +
                                " is not an interior vertex (its faces do not close around it)");
  const int n = p.num_nodes();
  std::vector<double> out;
  if (grads) grads->clear();
  const Eigen::Vector3d xv = node3(p, v);
  for (const auto& c : ordered) {
    const Eigen::Vector3d a = node3(p, c.next) - xv, b = node3(p, c.prev) - xv;
    const Eigen::Vector3d cr = a.cross(b);
    const double s = cr.norm(), d = a.dot(b);
    out.push_back(std::atan2(s, d));
    if (grads) {
      // d alpha/da = -(|a|^2 b - (a.b) a) / (|a|^2 |a x b|), symmetric for b.
      const Eigen::Vector3d ga = -(a.squaredNorm() * b - d * a) / (a.squaredNorm() * s);
      const Eigen::Vector3d gb = -(b.squaredNorm() * a - d * b) / (b.squaredNorm() * s);
      Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * n);
      g.segment<3>(3 * c.next) += ga;
      g.segment<3>(3 * c.prev) += gb;
      g.segment<3>(3 * v) -= ga + gb;
      grads->push_back(g);
    }
  }
  return out;
}

ConstraintValue evaluate_constraint(const ConstraintSpec& c, const SceneInstance& scene) {
  const Pattern& p = scene.pattern;
  const Model& m = scene.model;
  ConstraintValue r;
  r.dX0 = Eigen::VectorXd::Zero(m.num_dofs());
  auto scatter = [&](const Eigen::VectorXd& g3) {  // pattern nodes x 3 -> model dofs
    for (int i = 0; i < p.num_nodes(); ++i)
      for (int k = 0; k < m.dim; ++k) r.dX0[i * m.dim + k] += g3[3 * i + k];
  };
  switch (c.kind) {
    case ConstraintKind::Developability:
    case ConstraintKind::Kawasaki: {
      if (p.faces.empty())
        throw std::invalid_argument(prefix(c.where) + std::string(to_string(c.kind)) + " needs a pattern with faces");
      if (c.vertex < 0 || c.vertex >= p.num_nodes())
        throw std::invalid_argument(prefix(c.where) + "vertex " + std::to_string(c.vertex) + " does not exist");
      std::vector<Eigen::VectorXd> g;
      std::vector<double> a;
      try {
        a = sector_angles(p, c.vertex, &g);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(prefix(c.where) + e.what());
      }
      if (c.kind == ConstraintKind::Kawasaki && a.size() % 2)
        throw std::invalid_argument(prefix(c.where) +
                                    "Kawasaki's condition needs an even number of creases at vertex " +
                                    std::to_string(c.vertex) + " (it has " + std::to_string(a.size()) + ")");
      Eigen::VectorXd gsum = Eigen::VectorXd::Zero(3 * p.num_nodes());
      double v = 0;
      for (size_t k = 0; k < a.size(); ++k) {
        const double sgn = c.kind == ConstraintKind::Kawasaki ? (k % 2 ? -1.0 : 1.0) : 1.0;
        v += sgn * a[k];
        gsum += sgn * g[k];
      }
      r.value = c.kind == ConstraintKind::Developability ? v - 2 * M_PI : v;
      if (c.side != 0) {
        // One side of the band |h| <= band: side h - band <= 0.
        r.value = c.side * r.value - c.band;
        gsum *= c.side;
      }
      scatter(gsum);
      return r;
    }
    case ConstraintKind::Reach: {
      if (c.chain.size() < 2)
        throw std::invalid_argument(prefix(c.where) + "reach needs a chain of at least two nodes");
      const int last = c.chain.back();
      Eigen::Vector3d ubar = Eigen::Vector3d::Zero();
      for (const auto& pd : scene.bc.prescribed)
        if (pd.dof / m.dim == last) ubar[pd.dof % m.dim] = pd.value;
      if (ubar.norm() == 0)
        throw std::invalid_argument(prefix(c.where) + "reach: the last node of the chain (" + std::to_string(last) +
                                    ") has no prescribed displacement");
      const Eigen::Vector3d e = ubar.normalized();
      Eigen::VectorXd g3 = Eigen::VectorXd::Zero(3 * p.num_nodes());
      double L = 0;
      for (size_t k = 0; k + 1 < c.chain.size(); ++k) {
        const int a = c.chain[k], b = c.chain[k + 1];
        const Eigen::Vector3d d = node3(p, b) - node3(p, a);
        const double l = d.norm();
        if (!(l > 0))
          throw std::invalid_argument(prefix(c.where) + "reach: nodes " + std::to_string(a) + " and " +
                                      std::to_string(b) + " coincide");
        L += l;
        g3.segment<3>(3 * b) -= d / l;  // d(-L)/dx_b
        g3.segment<3>(3 * a) += d / l;
      }
      // g = |u| + margin - L + (X_k - X_0).e <= 0 (paper eq. 17 for the three-crease truss).
      r.value = ubar.norm() + c.margin - L + (node3(p, last) - node3(p, c.chain.front())).dot(e);
      g3.segment<3>(3 * last) += e;
      g3.segment<3>(3 * c.chain.front()) -= e;
      scatter(g3);
      return r;
    }
  }
  return r;
}

}  // namespace oristudio
