#pragma once
// The one-crease truss in closed form: the paper's eq. (5)-(9) read geometrically, shared by the
// one-crease test (tests/regression/one_crease_test.cpp) and the scale extremes
// (tests/regression/extremes/scale_extremes_test.cpp).
#include <cmath>

namespace oristudio::test {

/// Total energy after the joint moved down by u (symmetric deformation): half span s of the
/// bars of length l0 at height h0, bar stiffness kb, spring stiffness ks.
inline double one_crease_energy(double h0, double l0, double u, double kb, double ks) {
  const double s = std::sqrt(l0 * l0 - h0 * h0);
  const double l = std::sqrt(s * s + (h0 - u) * (h0 - u));
  const double th0 = std::atan2(s, h0), th = std::atan2(s, h0 - u);
  return kb * (l - l0) * (l - l0) + 2 * ks * (th - th0) * (th - th0);
}

}  // namespace oristudio::test
