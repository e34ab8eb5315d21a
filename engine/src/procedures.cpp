#include "beadpack/procedures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bp {

EquilibriumStatus checkEquilibrium(System& sys, const EquilibriumCriteria& crit) {
  sys.evaluate();
  const Observables& o = sys.observables();
  const ControlDef& c = sys.control();
  EquilibriumStatus st;
  st.maxForce = o.maxNetForce;
  const double diag[3] = {o.stress.xx, o.stress.yy, o.stress.zz};
  for (int a = 0; a < 3; ++a)
    if (c.stressControlled[a]) {
      const double t = c.targetStress[a];
      st.stressError = std::max(st.stressError, std::abs(diag[a] - t) / std::abs(t));
    }
  if (c.shear == ShearControl::Stress) {
    // |σ12 + τ| relative to the normal stress level (τ itself may be 0).
    double ref = 0;
    for (int a = 0; a < 3; ++a) ref = std::max(ref, std::abs(c.targetStress[a]));
    if (ref == 0) ref = 1;
    st.stressError = std::max(st.stressError, std::abs(o.stress.xy + c.shearStress) / ref);
  }
  st.kineticPerBead = (o.kineticEnergy + o.cellKineticEnergy) / sys.size();
  st.ok = st.maxForce < crit.force && st.stressError < crit.stress && st.kineticPerBead < crit.kinetic;
  return st;
}

System makeGasSystem(const SystemDef& def, const AssembleDef& a) {
  if (a.n < 2) throw std::invalid_argument("--n must be >= 2");
  Configuration cfg = randomGas(a.n, a.phi0, a.seed);
  return System(def, cfg.cell, cfg.positions);
}

ControlDef isotropicControl(double pressure) {
  ControlDef c;
  c.stressControlled = {true, true, true};
  c.targetStress = {pressure, pressure, pressure};
  return c;
}

AssembleResult runProcedureO(System& sys, const AssembleDef& a, const DriverCallbacks& cb) {
  sys.setControl(isotropicControl(a.pressure));
  AssembleResult r;
  const uint64_t start = sys.stepCount();
  const uint64_t every = std::max<uint64_t>(1, a.checkEvery);
  while (true) {
    r.status = checkEquilibrium(sys, a.criteria);
    r.steps = sys.stepCount() - start;
    if (r.status.ok) { r.equilibrated = true; break; }
    if (r.steps >= a.maxSteps) break;
    if (cb.progress && !cb.progress(sys)) { r.interrupted = true; break; }
    sys.step(std::min(every, a.maxSteps - r.steps));
  }
  return r;
}

ControlDef shearRateControl(double inertia, double sigma22) {
  ControlDef c;
  c.stressControlled = {false, true, false};
  c.targetStress = {sigma22, sigma22, sigma22};
  c.shear = ShearControl::Rate;
  c.shearRate = inertia;
  return c;
}

uint64_t sampleInterval(const System& sys, const ShearDef& d) {
  if (d.sampleEvery > 0) return d.sampleEvery;
  return std::max<uint64_t>(1, uint64_t(std::llround(0.002 / (d.inertia * sys.timeStep()))));
}

uint64_t estimateShearSteps(double timeStep, double inertia, double strain) {
  return uint64_t(std::ceil(strain / (inertia * timeStep)));
}

ShearResult runProcedureD(System& sys, const ShearDef& d, const DriverCallbacks& cb) {
  if (!(d.inertia > 0) || !std::isfinite(d.inertia)) throw std::invalid_argument("inertial number must be > 0");
  const ControlDef want = shearRateControl(d.inertia, d.sigma22);
  const ControlDef& have = sys.control();
  // A resumed run already has this control (and its Δt): do not touch it, so that the
  // continuation stays bit-identical.
  if (have.shear != ShearControl::Rate || have.shearRate != want.shearRate ||
      have.stressControlled != want.stressControlled || have.targetStress[1] != want.targetStress[1])
    sys.setControl(want);
  const uint64_t every = sampleInterval(sys, d);
  const uint64_t progressEvery = std::max<uint64_t>(1, cb.progressEvery);
  ShearResult r;
  const uint64_t start = sys.stepCount();
  double nextSnap = d.snapshotEveryStrain > 0
                        ? (std::floor(sys.shearStrain() / d.snapshotEveryStrain + 1e-9) + 1) * d.snapshotEveryStrain
                        : 1e300;
  while (sys.shearStrain() < d.targetStrain) {
    sys.step(1);
    const uint64_t s = sys.stepCount();
    if (cb.sample && s % every == 0) cb.sample(measure(sys));
    if (sys.shearStrain() >= nextSnap) {
      if (cb.snapshot) cb.snapshot(sys);
      nextSnap += d.snapshotEveryStrain;
    }
    if (s % progressEvery == 0 && cb.progress && !cb.progress(sys)) { r.interrupted = true; break; }
  }
  r.steps = sys.stepCount() - start;
  return r;
}

ControlDef shearStressControl(double tau, double pressure) {
  ControlDef c = isotropicControl(pressure);
  c.shear = ShearControl::Stress;
  c.shearStress = tau;
  return c;
}

StaticResult runProcedureS(System& sys, const StaticDef& d, const DriverCallbacks& cb,
                           const std::function<void(const StaticIncrement&, const System&)>& onIncrement) {
  if (!(d.tauStep > 0) || !std::isfinite(d.tauStep)) throw std::invalid_argument("--dtau must be > 0");
  if (d.maxStepsPerIncrement == 0) throw std::invalid_argument("the step budget per increment must be > 0");
  StaticResult r;
  const uint64_t every = std::max<uint64_t>(1, d.checkEvery);
  const uint64_t start = sys.stepCount();
  for (int k = 0;; ++k) {
    const double tau = k * d.tauStep;
    if (tau > d.maxTau) break;
    // τ changes the control only, not Δt (the reference force follows the largest imposed
    // stress, P here as long as τ < P).
    sys.setControl(shearStressControl(tau, d.pressure));
    const uint64_t s0 = sys.stepCount();
    const double strain0 = sys.shearStrain();
    EquilibriumStatus st;
    bool ok = false;
    try {
      while (true) {
        st = checkEquilibrium(sys, d.criteria);
        if (st.ok) { ok = true; break; }
        if (std::abs(sys.shearStrain() - strain0) > d.maxStrainPerIncrement) {
          r.flowReason = "strain grew by more than " + std::to_string(d.maxStrainPerIncrement) + " at this tau";
          break;
        }
        if (sys.stepCount() - s0 >= d.maxStepsPerIncrement) break;
        if (cb.progress && !cb.progress(sys)) { r.interrupted = true; break; }
        sys.step(std::min(every, d.maxStepsPerIncrement - (sys.stepCount() - s0)));
      }
    } catch (const std::invalid_argument& e) {
      // Above τ_max the sample flows; with all three edges stress-controlled the cell can
      // then change shape until an edge is too short for the neighbour search. That is a
      // failure to equilibrate at this τ, reported as such (the state is not kept).
      ok = false;
      r.flowReason = e.what();
    }
    r.lastStatus = st;
    if (!ok) break;
    StaticIncrement inc;
    inc.tau = tau;
    inc.steps = sys.stepCount() - s0;
    inc.state = measure(sys);
    r.increments.push_back(inc);
    r.tauMax = tau;
    if (onIncrement) onIncrement(inc, sys);
  }
  r.steps = sys.stepCount() - start;
  return r;
}

}  // namespace bp
