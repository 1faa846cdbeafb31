// zigzag: an out-of-tree example pattern plugin for OriStudio.
//
// A planar truss of n bars spanning `span` horizontally, its joints alternating between height 0
// and `height` (a zigzag), with a rotational spring at every interior joint. With n = 2 it is the
// one-crease truss of the built-in "one-crease" pattern.
//
//   node sets:  "ends"   = the first and last node (typically pinned)
//               "middle" = the joint nearest to the centre of the span (typically pushed)
//   families:   "bar", "spring"
#include <oristudio/pattern_plugin.h>

#include <stdexcept>
#include <string>

namespace {

class Zigzag : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.integer("n", 4, "number of bars (the joints alternate down/up)").at_least(2);
    p.real("span", 4.0, "horizontal distance between the two end nodes").greater_than(0);
    p.real("height", 1.0, "height of the raised joints above the end nodes").greater_than(0);
    return p;
  }

  explicit Zigzag(const oristudio::ParamSet& p) : n_(p.integer("n")), span_(p.real("span")), height_(p.real("height")) {
    if (n_ < 2) throw std::invalid_argument("n = " + std::to_string(n_) + " must be at least 2");
  }

  oristudio::Pattern generate() const override {
    oristudio::Pattern p;
    p.dim = 2;
    const int nodes = static_cast<int>(n_) + 1;
    p.nodes.resize(nodes, 2);
    for (int i = 0; i < nodes; ++i) {
      p.nodes(i, 0) = span_ * i / static_cast<double>(n_);
      p.nodes(i, 1) = (i % 2 == 1) ? height_ : 0.0;
    }
    for (int i = 0; i + 1 < nodes; ++i) p.bars.push_back({i, i + 1, "bar"});
    for (int i = 1; i + 1 < nodes; ++i) p.springs.push_back({i - 1, i, i + 1, "spring"});
    p.node_sets["ends"] = {0, nodes - 1};
    p.node_sets["middle"] = {static_cast<int>(n_ / 2)};
    p.families = {"bar", "spring"};
    return p;
  }

  // d(nodes)/d(parameter) in closed form (the core would otherwise use finite differences).
  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    const int nodes = static_cast<int>(n_) + 1;
    for (const auto& name : params) {
      Eigen::MatrixXd d = Eigen::MatrixXd::Zero(nodes, 2);
      if (name == "span") {
        for (int i = 0; i < nodes; ++i) d(i, 0) = i / static_cast<double>(n_);
      } else if (name == "height") {
        for (int i = 0; i < nodes; ++i) d(i, 1) = (i % 2 == 1) ? 1.0 : 0.0;
      } else {
        return false;
      }
      (*out)[name] = d;
    }
    return true;
  }

 private:
  long n_;
  double span_, height_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(
    Zigzag, "zigzag", "Planar zigzag truss: n bars alternating down/up over a span, springs at the interior joints.");
