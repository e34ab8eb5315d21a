// The paper's procedures (§II B, Table I, Table X): O (assemble an isotropic packing),
// D (shear at constant inertial number) and S (stepwise imposed shear stress), as drivers
// over a System with callbacks, so that the CLI (files, checkpoints), the GUI (live view)
// and tests run the same code.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "beadpack/measure.h"
#include "beadpack/reference/paper.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"

namespace bp {

/// Equilibrium tolerances of procedure O (paper §II B 1), in reduced units.
struct EquilibriumCriteria {
  double force = 1e-4;    ///< every bead's net force < force · P a²
  double stress = 1e-4;   ///< every controlled stress within relative `stress` of its target
  double kinetic = 1e-8;  ///< kinetic energy per bead (beads + cell) < kinetic · P a³
};

struct EquilibriumStatus {
  bool ok = false;
  double maxForce = 0;        ///< max_i |F_i| [P a²]
  double stressError = 0;     ///< max relative error of the controlled stresses (and of τ under S)
  double kineticPerBead = 0;  ///< (bead + cell kinetic energy) / N [P a³]
};

/// Evaluates the System at its current state and checks the criteria against its control.
EquilibriumStatus checkEquilibrium(System& sys, const EquilibriumCriteria& crit);

/// What a driver reports while it runs; return false from `progress` to stop early
/// (e.g. on SIGINT): the driver then returns with `interrupted = true`.
struct DriverCallbacks {
  std::function<bool(const System&)> progress;        ///< called every `progressEvery` steps
  std::function<void(const Sample&)> sample;          ///< a time-series row (D)
  std::function<void(const System&)> snapshot;        ///< a snapshot is due (D)
  uint64_t progressEvery = 1000;
};

// ---------------------------------------------------------------------------------------
// Procedure O
// ---------------------------------------------------------------------------------------

struct AssembleDef {
  uint32_t n = 1372;          ///< beads
  double phi0 = 0.3;          ///< packing fraction of the initial random gas
  uint64_t seed = 1;          ///< RNG seed of the gas
  double pressure = 1.0;      ///< P imposed on σ11, σ22, σ33 [P]
  uint64_t maxSteps = 20000000;  ///< step budget before giving up
  uint64_t checkEvery = 200;  ///< equilibrium test interval [steps]
  EquilibriumCriteria criteria;
};

struct AssembleResult {
  bool equilibrated = false;
  bool interrupted = false;
  uint64_t steps = 0;
  EquilibriumStatus status;
};

/// The random gas of procedure O and the System built on it (not yet stepped).
System makeGasSystem(const SystemDef& def, const AssembleDef& a);
/// All three edges controlled to P, γ̇ = 0.
ControlDef isotropicControl(double pressure);

/// Procedure O as a steppable driver: compress under P on all three edges, testing
/// equilibrium every `checkEvery` steps from the driver's start (and once more when the budget
/// is spent), until equilibrium or the budget. The tests fall on that grid whatever the lengths
/// of the advance() calls, so a caller that draws or polls between calls (the GUI) follows the
/// same trajectory as one call to the end.
class AssembleDriver {
 public:
  /// Sets the isotropic control on `sys`; the first advance() tests the starting state.
  AssembleDriver(System& sys, AssembleDef a);
  /// Tests equilibrium if a test is due at the current step, then steps up to `maxSteps`
  /// (advance(0) only runs a due test). Returns done().
  bool advance(uint64_t maxSteps);
  bool done() const { return done_; }
  bool equilibrated() const { return equilibrated_; }
  uint64_t steps() const;                 ///< steps since the driver started
  /// Fraction of the step budget spent, in [0, 1] (O has no better measure of how far it is).
  double progress() const;
  const EquilibriumStatus& status() const { return status_; }  ///< of the last test
  const AssembleDef& def() const { return a_; }
  AssembleResult result() const;          ///< equilibrated, steps and the last test (interrupted false)

