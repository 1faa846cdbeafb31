#pragma once
// The planar geometry of the paper's Section 3 three-crease structure, shared by the planar
// pattern (three-crease) and the 3D strip (three-crease-3d): the parameters, the joints of the
// half or the full structure and their derivatives with respect to the parameters.
//
// Rest state: left support at the origin, joint 1 at l1 (cos th10, sin th10), joint 2 on the
// symmetry axis at joint 1 + l2 (cos th20, sin th20); the right half is the mirror image.
//  * half (symmetric): rows 0 support, 1 joint 1, 2 joint 2, 3 auxiliary node (l2 above joint 2);
//  * full: rows 0 left support, 1 left joint 1, 2 joint 2, 3 right joint 1, 4 right support.
#include <oristudio/pattern_plugin.h>

#include <cmath>
#include <string>

namespace oristudio_patterns {

struct ThreeCreaseChain {
  double th1, th2, l1, l2;
  bool symmetric;

  /// Declares theta10, theta20, l1, l2 and symmetric (the planar and the 3D pattern share them).
  static void declare(oristudio::ParamSpecList& p, const std::string& symmetric_doc) {
    p.real("theta10", 0.5236, "angle of bar 1 (support to joint 1) from the horizontal at rest, radians")
        .greater_than(-M_PI / 2)
        .less_than(M_PI / 2);
    p.real("theta20", 0.6236, "angle of bar 2 (joint 1 to joint 2) from the horizontal at rest, radians")
        .greater_than(-M_PI / 2)
        .less_than(M_PI / 2);
    p.real("l1", 8.0, "length of bar 1 (support to joint 1)").greater_than(0);
    p.real("l2", 8.0, "length of bar 2 (joint 1 to joint 2)").greater_than(0);
    p.boolean("symmetric", true, symmetric_doc);
  }
  explicit ThreeCreaseChain(const oristudio::ParamSet& p)
      : th1(p.real("theta10")),
        th2(p.real("theta20")),
        l1(p.real("l1")),
        l2(p.real("l2")),
        symmetric(p.boolean("symmetric")) {}
  // |theta10|, |theta20| < pi/2 (declared) keeps joint 2 right of the support: x2 > 0.

  int rows() const { return symmetric ? 4 : 5; }

  /// The planar joints (rows() x 2), in the order of the header comment.
  Eigen::MatrixXd nodes() const {
    const double x1 = l1 * std::cos(th1), y1 = l1 * std::sin(th1);
    const double X2 = x1 + l2 * std::cos(th2), Y2 = y1 + l2 * std::sin(th2);
    Eigen::MatrixXd n(rows(), 2);
    if (symmetric)
      n << 0, 0, x1, y1, X2, Y2, X2, Y2 + l2;
    else
      n << 0, 0, x1, y1, X2, Y2, 2 * X2 - x1, y1, 2 * X2, 0;
    return n;
  }

  /// d(nodes())/d(parameter) for theta10, theta20, l1 or l2; false for any other name.
  bool derivative(const std::string& name, Eigen::MatrixXd* d) const {
    // d(joint 1) and d(joint 2) for this parameter; the rest follows from the construction.
    Eigen::Vector2d d1 = Eigen::Vector2d::Zero(), d2 = Eigen::Vector2d::Zero();
    double daux = 0;  // d(l2): the auxiliary node's offset above joint 2
    if (name == "theta10") {
      d1 << -l1 * std::sin(th1), l1 * std::cos(th1);
      d2 = d1;
    } else if (name == "theta20") {
      d2 << -l2 * std::sin(th2), l2 * std::cos(th2);
    } else if (name == "l1") {
      d1 << std::cos(th1), std::sin(th1);
      d2 = d1;
    } else if (name == "l2") {
      d2 << std::cos(th2), std::sin(th2);
      daux = 1;
    } else {
      return false;
    }
    *d = Eigen::MatrixXd::Zero(rows(), 2);
    d->row(1) = d1.transpose();
    d->row(2) = d2.transpose();
    if (symmetric) {
      (*d)(3, 0) = d2.x();
      (*d)(3, 1) = d2.y() + daux;
    } else {
      (*d)(3, 0) = 2 * d2.x() - d1.x();
      (*d)(3, 1) = d1.y();
      (*d)(4, 0) = 2 * d2.x();
    }
    return true;
  }
};

}  // namespace oristudio_patterns
