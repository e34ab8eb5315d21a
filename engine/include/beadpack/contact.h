// Normal contact law between equal frictionless spheres (paper Eqs. 1-3).
#pragma once

#include <cmath>

namespace bp {

/// Which stiffness enters the viscous force of Eq. 3, F_v = ζ √(2 m K) ḣ.
enum class DampingForm {
  Secant,   ///< K = F_e/h = (Ẽ/3)√(a h): reproduces the paper's quoted restitution coefficients
  Tangent,  ///< K = K_N = dF_e/dh = (Ẽ/2)√(a h): Eq. 3 exactly as printed
};

/// Material parameters of the beads (paper §II A, §II C), in reduced units (a = m = P = 1).
struct MaterialDef {
  double stiffnessNumber = 8400;  ///< κ = (Ẽ/P)^{2/3}; 39000 ≈ glass at 10 kPa, 8400 at 100 kPa
  double viscousDamping = 0.98;   ///< ζ, fraction of critical damping of a contact (0 ≤ ζ < ∞)
  DampingForm dampingForm = DampingForm::Secant;  ///< stiffness used in Eq. 3
  bool clampTensile = false;  ///< if true, F_N = max(0, F_e + F_v) (paper: tensile forces kept)
};

/// Precomputed coefficients of the contact law; F_N(h, ḣ) in reduced units.
/// h = a - r is the deflection (> 0 in contact), ḣ its rate (> 0 when approaching).
struct ContactLaw {
  double youngModulus = 0;   ///< Ẽ = κ^{3/2} P
  double elastic = 0;        ///< Ẽ √a / 3, so that F_e = elastic · h^{3/2}            (Eq. 1)
  double viscous = 0;        ///< ζ √(2 m c Ẽ √a), so that F_v = viscous · h^{1/4} · ḣ (Eq. 3)
  bool clampTensile = false;

  ContactLaw() = default;
  explicit ContactLaw(const MaterialDef& d) {
    youngModulus = std::pow(d.stiffnessNumber, 1.5);
    elastic = youngModulus / 3.0;
    // c = 1/3 (secant, K = F_e/h) or 1/2 (tangent, K = dF_e/dh): K = c Ẽ √(a h).
    double c = d.dampingForm == DampingForm::Secant ? 1.0 / 3.0 : 0.5;
    viscous = d.viscousDamping * std::sqrt(2.0 * c * youngModulus);
    clampTensile = d.clampTensile;
  }

  /// Elastic force F_e = (Ẽ/3) √a h^{3/2} (Eq. 1).
  double elasticForce(double h) const { return h > 0 ? elastic * h * std::sqrt(h) : 0.0; }
  /// Tangent stiffness K_N = (Ẽ/2) √(a h) (Eq. 2).
  double tangentStiffness(double h) const { return h > 0 ? 0.5 * youngModulus * std::sqrt(h) : 0.0; }
  /// K_N expressed through the elastic force: (3^{1/3}/2) Ẽ^{2/3} a^{1/3} F^{1/3} (Eq. 2).
  double tangentStiffnessAtForce(double F) const {
    return 0.5 * std::cbrt(3.0) * std::pow(youngModulus, 2.0 / 3.0) * std::cbrt(F);
  }
  /// Total normal force F_e + F_v (Eq. 1 + Eq. 3); tensile values kept unless clamped.
  double normalForce(double h, double hdot) const {
    if (h <= 0) return 0.0;
    double sh = std::sqrt(h);
    double f = elastic * h * sh + viscous * std::sqrt(sh) * hdot;
    return (clampTensile && f < 0) ? 0.0 : f;
  }
};

}  // namespace bp
