// The paper's constitutive fits, for the classroom's friction-law lesson (Peyneau & Roux 2008):
//
//   μ*(I) = μ0* + c I^α             (Eq. 12, coefficients of Table V)
//   1/Φ(I) = 1/Φ0 + e I^ν           (Eq. 17, coefficients of Table VI)
//
// each for the two stiffness levels of the paper, κ1 = 39000 and κ2 = 8400 (ζ = 0.98, N = 4000),
// and the size law of the isotropic random close packing of procedure O,
// Φ_iso(N) = 0.6397 − 0.15/√N (docs/validation.md, "Procedure O"). The same numbers are used by
// `beadpack sweep`'s report (app/cmd_sweep.cpp, kTable5 / kTable6); tests/test_paper_fits.cpp
// checks them against the paper's own data points (Table IV).
#pragma once

#include <cmath>

namespace bp::gui::paper {

/// One row of Table V (Eq. 12) or Table VI (Eq. 17): value at I → 0, exponent, coefficient,
/// each with the paper's error.
struct Fit {
  double limit, limitErr;   ///< μ0* (Table V) or Φ0 (Table VI)
  double exponent, expErr;  ///< α (Table V) or ν (Table VI)
  double coeff, coeffErr;   ///< c (Table V) or e (Table VI)
};

inline constexpr double kKappa1 = 39000, kKappa2 = 8400;
inline constexpr Fit kTableV[2] = {{0.101, 0.004, 0.38, 0.04, 0.40, 0.07}, {0.100, 0.003, 0.39, 0.02, 0.42, 0.03}};
inline constexpr Fit kTableVI[2] = {{0.6398, 2e-4, 0.39, 0.01, 0.1786, 8e-4}, {0.6405, 2e-4, 0.42, 0.02, 0.2038, 3e-4}};

/// 0 for κ1, 1 for κ2: the paper's stiffness level nearest to κ (in log κ).
inline int kappaLevel(double kappa) {
  return std::abs(std::log(kappa / kKappa1)) <= std::abs(std::log(kappa / kKappa2)) ? 0 : 1;
}
inline const char* kappaLevelName(int level) { return level == 0 ? "κ1 = 39000" : "κ2 = 8400"; }

/// Eq. 12 with Table V at the stiffness level nearest to κ.
inline double frictionEq12(double inertia, double kappa) {
  const Fit& f = kTableV[kappaLevel(kappa)];
  return f.limit + f.coeff * std::pow(inertia, f.exponent);
}
/// Eq. 17 with Table VI at the stiffness level nearest to κ.
inline double packingFractionEq17(double inertia, double kappa) {
  const Fit& f = kTableVI[kappaLevel(kappa)];
  return 1.0 / (1.0 / f.limit + f.coeff * std::pow(inertia, f.exponent));
}
/// Φ_iso of an N-bead isotropic random close packing (procedure O), the paper's size law.
inline double isotropicPackingFraction(double n) { return 0.6397 - 0.15 / std::sqrt(n); }

}  // namespace bp::gui::paper
