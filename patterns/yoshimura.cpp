// "yoshimura": a Yoshimura (diamond) tube, the buckling pattern of axially compressed cylinders.
//
// Ring k (k = 0..storeys) has n nodes (k, i), id k n + i, on the cylinder of radius R, each ring
// turned half a sector from the one below:
//   X = R cos(theta_ki), Y = R sin(theta_ki), Z = k h,  theta_ki = (2 i + k) pi / n,
//   h = R (1 - cos(pi/n)) tan(psi),
// where psi, the fold parameter, is the panels' inclination from the cross-section: a panel
// contains a polygon edge (a chord at distance R cos(pi/n) from the axis) and the node of the
// next ring at radius R between the chord's ends. Each polygon crease between storeys folds by
// 180 - 2 psi degrees (psi -> 90: unfolded, infinitely tall; psi -> 0: collapsed flat).
// Storey k holds 2n isosceles triangles: (k,i) (k,i+1) (k+1,i) pointing up and
// (k,i+1) (k+1,i+1) (k+1,i) pointing down, counter-clockwise seen from outside.
// Assignment, seen from outside: the polygon edges between storeys are valleys, the diagonals
// mountains (the diamond pattern); the bottom and top polygons are boundary. In the flat sheet
// this is a triangular lattice (every vertex has two valleys and four mountains, Maekawa).
#include <cmath>
#include <stdexcept>
#include <string>

#include "generator_support.h"
#include "oristudio/pattern_plugin.h"

namespace {

using namespace oristudio::patterns;
constexpr double kDeg = M_PI / 180;

class Yoshimura : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("n", 6, "number of nodes per ring (an n-gon)").at_least(3);
    p.integer("storeys", 2, "number of storeys (rings storeys + 1)").at_least(1);
    p.real("radius", 1.0, "radius of the cylinder through the nodes").greater_than(0);
    p.real("fold", 60.0,
           "fold parameter psi, degrees: the panels' inclination from the cross-section; storey height "
           "R (1 - cos(180/n)) tan(psi), polygon creases folded by 180 - 2 psi")
        .greater_than(0)
        .less_than(90);
    return p;
  }

  explicit Yoshimura(const oristudio::ParamSet& p)
      : n_(p.integer("n")), storeys_(p.integer("storeys")), radius_(p.real("radius")), fold_(p.real("fold")) {
    if (n_ < 3 || storeys_ < 1) throw std::invalid_argument("yoshimura: n must be >= 3 and storeys >= 1");
    if (!(radius_ > 0)) throw std::invalid_argument("yoshimura: radius must be > 0");
    if (!(fold_ > 0 && fold_ < 90)) throw std::invalid_argument("yoshimura: fold must lie in (0, 90) degrees");
  }

  oristudio::Pattern generate() const override {
    const int n = static_cast<int>(n_), S = static_cast<int>(storeys_);
    oristudio::Pattern pat;
    pat.dim = 3;
    pat.families = {"bar", "fold"};  // triangular panels only: no bending hinges
    pat.nodes = place<double>({radius_, fold_});
    auto id = [n](int k, int i) { return k * n + (i % n); };
    for (int k = 0; k < S; ++k)
      for (int i = 0; i < n; ++i) {
        pat.faces.push_back({id(k, i), id(k, i + 1), id(k + 1, i)});
        pat.faces.push_back({id(k, i + 1), id(k + 1, i + 1), id(k + 1, i)});
        add_edge(pat, id(k, i), id(k + 1, i), 'M');
        add_edge(pat, id(k, i + 1), id(k + 1, i), 'M');
      }
    for (int k = 0; k <= S; ++k)
      for (int i = 0; i < n; ++i) add_edge(pat, id(k, i), id(k, i + 1), (k == 0 || k == S) ? 'B' : 'V');
    add_ring_sets(pat, S + 1, n);
    return pat;
  }

  /// Exact d(nodes)/d(radius, fold) (fold per degree).
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    return ad_jacobian(
        params, {"radius", "fold"}, {radius_, fold_}, [this](const std::vector<Dual>& p) { return place<Dual>(p); },
        out);
  }

 private:
  template <class T>
  NodeMatrix<T> place(const std::vector<T>& p) const {
    using std::tan;
    const int n = static_cast<int>(n_), S = static_cast<int>(storeys_);
    const T h = p[0] * (1 - std::cos(M_PI / n)) * tan(p[1] * kDeg);
    NodeMatrix<T> X((S + 1) * n, 3);
    for (int k = 0; k <= S; ++k)
      for (int i = 0; i < n; ++i) {
        const double th = (2 * i + k) * M_PI / n;
        X(k * n + i, 0) = p[0] * std::cos(th);
        X(k * n + i, 1) = p[0] * std::sin(th);
        X(k * n + i, 2) = double(k) * h;
      }
    return X;
  }

  long n_, storeys_;
  double radius_, fold_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(Yoshimura, "yoshimura",
                           "Yoshimura (diamond) tube: rings of n nodes, triangular panels "
                           "(node sets bottom, top, ring<k>)");
