// "square-twist": the square twist (Silverberg et al., Nature Materials 14, 389 (2015)): a central
// square, turned by the twist angle alpha, with four pleats of width w running from its sides to
// the edges of an L x L sheet (centred at the origin, flat in z = 0).
//
// The square has side s = w / cos(alpha) and corners C_k = (s / sqrt 2) (cos t_k, sin t_k),
// t_k = alpha - 45 deg + 90 k deg, k = 0..3 (counter-clockwise). Pleat k leaves side C_k C_{k+1}
// along the axis d_k (+x, +y, -x, -y for k = 0..3) as two parallel creases, from C_k to P_k and
// from C_{k+1} to Q_k on the sheet's edge; its width is s cos(alpha) = w. Between pleats k and
// k+1 lies the corner panel C_{k+1} Q_k S_k P_{k+1}, S_k the sheet corner.
// Node ids: C_0..C_3, then P_0, Q_0, P_1, Q_1, ..., then S_0..S_3.
//
// Every C_k is a flat-foldable degree-4 vertex, sector angles 90 (square), 90 + alpha,
// 90 (corner panel), 90 - alpha (the pleats). Assignment, seen from +z (faces counter-clockwise
// from +z): the square's sides are valleys; by the big-little-big rule the creases bounding the
// smallest sector (90 - alpha, between side k and the crease C_{k+1} Q_k) differ, so C_{k+1} Q_k
// is a mountain and C_k P_k a valley: three valleys and one mountain at every vertex
// (Maekawa). The pattern is not rigidly foldable: it folds only by bending its panels (the
// "hidden degrees of freedom" of the paper), which the bar-and-hinge model has as bending
// hinges across the quads' diagonals.
//
// rest_fold (degrees) gives every crease a natural fold angle (FOLD edges_foldAngle: valleys
// +rest_fold, mountains -rest_fold), as a pre-creased sheet has; 0 rests flat.
//
// folded = true places the sheet flat-folded instead (every crease at 180 degrees, the panels
// stacked): each panel is mapped by the reflections across the creases crossed from the central
// square (pleat k: across side k; corner panel k: across C_{k+1} Q_k, then side k). Kawasaki
// makes both ways round a vertex agree. The result is turned by 180 - 2 alpha about the centre,
// which puts the sheet corners on an axis-aligned square of side L - 2w (the square turns by
// that much against them), and the layers are lifted apart by `gap` (Q_k and S_k; C_k and P_k
// stay at z = 0), which opens every crease a little in its assigned sense: a state the hinge
// angles can tell from its mirror image (an exactly flat-folded crease is at 0 = 2 pi). The
// lift is not an isometry of the flat sheet: the bars are at rest in the folded sheet, and the
// flat sheet strains them by O((gap / w)^2).
#include <cmath>
#include <stdexcept>
#include <string>

#include "generator_support.h"
#include "oristudio/pattern_plugin.h"