 private:
  System& sys_;
  AssembleDef a_;
  uint64_t start_ = 0, nextTest_ = 0;
  bool done_ = false, equilibrated_ = false;
  EquilibriumStatus status_;
};

/// Procedure O to the end in one call: the driver, with cb.progress after every test.
AssembleResult runProcedureO(System& sys, const AssembleDef& a, const DriverCallbacks& cb = {});

// ---------------------------------------------------------------------------------------
// Procedure D
// ---------------------------------------------------------------------------------------

struct ShearDef {
  double inertia = 0.01;          ///< I = γ̇ √(m/(aP)); γ̇ = I in reduced units
  double sigma22 = 1.0;           ///< Σ22 imposed on L2 [P]
  double targetStrain = 1.0;      ///< accumulated strain at which to stop
  uint64_t sampleEvery = 0;       ///< steps between samples; 0: every Δγ = 0.002
  double snapshotEveryStrain = 0; ///< strain between snapshots; 0: none during the run
};

struct ShearResult {
  bool interrupted = false;
  uint64_t steps = 0;
};

/// L1, L3 fixed, L2 under σ22 = Σ22, constant γ̇ (Table I).
ControlDef shearRateControl(double inertia, double sigma22);
/// Steps between samples for a ShearDef on a System (resolves sampleEvery = 0).
uint64_t sampleInterval(const System& sys, const ShearDef& d);
/// Procedure D as a steppable driver, from the System's current state up to d.targetStrain
/// (resumable: it continues from whatever strain the System has; samples fall on multiples of
/// the sample interval counted from step 0, snapshots on multiples of snapshotEveryStrain,
/// whatever the lengths of the advance() calls).
class ShearDriver {
 public:
  /// Sets the D control on `sys` unless it already has it (a resumed run keeps its Δt and
  /// stays bit-identical). Throws std::invalid_argument for I ≤ 0 or non-finite.
  ShearDriver(System& sys, ShearDef d);
  /// Steps up to `maxSteps` or to the target strain, calling cb.sample and cb.snapshot when
  /// they are due (cb.progress is not called: the caller polls between calls). Returns done().
  bool advance(uint64_t maxSteps, const DriverCallbacks& cb = {});
  bool done() const;                      ///< the target strain is reached
  /// Strain covered since the driver started over the strain it set out to cover, in [0, 1].
  double progress() const;
  uint64_t sampleEvery() const { return every_; }
  const ShearDef& def() const { return d_; }

 private:
  System& sys_;
  ShearDef d_;
  uint64_t every_ = 1;
  double startStrain_ = 0, nextSnap_ = 1e300;
};

/// Procedure D to the end in one call: the driver, with cb.progress every cb.progressEvery
/// steps (counted from step 0).
ShearResult runProcedureD(System& sys, const ShearDef& d, const DriverCallbacks& cb = {});

/// Estimated steps to shear by `strain` at inertial number I: strain / (I Δt).
uint64_t estimateShearSteps(double timeStep, double inertia, double strain);

// ---------------------------------------------------------------------------------------
// Procedure S
// ---------------------------------------------------------------------------------------

struct StaticDef {
  double pressure = 1.0;     ///< P imposed on σ11, σ22, σ33 [P]
  double tauStep = 0.005;    ///< δτ [P] (paper: 0.005 P)
  /// Budget per τ increment [steps]: the paper's 5×10⁷ (§II B 3). Nothing else ends an
  /// increment: a sample may flow a long way and re-jam at the same τ, which counts as
  /// equilibrium (the search §III E 1 describes).
  uint64_t maxStepsPerIncrement = reference::kStaticStepBudget;
  uint64_t checkEvery = 200;  ///< equilibrium test interval [steps]
  double maxTau = 2.0;        ///< stop raising τ beyond this [P] (safety)
  /// Opt-in rule the paper does not have: an increment whose strain grows by more than this
  /// counts as a failure at once. 0 (default): no such rule.
  double maxStrainPerIncrement = 0;
  /// An increment whose strain grows by more than this has *flowed* (recorded; the first
  /// flowing increment defines μ_first_flow). Does not end the increment.
  double flowStrain = 0.5;
  /// Appendix C: a sample whose fcc-like plus hcp-like bead fraction exceeds this at the end of an
  /// increment is flagged as crystallised (random packings: ≈ 12 % hcp-like, no fcc-like).
  double crystalThreshold = 0.3;
  /// Opt-in rule the paper does not have: end the run when an increment equilibrates
  /// crystallised. μ_stat of the random packing (the largest τ held before) is already fixed
  /// then; only the crystal's own τ_max, which can take hours to climb to, is not measured.
  bool stopAtCrystal = false;
  EquilibriumCriteria criteria;
};

/// One equilibrated increment of procedure S.
struct StaticIncrement {
  double tau = 0;        ///< imposed τ = -σ12 [P]
  uint64_t steps = 0;    ///< steps this increment took to equilibrate
  Sample state;          ///< measured at equilibrium (Φ, z, p_n, fabric, strain, ...)
};

/// What one τ increment did, equilibrated or not.
struct StaticIncrementRecord {
  double tau = 0;               ///< imposed τ [P]
  uint64_t steps = 0;           ///< steps spent at this τ
  double strainStart = 0, strainEnd = 0;  ///< shear strain at the start and end of the increment
  bool equilibrated = false;    ///< met procedure O's tolerances within the budget
  bool flowed = false;          ///< strain grew by more than StaticDef::flowStrain
  double fccFraction = 0, hcpFraction = 0;  ///< bond order at the end (Appendix C windows)
  bool crystallised = false;    ///< fcc + hcp fraction above StaticDef::crystalThreshold
  std::string failure;          ///< why it did not equilibrate ("" if it did)
};

/// Everything, besides the System's own state, that resumes a procedure-S run exactly.
struct StaticDriverState {
  int k = 0;                          ///< the current increment: τ = k δτ
  bool incrementOpen = false;         ///< the control for increment k is set
  uint64_t incrementStartStep = 0;    ///< System step count when increment k began
  double incrementStartStrain = 0;    ///< shear strain when increment k began
  bool finished = false;              ///< an increment failed, or τ passed maxTau
  std::vector<StaticIncrementRecord> log;  ///< every finished increment, in order
};

/// The numbers a procedure-S run reports (see StaticDriver::summary).
struct StaticSummary {
  double tauMax = 0;          ///< the largest equilibrated τ of the whole run (a stress) [P]
  double muStat = 0;          ///< μ_stat of the random packing: τ_max, or the largest τ held
                              ///< before the sample crystallised, over P [-]
  double muFirstFlow = 0;     ///< the largest τ held before the first increment that flowed (or failed), over P [-]
  bool crystallised = false;  ///< some increment ended crystallised
  double muStatCrystal = 0;   ///< τ_max of the crystal over P when an equilibrated increment was
                              ///< crystallised; 0 when the sample crystallised only in its failing flow,
                              ///< or when the run stopped at the crystal (stoppedAtCrystal) [-]
  bool stoppedAtCrystal = false;  ///< StaticDef::stopAtCrystal ended the run at a crystallised increment
  size_t equilibrated = 0;    ///< equilibrated increments
};

/// All three diagonal stresses at P, σ12 = -τ through Eq. A6.
ControlDef shearStressControl(double tau, double pressure);

/// Procedure S as a steppable driver: τ = 0, δτ, 2δτ, ... each held until equilibrium (O's
/// tolerances) or until the step budget is spent; the first τ that does not equilibrate
/// ends the run. advance() runs a bounded number of steps so that callers can checkpoint,
/// draw or stop between calls; state() with System::state() resumes bit-identically.
class StaticDriver {
 public:
  enum class Event { Running, IncrementDone, Finished };

