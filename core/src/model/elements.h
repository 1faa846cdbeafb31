#pragma once
// Geometric kernels of the elements: a measure (length or angle) with its exact gradient and
// Hessian with respect to the element's nodal coordinates. The energy of an element is a law
// (law.h) applied to its measure, so these kernels and the laws are all the mechanics there is.
#include <Eigen/Dense>

namespace oristudio {

/// Length of the segment a-b in `dim` (2 or 3) dimensions.
/// Inputs: xa, xb: coordinates (dim each).
/// Outputs: grad (2*dim: [d/dxa, d/dxb]) and hess (2*dim x 2*dim), each optional.
/// Returns the length; the derivatives are undefined for a zero-length segment.
double bar_length(const double* xa, const double* xb, int dim, Eigen::VectorXd* grad, Eigen::MatrixXd* hess);

/// Signed planar angle at joint b, counter-clockwise from ray b->a to ray b->c, from atan2.
/// The value is continued to the branch nearest to `reference` (the rest angle), so it is
/// continuous through pi and beyond: phi in (reference - pi, reference + pi]. A spring turned
/// more than half a turn away from its rest angle wraps (the choice is stateless on purpose:
/// energies depend on the configuration only, never on the path that led to it).
/// Outputs: grad (6: [a, b, c] x/y) and hess (6x6), each optional.
double planar_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, double reference,
                    Eigen::Matrix<double, 6, 1>* grad, Eigen::Matrix<double, 6, 6>* hess);

/// Dihedral angle of hinge [j, k, i, l] (axis j->k, wings i, l) in [0, 2pi), MERLIN's
/// convention: flat = pi, 0 and 2pi folded flat onto itself. Computed with atan2, so it is
/// accurate near 0, pi and 2pi.
/// Outputs: grad (12, order [j, k, i, l]) and hess (12x12), each optional.
/// Precondition: neither wing is degenerate (|m|, |n| > 0).
double dihedral_angle(const Eigen::Vector3d& xj, const Eigen::Vector3d& xk, const Eigen::Vector3d& xi,
                      const Eigen::Vector3d& xl, Eigen::Matrix<double, 12, 1>* grad,
                      Eigen::Matrix<double, 12, 12>* hess);

}  // namespace oristudio
