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

AssembleDriver::AssembleDriver(System& sys, AssembleDef a) : sys_(sys), a_(std::move(a)) {
  sys_.setControl(isotropicControl(a_.pressure));
  start_ = sys_.stepCount();
}

uint64_t AssembleDriver::steps() const { return sys_.stepCount() - start_; }

double AssembleDriver::progress() const {
  return a_.maxSteps > 0 ? std::min(1.0, double(steps()) / double(a_.maxSteps)) : 1.0;
}

bool AssembleDriver::advance(uint64_t maxSteps) {
  const uint64_t every = std::max<uint64_t>(1, a_.checkEvery);
  const uint64_t end = sys_.stepCount() + maxSteps;
  while (!done_) {
    const uint64_t s = steps();
    if (s == nextTest_) {
      status_ = checkEquilibrium(sys_, a_.criteria);
      if (status_.ok) equilibrated_ = done_ = true;
      else if (s >= a_.maxSteps) done_ = true;
      else nextTest_ = std::min(s + every, a_.maxSteps);
      if (done_) break;
    }
    if (sys_.stepCount() >= end) break;
    sys_.step(std::min(nextTest_ - s, end - sys_.stepCount()));
  }
  return done_;
}

AssembleResult AssembleDriver::result() const {
  AssembleResult r;
  r.equilibrated = equilibrated_;
  r.steps = steps();
  r.status = status_;
  return r;
}

AssembleResult runProcedureO(System& sys, const AssembleDef& a, const DriverCallbacks& cb) {
  AssembleDriver drv(sys, a);
  // Test, report, step to the next test: the order of the loop this driver replaced, so that
  // a progress callback sees the same states (and can stop before the first step).
  drv.advance(0);
  bool interrupted = false;
  while (!drv.done()) {
    if (cb.progress && !cb.progress(sys)) { interrupted = true; break; }
    drv.advance(std::max<uint64_t>(1, a.checkEvery));
  }
  AssembleResult r = drv.result();
  r.interrupted = interrupted;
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

ShearDriver::ShearDriver(System& sys, ShearDef d) : sys_(sys), d_(std::move(d)) {
  if (!(d_.inertia > 0) || !std::isfinite(d_.inertia)) throw std::invalid_argument("inertial number must be > 0");
  const ControlDef want = shearRateControl(d_.inertia, d_.sigma22);
  const ControlDef& have = sys_.control();
  // A resumed run already has this control (and its Δt): do not touch it, so that the
  // continuation stays bit-identical.
  if (have.shear != ShearControl::Rate || have.shearRate != want.shearRate ||
      have.stressControlled != want.stressControlled || have.targetStress[1] != want.targetStress[1])
    sys_.setControl(want);
  every_ = sampleInterval(sys_, d_);
  startStrain_ = sys_.shearStrain();
  if (d_.snapshotEveryStrain > 0)
    nextSnap_ = (std::floor(startStrain_ / d_.snapshotEveryStrain + 1e-9) + 1) * d_.snapshotEveryStrain;
}

bool ShearDriver::done() const { return !(sys_.shearStrain() < d_.targetStrain); }

double ShearDriver::progress() const {
  const double span = d_.targetStrain - startStrain_;
  if (!(span > 0)) return 1.0;
  return std::clamp((sys_.shearStrain() - startStrain_) / span, 0.0, 1.0);
}

bool ShearDriver::advance(uint64_t maxSteps, const DriverCallbacks& cb) {
  // One step at a time: the target strain and the snapshot strains are crossed at a step.
  for (uint64_t k = 0; k < maxSteps && !done(); ++k) {
    sys_.step(1);
    if (cb.sample && sys_.stepCount() % every_ == 0) cb.sample(measure(sys_));
    if (sys_.shearStrain() >= nextSnap_) {
      if (cb.snapshot) cb.snapshot(sys_);
      nextSnap_ += d_.snapshotEveryStrain;
    }
  }
  return done();
}

ShearResult runProcedureD(System& sys, const ShearDef& d, const DriverCallbacks& cb) {
  ShearDriver drv(sys, d);
  const uint64_t progressEvery = std::max<uint64_t>(1, cb.progressEvery);
  ShearResult r;
  const uint64_t start = sys.stepCount();
  while (!drv.done()) {
    // Up to the next multiple of progressEvery (counted from step 0), then report.
    drv.advance(progressEvery - sys.stepCount() % progressEvery, cb);
    if (sys.stepCount() % progressEvery == 0 && cb.progress && !cb.progress(sys)) { r.interrupted = true; break; }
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
