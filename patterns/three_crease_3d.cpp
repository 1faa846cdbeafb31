// three-crease-3d: the paper's Section 3 structure (the three-crease pattern) as a 3D
// bar-and-hinge strip, for checking the planar and the spatial models against each other, as
// one-crease-3d does for Section 2.
//
// The planar joint (x, y) of the three-crease pattern becomes the crease line from (x, 0, y) to
// (x, width, y): the planar model's plane is the xz plane, the strip's width runs along y. Each
// planar bar becomes a rectangular panel (two long edges and its diagonal a_i - b_{i+1} as bars,
// one bending hinge "bend" on the diagonal, N4B5 as MERLIN), each joint a transverse bar and,
// at joints 1 and 2, a fold hinge of family "spring1" or "spring2". Node ids: row a (y = 0)
// has the planar pattern's node ids, row b (y = width) follows.
//
//  * symmetric: true (default), the half structure of three-crease: row a = 0 support,
//    1 joint 1, 2 joint 2, 3 auxiliary (l2 above joint 2); row b = 4 support, 5 joint 1,
//    6 joint 2. The joint-2 hinge has the auxiliary node as its second wing tip: it measures
//    panel 2 against the vertical plane through joint 2's crease line (the symmetry plane, when
//    joint 2 is held on it), the 3D form of the planar half spring. As in the planar half, the
//    elements are repeated so that the energy is the full structure's: every panel (bars and
//    bending hinge), the support and joint-1 transverse bars and the joint-1 hinge twice, the
//    joint-2 half hinge four times; joint 2's transverse bar lies in the symmetry plane and is
//    listed once.
//  * symmetric: false, all five joints: row a = 0..4 as the planar full structure, row b = 5..9.
//
// Energies agree with the planar model (for the workflow's stiffnesses, see
// workflows/three-crease-3d.yaml) when the strip neither twists nor stretches across: the two
// long edges and the diagonal of a panel share the planar bar, k = K_b / (2 + cos^2 a) with a
// the diagonal's angle to the long edge (exact to first order in the strain), the fold hinges
// carry k = K_spr / width per unit length (linear-spring: U = 1/2 k L (theta - theta0)^2), the
// bending hinges keep the panels flat (they store nothing while the panels stay flat).
#include <oristudio/pattern_plugin.h>

#include "three_crease_geometry.h"

namespace {

using oristudio_patterns::ThreeCreaseChain;

class ThreeCrease3D : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    ThreeCreaseChain::declare(p,
                              "true: the half structure (symmetric modes only; fix node 'auxiliary' and joint2's "
                              "x); false: all five joints (asymmetric branches too)");
    p.real("width", 0.02, "strip width (small: the strip behaves as the planar truss)").greater_than(0);
    return p;
  }

  explicit ThreeCrease3D(const oristudio::ParamSet& p) : chain_(p), w_(p.real("width")) {}

  oristudio::Pattern generate() const override {
    oristudio::Pattern p;
    p.dim = 3;
    const Eigen::MatrixXd planar = chain_.nodes();
    const int na = static_cast<int>(planar.rows());  // row a: the planar nodes
    const int joints = chain_.symmetric ? 3 : 5;     // crease lines (the auxiliary node has none)
    p.nodes.resize(na + joints, 3);
    for (int i = 0; i < na; ++i) p.nodes.row(i) << planar(i, 0), 0, planar(i, 1);
    for (int i = 0; i < joints; ++i) p.nodes.row(na + i) << planar(i, 0), w_, planar(i, 1);
    auto a = [](int i) { return i; };
    auto b = [na](int i) { return na + i; };
    const int rep = chain_.symmetric ? 2 : 1;  // repeats of the elements off the symmetry plane
    auto bar = [&p](int i, int j, int n) {
      for (int r = 0; r < n; ++r) p.bars.push_back({i, j, "bar"});
    };
    auto hinge = [&p](int j, int k, int i, int l, const char* family, int n) {
      for (int r = 0; r < n; ++r) p.hinges.push_back({j, k, i, l, family});
    };
    // Panels between consecutive crease lines: long edges, diagonal a_i - b_{i+1}, its bending
    // hinge (wings b_i and a_{i+1}); triangles (a_i, a_{i+1}, b_{i+1}) and (a_i, b_{i+1}, b_i).
    for (int i = 0; i + 1 < joints; ++i) {
      bar(a(i), a(i + 1), rep);
      bar(b(i), b(i + 1), rep);
      bar(a(i), b(i + 1), rep);
      hinge(a(i), b(i + 1), b(i), a(i + 1), "bend", rep);
    }
    // Transverse bars; the half structure's joint 2 lies on the symmetry plane.
    for (int i = 0; i < joints; ++i) bar(a(i), b(i), chain_.symmetric && i == 2 ? 1 : rep);
    // Fold hinges at the interior crease lines: axis a_i -> b_i, wings a_{i-1} and b_{i+1}.
    for (int i = 1; i + 1 < joints; ++i) hinge(a(i), b(i), a(i - 1), b(i + 1), i == 2 ? "spring2" : "spring1", rep);
    if (chain_.symmetric) {
      // Joint 2 against the symmetry plane (wing tip: the auxiliary node), four times.
      hinge(a(2), b(2), a(1), 3, "spring2", 4);
      p.node_sets["supports"] = {a(0), b(0)};
      p.node_sets["joint1"] = {a(1), b(1)};
      p.node_sets["joint2"] = {a(2), b(2)};
      p.node_sets["auxiliary"] = {3};
    } else {
      p.node_sets["supports"] = {a(0), b(0), a(4), b(4)};
      p.node_sets["joint1"] = {a(1), b(1), a(3), b(3)};
      p.node_sets["joint2"] = {a(2), b(2)};
    }
    p.families = {"bar", "spring1", "spring2", "bend"};
    return p;
  }

  bool jacobian(const std::vector<std::string>& params, oristudio::PatternJacobian* out) const override {
    const int na = chain_.rows(), joints = chain_.symmetric ? 3 : 5;
    for (const auto& name : params) {
      Eigen::MatrixXd d = Eigen::MatrixXd::Zero(na + joints, 3);
      if (name == "width") {
        d.col(1).tail(joints).setOnes();
      } else {
        Eigen::MatrixXd dp;
        if (!chain_.derivative(name, &dp)) return false;
        d.col(0).head(na) = dp.col(0);
        d.col(2).head(na) = dp.col(1);
        d.col(0).tail(joints) = dp.col(0).head(joints);
        d.col(2).tail(joints) = dp.col(1).head(joints);
      }
      (*out)[name] = d;
    }
    return true;
  }

 private:
  ThreeCreaseChain chain_;
  double w_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(ThreeCrease3D, "three-crease-3d",
                           "The three-crease structure as a 3D strip of panels (planar vs 3D consistency check); "
                           "symmetric: half structure or all five joints, as three-crease.");
