// Third-order Gear predictor-corrector for second-order equations (Allen & Tildesley):
// four values per degree of freedom, stored scaled as
//   x0 = x, x1 = Δt ẋ, x2 = Δt²/2 ẍ, x3 = Δt³/6 x⃛.
#pragma once

namespace bp::gear {

/// Corrector coefficients for a second-order equation with four values.
inline constexpr double c0 = 1.0 / 6.0, c1 = 5.0 / 6.0, c2 = 1.0, c3 = 1.0 / 3.0;

/// Taylor predictor in place (Pascal triangle).
inline void predict(double& x0, double& x1, double& x2, double x3) {
  x0 += x1 + x2 + x3;
  x1 += 2.0 * x2 + 3.0 * x3;
  x2 += 3.0 * x3;
}

/// Corrector: accel is ẍ evaluated at the predicted state, halfDt2 = Δt²/2.
inline void correct(double& x0, double& x1, double& x2, double& x3, double accel, double halfDt2) {
  double d = accel * halfDt2 - x2;
  x0 += c0 * d;
  x1 += c1 * d;
  x2 += c2 * d;
  x3 += c3 * d;
}

/// One scalar degree of freedom (e.g. a cell edge or the Lees-Edwards offset).
struct Scalar {
  double x[4] = {0, 0, 0, 0};  ///< x, Δt ẋ, Δt²/2 ẍ, Δt³/6 x⃛
  void predict() { gear::predict(x[0], x[1], x[2], x[3]); }
  void correct(double accel, double halfDt2) { gear::correct(x[0], x[1], x[2], x[3], accel, halfDt2); }
  /// Change Δt to r Δt: the scaled derivatives scale as r^k.
  void rescale(double r) { x[1] *= r; x[2] *= r * r; x[3] *= r * r * r; }
  double value() const { return x[0]; }
  double rate(double dt) const { return x[1] / dt; }
};

}  // namespace bp::gear
