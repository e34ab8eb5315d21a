// The two experiments of the toy model (paper §III E 3, Fig. 12): the quasi-static force ramp (μ_S) and the
// piston at constant velocity (μ_D), with the analytic expectations beside them.
#pragma once

#include <functional>
#include <memory>

#include "beadpack/toymodel/profile.h"
#include "beadpack/toymodel/slider.h"

namespace bp::toy {

/// The quasi-static force ramp.
struct ForceRampDef {
  double forceStep = 2e-3;     ///< ΔF/W per quasi-static step [-]; typical 1e-3–1e-2
  double resolution = 1e-9;    ///< the last step is bisected until the bracket on F/W is this narrow [-]
  double maxTravel = 3.0;      ///< travel without coming to rest that means "no equilibrium" [λ]
  double maxRelaxTime = 1e4;   ///< longest re-equilibration at one force [t0]; longer = no equilibrium
  double maxForce = 50.0;      ///< the ramp gives up (μ_S = ∞) beyond this F/W [-]
};

/// Result of the force ramp.
struct StaticFrictionResult {
  double muStatic = 0;          ///< largest F/W with an equilibrium (measured) [-]
  double muStaticExpected = 0;  ///< tan(φ0 + ψ_max), = max h′ for μ0 = 0 [-]
  double position = 0;          ///< x1 of the last equilibrium (the point S of Fig. 12) [m]
  int steps = 0;                ///< force steps taken, bisection included [-]
  long takeoffs = 0;            ///< take-offs during the ramp [-]
};

/// Raises F in steps of forceStep·W from 0, re-equilibrating the slider at each (Slider::relax),
/// then bisects the last step. The slider starts at rest at the lowest point of the profile.
StaticFrictionResult measureStaticFriction(std::shared_ptr<const Profile> profile, const SliderDef& def,
                                   const ForceRampDef& ramp = {});

/// The piston run.
struct PistonRunDef {
  int transientPeriods = 2;  ///< periods (piston travel / λ) discarded before measuring, plus ¼ [-]
  int periods = 10;          ///< periods averaged over [-]
};

/// Result of the piston run (averages over the measured periods).
struct DynamicResult {
  double muDynamic = 0;             ///< ⟨P⟩ / W = piston work / (W × travel) [-]
  double muDynamicExpected = 0;     ///< total rise per period / λ (= H/λ for one hump) [-]
  double meanVerticalVelocity = 0;  ///< Δx2 / Δt over whole periods [m/s] (→ 0: no dilatancy)
  double meanRiseVelocity = 0;      ///< mean v2 while the piston pushes uphill [m/s] (> 0: local dilatancy)
  double fluctEnergy = 0;           ///< δe_c/(M V²), δe_c = ½M(⟨|v|²⟩ − |⟨v⟩|²) [-]
  double inertia = 0;               ///< I_toy = (V/λ)√(MH/W) [-]
  long takeoffs = 0;                ///< take-offs during the measured periods [-]
  double work = 0;                  ///< drive work over the whole run [J]
  double dissipated = 0;            ///< viscous + friction + impact losses over the whole run [J]
  double energyChange = 0;          ///< E_end − E_start [J]
  double energyBalanceError = 0;    ///< |work − dissipated − ΔE| / work [-]
};

/// Pushes the slider (at rest at the lowest point) with the piston for transient + measured
/// periods. progress (optional) receives the fraction done.
DynamicResult measureDynamicFriction(std::shared_ptr<const Profile> profile, const SliderDef& def,
                                     const PistonRunDef& run = {},
                                     const std::function<void(double)>& progress = {});

/// tan(φ0 + ψ_max) with ψ_max = atan(max h′), φ0 = atan μ0; +∞ if the angles reach 90°.
double expectedStaticFriction(const Profile& profile, double mu0);
/// Slow, damped limit with the slider stopping in every valley: total rise per period / λ.
double expectedDynamicFriction(const Profile& profile);
/// I_toy = (V/λ)√(MH/W).
double inertiaNumber(const Profile& profile, const SliderDef& def);

}  // namespace bp::toy
