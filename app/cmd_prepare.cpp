// beadpack prepare: procedure O — a random gas compressed isotropically under P to
// mechanical equilibrium (a random close packing).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "beadpack/procedures.h"
#include "beadpack/scene.h"
#include "run_common.h"
#include "run_output.h"

namespace bp::app {

namespace {
struct PrepareOptions {
  RunDescription run = packingDescription();
  std::string output;
  bool json = false;
  std::string aspect = "1,1,1";
};

/// The flags of `beadpack prepare`, bound to the fields above.
void declareFlags(CLI::App* sub, PrepareOptions& o) {
  sub->description("Procedure O: assemble an isotropic random close packing under P");
  cli::addMaterial(sub, o.run.material);
  cli::addCell(sub, o.run.cell, cli::kGas | cli::kNumerics);
  cli::addControl(sub, o.run.control, cli::kStepBudget, "O");
  cli::addThreads(sub, o.run.threads);
  cli::addOutput(sub, o.run.output, cli::kCheckpointEvery);
  sub->add_option("--aspect", o.aspect, "relative cell edge lengths A1,A2,A3 (e.g. 1,3,1: tall along x2, the gradient direction)")
      ->capture_default_str();
  sub->add_option("-o,--output", o.output, "output packing file (HDF5)")->required();
  cli::addJson(sub, o.json);
}

// --aspect A1,A2,A3: relative edge lengths of the cell (three numbers in [1e-3, 1e3]).
Vec3 parseAspect(const std::string& text) {
  Vec3 a{};
  size_t pos = 0;
  for (int k = 0; k < 3; ++k) {
    const size_t comma = text.find(',', pos);
    const std::string part = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    char* end = nullptr;
    a[k] = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !(a[k] >= 1e-3 && a[k] <= 1e3))
      throw cli::InputError("--aspect must be three numbers in [0.001, 1000] (A1,A2,A3), got '" + text + "'");
    if ((k < 2) != (comma != std::string::npos))
      throw cli::InputError("--aspect must be three numbers in [0.001, 1000] (A1,A2,A3), got '" + text + "'");
    pos = comma + 1;
  }
  return a;
}

int runPrepare(const PrepareOptions& o) {
  const Vec3 aspect = parseAspect(o.aspect);
  const io::OutputLock lock = guardOutput(o.output);
  installStopHandler();
  io::RunData run;
  run.params = o.run;
  run.params.control.procedure = "O";
  run.params.version = kVersion;
  const RunDescription& p = run.params;
  const AssembleDef a = assembleDef(p);
  SystemDef def = systemDef(p);
  std::unique_ptr<System> sys;
  try {
    // The gas in a cell of the chosen aspect; procedure O then compresses each edge under
    // its own σ_αα = P, so the final aspect is close to, not exactly, the requested one
    // (reported as "L" and "aspect").
    Configuration cfg = randomGas(a.n, a.phi0, a.seed, aspect);
    sys = std::make_unique<System>(def, cfg.cell, cfg.positions);
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
  if (!o.json)
    std::fprintf(stderr, "procedure O: N = %u, kappa = %g, zeta = %g, gas phi0 = %g, dt = %.3g\n", p.cell.n,
                 p.material.kappa, p.material.zeta, p.cell.phi0, sys->timeStep());

  const auto t0 = std::chrono::steady_clock::now();
  cli::Progress bar("assembling", 1.0);
  Checkpointer ckpt(o.output, p.output.checkpointSeconds);
  DriverCallbacks cb;
  // Progress: how far the largest net force has come down (log scale) towards 1e-4.
  double f0 = -1;
  cb.progress = [&](const System& s) {
    const double f = std::max(s.observables().maxNetForce, 1e-12);
    if (f0 < 0 && s.observables().contacts > 0) f0 = std::max(f, 1.0);
    const double frac = f0 > 0 ? std::clamp(std::log(f0 / f) / std::log(f0 / a.criteria.force), 0.0, 0.999) : 0.0;
    char extra[96];
    std::snprintf(extra, sizeof extra, " step %llu  phi %.4f  max force %.1e",
                  (unsigned long long)s.stepCount(), s.packingFraction(), f);
    bar.update(frac, extra);
    if (ckpt.due()) {
      // Progress so far, marked as not (yet) equilibrated.
      run.checkpoint = s.state();
      run.resultsJson = nlohmann::json{{"equilibrated", false}, {"steps", s.stepCount()}}.dump();
      ckpt.write(run);
    }
    return !stopRequested();
  };
  AssembleResult r = runProcedureO(*sys, a, cb);
  bar.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Sample s = measure(*sys);
  run.series = {s};
  run.snapshots = {takeSnapshot(*sys)};
  run.checkpoint = sys->state();
  nlohmann::json j = stateSummary(s);
  j["steps"] = r.steps;
  j["equilibrated"] = r.equilibrated;
  j["interrupted"] = r.interrupted;
  j["wall_seconds"] = wall;
  j["n"] = p.cell.n;
  j["kappa"] = p.material.kappa;
  j["zeta"] = p.material.zeta;
  j["seed"] = p.cell.seed;
  j["max_net_force"] = r.status.maxForce;
  j["stress_error"] = r.status.stressError;
  j["kinetic_per_bead"] = r.status.kineticPerBead;
  j["output"] = o.output;
  const Vec3 L = sys->cell().L;
  j["L"] = {L[0], L[1], L[2]};
  j["aspect"] = {L[0] / L[0], L[1] / L[0], L[2] / L[0]};
  j["aspect_requested"] = {aspect[0] / aspect[0], aspect[1] / aspect[0], aspect[2] / aspect[0]};
  finishRun(run, ckpt, j, o.json, [&] {
    std::printf("%s after %llu steps (%.1f s)\n",
                r.equilibrated ? "Equilibrated" : (r.interrupted ? "INTERRUPTED" : "NOT equilibrated"),
                (unsigned long long)r.steps, wall);
    std::printf("  packing fraction Phi      %.5f\n", s.phi);
    std::printf("  coordination z            %.4f\n", s.z);
    std::printf("  backbone z* = z/(1-p0)    %.4f\n", s.zBackbone);
    std::printf("  rattlers p0               %.4f\n", s.pn[0]);
    std::printf("  p1 p2 p3                  %.4f %.4f %.4f\n", s.pn[1], s.pn[2], s.pn[3]);
    std::printf("  max net force             %.2e  (tolerance %.0e)\n", r.status.maxForce, a.criteria.force);
    std::printf("  stress error              %.2e  (tolerance %.0e)\n", r.status.stressError, a.criteria.stress);
    std::printf("  kinetic energy per bead   %.2e  (tolerance %.0e)\n", r.status.kineticPerBead, a.criteria.kinetic);
    std::printf("wrote %s\n", o.output.c_str());
  });
  return r.equilibrated ? 0 : 3;
}
}  // namespace

void addPrepare(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<PrepareOptions>(app, body, "prepare", declareFlags, runPrepare);
}

}  // namespace bp::app
