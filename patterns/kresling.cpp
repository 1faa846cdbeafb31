// "kresling": a Kresling tower, `storeys` storeys of an n-gon prism twisted into triangles.
//
// Ring k (k = 0..storeys) has nodes (k, i), i = 0..n-1, id k n + i, on the cylinder of radius R:
//   X = R cos(theta_ki), Y = R sin(theta_ki), Z = k h,  theta_ki = 2 pi i / n + c_k phi,
// c_k = sum_{j<k} s_j, s_j = +1 (or (-1)^j with `alternate`: storeys of alternating chirality).
// Storey k, sector i, is the quad B_i B_{i+1} T_{i+1} T_i (B ring k, T ring k+1), split along
// its long diagonal: B_i-T_{i+1} for s_k = +1, B_{i+1}-T_i for s_k = -1. Its two triangles are
// congruent, with sides a = 2R sin(pi/n) (the polygon edge), b (the side B_i-T_i, a chord over
// the angle phi) and c (the diagonal, over 2pi/n + phi):
//   b^2 = h^2 + 4R^2 sin^2(phi/2),  c^2 = h^2 + 4R^2 sin^2(pi/n + phi/2).
// Compatibility at a second height h2 with twist phi2 (same a, b, c): subtracting the two
// equations gives sin(pi/n + phi) = sin(pi/n + phi2), so phi + phi2 = pi - 2 pi/n, and then
//   h^2 - h2^2 = 4R^2 cos(pi/n) sin((phi2 - phi)/2),
// i.e. phi = pi/2 - pi/n - asin((h^2 - h2^2) / (4R^2 cos(pi/n))): the twist that
// `second_height` sets. The tower is then stress-free in its bars at both heights and must
// stretch them in between (the bistability of Kresling towers; docs/patterns.md).
//
// Assignment, seen from outside (faces are counter-clockwise from outside, normals outward):
// the diagonals are valleys (the quad folds inwards along its long diagonal), the sides b and
// the polygon edges between storeys are mountains, the bottom and top polygons are boundary.
#include <cmath>
#include <stdexcept>
#include <string>

#include "generator_support.h"
#include "oristudio/pattern_plugin.h"

