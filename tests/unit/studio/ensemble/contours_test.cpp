// Marching-squares contours of a gridded field (studio/ensemble/contours.h), for the barrier contours of an
// ensemble's verdict map.
#include <catch2/catch.hpp>

#include <cmath>

#include "ensemble/contours.h"

using namespace oristudio::studio;

namespace {

std::vector<double> grid(int n, double lo, double hi) {
  std::vector<double> v(n);
  for (int k = 0; k < n; ++k) v[k] = lo + (hi - lo) * k / (n - 1);
  return v;
}

}  // namespace

TEST_CASE("contours: a linear field's contour is its straight level line, on every crossed cell", "[contours]") {
  const auto x = grid(6, 0, 1), y = grid(5, -1, 1);
  std::vector<double> f;
  for (double u : x)
    for (double v : y) f.push_back(2 * u + v);  // f = 2x + y
  const double level = 0.7;
  const auto segs = contour_segments(x, y, f, level);
  REQUIRE_FALSE(segs.empty());
  double length = 0;
  for (const auto& s : segs) {
    CHECK(2 * s.x0 + s.y0 == Approx(level).margin(1e-12));
    CHECK(2 * s.x1 + s.y1 == Approx(level).margin(1e-12));
    length += std::hypot(s.x1 - s.x0, s.y1 - s.y0);
  }
  // The line 2x + y = 0.7 inside [0, 1] x [-1, 1] runs from (0, 0.7) to (0.85, -1).
  CHECK(length == Approx(std::hypot(0.85, 1.7)).epsilon(1e-12));
  CHECK(contour_segments(x, y, f, 5).empty());  // above every value
}

TEST_CASE("contours: a circle's contour stays near the circle; NaN cells are skipped", "[contours]") {
  const auto x = grid(41, -1, 1), y = grid(41, -1, 1);
  std::vector<double> f;
  for (double u : x)
    for (double v : y) f.push_back(u * u + v * v);
  const auto segs = contour_segments(x, y, f, 0.25);
  double worst = 0, length = 0;
  for (const auto& s : segs) {
    worst = std::max({worst, std::abs(std::hypot(s.x0, s.y0) - 0.5), std::abs(std::hypot(s.x1, s.y1) - 0.5)});
    length += std::hypot(s.x1 - s.x0, s.y1 - s.y0);
  }
  CHECK(worst < 2e-3);                                    // linear interpolation on a 0.05 grid
  CHECK(length == Approx(2 * M_PI * 0.5).epsilon(5e-3));  // a closed curve of the right length
  // Holes: no segment touches a cell with a NaN corner.
  for (size_t i = 0; i < x.size(); ++i) f[i * y.size() + 20] = NAN;  // the line y = 0
  for (const auto& s : contour_segments(x, y, f, 0.25)) {
    CHECK(std::abs(s.y0) >= 0.05 - 1e-12);
    CHECK(std::abs(s.y1) >= 0.05 - 1e-12);
  }
}

TEST_CASE("contours: a saddle cell is split by its centre value", "[contours]") {
  const std::vector<double> x{0, 1}, y{0, 1};
  // Corners (0,0) and (1,1) high, (1,0) and (0,1) low.
  const auto joined = contour_segments(x, y, {1, 0, 0, 0.9}, 0.4);  // centre 0.475 > level
  const auto split = contour_segments(x, y, {1, 0, 0, 0.9}, 0.6);   // centre 0.475 < level
  REQUIRE(joined.size() == 2);
  REQUIRE(split.size() == 2);
  // Joined: each segment cuts off a low corner, so it stays near (1, 0) or (0, 1).
  for (const auto& s : joined) CHECK(std::abs((s.x0 + s.x1) - (s.y0 + s.y1)) > 0.5);
  // Split: each segment cuts off a high corner, near (0, 0) or (1, 1).
  for (const auto& s : split) CHECK(std::abs((s.x0 + s.x1) + (s.y0 + s.y1) - 2) > 0.5);
}

TEST_CASE("contours: levels are evenly spread and rounded to two digits", "[contours]") {
  const auto q = contour_levels(0, 1, 3);
  REQUIRE(q.size() == 3);
  CHECK(q[0] == 0.25);
  CHECK(q[1] == 0.5);
  CHECK(q[2] == 0.75);
  const auto l = contour_levels(0, 0.0123, 3);
  REQUIRE(l.size() == 3);
  CHECK(l[0] == Approx(0.0031));
  CHECK(l[2] == Approx(0.0092));
  CHECK(contour_levels(1, 1, 3).empty());
  CHECK_THROWS(contour_segments({0}, {0, 1}, {1, 2}, 0.5));
}
