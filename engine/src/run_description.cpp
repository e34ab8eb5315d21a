#include "beadpack/run_description.h"

#include <cmath>
#include <cstdio>

namespace bp {

namespace {
std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}
}  // namespace

std::string RunDescription::validate() const {
  // Each check names the parameter by its schema key (forEachStoredField).
  auto positive = [](const char* key, double v) {
    return std::isfinite(v) && v > 0 ? std::string() : "parameter " + std::string(key) + " = " + fmt(v) + " (must be finite and > 0)";
  };
  auto nonNegative = [](const char* key, double v) {
    return std::isfinite(v) && v >= 0 ? std::string() : "parameter " + std::string(key) + " = " + fmt(v) + " (must be finite and >= 0)";
  };
  for (const std::string& why :
       {positive("kappa", material.kappa), nonNegative("zeta", material.zeta),
        positive("time_step_factor", cell.timeStepFactor), positive("cell_mass_factor", cell.cellMassFactor),
        positive("skin", cell.skin), positive("pressure", control.pressure), nonNegative("phi0", cell.phi0),
        nonNegative("inertia", control.inertia), nonNegative("target_strain", control.targetStrain),
        nonNegative("tau_step", control.tauStep), nonNegative("snapshot_every_strain", output.snapshotEveryStrain),
        nonNegative("strain_step", control.strainStep), nonNegative("force_tolerance", control.forceTolerance),
        nonNegative("stress_tolerance", control.stressTolerance), nonNegative("move_threshold", control.moveThreshold)})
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

MaterialDef materialDef(const RunDescription::Material& m) {
  MaterialDef d;
  d.stiffnessNumber = m.kappa;
  d.viscousDamping = m.zeta;
  d.dampingForm = m.damping == "tangent" ? DampingForm::Tangent : DampingForm::Secant;
  d.clampTensile = m.clampTensile;
  return d;
}

SystemDef systemDef(const RunDescription& r) {
  SystemDef d;
  d.material = materialDef(r.material);
  d.timeStepFactor = r.cell.timeStepFactor;
  d.cellMassFactor = r.cell.cellMassFactor;
  d.skin = r.cell.skin;
  d.threads = r.threads;
  return d;
}

AssembleDef assembleDef(const RunDescription& r) {
  AssembleDef a;
  a.n = r.cell.n;
  a.phi0 = r.cell.phi0;
  a.seed = r.cell.seed;
  a.pressure = r.control.pressure;
  a.maxSteps = r.control.stepBudget;
  return a;
}

ShearDef shearDef(const RunDescription& r) {
  ShearDef d;
  d.inertia = r.control.inertia;
  d.sigma22 = r.control.pressure;
  d.targetStrain = r.control.targetStrain;
  d.sampleEvery = r.output.sampleEvery;
  d.snapshotEveryStrain = r.output.snapshotEveryStrain;
  return d;
}

QuasistaticDef quasistaticDef(const RunDescription& r) {
  QuasistaticDef d;
  d.sigma22 = r.control.pressure;
  d.strainStep = r.control.strainStep;
  d.targetStrain = r.control.targetStrain;
  d.maxIterations = r.control.stepBudget;
  d.criteria.force = r.control.forceTolerance;
  d.criteria.stress = r.control.stressTolerance;
  d.moveThreshold = r.control.moveThreshold;
  return d;
}

}  // namespace bp
