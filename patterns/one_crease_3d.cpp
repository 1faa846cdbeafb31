// one-crease-3d: the paper's Section 2 structure as a 3D bar-and-hinge strip, for checking the
// planar and the spatial models against each other. Two rectangular panels of length l0 and
// width w meet at the crease, of height h0 above the supporting edges.
#include <oristudio/pattern_plugin.h>

#include <cmath>
#include <stdexcept>

namespace {

class OneCrease3D : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("l0", 2.0, "panel length (the planar model's bar length)").greater_than(0);
    p.real("h0", 1.0, "height of the crease above the supported edges, 0 < h0 < l0").greater_than(0);
    p.real("width", 0.02, "strip width (small: the strip behaves as the planar truss)").greater_than(0);
    return p;
  }
  explicit OneCrease3D(const oristudio::ParamSet& p) : l0_(p.real("l0")), h0_(p.real("h0")), w_(p.real("width")) {
    if (!(h0_ < l0_)) throw std::invalid_argument("h0 must be smaller than the panel length l0");
  }
  oristudio::Pattern generate() const override {
    oristudio::Pattern p;
    p.dim = 3;
    const double s = std::sqrt(l0_ * l0_ - h0_ * h0_);
    p.nodes.resize(6, 3);
    p.nodes << -s, 0, 0, 0, 0, h0_, s, 0, 0, -s, w_, 0, 0, w_, h0_, s, w_, 0;
    p.faces = {{0, 1, 4, 3}, {1, 2, 5, 4}};
    p.edges = {{0, 1, 'B'}, {1, 2, 'B'}, {3, 4, 'B'}, {4, 5, 'B'}, {0, 3, 'B'}, {2, 5, 'B'}, {1, 4, 'M'}};
    p.node_sets["supports"] = {0, 2, 3, 5};
    p.node_sets["crease"] = {1, 4};
    p.families = {"bar", "fold", "bend"};
    return p;
  }
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    const double s = std::sqrt(l0_ * l0_ - h0_ * h0_);
    for (const auto& name : params) {
      Eigen::MatrixXd d = Eigen::MatrixXd::Zero(6, 3);
      double ds;
      if (name == "h0") {
        ds = -h0_ / s;
        d(1, 2) = d(4, 2) = 1;
      } else if (name == "l0") {
        ds = l0_ / s;
      } else if (name == "width") {
        ds = 0;
        d(3, 1) = d(4, 1) = d(5, 1) = 1;
      } else {
        return false;
      }
      d(0, 0) = d(3, 0) = -ds;
      d(2, 0) = d(5, 0) = ds;
      (*out)[name] = d;
    }
    return true;
  }

 private:
  double l0_, h0_, w_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(OneCrease3D, "one-crease-3d",
                           "The one-crease structure as a 3D strip of two panels (planar vs 3D consistency check).");
