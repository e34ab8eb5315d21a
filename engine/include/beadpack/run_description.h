// The run description: one struct for everything that defines a run of the paper's
// procedures (§II B) — the beads' material, the sample and its cell, the control of the
// procedure, the output cadence — with one default per quantity and one validation.
//
// It is the parameter set of every front end (docs/ARCHITECTURE.md, "The run description"):
//   - the run file stores it as the attributes of /parameters (io/run_file.h, through
//     forEachStoredField below: the schema keys and their order are stated once, here);
//   - the CLI declares its option groups on it (app/cli.h: cli::addMaterial, addCell,
//     addOutput), so a flag, its range and its default are written once for all commands;
//   - presets and GUI settings files fill it (app/presets.h);
//   - the engine definitions are made from it (materialDef, systemDef, assembleDef,
//     shearDef, staticDef, quasistaticDef below).
// Where a default is the engine's, it is taken from the engine definition (MaterialDef,
// SystemDef, AssembleDef, StaticDef, QuasistaticDef), so that it is stated once.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

#include "beadpack/contact.h"
#include "beadpack/procedures.h"
#include "beadpack/quasistatic.h"
#include "beadpack/system.h"

namespace bp {

struct RunDescription {
  /// The beads' normal contact law (§II A, Eqs. 1–3).
  struct Material {
    double kappa = MaterialDef{}.stiffnessNumber;  ///< stiffness number κ = (Ẽ/P)^{2/3}
    double zeta = MaterialDef{}.viscousDamping;    ///< viscous damping ζ (fraction of critical)
    std::string damping = "secant";                ///< stiffness in Eq. 3: "secant" or "tangent"
    bool clampTensile = MaterialDef{}.clampTensile;  ///< F_N = max(0, F_e + F_v)
  };
  /// The sample and its cell: procedure O's initial gas and the integration numerics
  /// (Eq. 4's time step, the cell's mass of Eq. A5, the Verlet skin).
  struct Cell {
    uint32_t n = AssembleDef{}.n;                          ///< number of beads N
    uint64_t seed = AssembleDef{}.seed;                    ///< random seed of the initial gas
    double phi0 = AssembleDef{}.phi0;                      ///< packing fraction of the initial gas
    double timeStepFactor = SystemDef{}.timeStepFactor;    ///< δ of Eq. 4
    double cellMassFactor = SystemDef{}.cellMassFactor;    ///< M / (N m)
    double skin = SystemDef{}.skin;                        ///< Verlet skin [a]
  };
  /// The procedure and what it imposes.
  struct Control {
    std::string procedure = "O";  ///< "O" (prepare), "D" (shear), "S" (static), "Q" (quasistatic), "imported"
    double pressure = AssembleDef{}.pressure;  ///< P: imposed σ_αα (O, S) or σ22 (D, Q) [P]
    double inertia = 0;           ///< I = γ̇ (procedure D); 0: none
    double targetStrain = 0;      ///< total strain to reach (D, Q); 0: not set
    double tauStep = StaticDef{}.tauStep;  ///< δτ (procedure S) [P]
    /// The step budget of the procedure: O, all of its equilibration (defaultStepBudget("O"));
    /// S, each τ increment; Q, FIRE iterations per strain step. 0: not set.
    uint64_t stepBudget = 0;
    double strainStep = 0;        ///< Δγ per step (procedure Q); 0: not set
    double forceTolerance = EquilibriumCriteria{}.force;    ///< equilibrium net force [P a²] (Q)
    double stressTolerance = EquilibriumCriteria{}.stress;  ///< equilibrium relative σ22 error (Q)
    double moveThreshold = QuasistaticDef{}.moveThreshold;  ///< non-affine displacement that counts a bead as moved [a] (Q)
  };
  /// What the run records and how often.
  struct Output {
    uint64_t sampleEvery = 0;        ///< time-series row every k steps (0: every strain 0.002, D)
    double snapshotEveryStrain = 0;  ///< strain between snapshots (0: start and end only)
    /// Wall-clock seconds between checkpoints. Not stored in the run file: it changes no
    /// result (a checkpoint restores bit-identically, docs/ARCHITECTURE.md "Determinism").
    double checkpointSeconds = 120;
  };

  Material material;
  Cell cell;
  Control control;
  Output output;
  int threads = 1;      ///< OpenMP threads (results are bit-identical per count)
  std::string source;   ///< the file this run started from ("" for O)
  std::string version;  ///< beadpack version that wrote the file

