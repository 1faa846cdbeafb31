// "miura-unit": one degree-4 Miura vertex, 3 x 3 nodes and 4 quad panels; the geometry of
// MERLIN's ConfigMiura(1, 1, theta, a, b, gamma) (bar-and-hinge.md, "Miura-ori generator";
// the unit cell of the paper's Sec. 5 examples, centre node 5 in its 1-based numbering).
// Node (i, j), i, j in {0, 1, 2}, has id 3 i + j and coordinates
//   X = s i, Y = l j + v [i = 1], Z = h [j = 1],
// with h, s, l, v as in patterns/miura.cpp (which this file mirrors for one cell; the tests
// check that both generators agree).
//
// Optional "coordinates" (27 reals x0, y0, z0, x1, ...) replace the parametric positions
// node by node, e.g. an imperfect or measured specimen; topology, labels and node sets stay.
//
// Mountain/valley, seen from +z (the panels are counter-clockwise from +z): creases 1-4 and
// 4-7 (along x through the raised centre) and 4-5 are mountains, 3-4 is the valley
// (0-based ids), matching the rule of patterns/miura.cpp.
#include <cmath>
#include <stdexcept>
#include <string>

#include "oristudio/pattern_plugin.h"

namespace {

constexpr double kDeg = M_PI / 180;

class MiuraUnit : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("theta", 60.0, "sector angle of the parallelogram panels, degrees").greater_than(0).less_than(90);
    p.real("a", 2.0, "length of the panel edges (i, j)-(i, j+1), the straight creases along y").greater_than(0);
    p.real("b", 2.0, "length of the panel edges (i, j)-(i+1, j), the zig-zag creases along x").greater_than(0);
    p.real("gamma", 30.0, "fold parameter, degrees (0 = flat sheet)").at_least(0).less_than(90);
    p.real_list("coordinates", std::vector<double>{},
                "optional 27 numbers x,y,z per node (ids 0..8) overriding the parametric geometry");
    return p;
  }

  explicit MiuraUnit(const oristudio::ParamSet& p)
      : theta_(p.real("theta")),
        a_(p.real("a")),
        b_(p.real("b")),
        gamma_(p.real("gamma")),
        coords_(p.has("coordinates") ? p.real_list("coordinates") : std::vector<double>{}) {
    if (!(theta_ > 0 && theta_ < 90)) throw std::invalid_argument("miura-unit: theta must lie in (0, 90) degrees");
    if (!(a_ > 0 && b_ > 0)) throw std::invalid_argument("miura-unit: a and b must be > 0");
    if (!(gamma_ >= 0 && gamma_ < 90)) throw std::invalid_argument("miura-unit: gamma must lie in [0, 90) degrees");
    if (!coords_.empty() && coords_.size() != 27)
      throw std::invalid_argument("miura-unit: 'coordinates' needs 27 numbers (x, y, z of nodes 0..8), got " +
                                  std::to_string(coords_.size()));
    for (double x : coords_)
      if (!std::isfinite(x)) throw std::invalid_argument("miura-unit: 'coordinates' must be finite");
  }

  oristudio::Pattern generate() const override {
    oristudio::Pattern pat;
    pat.dim = 3;
    pat.nodes.resize(9, 3);
    if (coords_.empty()) {
      const Cell c = cell();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) pat.nodes.row(3 * i + j) << c.s * i, c.l * j + c.v * (i % 2), c.h * (j % 2);
    } else {
      for (int n = 0; n < 9; ++n) pat.nodes.row(n) << coords_[3 * n], coords_[3 * n + 1], coords_[3 * n + 2];
    }
    // Panels [n1, n2, n2+1, n1+1], counter-clockwise from +z.
    pat.faces = {{0, 3, 4, 1}, {1, 4, 5, 2}, {3, 6, 7, 4}, {4, 7, 8, 5}};
    auto edge = [&pat](int a, int b, char asg) {
      oristudio::EdgeSpec e;
      e.a = a;
      e.b = b;
      e.assignment = asg;
      pat.edges.push_back(e);
    };
    edge(1, 4, 'M');
    edge(4, 7, 'M');
    edge(4, 5, 'M');
    edge(3, 4, 'V');
    for (auto e : {std::pair<int, int>{0, 3}, {3, 6}, {2, 5}, {5, 8}, {0, 1}, {1, 2}, {6, 7}, {7, 8}})
      edge(e.first, e.second, 'B');
    pat.node_sets["centre"] = {4};
    pat.node_sets["corners"] = {0, 2, 6, 8};
    pat.node_sets["boundary"] = {0, 1, 2, 3, 5, 6, 7, 8};
    return pat;
  }

  /// d(nodes)/d(parameter) for theta, a, b, gamma (angles per degree). With overridden
  /// coordinates the geometry does not depend on them: the exact derivative is zero.
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    for (const auto& name : params)
      if (name != "theta" && name != "a" && name != "b" && name != "gamma") return false;
    const double th = theta_ * kDeg, g = gamma_ * kDeg;
    const double T = std::tan(th), ct = std::cos(th), st = std::sin(th);
    const double cg = std::cos(g), sg = std::sin(g);
    const double sec2 = 1 / (ct * ct);
    const double q = 1 + cg * cg * T * T, q32 = q * std::sqrt(q);
    const double sp = std::sqrt(1 - sg * sg * st * st);
    const Cell c = cell();
    for (const auto& name : params) {
      // Derivatives of (h, s, l, v); see the formulas in patterns/miura.cpp.
      Cell d{0, 0, 0, 0};
      if (name == "theta")
        d = {a_ * ct * sg * kDeg, b_ * cg * sec2 / q32 * kDeg, -a_ * sg * sg * st * ct / sp * kDeg,
             -b_ * cg * cg * T * sec2 / q32 * kDeg};
      else if (name == "gamma")
        d = {a_ * st * cg * kDeg, -b_ * T * sg / q32 * kDeg, -a_ * sg * cg * st * st / sp * kDeg,
             b_ * cg * sg * T * T / q32 * kDeg};
      else if (name == "a")
        d = {c.h / a_, 0, c.l / a_, 0};
      else
        d = {0, c.s / b_, 0, c.v / b_};
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(9, 3);
      if (coords_.empty())
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) J.row(3 * i + j) << d.s * i, d.l * j + d.v * (i % 2), d.h * (j % 2);
      (*out)[name] = J;
    }
    return true;
  }

 private:
  struct Cell {
    double h, s, l, v;
  };

  Cell cell() const {
    const double th = theta_ * kDeg, g = gamma_ * kDeg;
    const double T = std::tan(th), cg = std::cos(g), sg = std::sin(g), st = std::sin(th);
    const double q = 1 + cg * cg * T * T;
    return {a_ * st * sg, b_ * cg * T / std::sqrt(q), a_ * std::sqrt(1 - sg * sg * st * st), b_ / std::sqrt(q)};
  }

  double theta_, a_, b_, gamma_;
  std::vector<double> coords_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(MiuraUnit, "miura-unit",
                           "One Miura vertex: 9 nodes, 4 panels, centre node 4 (ConfigMiura(1,1))");
