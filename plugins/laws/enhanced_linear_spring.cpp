// "enhanced-linear-spring": MERLIN's rotational spring law (bar-and-hinge.md, "Rotational
// springs: enhanced linear law"; Liu & Paulino, PRSA 2017, Sec. 3.2). Linear in
// theta1 <= theta <= theta2, stiffening to infinity as theta -> 0 or 2pi so panels cannot
// penetrate each other. With Delta = theta - theta0 and U = L k phi:
//   linear:        phi = Delta^2 / 2
//   theta < theta1, c1 = pi/(2 theta1):
//     phi = (theta0-theta1)^2/2 + (theta0-theta1)(theta1-theta) - ln cos(c1(theta1-theta))/c1^2
//   theta > theta2, c2 = pi/(2(2pi - theta2)):
//     phi = (theta2-theta0)^2/2 + (theta2-theta0)(theta-theta2) - ln cos(c2(theta-theta2))/c2^2
// The moment is M = L k phi_t and the tangent L k phi_tt (MERLIN's M and k_t include L0).
// In every range phi_r = d phi / d theta0 = theta0 - theta and phi_tr = -1: the theta0
// dependence is the same quadratic in all three pieces.
#include <cmath>
#include <stdexcept>
#include <string>

#include "oristudio/law_plugin.h"

namespace {

class EnhancedLinearSpring : public oristudio::SpringLaw {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("k", std::nullopt, "rotational stiffness per unit hinge length (K_f or K_b)").at_least(0);
    p.real("theta1", 45.0, "lower end of the linear range, degrees (stiffens below)").greater_than(0).less_than(360);
    p.real("theta2", 315.0, "upper end of the linear range, degrees (stiffens above)").greater_than(0).less_than(360);
    return p;
  }

  explicit EnhancedLinearSpring(const oristudio::ParamSet& p)
      : k_(p.real("k")), t1_(p.real("theta1") * M_PI / 180), t2_(p.real("theta2") * M_PI / 180) {
    if (!(k_ >= 0)) throw std::invalid_argument("enhanced-linear-spring: k must be >= 0, got " + std::to_string(k_));
    if (!(t1_ > 0 && t2_ < 2 * M_PI))
      throw std::invalid_argument("enhanced-linear-spring: theta1 and theta2 must lie in (0, 360) degrees");
    if (!(t1_ < t2_))
      throw std::invalid_argument("enhanced-linear-spring: theta1 (" + std::to_string(p.real("theta1")) +
                                  " deg) must be smaller than theta2 (" + std::to_string(p.real("theta2")) + " deg)");
    c1_ = M_PI / (2 * t1_);
    c2_ = M_PI / (2 * (2 * M_PI - t2_));
  }

  /// th: current angle (rad, in (0, 2pi) for a finite energy), th0: rest angle (rad),
  /// L: hinge axis length. Returns U and its exact partials (law.h).
  oristudio::SpringLawEval evaluate(double th, double th0, double L) const override {
    double phi, phi_t, phi_tt;
    if (th < t1_) {
      const double x = c1_ * (th - t1_);
      const double sec = 1 / std::cos(x);
      phi = 0.5 * (th0 - t1_) * (th0 - t1_) + (th0 - t1_) * (t1_ - th) - std::log(std::abs(std::cos(x))) / (c1_ * c1_);
      phi_t = (t1_ - th0) + std::tan(x) / c1_;
      phi_tt = sec * sec;
    } else if (th > t2_) {
      const double x = c2_ * (th - t2_);
      const double sec = 1 / std::cos(x);
      phi = 0.5 * (t2_ - th0) * (t2_ - th0) + (t2_ - th0) * (th - t2_) - std::log(std::abs(std::cos(x))) / (c2_ * c2_);
      phi_t = (t2_ - th0) + std::tan(x) / c2_;
      phi_tt = sec * sec;
    } else {
      phi = 0.5 * (th - th0) * (th - th0);
      phi_t = th - th0;
      phi_tt = 1;
    }
    oristudio::SpringLawEval r;
    r.U = L * k_ * phi;
    r.U_t = L * k_ * phi_t;
    r.U_tt = L * k_ * phi_tt;
    r.U_r = L * k_ * (th0 - th);
    r.U_tr = -L * k_;
    r.U_L = k_ * phi;
    r.U_tL = k_ * phi_t;
    return r;
  }

  bool is_null() const override { return k_ == 0; }
  double stiffness() const override { return k_; }

 private:
  double k_, t1_, t2_, c1_ = 0, c2_ = 0;
};

}  // namespace

ORISTUDIO_REGISTER_SPRING_LAW(EnhancedLinearSpring, "enhanced-linear-spring",
                              "MERLIN's enhanced linear rotational spring, stiffening near 0 and 2pi");