  /// A fresh run from an equilibrated packing (st = {}) or a resumed one.
  StaticDriver(System& sys, StaticDef d, StaticDriverState st = {});

  /// Steps up to `maxSteps` (in checkEvery chunks, equilibrium tested between them).
  /// Returns IncrementDone when an increment ended in equilibrium (then lastIncrement()
  /// holds it), Finished when the run ended, Running otherwise.
  Event advance(uint64_t maxSteps);
  bool done() const { return st_.finished; }

  double tau() const { return st_.k * d_.tauStep; }
  uint64_t stepsInIncrement() const;
  double strainInIncrement() const;
  const StaticDef& def() const { return d_; }
  const StaticDriverState& state() const { return st_; }
  const EquilibriumStatus& lastStatus() const { return status_; }
  const StaticIncrement& lastIncrement() const { return last_; }
  StaticSummary summary() const;

 private:
  void openIncrement();
  Event test();  ///< the equilibrium test and the stop rules, at a grid step
  /// Logs the open increment. `stateMeasurable` false: the state cannot be measured (a cell
  /// too thin for the neighbour search, a non-finite state); the bond-order fractions stay 0.
  void closeIncrement(bool ok, const std::string& failure, bool stateMeasurable = true);
  System& sys_;
  StaticDef d_;
  StaticDriverState st_;
  EquilibriumStatus status_;
  StaticIncrement last_;
};

/// The summary of a finished increment log (one definition, used by the driver and by
/// readers of run files): τ_max stays a stress, the μ fields are τ / `pressure`. With
/// `stopAtCrystal` (StaticDef::stopAtCrystal) the crystal's τ_max is not measured.
StaticSummary summarizeStatic(const std::vector<StaticIncrementRecord>& log, double pressure = 1.0,
                              bool stopAtCrystal = false);

struct StaticRunResult {
  double tauMax = 0;     ///< the largest τ with an equilibrium [P]; μ_stat = τ_max / P
  bool interrupted = false;
  uint64_t steps = 0;
  std::vector<StaticIncrement> increments;  ///< equilibrated ones, τ ascending (τ = 0 first)
  EquilibriumStatus lastStatus;             ///< of the increment that failed (or was stopped)
  StaticSummary summary;
  std::vector<StaticIncrementRecord> log;
};

/// Procedure S to the end in one call (tests, scripts): the driver in a loop. `onIncrement`
/// is called after each success; cb.progress between checks may stop it.
StaticRunResult runProcedureS(System& sys, const StaticDef& d, const DriverCallbacks& cb = {},
                           const std::function<void(const StaticIncrement&, const System&)>& onIncrement = {});

}  // namespace bp
