#pragma once
// Constitutive laws: the energy of one bar or one rotational spring as a function of its
// deformation measure. Laws are plugins (ORISTUDIO_REGISTER_BAR_LAW / _SPRING_LAW); the core
// only ever sees these interfaces.
//
// Derivatives with respect to the rest measures are part of the interface because the
// shape sensitivities (adjoint.h) need them: the rest length and rest angle depend on the
// undeformed geometry, which is the design.

namespace oristudio {

/// Energy of a bar and its partial derivatives.
/// l: current length, L: rest length. Subscripts: l, L.
struct BarLawEval {
  double U = 0;     ///< energy
  double U_l = 0;   ///< dU/dl  (axial force)
  double U_ll = 0;  ///< d2U/dl2
  double U_L = 0;   ///< dU/dL
  double U_lL = 0;  ///< d2U/dl dL
};

class BarLaw {
 public:
  virtual ~BarLaw() = default;
  /// Energy of a bar of current length l > 0 and rest length L > 0.
  virtual BarLawEval evaluate(double l, double L) const = 0;
  /// True when this law stores no energy for any deformation (e.g. zero stiffness):
  /// the model then skips the family in assembly.
  virtual bool is_null() const { return false; }
  /// The cross-section area A the law's energy is proportional to (U = A f(l, L)), or 0 when
  /// its energy is not proportional to an area (e.g. a spring constant k). Calibrated bar areas
  /// (ModelOptions::bar_areas, ModelOptions::calibrator) scale such a law bar by bar by A_i / A.
  virtual double area() const { return 0; }
};

/// Energy of a rotational spring and its partial derivatives.
/// th: current angle, th0: rest angle, L: length scale (hinge axis length in 3D, 1 in planar
/// models). Subscripts: t = th, r = th0 (rest), L.
struct SpringLawEval {
  double U = 0;
  double U_t = 0;   ///< moment M = dU/dth
  double U_tt = 0;  ///< tangent stiffness dM/dth
  double U_r = 0;   ///< dU/dth0
  double U_tr = 0;  ///< d2U/dth dth0
  double U_L = 0;   ///< dU/dL
  double U_tL = 0;  ///< d2U/dth dL
};

class SpringLaw {
 public:
  virtual ~SpringLaw() = default;
  virtual SpringLawEval evaluate(double th, double th0, double L) const = 0;
  virtual bool is_null() const { return false; }
  /// The stiffness k per unit length the law's energy is proportional to (U = k f(th, th0, L)),
  /// or 0 when it is not (e.g. a stiffness computed from the hinge length). Calibrated hinge
  /// stiffnesses (ModelOptions::calibrator) scale such a law hinge by hinge by k_i / k.
  virtual double stiffness() const { return 0; }
};

}  // namespace oristudio
