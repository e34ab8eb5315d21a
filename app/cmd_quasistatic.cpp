// beadpack quasistatic: procedure Q — athermal quasistatic shear (strain steps Δγ, each followed
// by a FIRE minimisation of the enthalpy at σ22 = P) from a packing made by `beadpack prepare`;
// resumable from its checkpoints (engine/include/beadpack/quasistatic.h).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "analysis.h"
#include "beadpack/quasistatic.h"
#include "quasistatic.h"
#include "run_common.h"
#include "run_output.h"

namespace bp::app {

namespace {
RunDescription quasistaticDescription();

struct QuasistaticOptions {
  std::string input;
  std::string resume;
  /// The control and output flags; the material and the cell come from the packing.
  RunDescription run = quasistaticDescription();
  bool force = false;
  std::string output;
  bool json = false;
};

/// The flags of `beadpack quasistatic`, bound to the fields above.
void declareFlags(CLI::App* sub, QuasistaticOptions& o) {
  sub->description("Procedure Q: athermal quasistatic shear (strain steps, enthalpy minimised at sigma22 = P)");
  cli::addStart(sub, o.input, o.resume, "up to --strain, default its target");
  cli::addControl(sub, o.run.control, cli::kStrain | cli::kStrainStep | cli::kSigma22 | cli::kTolerances |
                                         cli::kStepBudget | cli::kMoveThreshold, "Q");
  cli::addOutput(sub, o.run.output, cli::kSnapshotEvery);
  cli::addThreads(sub, o.run.threads);
  cli::addOutput(sub, o.run.output, cli::kCheckpointEvery);
  sub->add_flag("--force", o.force, "shear a packing that is not an equilibrated procedure-O packing");
  sub->add_option("-o,--output", o.output, "output run file (HDF5)");
  cli::addJson(sub, o.json);
}

// The flags' defaults: the run description's, except snapshots every 0.05 of strain (a
// command-level default: a Q run has no time series of snapshots otherwise).
RunDescription quasistaticDescription() {
  RunDescription d;
  d.control.procedure = "Q";
  d.output.snapshotEveryStrain = 0.05;
  return d;
}

// The per-step columns stored beside the series (RunData::columns).
void record(io::RunData& run, const QuasistaticStep& s) {
  run.series.push_back(s.sample);
  auto& c = run.columns;
  c["iterations"].push_back(double(s.min.iterations));
  c["converged"].push_back(s.min.converged ? 1.0 : 0.0);
  c["energy"].push_back(s.energy);
  c["enthalpy"].push_back(s.enthalpy);
  c["moved_beads"].push_back(double(s.moved));
  c["max_displacement"].push_back(s.maxDisplacement);
  c["stress_error"].push_back(s.min.stressError);
}

Snapshot snapshotOf(const System& sys, const QuasistaticStep& s) {
  Snapshot snap = takeSnapshot(sys);
  snap.step = s.index;
  snap.time = s.strain;
  snap.strain = s.strain;
  return snap;
}

// A new run's RunData from the packing, after every check on the input; `lock` holds the output.
io::RunData newRun(const QuasistaticOptions& o, io::OutputLock& lock) {
  requirePackingAndOutput(o.input, o.output);
  if (!(o.run.control.targetStrain > 0)) throw cli::InputError("--strain is required and must be > 0");
  if (!(o.run.control.strainStep > 0)) throw cli::InputError("--dgamma is required and must be > 0");
  if (o.run.output.snapshotEveryStrain > 0 && o.run.output.snapshotEveryStrain < o.run.control.strainStep)
    throw cli::InputError("--snapshot-every-strain must be 0 or at least --dgamma");
  cli::requireStepEstimate(o.run.control.targetStrain / o.run.control.strainStep, "quasistatic strain steps");
  lock = guardOutput(o.output, {o.input});  // not a device/folder/the input; a second writer is refused
  io::RunData run = runFromPacking(o.input, "Q", o.run.threads, o.force, true);
  run.params.control.targetStrain = o.run.control.targetStrain;
  run.params.control.pressure = o.run.control.pressure;
  run.params.control.strainStep = o.run.control.strainStep;
  run.params.control.forceTolerance = o.run.control.forceTolerance;
  run.params.control.stressTolerance = o.run.control.stressTolerance;
  run.params.control.stepBudget = o.run.control.stepBudget;
  run.params.output.snapshotEveryStrain = o.run.output.snapshotEveryStrain;
  run.params.control.moveThreshold = o.run.control.moveThreshold;
  run.params.control.inertia = 0;
  run.checkpoint->strain = 0;
  run.checkpoint->steps = 0;
  return run;
}

// The command's JSON summary: averages over the steady part (analyzeRun's blocking errors) and
// the minimiser's cost.
nlohmann::json summary(const io::RunData& run, const std::string& path, double wall, bool interrupted) {
  nlohmann::json j;
  const auto& it = run.columns.at("iterations");
  const auto& conv = run.columns.at("converged");
  double sum = 0, mx = 0;
  size_t bad = 0;
  for (size_t k = 0; k < it.size(); ++k) {
    sum += it[k];
    mx = std::max(mx, it[k]);
    bad += conv[k] == 0 ? 1 : 0;
  }
  j["steps"] = run.series.empty() ? 0 : run.series.back().step;
  j["strain"] = run.series.empty() ? 0.0 : run.series.back().strain;
  j["target_strain"] = run.params.control.targetStrain;
  j["dgamma"] = run.params.control.strainStep;
  j["iterations_mean"] = it.empty() ? 0.0 : sum / double(it.size());
  j["iterations_max"] = mx;
  j["not_converged"] = bad;
  j["interrupted"] = interrupted;
  j["wall_s"] = wall;
  j["output"] = path;
  for (const char* k : {"mu", "mu_err", "phi", "phi_err", "z"}) j[k] = nullptr;
  if (run.series.size() >= 16) {
    AnalysisOptions ao;
    ao.microstructure = false;
    const analysis::RunAnalysis a = analyzeRun(run, path, ao);
    const analysis::SteadyState& st = a.steady.value();  // procedure Q: a sheared run
    j["mu"] = st.mu.mean, j["mu_err"] = st.mu.error;
    j["phi"] = st.phi.mean, j["phi_err"] = st.phi.error;
    j["z"] = st.z.mean, j["z_err"] = st.z.error;
    j["steady_from_strain"] = st.window.fromStrain;
    if (a.quasistatic) j["stress_drops"] = a.quasistatic->drops.count;
  }
  return j;
}

// A run to continue in place to `target` (0: the run's own): only the strain, the threads
// and the checkpoint cadence may change; rows after the checkpoint would be redone.
io::RunData resumeRun(const QuasistaticOptions& o, const CLI::App& sub, io::OutputLock& lock, double& target) {
  for (const char* opt : {"packing", "-o", "--dgamma", "--force", "--sigma22", "--force-tol", "--stress-tol",
                          "--max-iterations", "--snapshot-every-strain", "--move-threshold"})
    if (sub.count(opt))
      throw cli::InputError(std::string("--resume continues a run in place: only --strain, --threads, "
                                        "--checkpoint-every and --json may be given, not ") + opt);
  lock = guardOutput(o.resume);  // a second writer or resumer of the same run is refused
  io::RunData run = readRunOrFail(o.resume);
  if (run.params.control.procedure != "Q" || !run.checkpoint || !run.columns.count("iterations"))
    throw cli::InputError("'" + o.resume + "' is not a procedure-Q run with a checkpoint");
  if (target == 0) target = run.params.control.targetStrain;
  cli::requireStepEstimate(std::max(0.0, target - run.checkpoint->strain) / run.params.control.strainStep,
                           "quasistatic strain steps");
  run.params.control.targetStrain = target;
  run.params.threads = o.run.threads;
  // Rows written after the checkpoint (none: checkpoints fall between steps) would be redone.
  while (!run.series.empty() && run.series.back().step > run.checkpoint->steps) {
    run.series.pop_back();
    for (auto& [name, v] : run.columns) v.pop_back();
  }
  return run;
}

int runQuasistatic(const QuasistaticOptions& o, const CLI::App& sub) {
  installStopHandler();
  if (o.run.control.strainStep != 0) requireQuasistaticStrainStep(o.run.control.strainStep, "--dgamma");
  io::OutputLock lock;
  double target = o.run.control.targetStrain;
  io::RunData run = o.resume.empty() ? newRun(o, lock) : resumeRun(o, sub, lock, target);
  const std::string outPath = o.resume.empty() ? o.output : o.resume;
  SystemDef def = systemDef(run.params);
  System sys(def, *run.checkpoint);
  QuasistaticDef d = quasistaticDef(run.params);
  d.targetStrain = target;
  QuasistaticDriver drv(sys, d, run.checkpoint->strain, run.checkpoint->steps);
  const auto t0 = std::chrono::steady_clock::now();
  const double snapEvery = run.params.output.snapshotEveryStrain;
  double nextSnap = snapEvery > 0 ? (std::floor(drv.strain() / snapEvery + 1e-9) + 1) * snapEvery : 1e300;
  if (o.resume.empty()) {
    QuasistaticStep s0 = drv.relax();
    record(run, s0);
    run.snapshots.push_back(snapshotOf(sys, s0));
  }
  if (drv.done()) {
    if (!o.json) std::printf("%s already at strain %.4f >= %.4f: nothing to do\n", outPath.c_str(), drv.strain(), target);
  }
  const double start = drv.strain();
  if (!o.json || cli::stderrIsTty())
    std::fprintf(stderr, "procedure Q: N = %u, kappa = %g, dgamma = %g, strain %.4f -> %.4f (%llu steps)\n",
                 sys.size(), run.params.material.kappa, d.strainStep, start, target,
                 (unsigned long long)std::llround(std::max(0.0, target - start) / d.strainStep));
  Checkpointer ckpt(outPath, o.run.output.checkpointSeconds);
  cli::Progress bar("quasistatic shear", std::max(1e-12, target - start));
  drv.advance(UINT64_MAX, [&](const QuasistaticStep& s) {
    record(run, s);
    if (s.strain >= nextSnap - 0.5 * d.strainStep) {
      run.snapshots.push_back(snapshotOf(sys, s));
      nextSnap += snapEvery;
    }
    if (!s.min.converged)
      std::fprintf(stderr, "\nstep %llu (strain %.5f) not converged: %s (max force %.3g, sigma22 error %.3g)\n",
                   (unsigned long long)s.index, s.strain, s.min.failure.c_str(), s.min.maxForce, s.min.stressError);
    char extra[112];
    std::snprintf(extra, sizeof extra, " strain %.4f  mu %.3f  phi %.4f  iterations %llu", s.strain, s.sample.mu,
                  s.sample.phi, (unsigned long long)s.min.iterations);
    bar.update(s.strain - start, extra);
    return ckpt.checkpointAndContinue(run, [&] { return drv.state(); });
  });
  bar.finish();
  const bool interrupted = !drv.done();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (run.snapshots.empty() || run.snapshots.back().step != drv.index()) {
    QuasistaticStep last;
    last.index = drv.index();
    last.strain = drv.strain();
    run.snapshots.push_back(snapshotOf(sys, last));
  }
  run.checkpoint = drv.state();
  run.resultsJson = "{}";
  nlohmann::json j = summary(run, outPath, wall, interrupted);
  finishRun(run, ckpt, j, o.json, [&] {
    std::printf("%s at strain %.4f after %llu steps (%.1f s, %.0f FIRE iterations per step, max %.0f)\n",
                interrupted ? "Interrupted (checkpoint written)" : "Reached", drv.strain(),
                (unsigned long long)drv.index(), wall, j["iterations_mean"].get<double>(),
                j["iterations_max"].get<double>());
    if (!j["mu"].is_null())
      std::printf("mu = %.4f +- %.4f, phi = %.5f +- %.5f, z = %.3f (steady from strain %.3f)\n", j["mu"].get<double>(),
                  j["mu_err"].get<double>(), j["phi"].get<double>(), j["phi_err"].get<double>(), j["z"].get<double>(),
                  j["steady_from_strain"].get<double>());
    std::printf("wrote %s (%zu steps, %zu snapshots); analyse with: beadpack analyze %s\n", outPath.c_str(),
                run.series.size(), run.snapshots.size(), outPath.c_str());
  });
  const size_t bad = j["not_converged"].get<size_t>();
  if (bad > 0)
    std::fprintf(stderr, "warning: %zu step(s) did not reach the tolerances within %llu iterations (see the converged column)\n",
                 bad, (unsigned long long)d.maxIterations);
  if (interrupted) return 130;
  return bad > 0 ? 3 : 0;
}
}  // namespace

void requireQuasistaticStrainStep(double dgamma, const std::string& flag) {
  if (!(dgamma > 0 && dgamma <= kQuasistaticMaxStrainStep)) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", kQuasistaticMaxStrainStep);
    throw cli::InputError(flag + " must be in (0, " + b + "] (a quasistatic step is small)");
  }
}

void addQuasistatic(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<QuasistaticOptions>(app, body, "quasistatic", declareFlags, runQuasistatic);
}

}  // namespace bp::app
