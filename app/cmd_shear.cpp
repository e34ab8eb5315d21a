// beadpack shear: procedure D — steady simple shear at constant inertial number I under
// σ22 = P, from a packing made by `beadpack prepare`; resumable bit-identically.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "beadpack/analysis/localization.h"
#include "beadpack/procedures.h"
#include "run_common.h"
#include "run_output.h"
#include "shear_start.h"

namespace bp::app {

namespace {
struct ShearOptions {
  std::string input;
  std::string resume;
  /// The control and output flags; the material and the cell come from the packing, except
  /// --delta and --cell-mass when given (`numerics`).
  RunDescription run;
  cli::CellOptions numerics;
  std::string start = kAffineStartDefault ? "affine" : "rest";
  const CLI::Option* startFlag = nullptr;  ///< --start (given: a fresh run only)
  std::string output;
  bool json = false;
};

/// The flags of `beadpack shear`, bound to the fields above.
void declareFlags(CLI::App* sub, ShearOptions& o) {
  sub->description("Procedure D: shear a packing at constant inertial number I under sigma22 = P");
  cli::addStart(sub, o.input, o.resume, "up to --strain, default its target");
  cli::addControl(sub, o.run.control, cli::kInertia | cli::kStrain | cli::kSigma22);
  cli::addOutput(sub, o.run.output, cli::kSampleEvery | cli::kSnapshotEvery);
  cli::addThreads(sub, o.run.threads);
  o.numerics = cli::addCell(sub, o.run.cell, cli::kDelta | cli::kCellMass, /*inherited=*/true);
  cli::addOutput(sub, o.run.output, cli::kCheckpointEvery);
  o.startFlag = sub->add_option("--start", o.start,
                                "initial bead velocities: affine (v1 = shear rate (x2 - L2/2), the images' flow) or rest")
                    ->check(CLI::IsMember({"affine", "rest"}))->capture_default_str();
  sub->add_option("-o,--output", o.output, "output run file (HDF5)");
  cli::addJson(sub, o.json);
}

// The run to shear and where it goes: resumed in place (only --strain may extend it), or
// started from a packing with the request's control and output settings.
io::RunData openShearRun(const ShearOptions& o, io::OutputLock& lock, std::string& outPath, double& target) {
  const RunDescription& req = o.run;
  io::RunData run;
  if (!o.resume.empty()) {
    if (!o.input.empty() || !o.output.empty() || req.control.inertia > 0 || req.output.sampleEvery > 0 ||
        req.output.snapshotEveryStrain > 0 || o.numerics.delta->count() || o.numerics.cellMass->count() || o.startFlag->count())
      throw cli::InputError("--resume continues a run in place: only --strain, --threads and --json may be given");
    lock = guardOutput(o.resume);  // a second writer or resumer of the same run is refused
    run = readRunOrFail(o.resume);
    if (run.params.control.procedure != "D" || !run.checkpoint)
      throw cli::InputError("'" + o.resume + "' is not a procedure-D run with a checkpoint");
    outPath = o.resume;
    if (target == 0) target = run.params.control.targetStrain;
    run.params.control.targetStrain = target;
    return run;
  }
  requirePackingAndOutput(o.input, o.output);
  if (!(req.control.inertia > 0)) throw cli::InputError("--inertia is required and must be > 0");
  if (!(req.control.targetStrain > 0)) throw cli::InputError("--strain is required and must be > 0");
  lock = guardOutput(o.output, {o.input});
  run = runFromPacking(o.input, "D", req.threads);
  run.params.control.inertia = req.control.inertia;
  run.params.control.targetStrain = req.control.targetStrain;
  run.params.control.pressure = req.control.pressure;
  run.params.output.sampleEvery = req.output.sampleEvery;
  run.params.output.snapshotEveryStrain = req.output.snapshotEveryStrain;
  if (o.numerics.delta->count()) run.params.cell.timeStepFactor = req.cell.timeStepFactor;
  if (o.numerics.cellMass->count()) run.params.cell.cellMassFactor = req.cell.cellMassFactor;
  outPath = o.output;
  return run;
}

int runShear(const ShearOptions& o) {
  installStopHandler();
  std::string outPath;
  const RunDescription& req = o.run;
  double target = req.control.targetStrain;
  io::OutputLock lock;
  io::RunData run = openShearRun(o, lock, outPath, target);
  SystemDef def = systemDef(run.params);
  std::unique_ptr<System> sysp = std::make_unique<System>(def, *run.checkpoint);
  ShearDef d = shearDef(run.params);
  d.targetStrain = target;
  if (o.resume.empty()) {
    sysp->setControl(shearRateControl(d.inertia, d.sigma22));
    if (o.start == "affine") sysp = std::make_unique<System>(affineStart(def, *sysp, d.inertia));
    run.snapshots.push_back(takeSnapshot(*sysp));
  }
  System& sys = *sysp;
  const double start = sys.shearStrain();
  if (start >= target) {
    if (!o.json) std::printf("%s already at strain %.4f >= %.4f: nothing to do\n", outPath.c_str(), start, target);
    else cli::printJson({{"strain", start}, {"target_strain", target}, {"steps", 0}, {"output", outPath}});
    return 0;
  }
  // Refuse absurd or overflowing step counts (I = 1e-300, strain 1e308) before starting.
  cli::requireStepEstimate((target - start) / (d.inertia * sys.timeStep()),
                           "shearing by strain " + std::to_string(target - start) + " at I = " + std::to_string(d.inertia));
  const uint64_t est = estimateShearSteps(sys.timeStep(), d.inertia, target - start);
  const double estWall = double(est) * sys.size() / (kFirstEstimateRate * std::max(1, run.params.threads));
  if (!o.json || cli::stderrIsTty())
    std::fprintf(stderr,
                 "procedure D: N = %u, I = %g, kappa = %g, strain %.3f -> %.3f: about %llu steps "
                 "(sqrt(kappa)/I scaling), estimated %s\n",
                 sys.size(), d.inertia, run.params.material.kappa, start, target, (unsigned long long)est,
                 cli::formatDuration(estWall).c_str());

  Checkpointer ckpt(outPath, req.output.checkpointSeconds);
  cli::Progress bar("shearing", target - start);
  DriverCallbacks cb;
  cb.progressEvery = 500;
  // Every row also gets the localization index of the instantaneous velocity field
  // (docs/bands.md; its cost is in docs/benchmarks.md).
  double locSeconds = 0;
  cb.sample = [&](const Sample& s) {
    const auto l0 = std::chrono::steady_clock::now();
    run.series.push_back(s);
    run.series.back().localization = analysis::localizationIndex(sys);
    locSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - l0).count();
  };
  cb.snapshot = [&](const System& s) { run.snapshots.push_back(takeSnapshot(s)); };
  cb.progress = [&](const System& s) {
    char extra[96];
    const auto& st = s.observables().stress;
    std::snprintf(extra, sizeof extra, " strain %.4f  mu %.3f  phi %.4f", s.shearStrain(),
                  stressRatio(st), s.packingFraction());
    bar.update(s.shearStrain() - start, extra);
    return ckpt.checkpointAndContinue(run, s);
  };
  const auto t0 = std::chrono::steady_clock::now();
  ShearResult r = runProcedureD(sys, d, cb);
  bar.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (run.snapshots.empty() || run.snapshots.back().step != sys.stepCount()) run.snapshots.push_back(takeSnapshot(sys));
  run.checkpoint = sys.state();
  nlohmann::json j{{"strain", sys.shearStrain()}, {"target_strain", target}, {"steps", r.steps},
                   {"start", o.resume.empty() ? nlohmann::json(o.start) : nlohmann::json(nullptr)},
                   {"interrupted", r.interrupted}, {"wall_seconds", wall}, {"series_rows", run.series.size()},
                   {"snapshots", run.snapshots.size()}, {"output", outPath},
                   {"particle_steps_per_s", wall > 0 ? double(r.steps) * sys.size() / wall : 0.0},
                   {"localization_seconds", locSeconds}};
  finishRun(run, ckpt, j, o.json, [&] {
    std::printf("%s at strain %.4f after %llu steps (%.1f s, %.2e particle-steps/s)\n",
                r.interrupted ? "Interrupted (checkpoint written)" : "Reached", sys.shearStrain(),
                (unsigned long long)r.steps, wall, j["particle_steps_per_s"].get<double>());
    std::printf("wrote %s (%zu samples, %zu snapshots); analyse with: beadpack analyze %s\n", outPath.c_str(),
                run.series.size(), run.snapshots.size(), outPath.c_str());
  });
  return r.interrupted ? 130 : 0;
}
}  // namespace

void addShear(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<ShearOptions>(app, body, "shear", declareFlags, runShear);
}

}  // namespace bp::app
