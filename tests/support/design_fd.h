#pragma once
// Central differences of a design's objective, the reference the adjoint gradient is checked
// against in the studio tests: component i from the designs p +- h[i] e_i (both must evaluate).
#include <catch2/catch.hpp>

#include "design/design.h"

namespace oristudio::test {

inline Eigen::VectorXd design_central_differences(const SceneBuilder& sb, const std::vector<DesignVariable>& vars,
                                                  const std::vector<WeightedObjective>& obj, const PathOptions& path,
                                                  const Eigen::VectorXd& p, const Eigen::VectorXd& h) {
  Eigen::VectorXd fd(p.size());
  for (int i = 0; i < p.size(); ++i) {
    Eigen::VectorXd a = p, b = p;
    a[i] += h[i];
    b[i] -= h[i];
    const auto ea = evaluate_design(sb, vars, obj, path, a, false), eb = evaluate_design(sb, vars, obj, path, b, false);
    REQUIRE(ea.ok);
    REQUIRE(eb.ok);
    fd[i] = (ea.objective - eb.objective) / (2 * h[i]);
  }
  return fd;
}

}  // namespace oristudio::test