  /// "" when every stored number is inside its range (parameterRange below; 0 also for the
  /// fields where it means "not set") and the damping is secant or tangent, else one line
  /// naming the first bad parameter by its schema key: "parameter kappa = -1 is outside the
  /// meaningful range of a stiffness number κ, [1, 1e+08]".
  std::string validate() const;
};

/// The meaningful range of one stored parameter, by its schema key (forEachStoredField): the
/// one check that RunDescription::validate, the CLI's flags (app/cli.h), presets
/// (app/presets.h) and the GUI's settings (docs/gui.md) apply to it. A front end may narrow
/// it with a limit of its own (the GUI's 4000 beads), never widen it.
struct ParameterRange {
  const char* key;    ///< schema key ("kappa")
  const char* group;  ///< the part of RunDescription that holds it: "material", "cell", "control", "output", "run"
  const char* what;   ///< what it is, for messages ("stiffness number κ")
  double lo, hi;
  bool lowOpen = false, highOpen = false;  ///< lo (hi) itself excluded
  bool whole = false;      ///< a whole number (N, seed, step counts)
  bool zeroUnset = false;  ///< 0 stands for "not set" (I, target strain, step budget, Δγ)
};
/// The range of the numeric stored parameter `key`; nullptr for a key without one (procedure,
/// damping, clamp_tensile, source, version) or an unknown key.
const ParameterRange* parameterRange(std::string_view key);
/// Every numeric stored parameter's range, in forEachStoredField's order (count in *n).
const ParameterRange* parameterRanges(size_t* n);
/// The range as text: "[1, 1e+08]", "(0, 0.01]".
std::string rangeText(const ParameterRange& r);
/// True when v is finite and inside r (a zeroUnset parameter's 0 is not: callers that store
/// "not set" test for it first).
bool inRange(const ParameterRange& r, double v);
/// The numeric stored parameter `key` of d, as a double; NaN for a key without a range.
double parameterValue(const RunDescription& d, std::string_view key);
/// Sets the numeric stored parameter `key` of d to v (converted to the field's type, unchecked:
/// checkParameter first); false for a key without a range.
bool setParameterValue(RunDescription& d, std::string_view key, double v);
/// "" when v is a valid value of parameter `key`, else "kappa = -1 is outside the meaningful
/// range of a stiffness number κ, [1, 1e+08]" (a whole-number parameter also refuses 2.5).
std::string checkParameter(std::string_view key, double v);

/// The step budget of a procedure when none is given: O, AssembleDef::maxSteps; S,
/// StaticDef::maxStepsPerIncrement; Q, QuasistaticDef::maxIterations; else 0.
uint64_t defaultStepBudget(const std::string& procedure);

/// Calls v(key, field, sinceQ) for every field the run file stores, in the order of its
/// /parameters attributes; key is the schema name (snake_case), sinceQ marks the fields
/// added with procedure Q (absent from older files, which then read with the default).
/// `D` is RunDescription or const RunDescription. Output::checkpointSeconds is not stored.
template <class D, class V>
void forEachStoredField(D& d, V&& v) {
  v("procedure", d.control.procedure, false);
  v("n", d.cell.n, false);
  v("kappa", d.material.kappa, false);
  v("zeta", d.material.zeta, false);
  v("damping", d.material.damping, false);
  v("clamp_tensile", d.material.clampTensile, false);
  v("time_step_factor", d.cell.timeStepFactor, false);
  v("cell_mass_factor", d.cell.cellMassFactor, false);
  v("skin", d.cell.skin, false);
  v("seed", d.cell.seed, false);
  v("phi0", d.cell.phi0, false);
  v("pressure", d.control.pressure, false);
  v("inertia", d.control.inertia, false);
  v("target_strain", d.control.targetStrain, false);
  v("tau_step", d.control.tauStep, false);
  v("max_steps_per_increment", d.control.stepBudget, false);  // the key predates its use by O and Q
  v("sample_every", d.output.sampleEvery, false);
  v("snapshot_every_strain", d.output.snapshotEveryStrain, false);
  v("threads", d.threads, false);
  v("source", d.source, false);
  v("version", d.version, false);
  v("strain_step", d.control.strainStep, true);
  v("force_tolerance", d.control.forceTolerance, true);
  v("stress_tolerance", d.control.stressTolerance, true);
  v("move_threshold", d.control.moveThreshold, true);
}

/// Calls v(key, field) for every numeric stored field (those with a ParameterRange; not the
/// strings and the bool), in forEachStoredField's order.
template <class D, class V>
void forEachNumericField(D& d, V&& v) {
  forEachStoredField(d, [&](const char* key, auto& value, bool) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) v(key, value);
  });
}

/// The contact law's definition (Eqs. 1–3) of a material.
MaterialDef materialDef(const RunDescription::Material& m);
/// The engine definition of the run (material, δ, M, skin, threads).
SystemDef systemDef(const RunDescription& d);
/// Procedure O's definition: the gas (N, Φ0, seed), P and the step budget.
AssembleDef assembleDef(const RunDescription& d);
/// Procedure D's definition: I, σ22 = P, the target strain and the output cadence.
ShearDef shearDef(const RunDescription& d);
/// Procedure S's definition: P, δτ and the budget per increment (its StaticDef default when
/// the description's is 0); the opt-in rules keep StaticDef's defaults.
StaticDef staticDef(const RunDescription& d);
/// Procedure Q's definition: Σ22 = P, Δγ, the target strain, the FIRE budget, the tolerances.
QuasistaticDef quasistaticDef(const RunDescription& d);

}  // namespace bp
