// "miura": Miura-ori sheet, MERLIN's ConfigMiura (bar-and-hinge.md, "Miura-ori generator").
//
// Grid of (2 x_divs + 1) x (2 y_divs + 1) nodes, node (i, j) with id i (numy + 1) + j:
//   X = s i,  Y = l j + v [i odd],  Z = h [j odd],
//   h = a sin(theta) sin(gamma),  l = a sqrt(1 - sin^2(gamma) sin^2(theta)),
//   s = b cos(gamma) tan(theta) / sqrt(1 + cos^2(gamma) tan^2(theta)),
//   v = b / sqrt(1 + cos^2(gamma) tan^2(theta)).
// Panels [n1, n2, n2 + 1, n1 + 1] (n1 = (i-1)(numy+1) + j, n2 = i(numy+1) + j) are
// counter-clockwise seen from +z, so face normals point up.
//
// Mountain/valley, seen from +z (the face normals' side; see triangulate.cpp for the hinge
// convention that makes valley theta < pi): the zig-zag creases along x (nodes (i-1, j)-(i, j))
// are mountains on the raised rows (j odd) and valleys on the others; the straight creases
// along y (nodes (i, j)-(i, j+1)) are valleys when i + j is odd and mountains otherwise. Every
// interior vertex gets three of one kind and one of the other (Maekawa). The labels do not
// depend on gamma in (0, 90) deg, and gamma = 0 keeps the labels of the folding direction.
#include <cmath>
#include <stdexcept>
#include <string>

#include "oristudio/pattern_plugin.h"

