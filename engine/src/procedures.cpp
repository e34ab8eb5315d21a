#include "beadpack/procedures.h"

#include "beadpack/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
  if (a.n < 2) throw std::invalid_argument("bead count N must be >= 2");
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

StaticDriver::StaticDriver(System& sys, StaticDef d, StaticDriverState st)
    : sys_(sys), d_(std::move(d)), st_(std::move(st)) {
  if (!(d_.tauStep > 0) || !std::isfinite(d_.tauStep)) throw std::invalid_argument("the shear stress increment must be > 0");
  if (d_.maxStepsPerIncrement == 0) throw std::invalid_argument("the step budget per increment must be > 0");
  if (!(d_.crystalThreshold > 0 && d_.crystalThreshold < 1))
    throw std::invalid_argument("the crystallisation threshold must lie in (0, 1)");
  if (!(d_.flowStrain > 0) || !(d_.maxStrainPerIncrement >= 0))
    throw std::invalid_argument("the flow strain must be > 0 and the strain cap >= 0");
}

uint64_t StaticDriver::stepsInIncrement() const {
  return st_.incrementOpen ? sys_.stepCount() - st_.incrementStartStep : 0;
}

double StaticDriver::strainInIncrement() const {
  return st_.incrementOpen ? sys_.shearStrain() - st_.incrementStartStrain : 0;
}

void StaticDriver::openIncrement() {
  // τ changes the control only, not Δt (the reference force follows the largest imposed
  // stress, P here as long as τ < P). A resumed open increment already has its control.
  sys_.setControl(shearStressControl(tau(), d_.pressure));
  st_.incrementOpen = true;
  st_.incrementStartStep = sys_.stepCount();
  st_.incrementStartStrain = sys_.shearStrain();
}

void StaticDriver::closeIncrement(bool ok, const std::string& failure, bool stateMeasurable) {
  StaticIncrementRecord rec;
  rec.tau = tau();
  rec.steps = sys_.stepCount() - st_.incrementStartStep;
  rec.strainStart = st_.incrementStartStrain;
  rec.strainEnd = sys_.shearStrain();
  rec.equilibrated = ok;
  rec.flowed = std::abs(rec.strainEnd - rec.strainStart) > d_.flowStrain;
  rec.failure = failure;
  if (stateMeasurable && std::isfinite(rec.strainEnd)) {
    // Bonds < 1.4 a need a cell the bond search fits; a thinner flowed cell keeps the fractions at 0.
    constexpr double kBond = 1.4;  // bonds < 1.4 a (Appendix C)
    if (NeighborList::fits(sys_.cell(), kBond)) {
      const BondOrder bo = bondOrder(takeSnapshot(sys_), kBond, 0.05, d_.crystalThreshold);
      rec.fccFraction = bo.fccFraction;
      rec.hcpFraction = bo.hcpFraction;
      rec.crystallised = bo.crystallised;  // fcc + hcp fraction above the threshold (one definition: bondOrder)
    }
  }
  st_.log.push_back(rec);
  st_.incrementOpen = false;
  if (ok) {
    last_.tau = rec.tau;
    last_.steps = rec.steps;
    last_.state = measure(sys_);
    ++st_.k;
    if (tau() > d_.maxTau + 1e-12 || (d_.stopAtCrystal && rec.crystallised)) st_.finished = true;
  } else {
    st_.finished = true;
  }
}

