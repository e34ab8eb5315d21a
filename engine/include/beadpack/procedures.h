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
/// Procedure O: compress until equilibrium or the budget is spent.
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
/// Procedure D from the System's current state up to d.targetStrain (resumable: it
/// continues from whatever strain the System has; samples fall on multiples of the
/// interval counted from step 0, snapshots on multiples of snapshotEveryStrain).
ShearResult runProcedureD(System& sys, const ShearDef& d, const DriverCallbacks& cb = {});

/// Estimated steps to shear by `strain` at inertial number I: strain / (I Δt).
uint64_t estimateShearSteps(double timeStep, double inertia, double strain);

// ---------------------------------------------------------------------------------------
// Procedure S
// ---------------------------------------------------------------------------------------

struct StaticDef {
  double pressure = 1.0;     ///< P imposed on σ11, σ22, σ33 [P]
  double tauStep = 0.005;    ///< δτ [P] (paper: 0.005 P)
  /// Budget per τ increment [steps]. The paper used 5e7; the default 4e6 keeps an N = 500
  /// run within minutes here (a larger budget can only raise τ_max).
  uint64_t maxStepsPerIncrement = 4000000;
  uint64_t checkEvery = 200;  ///< equilibrium test interval [steps]
  double maxTau = 2.0;        ///< stop raising τ beyond this [P] (safety)
  /// An increment whose strain grows by more than this has flowed, not found a static
  /// equilibrium: it counts as a failure. (Not in the paper's criteria: with a large budget
  /// a small sample above τ_max can flow, crystallise (Appendix C) and come to rest.)
  double maxStrainPerIncrement = 0.5;
  EquilibriumCriteria criteria;
};

/// One equilibrated increment of procedure S.
struct StaticIncrement {
  double tau = 0;        ///< imposed τ = -σ12 [P]
  uint64_t steps = 0;    ///< steps this increment took to equilibrate
  Sample state;          ///< measured at equilibrium (Φ, z, p_n, fabric, strain, ...)
};

struct StaticResult {
  double tauMax = 0;     ///< the largest τ with an equilibrium [P]; μ_stat = τ_max / P
  bool interrupted = false;
  uint64_t steps = 0;
  std::vector<StaticIncrement> increments;  ///< equilibrated ones, τ ascending (τ = 0 first)
  EquilibriumStatus lastStatus;             ///< of the increment that failed (or was stopped)
  std::string flowReason;                   ///< set if the failed increment ended because the cell deformed too far
};

/// All three diagonal stresses at P, σ12 = -τ through Eq. A6.
ControlDef shearStressControl(double tau, double pressure);
/// Procedure S: τ = 0, δτ, 2δτ, ... each equilibrated in turn; stops at the first τ that
/// does not equilibrate within the budget. `onIncrement` is called after each success.
StaticResult runProcedureS(System& sys, const StaticDef& d, const DriverCallbacks& cb = {},
                           const std::function<void(const StaticIncrement&, const System&)>& onIncrement = {});

}  // namespace bp
