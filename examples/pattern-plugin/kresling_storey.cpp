// kresling-storey: an out-of-tree example of a face-based 3D pattern plugin for OriStudio.
//
// One storey of a Kresling tower (the built-in `kresling` pattern, patterns/kresling.cpp, builds
// whole towers, with chirality and a second_height parameterisation; this is its core, by hand): a bottom and a top regular n-gon of circumradius `radius`,
// `height` apart, the top turned by `twist` degrees, joined by 2n triangular panels. The core
// triangulates nothing here (every panel is a triangle) and builds from the faces:
//   bars    every panel edge (the two rings, the n "verticals" b_i-t_i, the n diagonals b_i-t_{i+1})
//   folds   one dihedral hinge per crease (vertical 'M', diagonal 'V'), rest angle from the geometry
// and no bending hinge (no quadrilateral panels, no 'F' edges): its materials are `bar` and
// `fold` only.
//
// Bistability: the crease lengths are also those of a second stress-free state at twist
// 180 - 360/n - twist and height sqrt(height^2 + 2 radius^2 (cos(twist') - cos(twist))), when real;
// pushing the top down passes an energy barrier (the bars stretch) on the way there.
//
//   node sets:  "bottom" = b_0..b_{n-1} (nodes 0..n-1), "top" = t_0..t_{n-1} (nodes n..2n-1)
//   families:   derived by the core from the faces: "bar", "fold"
#include <oristudio/pattern_plugin.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace {

class KreslingStorey : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("n", 6, "number of sides of the two polygons").at_least(3);
    p.real("radius", 1.0, "circumradius of the bottom and the top polygon").greater_than(0);
    p.real("height", 1.5, "height of the top polygon above the bottom one").greater_than(0);
    p.real("twist", 30.0, "rotation of the top polygon about the axis, in degrees").greater_than(0).less_than(180);
    return p;
  }

  explicit KreslingStorey(const oristudio::ParamSet& p)
      : n_(static_cast<int>(p.integer("n"))), r_(p.real("radius")), h_(p.real("height")), twist_(p.real("twist")) {}

  oristudio::Pattern generate() const override {
    oristudio::Pattern p;
    p.dim = 3;
    p.nodes.resize(2 * n_, 3);
    for (int i = 0; i < n_; ++i) {
      p.nodes.row(i) << r_ * std::cos(bottom_angle(i)), r_ * std::sin(bottom_angle(i)), 0.0;
      p.nodes.row(n_ + i) << r_ * std::cos(top_angle(i)), r_ * std::sin(top_angle(i)), h_;
    }
    auto b = [this](int i) { return (i % n_ + n_) % n_; };
    auto t = [this](int i) { return n_ + (i % n_ + n_) % n_; };
    for (int i = 0; i < n_; ++i) {
      // Counter-clockwise seen from outside (outward normals).
      p.faces.push_back({b(i), b(i + 1), t(i + 1)});
      p.faces.push_back({b(i), t(i + 1), t(i)});
      p.edges.push_back({b(i), b(i + 1), 'B'});
      p.edges.push_back({t(i), t(i + 1), 'B'});
      p.edges.push_back({b(i), t(i), 'M'});
      p.edges.push_back({b(i), t(i + 1), 'V'});
    }
    for (int i = 0; i < n_; ++i) {
      p.node_sets["bottom"].push_back(b(i));
      p.node_sets["top"].push_back(t(i));
    }
    return p;
  }

  // d(nodes)/d(parameter) in closed form: the top ring moves with height and twist, every node
  // scales with the radius. The core would otherwise difference generate() numerically.
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    for (const auto& name : params) {
      Eigen::MatrixXd d = Eigen::MatrixXd::Zero(2 * n_, 3);
      for (int i = 0; i < n_; ++i) {
        if (name == "height") {
          d(n_ + i, 2) = 1;
        } else if (name == "twist") {
          const double a = top_angle(i), per_degree = M_PI / 180;
          d.row(n_ + i) << -r_ * std::sin(a) * per_degree, r_ * std::cos(a) * per_degree, 0.0;
        } else if (name == "radius") {
          d.row(i) << std::cos(bottom_angle(i)), std::sin(bottom_angle(i)), 0.0;
          d.row(n_ + i) << std::cos(top_angle(i)), std::sin(top_angle(i)), 0.0;
        } else {
          return false;  // not a real parameter: the core falls back to differences
        }
      }
      (*out)[name] = d;
    }
    return true;
  }

 private:
  double bottom_angle(int i) const { return 2 * M_PI * i / n_; }
  double top_angle(int i) const { return bottom_angle(i) + twist_ * M_PI / 180; }
  int n_;
  double r_, h_, twist_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(KreslingStorey, "kresling-storey",
                           "One storey of a Kresling tower: two twisted n-gons joined by 2n triangular panels.");
