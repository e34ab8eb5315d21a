// The paper's constitutive fits as the classroom's friction-law lesson uses them (Peyneau &
// Roux 2008), at the paper's stiffness level nearest to a run's κ:
//
//   μ*(I) = μ0* + c I^α             (Eq. 12, coefficients of Table V)
//   1/Φ(I) = 1/Φ0 + e I^ν           (Eq. 17, coefficients of Table VI)
//
// and the size law of the isotropic random close packing, Φ_iso(N) = 0.6397 − 0.15/√N. The
// numbers live in reference/ (beadpack/reference/paper.h), as for `beadpack sweep`'s report;
// tests/test_paper_fits.cpp checks these against the paper's own data points (Tables III, IV).
#pragma once

#include <cmath>

#include "beadpack/reference/paper.h"

namespace bp::gui::paper {

namespace ref = bp::reference;
using Fit = ref::PowerLawFit;  ///< p0 (μ0* or Φ0), a (α or ν), c (c or e), each with its error
inline constexpr double kKappa1 = ref::kKappa1, kKappa2 = ref::kKappa2;
inline constexpr const Fit (&kTableV)[2] = ref::kTable5;
inline constexpr const Fit (&kTableVI)[2] = ref::kTable6;

/// 0 for κ1, 1 for κ2: the paper's stiffness level nearest to κ (in log κ).
inline int kappaLevel(double kappa) {
  return std::abs(std::log(kappa / kKappa1)) <= std::abs(std::log(kappa / kKappa2)) ? 0 : 1;
}
inline const char* kappaLevelName(int level) { return level == 0 ? "κ1 = 39000" : "κ2 = 8400"; }

/// Eq. 12 with Table V at the stiffness level nearest to κ.
inline double frictionEq12(double inertia, double kappa) { return ref::eq12Mu(inertia, kTableV[kappaLevel(kappa)]); }
/// Eq. 17 with Table VI at the stiffness level nearest to κ.
inline double packingFractionEq17(double inertia, double kappa) {
  return ref::eq17Phi(inertia, kTableVI[kappaLevel(kappa)]);
}
/// Φ_iso of an N-bead isotropic random close packing (procedure O), the paper's size law.
inline double isotropicPackingFraction(double n) { return ref::kIsoPhiInf - ref::kIsoPhiK / std::sqrt(n); }

}  // namespace bp::gui::paper
