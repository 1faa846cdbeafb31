// three-crease: the paper's Section 3 (Fig. 3c): a singly corrugated origami with three creases,
// a planar truss of four bars and three rotational springs, symmetric, pinned at both ends; the
// middle joint (joint 2) is moved down by u.
//
// Geometry (rest state): left support at the origin, joint 1 at l1 (cos th10, sin th10), joint 2
// on the symmetry axis at joint 1 + l2 (cos th20, sin th20); the right half is the mirror image.
// th10, th20 are the bar angles from the horizontal, l1, l2 the bar lengths.
//
// Energies (with linear-bar U = 1/2 k (l - L)^2 and linear-spring U = 1/2 k (phi - phi0)^2) equal
// the paper's eq. (15)-(16) for a symmetric deformation, with k = K_b for family "bar",
// k = K_spr1 for "spring1" and k = K_spr2 for "spring2":
//   U_bar  = K_b (l1' - l1)^2 + K_b (l2' - l2)^2
//   U_spr1 = K_spr1 (th1 - th10 - th2 + th20)^2
//   U_spr2 = 2 K_spr2 (th2 - th20)^2
//
// Two models (parameter `symmetric`):
//  * symmetric: false, the full structure: nodes 0 (left support), 1 (left joint 1), 2 (joint 2),
//    3 (right joint 1), 4 (right support); bars 0-1, 1-2, 2-3, 3-4; springs at 1 (bar 1 vs bar 2),
//    at 3 (mirror) and at 2 (between the two bar 2s, angle pi - 2 th2). Every deformation mode is
//    present, asymmetric bifurcation branches included.
//  * symmetric: true (default), the paper's reading "we may consider only half DOFs": the left
//    half, exactly. Nodes 0 (left support), 1 (joint 1), 2 (joint 2, on the axis), 3 (an auxiliary
//    node on the axis, l2 above joint 2; joint 2 must stay below it, i.e. not be pulled up by l2). The joint-2 spring measures bar 2 against the axis
//    (angle pi/2 + th2, so its change is th2 - th20, half of the full spring's). Families are shared
//    laws without per-element scaling, so the half model repeats elements to carry the paper's
//    full-structure energy exactly: each bar twice (2 x 1/2 K_b dl^2 = K_b dl^2), the joint-1
//    spring twice, the half joint-2 spring four times (4 x 1/2 K_spr2 dth2^2 = 2 K_spr2 dth2^2).
//    The workflow must fix the support, the auxiliary node (x, y) and joint 2's x (the symmetry
//    condition), and prescribe joint 2's y.
#include <oristudio/pattern_plugin.h>

#include "three_crease_geometry.h"

namespace {

using oristudio_patterns::ThreeCreaseChain;

class ThreeCrease : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    ThreeCreaseChain::declare(p,
                              "true: the half structure (symmetric modes only, the paper's reading; fix nodes "
                              "'auxiliary' and joint2's x); false: all five joints (asymmetric branches too)");
    return p;
  }

  explicit ThreeCrease(const oristudio::ParamSet& p) : chain_(p) {}

  oristudio::Pattern generate() const override {
    oristudio::Pattern p;
    p.dim = 2;
    p.nodes = chain_.nodes();
    if (chain_.symmetric) {
      // Repeated elements carry the full structure's energy (see the header comment).
      for (int r = 0; r < 2; ++r) {
        p.bars.push_back({0, 1, "bar"});
        p.bars.push_back({1, 2, "bar"});
        p.springs.push_back({0, 1, 2, "spring1"});
      }
      for (int r = 0; r < 4; ++r) p.springs.push_back({3, 2, 1, "spring2"});
      p.node_sets["supports"] = {0};
      p.node_sets["joint1"] = {1};
      p.node_sets["joint2"] = {2};
      p.node_sets["auxiliary"] = {3};
    } else {
      p.bars = {{0, 1, "bar"}, {1, 2, "bar"}, {2, 3, "bar"}, {3, 4, "bar"}};
      p.springs = {{0, 1, 2, "spring1"}, {2, 3, 4, "spring1"}, {1, 2, 3, "spring2"}};
      p.node_sets["supports"] = {0, 4};
      p.node_sets["joint1"] = {1, 3};
      p.node_sets["joint2"] = {2};
    }
    p.families = {"bar", "spring1", "spring2"};
    return p;
  }

  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    for (const auto& name : params) {
      Eigen::MatrixXd d;
      if (!chain_.derivative(name, &d)) return false;
      (*out)[name] = d;
    }
    return true;
  }

 private:
  ThreeCreaseChain chain_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(ThreeCrease, "three-crease",
                           "Singly corrugated origami with three creases (paper Section 3): four bars, three springs, "
                           "pinned supports; symmetric: half structure (paper) or all five joints.");
