// Force ramp (μ_S) and piston run (μ_D) for the slider toy model.
#include "beadpack/toymodel/experiments.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace bp::toy {

double expectedStaticFriction(const Profile& profile, double mu0) {
  // Stress–dilatancy (paper §III E 3): the reaction may lean φ0 from the normal, which itself
  // leans ψ from the vertical at the steepest point S, so φ = φ0 + ψ_max.
  const double angle = std::atan(mu0) + std::atan(profile.stats().maxSlope);
  if (angle >= std::numbers::pi / 2) return std::numeric_limits<double>::infinity();
  return std::tan(angle);
}

double expectedDynamicFriction(const Profile& profile) {
  // Energy dropped per wavelength (each descent, the slider stops in every valley) over W λ.
  return profile.stats().totalRise / profile.wavelength();
}

double inertiaNumber(const Profile& profile, const SliderDef& def) {
  return def.pistonVelocity / profile.wavelength() *
         std::sqrt(def.mass * profile.peakToTrough() / def.weight);
}

StaticFrictionResult measureStaticFriction(std::shared_ptr<const Profile> profile, const SliderDef& def,
                                   const ForceRampDef& ramp) {
  StaticFrictionResult r;
  r.muStaticExpected = expectedStaticFriction(*profile, def.friction);
  Slider good(profile, def);
  good.setForce(0);
  const double tMax = ramp.maxRelaxTime * good.timeScale();
  if (good.relax(ramp.maxTravel, tMax) != RelaxOutcome::Equilibrium)
    throw std::runtime_error("slider: no equilibrium at F = 0");
  const double W = def.weight;
  double fGood = 0, fBad = std::numeric_limits<double>::infinity();
  // One trial at force f from the last equilibrium; if it holds, it becomes the last equilibrium.
  Slider trial = good;
  const auto holdsAt = [&](double f) {
    trial = good;
    trial.setForce(f);
    ++r.steps;
    if (trial.relax(ramp.maxTravel, tMax) != RelaxOutcome::Equilibrium) return false;
    good = trial;
    fGood = f;
    return true;
  };
  // Ramp: continue from each equilibrium.
  for (;;) {
    const double f = fGood + ramp.forceStep * W;
    if (f > ramp.maxForce * W) break;
    if (!holdsAt(f)) {
      r.takeoffs += trial.state().takeoffs - good.state().takeoffs;
      fBad = f;
      break;
    }
  }
  if (!std::isfinite(fBad)) {
    r.muStatic = std::numeric_limits<double>::infinity();
    r.position = good.state().position.x;
    return r;
  }
  // Bisect the failing step, always restarting from the last equilibrium.
  while (fBad - fGood > ramp.resolution * W) {
    const double f = 0.5 * (fGood + fBad);
    if (!holdsAt(f)) fBad = f;
  }
  r.muStatic = fGood / W;
  r.position = good.state().position.x;
  r.takeoffs += good.state().takeoffs;
  return r;
}

DynamicResult measureDynamicFriction(std::shared_ptr<const Profile> profile, const SliderDef& def,
                                     const PistonRunDef& run,
                                     const std::function<void(double)>& progress) {
  if (run.periods < 1 || run.transientPeriods < 0)
    throw std::invalid_argument("slider: periods must be >= 1 and transient periods >= 0");
  DynamicResult r;
  r.muDynamicExpected = expectedDynamicFriction(*profile);
  r.inertia = inertiaNumber(*profile, def);
  Slider s(profile, def);
  const double E0 = s.mechanicalEnergy();
  s.startPiston();
  const double V = def.pistonVelocity, lambda = profile->wavelength();
  const double T = lambda / V, t0 = s.state().time;
  const int total = run.transientPeriods + run.periods;
  // The window starts a quarter period after the transient (and is whole periods long), so that
  // it does not open on a take-off off a drop or a catch at the lowest point.
  const int chunks = 20;
  const int offset = chunks / 4;
  double riseTime = 0, riseHeight = 0;
  SliderState a;
  const int first = run.transientPeriods * chunks + offset;
  for (int k = 0; k < total * chunks + offset; ++k) {
    if (k == first) a = s.state();
    const double tEnd = t0 + T * double(k + 1) / chunks;
    // Sample the pushed uphill phases for the local dilatancy rate (coarse, for the report).
    while (s.state().time < tEnd) {
      const SliderState before = s.state();
      s.advanceTo(std::min(tEnd, before.time + T / 400));
      const SliderState& now = s.state();
      if (k >= first && before.pushed && now.pushed &&
          now.position.y > before.position.y) {
        riseTime += now.time - before.time;
        riseHeight += now.position.y - before.position.y;
      }
    }
    if (progress) progress(double(k + 1) / (total * chunks + offset));
  }
  const SliderState& b = s.state();
  const double dt = b.time - a.time;
  const double W = def.weight, M = def.mass;
  r.muDynamic = (b.driveWork - a.driveWork) / (W * V * dt);
  r.meanVerticalVelocity = (b.position.y - a.position.y) / dt;
  r.meanRiseVelocity = riseTime > 0 ? riseHeight / riseTime : 0;
  const double m1 = (b.integralV1 - a.integralV1) / dt, m2 = (b.integralV2 - a.integralV2) / dt;
  const double m11 = (b.integralSpeed2 - a.integralSpeed2) / dt;
  r.fluctEnergy = 0.5 * M * (m11 - m1 * m1 - m2 * m2) / (M * V * V);
  r.takeoffs = b.takeoffs - a.takeoffs;
  r.work = b.driveWork;
  r.dissipated = b.viscousLoss + b.frictionLoss + b.impactLoss;
  r.energyChange = s.mechanicalEnergy() - E0;
  r.energyBalanceError = std::abs(r.work - r.dissipated - r.energyChange) / std::abs(r.work);
  return r;
}

}  // namespace bp::toy
