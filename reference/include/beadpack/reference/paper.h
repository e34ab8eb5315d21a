// The numbers of Peyneau & Roux 2008 ("Frictionless bead packs have macroscopic friction, but
// no dilatancy") that beadpack compares with: Tables III-IX as named data and the fit laws
// (Eqs. 11, 12, 14, 17, 20) as functions. Every paper value used by the code lives here; a
// comparison elsewhere names the table or the function, never a literal.
// Units: the paper's reduced units (beadpack/reference/units.h).
#pragma once

#include <cmath>

namespace bp::reference {

// ---------------------------------------------------------------- stiffness levels
/// The paper's two stiffness numbers κ1 and κ2; the tables below give one column (or row) per
/// level, index 0 for κ1 and 1 for κ2.
inline constexpr double kKappa1 = 39000, kKappa2 = 8400;
inline constexpr double kKappa[2] = {kKappa1, kKappa2};

/// The sizes of the paper's reference runs: Tables III, V, VI and IX are for N = 4000,
/// Table VIII for N = 1372.
inline constexpr unsigned kTable3N = 4000, kTable8N = 1372;
/// Procedure S's budget per stress increment (§II B 3): 5×10⁷ time steps.
inline constexpr unsigned long long kStaticStepBudget = 50000000;
/// The paper fits Eqs. 12 and 17 for I ≤ 0.01 and notes that Eq. 12 is not accurate above.
inline constexpr double kFitMaxInertia = 0.01;

// ---------------------------------------------------------------- Table III
/// Table III: steady-state μ* (with its error bar) against I, N = 4000, for κ1 and κ2.
struct MuAtInertia { double inertia, mu1, err1, mu2, err2; };
inline constexpr MuAtInertia kTable3[] = {{5.6e-4, 0.1250, 0.0006, 0.1225, 0.0003},
                                          {5.6e-3, 0.1571, 0.0004, 0.1554, 0.0003},
                                          {5.6e-2, 0.2435, 0.0003, 0.2428, 0.0002},
                                          {5.6e-1, 0.5031, 0.0009, 0.5049, 0.0004}};

// ---------------------------------------------------------------- Table IV
/// Table IV (κ1): by I and N, μ*, its relative fluctuation Δμ/μ*, the top-percentile mean
/// μ*,100, Φ, ΔΦ/Φ and Φ100.
struct SteadyStateBySize { double inertia; unsigned n; double mu, dmu, mu100, phi, dphi, phi100; };
inline constexpr SteadyStateBySize kTable4[] = {
    {3.2e-5, 500, 0.1169, 0.3100, 0.2188, 0.6367, 0.0022, 0.6403}, {3.2e-5, 1372, 0.1101, 0.1907, 0.1609, 0.6380, 0.0015, 0.6408},
    {3.2e-5, 4000, 0.1090, 0.1245, 0.1431, 0.6387, 0.0008, 0.6404}, {3.2e-4, 500, 0.1432, 1.263, 0.8378, 0.6738, 0.0178, 0.7148},
    {3.2e-4, 1372, 0.1209, 0.1689, 0.1779, 0.6365, 0.0016, 0.6390}, {3.2e-4, 4000, 0.1197, 0.1002, 0.1519, 0.6368, 0.0010, 0.6388},
    {3.2e-3, 500, 0.1473, 0.2091, 0.2275, 0.6316, 0.0027, 0.6360}, {3.2e-3, 1372, 0.1457, 0.1293, 0.1966, 0.6322, 0.0016, 0.6346},
    {3.2e-3, 4000, 0.1458, 0.0764, 0.1752, 0.6323, 0.0009, 0.6338}, {3.2e-2, 500, 0.2112, 0.2045, 0.3317, 0.6193, 0.0025, 0.6234},
    {3.2e-2, 1372, 0.2123, 0.1197, 0.2802, 0.6197, 0.0015, 0.6223}, {3.2e-2, 4000, 0.2125, 0.0694, 0.2517, 0.6200, 0.0009, 0.6215}};
/// Table IV's error bars on μ* "lie within 1e-4 and 1e-3": the comparisons take 5e-4.
inline constexpr double kTable4MuErr = 5e-4;
/// The error bar taken for the paper's Φ values (Table VI's on Φ0).
inline constexpr double kPhiErr = 2e-4;

// ---------------------------------------------------------------- Tables V, VI
/// A three-parameter fit y = y0 + c I^a with its errors (Table V: Eq. 12, y0 = μ0; Table VI:
/// Eq. 17, y0 = Φ0, c = e, a = ν).
struct PowerLawFit { double p0, e0, a, ea, c, ec; };
/// Table V: Eq. 12 fitted to μ*(I), for κ1 and κ2.
inline constexpr PowerLawFit kTable5[2] = {{0.101, 0.004, 0.38, 0.04, 0.40, 0.07}, {0.100, 0.003, 0.39, 0.02, 0.42, 0.03}};
/// Table VI: Eq. 17 fitted to Φ(I), for κ1 and κ2.
inline constexpr PowerLawFit kTable6[2] = {{0.6398, 2e-4, 0.39, 0.01, 0.1786, 8e-4}, {0.6405, 2e-4, 0.42, 0.02, 0.2038, 3e-4}};

// ---------------------------------------------------------------- Table VII
/// Table VII: static friction ⟨μ_stat⟩ and its sample-to-sample deviation by N (procedure S,
/// κ1 and κ2 samples aggregated).
struct StaticFrictionBySize { unsigned n, samples; double mu, sd; };
inline constexpr StaticFrictionBySize kTable7[] = {{256, 4, 0.246, 0.022},  {500, 4, 0.210, 0.007},
                                                   {1372, 6, 0.169, 0.004}, {2048, 6, 0.154, 0.004},
                                                   {2916, 6, 0.145, 0.007}, {4000, 10, 0.136, 0.007},
                                                   {8788, 6, 0.122, 0.005}};

// ---------------------------------------------------------------- Table VIII
/// Table VIII: connectivity p_n (percent of beads with n = 0..10 contacts), κ1, N = 1372,
/// procedure D by I ...
struct ConnectivityAtInertia { double inertia; double p[11]; };
inline constexpr ConnectivityAtInertia kTable8[] = {
    {0.32, {30.0, 21.8, 21.8, 17.9, 7.40, 1.1, 0, 0, 0, 0, 0}},
    {0.032, {4.0, 5.3, 9.3, 19.1, 30.0, 21.3, 8.6, 2.1, 0.3, 0, 0}},
    {0.0032, {1.6, 1.4, 2.2, 6.7, 22.1, 28.4, 22.3, 11.2, 3.4, 0.5, 0}},
    {3.2e-4, {1.2, 0.6, 0.6, 2.1, 15.7, 26.2, 27.0, 17.9, 7.2, 1.5, 0.1}},
    {3.2e-5, {1.2, 0.2, 0.2, 0.6, 12.6, 24.1, 28.3, 21.1, 9.4, 2.2, 0.2}}};
/// ... and its static rows (procedure S equilibria), for κ1 and κ2.
inline constexpr double kTable8Static[2][11] = {{1.3, 0, 0, 0, 10.8, 22.7, 29.1, 23.1, 10.2, 2.5, 0.3},
                                                {1.2, 0, 0, 0, 9.3, 21.6, 29.4, 23.7, 11.4, 3.0, 0.3}};
/// The coordination number z = Σ n p_n of a Table VIII row (p in percent).
inline double coordination(const double (&p)[11]) {
  double z = 0;
  for (int i = 0; i <= 10; ++i) z += i * p[i] / 100;
  return z;
}

// ---------------------------------------------------------------- Table IX
/// Table IX: the fabric's |F12| against I, N = 4000, for κ1 (f1) and κ2 (f2).
struct FabricAtInertia { double inertia, f1, f2; };
inline constexpr FabricAtInertia kTable9[] = {{5.6e-4, 0.0248883, 0.0229216}, {5.6e-3, 0.0368044, 0.0333569},
                                              {5.6e-2, 0.0648169, 0.0594749}, {5.6e-1, 0.125109, 0.11695}};
/// The quasistatic limits of F12 the paper quotes beside Table IX (κ1, κ2; error bar), and
/// the exponent of its approach.
inline constexpr double kF12Limit[2] = {-0.0165, -0.0156}, kF12LimitErr = 0.0007, kF12Exponent = 0.36;

// ---------------------------------------------------------------- fit laws
/// Eq. 11: Δμ/μ* = A N^{-1/2} at I = 3.2e-5 (κ1), A = 7.6 ± 0.7.
inline constexpr double kEq11A = 7.6, kEq11AErr = 0.7, kEq11Inertia = 3.2e-5;
inline double eq11RelativeFluctuation(double n) { return kEq11A / std::sqrt(n); }

/// Eq. 12: μ*(I) = μ0 + c I^α, with a Table V row.
inline double eq12Mu(double inertia, const PowerLawFit& t) { return t.p0 + t.c * std::pow(inertia, t.a); }
/// The internal friction angle φ0* = atan μ0 the paper gives from Table V [degrees].
inline constexpr double kFrictionAngle0 = 5.76, kFrictionAngle0Err = 0.22;

/// Eqs. 14-15: Φ(N) = Φ∞ − k N^{-1/2} at I = 3.2e-5 (κ1), Φ∞ = 0.6398, k = 0.070.
inline constexpr double kEq14PhiInf = 0.6398, kEq14K = 0.070;
inline double eq14Phi(double n) { return kEq14PhiInf - kEq14K / std::sqrt(n); }

/// Eq. 17: 1/Φ(I) = 1/Φ0 + e I^ν, with a Table VI row.
inline double eq17Phi(double inertia, const PowerLawFit& t) { return 1.0 / (1.0 / t.p0 + t.c * std::pow(inertia, t.a)); }

/// Eq. 20: μ_stat(N) = μ∞ + d N^{-1/2}, μ∞ = 0.091 ± 0.009, d = 2.87 ± 0.32 (fitted to Table VII).
inline constexpr double kEq20MuInf = 0.091, kEq20MuInfErr = 0.009, kEq20D = 2.87, kEq20DErr = 0.32;
inline double eq20StaticFriction(double n) { return kEq20MuInf + kEq20D / std::sqrt(n); }

// ---------------------------------------------------------------- isotropic packings
/// The paper's isotropic packings (procedure O): Φ_iso = 0.6397 − 0.15 N^{-1/2} and a
/// backbone coordination z* between 6.0 and 6.2 (as docs/validation.md quotes them).
inline constexpr double kIsoPhiInf = 0.6397, kIsoPhiK = 0.15, kIsoBackboneZLo = 6.0, kIsoBackboneZHi = 6.2;

}  // namespace bp::reference