namespace {

using namespace oristudio::patterns;
constexpr double kDeg = M_PI / 180;

class SquareTwist : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("size", 4.0, "side L of the square sheet").greater_than(0);
    p.real("twist", 30.0, "twist angle alpha of the central square against the pleats, degrees")
        .greater_than(0)
        .less_than(45);
    p.real("width", 1.0, "pleat width w (the central square's side is w / cos(alpha))").greater_than(0);
    p.real("rest_fold", 0.0, "natural fold angle of every crease, degrees (valleys +, mountains -; 0 = flat)")
        .at_least(0)
        .less_than(180);
    p.boolean("folded", false,
              "place the sheet flat-folded (every crease at 180 degrees, layers `gap` apart) instead of flat");
    p.real("gap", 0.02, "folded: the lift between the stacked layers (Q_k and S_k above C_k and P_k)").at_least(0);
    return p;
  }

  explicit SquareTwist(const oristudio::ParamSet& p)
      : size_(p.real("size")),
        twist_(p.real("twist")),
        width_(p.real("width")),
        rest_(p.real("rest_fold")),
        folded_(p.boolean("folded")),
        gap_(p.real("gap")) {
    if (!(size_ > 0 && width_ > 0)) throw std::invalid_argument("square-twist: size and width must be > 0");
    if (!(twist_ > 0 && twist_ < 45)) throw std::invalid_argument("square-twist: twist must lie in (0, 45) degrees");
    if (!(rest_ >= 0 && rest_ < 180))
      throw std::invalid_argument("square-twist: rest_fold must lie in [0, 180) degrees");
    const double reach = width_ / std::cos(twist_ * kDeg) / std::sqrt(2.0) * std::cos((45 - twist_) * kDeg);
    if (!(reach < 0.5 * size_))
      throw std::invalid_argument("square-twist: the central square (side " +
                                  std::to_string(width_ / std::cos(twist_ * kDeg)) +
                                  ") does not fit inside the sheet of size " + std::to_string(size_));
  }

  oristudio::Pattern generate() const override {
    oristudio::Pattern pat;
    pat.dim = 3;
    pat.nodes = place<double>(values());
    auto C = [](int k) { return k % 4; };
    auto P = [](int k) { return 4 + 2 * (k % 4); };
    auto Q = [](int k) { return 5 + 2 * (k % 4); };
    auto S = [](int k) { return 12 + k % 4; };
    pat.faces.push_back({C(0), C(1), C(2), C(3)});
    for (int k = 0; k < 4; ++k) {
      pat.faces.push_back({C(k), P(k), Q(k), C(k + 1)});
      pat.faces.push_back({C(k + 1), Q(k), S(k), P(k + 1)});
    }
    for (int k = 0; k < 4; ++k) {
      add_edge(pat, C(k), C(k + 1), 'V', rest_);
      add_edge(pat, C(k), P(k), 'V', rest_);
      add_edge(pat, C(k + 1), Q(k), 'M', -rest_);
      add_edge(pat, P(k), Q(k), 'B');
      add_edge(pat, Q(k), S(k), 'B');
      add_edge(pat, S(k), P(k + 1), 'B');
    }
    pat.node_sets["square"] = {C(0), C(1), C(2), C(3)};
    pat.node_sets["corners"] = {S(0), S(1), S(2), S(3)};
    pat.node_sets["boundary"] = {4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    return pat;
  }

  /// Exact d(nodes)/d(size, twist, width, gap) (twist per degree); rest_fold moves no node, nor
  /// does gap when the sheet is flat.
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    return ad_jacobian(
        params, {"size", "twist", "width", "rest_fold", "gap"}, values(),
        [this](const std::vector<Dual>& p) { return place<Dual>(p); }, out);
  }

 private:
  std::vector<double> values() const { return {size_, twist_, width_, rest_, gap_}; }

  template <class T>
  NodeMatrix<T> place(const std::vector<T>& p) const {
    using std::cos;
    using std::sin;
    const T half = 0.5 * p[0], alpha = p[1] * kDeg;
    const T r = p[2] / cos(alpha) / std::sqrt(2.0);  // half diagonal of the central square
    NodeMatrix<T> X(16, 3);
    for (int k = 0; k < 4; ++k) {
      const T t = alpha + (90.0 * k - 45.0) * kDeg;
      X.row(k) << r * cos(t), r * sin(t), T(0.0);
    }
    // P_k, Q_k: the ends of pleat k's creases from C_k and C_{k+1} on the edge the pleat runs to.
    for (int k = 0; k < 4; ++k) {
      const int a = k, b = (k + 1) % 4;
      const double sx = k == 0 ? 1 : k == 2 ? -1 : 0, sy = k == 1 ? 1 : k == 3 ? -1 : 0;
      for (int e = 0; e < 2; ++e) {
        const int from = e == 0 ? a : b;
        const T x = sx != 0 ? T(sx * half) : T(X(from, 0));
        const T y = sy != 0 ? T(sy * half) : T(X(from, 1));
        X.row(4 + 2 * k + e) << x, y, T(0.0);
      }
    }
    const double corner[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    for (int k = 0; k < 4; ++k) X.row(12 + k) << corner[k][0] * half, corner[k][1] * half, T(0.0);
    return folded_ ? fold_flat(X, alpha, p[4]) : X;
  }

  // Reflection of x across the line through a and b (in the plane).
  template <class T>
  static Eigen::Matrix<T, 1, 2> reflect(const NodeMatrix<T>& X, int a, int b, const Eigen::Matrix<T, 1, 2>& x) {
    const Eigen::Matrix<T, 1, 2> pa = X.row(a).template head<2>(), d0 = X.row(b).template head<2>() - pa;
    const Eigen::Matrix<T, 1, 2> d = d0 / sqrt(d0.squaredNorm()), v = x - pa;
    return pa + T(2.0) * v.dot(d) * d - v;
  }

  // The flat-folded sheet (see the file comment), from the flat one X.
  template <class T>
  static NodeMatrix<T> fold_flat(const NodeMatrix<T>& X, const T& alpha, const T& gap) {
    using std::cos;
    using std::sin;
    NodeMatrix<T> F = X;
    for (int k = 0; k < 4; ++k) {
      const int c0 = k, c1 = (k + 1) % 4, p = 4 + 2 * k, q = 5 + 2 * k, s = 12 + k;
      F.row(p).template head<2>() = reflect<T>(X, c0, c1, X.row(p).template head<2>());
      F.row(q).template head<2>() = reflect<T>(X, c0, c1, X.row(q).template head<2>());
      F.row(s).template head<2>() = reflect<T>(X, c0, c1, reflect<T>(X, c1, q, X.row(s).template head<2>()));
      F(q, 2) = gap;
      F(s, 2) = gap;
    }
    const T a = M_PI - 2.0 * alpha, ca = cos(a), sa = sin(a);
    for (int i = 0; i < F.rows(); ++i) {
      const T x = F(i, 0), y = F(i, 1);
      F(i, 0) = ca * x - sa * y;
      F(i, 1) = sa * x + ca * y;
    }
    return F;
  }

  double size_, twist_, width_, rest_;
  bool folded_;
  double gap_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(SquareTwist, "square-twist",
                           "Square twist of Silverberg et al. (2015): a turned central square and four pleats "
                           "(node sets square, corners, boundary)");