namespace {

constexpr double kDeg = M_PI / 180;

class Miura : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("x_divs", 1, "number of unit cells along x (2 x_divs panels)").at_least(1).at_most(10000);
    p.integer("y_divs", 1, "number of unit cells along y (2 y_divs panels)").at_least(1).at_most(10000);
    p.real("theta", 60.0, "sector angle of the parallelogram panels, degrees").greater_than(0).less_than(90);
    p.real("a", 2.0, "length of the panel edges (i, j)-(i, j+1), the straight creases along y").greater_than(0);
    p.real("b", 2.0, "length of the panel edges (i, j)-(i+1, j), the zig-zag creases along x").greater_than(0);
    p.real("gamma", 30.0, "fold parameter, degrees (0 = flat sheet)").at_least(0).less_than(90);
    return p;
  }

  explicit Miura(const oristudio::ParamSet& p)
      : xd_(p.integer("x_divs")),
        yd_(p.integer("y_divs")),
        theta_(p.real("theta")),
        a_(p.real("a")),
        b_(p.real("b")),
        gamma_(p.real("gamma")) {
    if (xd_ < 1 || yd_ < 1) throw std::invalid_argument("miura: x_divs and y_divs must be >= 1");
    if (!(theta_ > 0 && theta_ < 90)) throw std::invalid_argument("miura: theta must lie in (0, 90) degrees");
    if (!(a_ > 0 && b_ > 0)) throw std::invalid_argument("miura: a and b must be > 0");
    if (!(gamma_ >= 0 && gamma_ < 90)) throw std::invalid_argument("miura: gamma must lie in [0, 90) degrees");
  }

  oristudio::Pattern generate() const override {
    const int numx = 2 * static_cast<int>(xd_), numy = 2 * static_cast<int>(yd_);
    const Cell c = cell();
    oristudio::Pattern pat;
    pat.dim = 3;
    pat.nodes.resize((numx + 1) * (numy + 1), 3);
    for (int i = 0; i <= numx; ++i)
      for (int j = 0; j <= numy; ++j) pat.nodes.row(id(i, j)) << c.s * i, c.l * j + c.v * (i % 2), c.h * (j % 2);

    for (int i = 1; i <= numx; ++i)
      for (int j = 0; j < numy; ++j) {
        const int n1 = id(i - 1, j), n2 = id(i, j);
        pat.faces.push_back({n1, n2, n2 + 1, n1 + 1});
      }

    auto edge = [&pat](int a, int b, char asg) {
      oristudio::EdgeSpec e;
      e.a = a;
      e.b = b;
      e.assignment = asg;
      pat.edges.push_back(e);
    };
    // Creases along x: (i-1, j)-(i, j).
    for (int j = 0; j <= numy; ++j)
      for (int i = 1; i <= numx; ++i) {
        const bool boundary = (j == 0 || j == numy);
        edge(id(i - 1, j), id(i, j), boundary ? 'B' : (j % 2 ? 'M' : 'V'));
      }
    // Creases along y: (i, j)-(i, j+1).
    for (int i = 0; i <= numx; ++i)
      for (int j = 0; j < numy; ++j) {
        const bool boundary = (i == 0 || i == numx);
        edge(id(i, j), id(i, j + 1), boundary ? 'B' : ((i + j) % 2 ? 'V' : 'M'));
      }

    std::vector<int> boundary;
    for (int i = 0; i <= numx; ++i)
      for (int j = 0; j <= numy; ++j)
        if (i == 0 || i == numx || j == 0 || j == numy) boundary.push_back(id(i, j));
    pat.node_sets["boundary"] = boundary;
    // The middle vertex of the grid (MERLIN's load node 61 of the 5 x 5 pop-through example).
    pat.node_sets["centre"] = {id(numx / 2, numy / 2)};
    pat.node_sets["corners"] = {id(0, 0), id(0, numy), id(numx, 0), id(numx, numy)};
    return pat;
  }

  /// d(nodes)/d(parameter) for theta, a, b, gamma (angles per degree, as declared).
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    for (const auto& name : params)
      if (name != "theta" && name != "a" && name != "b" && name != "gamma") return false;
    const int numx = 2 * static_cast<int>(xd_), numy = 2 * static_cast<int>(yd_);
    const CellDerivatives d = cell_derivatives();
    for (const auto& name : params) {
      const Cell& dc = name == "theta" ? d.theta : name == "a" ? d.a : name == "b" ? d.b : d.gamma;
      Eigen::MatrixXd J((numx + 1) * (numy + 1), 3);
      for (int i = 0; i <= numx; ++i)
        for (int j = 0; j <= numy; ++j) J.row(id(i, j)) << dc.s * i, dc.l * j + dc.v * (i % 2), dc.h * (j % 2);
      (*out)[name] = J;
    }
    return true;
  }

 private:
  // The four lengths that place every node.
  struct Cell {
    double h, s, l, v;
  };
  struct CellDerivatives {
    Cell theta, a, b, gamma;
  };

  int id(int i, int j) const { return i * (2 * static_cast<int>(yd_) + 1) + j; }

  Cell cell() const {
    const double th = theta_ * kDeg, g = gamma_ * kDeg;
    const double T = std::tan(th), cg = std::cos(g), sg = std::sin(g), st = std::sin(th);
    const double q = 1 + cg * cg * T * T;
    return {a_ * st * sg, b_ * cg * T / std::sqrt(q), a_ * std::sqrt(1 - sg * sg * st * st), b_ / std::sqrt(q)};
  }

  // Exact derivatives of cell(). With T = tan(theta), q = 1 + cos^2(gamma) T^2,
  // p = 1 - sin^2(gamma) sin^2(theta):
  //   ds/dtheta = b cos(gamma) sec^2(theta) q^-3/2,  ds/dgamma = -b T sin(gamma) q^-3/2,
  //   dv/dtheta = -b cos^2(gamma) T sec^2(theta) q^-3/2,  dv/dgamma = b cos(gamma) sin(gamma) T^2 q^-3/2,
  //   dl/dtheta = -a sin^2(gamma) sin(theta) cos(theta)/sqrt(p),
  //   dl/dgamma = -a sin(gamma) cos(gamma) sin^2(theta)/sqrt(p);
  // the angle derivatives are multiplied by pi/180 because the parameters are in degrees.
  CellDerivatives cell_derivatives() const {
    const double th = theta_ * kDeg, g = gamma_ * kDeg;
    const double T = std::tan(th), ct = std::cos(th), st = std::sin(th);
    const double cg = std::cos(g), sg = std::sin(g);
    const double sec2 = 1 / (ct * ct);
    const double q = 1 + cg * cg * T * T, q32 = q * std::sqrt(q);
    const double sp = std::sqrt(1 - sg * sg * st * st);
    const Cell c = cell();
    CellDerivatives d;
    d.theta = {a_ * ct * sg * kDeg, b_ * cg * sec2 / q32 * kDeg, -a_ * sg * sg * st * ct / sp * kDeg,
               -b_ * cg * cg * T * sec2 / q32 * kDeg};
    d.gamma = {a_ * st * cg * kDeg, -b_ * T * sg / q32 * kDeg, -a_ * sg * cg * st * st / sp * kDeg,
               b_ * cg * sg * T * T / q32 * kDeg};
    d.a = {c.h / a_, 0, c.l / a_, 0};
    d.b = {0, c.s / b_, 0, c.v / b_};
    return d;
  }

  long xd_, yd_;
  double theta_, a_, b_, gamma_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(Miura, "miura", "Miura-ori sheet of x_divs x y_divs cells (MERLIN's ConfigMiura)");