namespace {

using namespace oristudio::patterns;
constexpr double kDeg = M_PI / 180;
constexpr double kDefaultTwist = 25.0;

class Kresling : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("n", 6, "number of sides of the polygon").at_least(3);
    p.integer("storeys", 1, "number of storeys (rings storeys + 1)").at_least(1);
    p.real("radius", 1.0, "radius of the polygons' circumscribed circle").greater_than(0);
    p.real("height", 1.5, "storey height of the generated (first stable) state").greater_than(0);
    p.real("twist", kDefaultTwist,
           "relative rotation phi of a storey's top polygon, degrees, in [0, 180 - 360/n); "
           "leave it at its default when second_height is given")
        .at_least(0)
        .less_than(180);
    p.real("second_height", 0.0,
           "second stable storey height h2 (> 0): sets the twist that makes a storey compatible at "
           "both heights, phi = 90 - 180/n - asin((h^2 - h2^2) / (4 R^2 cos(180/n))); 0: use twist")
        .at_least(0);
    p.boolean("alternate", false, "alternate the chirality from storey to storey (the top does not turn)");
    return p;
  }

  explicit Kresling(const oristudio::ParamSet& p)
      : n_(p.integer("n")),
        storeys_(p.integer("storeys")),
        radius_(p.real("radius")),
        height_(p.real("height")),
        twist_(p.real("twist")),
        h2_(p.real("second_height")),
        alternate_(p.boolean("alternate")) {
    if (n_ < 3 || storeys_ < 1) throw std::invalid_argument("kresling: n must be >= 3 and storeys >= 1");
    if (!(radius_ > 0 && height_ > 0)) throw std::invalid_argument("kresling: radius and height must be > 0");
    const double max_twist = 180.0 - 360.0 / n_;
    if (h2_ > 0) {
      if (twist_ != kDefaultTwist)
        throw std::invalid_argument("kresling: give either twist or second_height (second_height sets the twist)");
      const double u = (height_ * height_ - h2_ * h2_) / (4 * radius_ * radius_ * std::cos(M_PI / n_));
      const double phi = std::abs(u) <= 1 ? twist_of(values()) / kDeg : -1;
      if (!(phi >= 0 && phi < max_twist))
        throw std::invalid_argument("kresling: no storey of radius " + std::to_string(radius_) +
                                    " is compatible at heights " + std::to_string(height_) + " and " +
                                    std::to_string(h2_) + " with a twist in [0, 180 - 360/n)");
    } else if (!(twist_ >= 0 && twist_ < max_twist)) {
      throw std::invalid_argument("kresling: twist must lie in [0, " + std::to_string(max_twist) +
                                  ") degrees for n = " + std::to_string(n_));
    }
  }

  oristudio::Pattern generate() const override {
    const int n = static_cast<int>(n_), S = static_cast<int>(storeys_);
    oristudio::Pattern pat;
    pat.dim = 3;
    pat.families = {"bar", "fold"};  // triangular panels only: no bending hinges
    pat.nodes = place<double>(values());
    auto id = [n](int k, int i) { return k * n + (i % n); };
    for (int k = 0; k < S; ++k)
      for (int i = 0; i < n; ++i) {
        const int b0 = id(k, i), b1 = id(k, i + 1), t0 = id(k + 1, i), t1 = id(k + 1, i + 1);
        if (chirality(k) > 0) {
          pat.faces.push_back({b0, b1, t1});
          pat.faces.push_back({b0, t1, t0});
          add_edge(pat, b0, t1, 'V');
        } else {
          pat.faces.push_back({b0, b1, t0});
          pat.faces.push_back({b1, t1, t0});
          add_edge(pat, b1, t0, 'V');
        }
        add_edge(pat, b0, t0, 'M');
      }
    for (int k = 0; k <= S; ++k)
      for (int i = 0; i < n; ++i) add_edge(pat, id(k, i), id(k, i + 1), (k == 0 || k == S) ? 'B' : 'M');
    add_ring_sets(pat, S + 1, n);
    return pat;
  }

  /// Exact d(nodes)/d(radius, height, twist, second_height) (angles per degree). Of twist and
  /// second_height only the one in use moves nodes; the other's column is zero.
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    return ad_jacobian(
        params, {"radius", "height", "twist", "second_height"}, values(),
        [this](const std::vector<Dual>& p) { return place<Dual>(p); }, out);
  }

 private:
  std::vector<double> values() const { return {radius_, height_, twist_, h2_}; }
  int chirality(int k) const { return alternate_ && (k % 2) ? -1 : 1; }

  // The twist phi in radians from (radius, height, twist, second_height).
  template <class T>
  T twist_of(const std::vector<T>& p) const {
    using std::asin;
    using std::cos;
    if (h2_ > 0) {
      const T u = (p[1] * p[1] - p[3] * p[3]) / (4.0 * p[0] * p[0] * cos(M_PI / n_));
      return T(M_PI / 2 - M_PI / n_) - asin(u);
    }
    return p[2] * kDeg;
  }

  template <class T>
  NodeMatrix<T> place(const std::vector<T>& p) const {
    using std::cos;
    using std::sin;
    const int n = static_cast<int>(n_), S = static_cast<int>(storeys_);
    const T phi = twist_of(p);
    NodeMatrix<T> X((S + 1) * n, 3);
    int c = 0;  // c_k: accumulated twist, in units of phi
    for (int k = 0; k <= S; ++k) {
      for (int i = 0; i < n; ++i) {
        const T th = T(2 * M_PI * i / n) + double(c) * phi;
        X(k * n + i, 0) = p[0] * cos(th);
        X(k * n + i, 1) = p[0] * sin(th);
        X(k * n + i, 2) = double(k) * p[1];
      }
      c += chirality(k);
    }
    return X;
  }

  long n_, storeys_;
  double radius_, height_, twist_, h2_;
  bool alternate_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(Kresling, "kresling",
                           "Kresling tower: n-gon storeys of triangular panels, bistable by design "
                           "(node sets bottom, top, ring<k>)");
