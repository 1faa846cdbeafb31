// "waterbomb": an m x n tessellation of waterbomb bases, the six-crease vertex (sector angles
// 45, 45, 90, 45, 45, 90 degrees): square units of side a, each with its centre, its two
// diagonals (mountains) and its horizontal midline (two valleys, centre to side midpoints).
// Units meet along their sides, which are valleys inside the sheet and boundary outside.
//
// Node ids: corners (i, j), i = 0..m, j = 0..n, id i (n+1) + j; then side midpoints (i, j),
// i = 0..m, j = 0..n-1; then unit centres (i, j), i = 0..m-1, j = 0..n-1.
// Folding, fold parameter beta (0 = flat): every unit folds in the symmetric mode of the
// six-crease vertex (mirror symmetric about its midline and its vertical axis). With the centre
// at the origin and half side h = a/2, the 90-degree panels turn about the midline by beta, so
// the corners sit at (+-h, +-h cos(beta), -h sin(beta)); a side midpoint (p, 0, q) keeps its
// distances h to the centre and to the corners, which gives, with s = sin(beta),
//   p = h (1 - s^2) / (1 + s^2),  q = -2 h s / (1 + s^2).
// In the sheet (corners on z = 0):
//   corner (a i, a cos(beta) j, 0), centre (a i + h, a cos(beta) (j + 1/2), h s),
//   midpoint (x_i, a cos(beta) (j + 1/2), h s + q) with x_0 = h - p, x_m = a m - h + p and,
//   inside the sheet, x_i = a i: two units side by side would put their shared midpoint at
//   a i -+ (h - p), so it is placed between them. A single column (m = 1) is therefore an exact
//   rigid folding of the flat sheet; wider sheets are folded designs whose vertices inside the
//   sheet are not developable (stress-free all the same: rest lengths come from this geometry).
// Faces are counter-clockwise seen from +z; seen from there the diagonals are mountains, the
// midlines and the shared sides valleys.
#include <cmath>
#include <stdexcept>
#include <string>

#include "generator_support.h"
#include "oristudio/pattern_plugin.h"

namespace {

using namespace oristudio::patterns;
constexpr double kDeg = M_PI / 180;

class Waterbomb : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("m", 1, "number of units along x").at_least(1);
    p.integer("n", 1, "number of units along y").at_least(1);
    p.real("a", 1.0, "side of a square unit (flat)").greater_than(0);
    p.real("fold", 30.0, "fold parameter beta, degrees: the 90-degree panels' rotation about the midline (0 = flat)")
        .at_least(0)
        .less_than(90);
    return p;
  }

  explicit Waterbomb(const oristudio::ParamSet& p)
      : m_(p.integer("m")), n_(p.integer("n")), a_(p.real("a")), fold_(p.real("fold")) {
    if (m_ < 1 || n_ < 1) throw std::invalid_argument("waterbomb: m and n must be >= 1");
    if (!(a_ > 0)) throw std::invalid_argument("waterbomb: a must be > 0");
    if (!(fold_ >= 0 && fold_ < 90)) throw std::invalid_argument("waterbomb: fold must lie in [0, 90) degrees");
  }

  oristudio::Pattern generate() const override {
    const int m = static_cast<int>(m_), n = static_cast<int>(n_);
    oristudio::Pattern pat;
    pat.dim = 3;
    pat.families = {"bar", "fold"};  // triangular panels only: no bending hinges
    pat.nodes = place<double>({a_, fold_});
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) {
        const int c = centre(i, j), bl = corner(i, j), br = corner(i + 1, j), tl = corner(i, j + 1),
                  tr = corner(i + 1, j + 1), ml = mid(i, j), mr = mid(i + 1, j);
        pat.faces.insert(pat.faces.end(),
                         {{c, bl, br}, {c, br, mr}, {c, mr, tr}, {c, tr, tl}, {c, tl, ml}, {c, ml, bl}});
        for (int k : {bl, br, tr, tl}) add_edge(pat, c, k, 'M');
        add_edge(pat, c, ml, 'V');
        add_edge(pat, c, mr, 'V');
      }
    // Unit sides: vertical ones in two halves through the midpoint, horizontal ones whole.
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j < n; ++j) {
        const char asg = (i == 0 || i == m) ? 'B' : 'V';
        add_edge(pat, corner(i, j), mid(i, j), asg);
        add_edge(pat, mid(i, j), corner(i, j + 1), asg);
      }
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i < m; ++i) add_edge(pat, corner(i, j), corner(i + 1, j), (j == 0 || j == n) ? 'B' : 'V');

    std::vector<int> centres, boundary;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) centres.push_back(centre(i, j));
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j <= n; ++j)
        if (i == 0 || i == m || j == 0 || j == n) boundary.push_back(corner(i, j));
    for (int j = 0; j < n; ++j) {
      boundary.push_back(mid(0, j));
      boundary.push_back(mid(m, j));
    }
    pat.node_sets["centres"] = centres;
    pat.node_sets["centre"] = {centre(m / 2, n / 2)};
    pat.node_sets["corners"] = {corner(0, 0), corner(m, 0), corner(0, n), corner(m, n)};
    pat.node_sets["boundary"] = boundary;
    return pat;
  }

  /// Exact d(nodes)/d(a, fold) (fold per degree).
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    return ad_jacobian(
        params, {"a", "fold"}, {a_, fold_}, [this](const std::vector<Dual>& p) { return place<Dual>(p); }, out);
  }

 private:
  int corner(int i, int j) const { return i * (static_cast<int>(n_) + 1) + j; }
  int mid(int i, int j) const { return static_cast<int>((m_ + 1) * (n_ + 1)) + i * static_cast<int>(n_) + j; }
  int centre(int i, int j) const {
    return static_cast<int>((m_ + 1) * (n_ + 1) + (m_ + 1) * n_) + i * static_cast<int>(n_) + j;
  }

  template <class T>
  NodeMatrix<T> place(const std::vector<T>& p) const {
    using std::cos;
    using std::sin;
    const int m = static_cast<int>(m_), n = static_cast<int>(n_);
    const T a = p[0], h = 0.5 * p[0], s = sin(p[1] * kDeg), c = cos(p[1] * kDeg);
    const T inset = h * (2.0 * s * s) / (1.0 + s * s);  // h - p: how far a free midpoint moves in
    const T zmid = h * s - 2.0 * h * s / (1.0 + s * s);
    NodeMatrix<T> X((m + 1) * (n + 1) + (m + 1) * n + m * n, 3);
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j <= n; ++j) X.row(corner(i, j)) << double(i) * a, double(j) * a * c, T(0.0);
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j < n; ++j) {
        const T x = i == 0 ? T(inset) : i == m ? T(double(m) * a - inset) : T(double(i) * a);
        X.row(mid(i, j)) << x, (j + 0.5) * a * c, zmid;
      }
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) X.row(centre(i, j)) << double(i) * a + h, (j + 0.5) * a * c, h * s;
    return X;
  }

  long m_, n_;
  double a_, fold_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(Waterbomb, "waterbomb",
                           "m x n tessellation of six-crease waterbomb bases, flat or folded "
                           "(node sets centre, centres, corners, boundary)");
