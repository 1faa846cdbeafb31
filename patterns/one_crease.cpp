// one-crease: the paper's Section 2 (Fig. 1c): two bars of length l0 meeting at a middle joint
// of height h0 above two pinned supports, with one rotational spring at the joint.
#include <oristudio/pattern_plugin.h>

#include <cmath>
#include <stdexcept>

namespace {

class OneCrease : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("l0", 2.0, "length of each bar").greater_than(0);
    p.real("h0", 1.0, "height of the middle joint above the supports, 0 < h0 < l0").greater_than(0);
    return p;
  }
  explicit OneCrease(const oristudio::ParamSet& p) : l0_(p.real("l0")), h0_(p.real("h0")) {
    if (!(h0_ < l0_))
      throw std::invalid_argument("h0 = " + std::to_string(h0_) + " must be smaller than the bar length l0 = " +
                                  std::to_string(l0_) + " (the truss would be vertical or impossible)");
  }
  oristudio::Pattern generate() const override {
    oristudio::Pattern p;
    p.dim = 2;
    const double s = std::sqrt(l0_ * l0_ - h0_ * h0_);
    p.nodes.resize(3, 2);
    p.nodes << -s, 0, 0, h0_, s, 0;
    p.bars = {{0, 1, "bar"}, {1, 2, "bar"}};
    // Angle at the joint measured on the supports' side: 2*theta0 with the paper's half angle.
    p.springs = {{0, 1, 2, "spring"}};
    p.node_sets["supports"] = {0, 2};
    p.node_sets["joint"] = {1};
    p.families = {"bar", "spring"};
    return p;
  }
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    const double s = std::sqrt(l0_ * l0_ - h0_ * h0_);
    for (const auto& name : params) {
      Eigen::MatrixXd d = Eigen::MatrixXd::Zero(3, 2);
      if (name == "h0") {
        d(0, 0) = h0_ / s;
        d(2, 0) = -h0_ / s;
        d(1, 1) = 1;
      } else if (name == "l0") {
        d(0, 0) = -l0_ / s;
        d(2, 0) = l0_ / s;
      } else {
        return false;
      }
      (*out)[name] = d;
    }
    return true;
  }

 private:
  double l0_, h0_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(
    OneCrease, "one-crease",
    "Singly corrugated origami with one crease (paper Section 2): two bars, one spring, pinned supports.");
