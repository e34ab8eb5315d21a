#include "beadpack/run_description.h"

#include <cmath>
#include <cstdio>
#include <type_traits>

namespace bp {

namespace {
// The meaningful range of every numeric stored parameter, in forEachStoredField's order: the
// one table of valid values (docs/cli.md "Ranges"). A range keeps every value the engine runs
// without overflow, a hang or NaN, and every value a run of the paper needs.
constexpr double kMaxStepBudget = 1125899906842624.0;  // 2^50 steps: no step counter overflows
constexpr double kMaxSeed = 9007199254740992.0;        // 2^53: every seed is exact in a double (JSON)
constexpr ParameterRange kRanges[] = {
    {"n", "cell", "number of beads N", 2, 1e7, false, false, true},
    {"kappa", "material", "stiffness number κ", 1, 1e8},
    {"zeta", "material", "viscous damping ζ", 0, 10},
    {"time_step_factor", "cell", "time-step factor δ (Eq. 4)", 1e-4, 0.2},
    {"cell_mass_factor", "cell", "cell mass M / (N m)", 1e-3, 1e3},
    {"skin", "cell", "Verlet skin [a]", 0.01, 1},
    {"seed", "cell", "random seed", 0, kMaxSeed, false, false, true},
    {"phi0", "cell", "packing fraction Φ0 of the initial gas", 1e-3, 0.4},
    {"pressure", "control", "pressure [P]", 1e-3, 1e3},
    {"inertia", "control", "inertial number I", 1e-6, 1, false, false, false, true},
    {"target_strain", "control", "total shear strain", 1e-6, 1e4, false, false, false, true},
    {"tau_step", "control", "stress increment δτ [P]", 1e-6, 1, false, true},
    {"max_steps_per_increment", "control", "step budget", 1, kMaxStepBudget, false, false, true, true},
    {"sample_every", "output", "number of steps between time-series rows", 0, 1e12, false, false, true},
    {"snapshot_every_strain", "output", "strain between snapshots", 0, 1e4},
    {"threads", "run", "number of OpenMP threads", 1, 256, false, false, true},
    {"strain_step", "control", "strain step Δγ", 0, 0.01, true, false, false, true},
    {"force_tolerance", "control", "equilibrium force tolerance [P a²]", 0, 1, true},
    {"stress_tolerance", "control", "equilibrium stress tolerance (relative)", 0, 1, true},
    {"move_threshold", "control", "moved-bead threshold [a]", 1e-8, 10},
};

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}
}  // namespace

const ParameterRange* parameterRanges(size_t* n) {
  *n = sizeof kRanges / sizeof kRanges[0];
  return kRanges;
}

const ParameterRange* parameterRange(std::string_view key) {
  for (const ParameterRange& r : kRanges)
    if (key == r.key) return &r;
  return nullptr;
}

std::string rangeText(const ParameterRange& r) {
  return std::string(r.lowOpen ? "(" : "[") + fmt(r.lo) + ", " + fmt(r.hi) + (r.highOpen ? ")" : "]");
}

bool inRange(const ParameterRange& r, double v) {
  return std::isfinite(v) && (r.lowOpen ? v > r.lo : v >= r.lo) && (r.highOpen ? v < r.hi : v <= r.hi);
}

std::string checkParameter(std::string_view key, double v) {
  const ParameterRange* r = parameterRange(key);
  if (!r) return std::string(key) + ": not a numeric parameter";
  if (!inRange(*r, v))
    return std::string(key) + " = " + fmt(v) + " is outside the meaningful range of a " + r->what + ", " + rangeText(*r);
  if (r->whole && v != std::floor(v)) return std::string(key) + " = " + fmt(v) + " must be a whole number";
  return "";
}

double parameterValue(const RunDescription& d, std::string_view key) {
  double out = std::nan("");
  forEachNumericField(d, [&](const char* k, const auto& value) {
    if (key == k) out = double(value);
  });
  return out;
}

bool setParameterValue(RunDescription& d, std::string_view key, double v) {
  bool set = false;
  forEachNumericField(d, [&](const char* k, auto& value) {
    if (key == k) value = std::decay_t<decltype(value)>(v), set = true;
  });
  return set;
}

std::string RunDescription::validate() const {
  // Every numeric field against its range, in the schema's order; 0 passes where it means "not set".
  std::string why;
  forEachNumericField(*this, [&](const char* key, const auto& value) {
    const ParameterRange* r = parameterRange(key);
    if (!why.empty() || !r || (r->zeroUnset && value == 0)) return;
    if (std::string w = checkParameter(key, double(value)); !w.empty()) why = "parameter " + w;
  });
  if (!why.empty()) return why;
  if (material.damping != "secant" && material.damping != "tangent")
    return "parameter damping = '" + material.damping + "' (must be secant or tangent)";
  return "";
}

uint64_t defaultStepBudget(const std::string& procedure) {
  if (procedure == "O") return AssembleDef{}.maxSteps;
  if (procedure == "S") return StaticDef{}.maxStepsPerIncrement;
  if (procedure == "Q") return QuasistaticDef{}.maxIterations;
  return 0;
}

// The engine's Def of each layer, from the description. Designated initializers: a field not
// named keeps the Def's own default.
MaterialDef materialDef(const RunDescription::Material& m) {
  return {.stiffnessNumber = m.kappa, .viscousDamping = m.zeta,
          .dampingForm = m.damping == "tangent" ? DampingForm::Tangent : DampingForm::Secant,
          .clampTensile = m.clampTensile};
}

SystemDef systemDef(const RunDescription& r) {
  return {.material = materialDef(r.material), .timeStepFactor = r.cell.timeStepFactor,
          .cellMassFactor = r.cell.cellMassFactor, .skin = r.cell.skin, .threads = r.threads};
}

AssembleDef assembleDef(const RunDescription& r) {
  return {.n = r.cell.n, .phi0 = r.cell.phi0, .seed = r.cell.seed, .pressure = r.control.pressure,
          .maxSteps = r.control.stepBudget, .criteria = {}};
}

ShearDef shearDef(const RunDescription& r) {
  return {.inertia = r.control.inertia, .sigma22 = r.control.pressure, .targetStrain = r.control.targetStrain,
          .sampleEvery = r.output.sampleEvery, .snapshotEveryStrain = r.output.snapshotEveryStrain};
}

StaticDef staticDef(const RunDescription& r) {
  const uint64_t budget = r.control.stepBudget > 0 ? r.control.stepBudget : StaticDef{}.maxStepsPerIncrement;
  return {.pressure = r.control.pressure, .tauStep = r.control.tauStep, .maxStepsPerIncrement = budget,
          .criteria = {}};
}

QuasistaticDef quasistaticDef(const RunDescription& r) {
  const RunDescription::Control& c = r.control;
  return {.sigma22 = c.pressure, .strainStep = c.strainStep, .targetStrain = c.targetStrain,
          .maxIterations = c.stepBudget, .criteria = {.force = c.forceTolerance, .stress = c.stressTolerance},
          .fire = {}, .moveThreshold = c.moveThreshold};
}

}  // namespace bp