StaticDriver::Event StaticDriver::advance(uint64_t maxSteps) {
  if (st_.finished) return Event::Finished;
  const uint64_t every = std::max<uint64_t>(1, d_.checkEvery);
  const uint64_t end = sys_.stepCount() + maxSteps;
  try {
    // Equilibrium is tested on a fixed grid (every `checkEvery` steps from the start of the
    // increment, and at the budget), never twice at one step: the trajectory is then the
    // same whatever the lengths of the advance() calls, and after a resume.
    if (!st_.incrementOpen) {
      openIncrement();
      if (const Event ev = test(); ev != Event::Running) return ev;
    }
    while (sys_.stepCount() < end) {
      const uint64_t used = stepsInIncrement();
      sys_.step(std::min({every - used % every, d_.maxStepsPerIncrement - used, end - sys_.stepCount()}));
      const uint64_t now = stepsInIncrement();
      if (now % every == 0 || now >= d_.maxStepsPerIncrement)
        if (const Event ev = test(); ev != Event::Running) return ev;
    }
    return Event::Running;
  } catch (const std::invalid_argument& e) {
    // Above τ_max the sample flows; with all three edges stress-controlled the cell can
    // then change shape until an edge is too short for the neighbour search. That is a
    // failure to equilibrate at this τ, reported as such.
    closeIncrement(false, std::string("the cell deformed too far for the neighbour search: ") + e.what(), false);
    return Event::Finished;
  }
}

StaticDriver::Event StaticDriver::test() {
  status_ = checkEquilibrium(sys_, d_.criteria);
  if (status_.ok) {
    closeIncrement(true, "");
    return st_.finished ? Event::Finished : Event::IncrementDone;
  }
  if (stepsInIncrement() >= d_.maxStepsPerIncrement) {
    closeIncrement(false, "not equilibrated within " + std::to_string(d_.maxStepsPerIncrement) + " steps");
    return Event::Finished;
  }
  if (d_.maxStrainPerIncrement > 0 && std::abs(strainInIncrement()) > d_.maxStrainPerIncrement) {
    char why[96];
    std::snprintf(why, sizeof why, "strain grew by more than %g (the opt-in strain cap)", d_.maxStrainPerIncrement);
    closeIncrement(false, why);
    return Event::Finished;
  }
  if (!std::isfinite(sys_.shearStrain()) || !std::isfinite(status_.maxForce)) {
    closeIncrement(false, "the state became non-finite", false);
    return Event::Finished;
  }
  return Event::Running;
}

StaticSummary summarizeStatic(const std::vector<StaticIncrementRecord>& log, double pressure, bool stopAtCrystal) {
  StaticSummary s;
  bool flowSeen = false, crystalSeen = false, crystalHeld = false;
  for (const auto& r : log) {
    if (!r.equilibrated || r.flowed) flowSeen = true;
    if (r.crystallised) crystalSeen = true;
    if (!r.equilibrated) break;
    if (r.crystallised) crystalHeld = true;
    ++s.equilibrated;
    s.tauMax = r.tau;
    if (!flowSeen) s.muFirstFlow = r.tau;
    if (!crystalSeen) s.muStat = r.tau;
  }
  s.crystallised = crystalSeen;
  s.stoppedAtCrystal = stopAtCrystal && crystalHeld;
  if (crystalHeld && !s.stoppedAtCrystal) s.muStatCrystal = s.tauMax;
  s.muStat /= pressure;
  s.muFirstFlow /= pressure;
  s.muStatCrystal /= pressure;
  return s;
}

StaticSummary StaticDriver::summary() const { return summarizeStatic(st_.log, d_.pressure, d_.stopAtCrystal); }

StaticRunResult runProcedureS(System& sys, const StaticDef& d, const DriverCallbacks& cb,
                           const std::function<void(const StaticIncrement&, const System&)>& onIncrement) {
  StaticDriver drv(sys, d);
  StaticRunResult r;
  const uint64_t start = sys.stepCount();
  const uint64_t chunk = std::max<uint64_t>(1, std::max(cb.progressEvery, d.checkEvery));
  while (true) {
    const StaticDriver::Event ev = drv.advance(chunk);
    if (ev != StaticDriver::Event::Running && !drv.state().log.empty() && drv.state().log.back().equilibrated) {
      r.increments.push_back(drv.lastIncrement());
      if (onIncrement) onIncrement(drv.lastIncrement(), sys);
    }
    if (ev == StaticDriver::Event::Finished) break;
    if (cb.progress && !cb.progress(sys)) { r.interrupted = true; break; }
  }
  r.lastStatus = drv.lastStatus();
  r.summary = drv.summary();
  r.tauMax = r.summary.tauMax;
  r.log = drv.state().log;
  r.steps = sys.stepCount() - start;
  return r;
}

}  // namespace bp
