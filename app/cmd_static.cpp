// beadpack static: procedure S (paper §II B 3) — τ raised stepwise by δτ, each value held
// until procedure O's tolerances are met or the step budget (the paper's 5×10⁷) is spent;
// μ_stat = τ_max / P. A failing increment may flow a long way and re-jam: that counts as
// equilibrium. The run checkpoints inside increments and resumes bit-identically.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "beadpack/procedures.h"
#include "run_common.h"
#include "run_output.h"

namespace bp::app {

namespace {
struct StaticOptions {
  std::string input, output, resume;
  /// --dtau, the step budget per increment, --threads and --checkpoint-every; the rest of the
  /// description comes from the packing.
  RunDescription run;
  double maxStrain = 0;
  double flowStrain = StaticDef{}.flowStrain;
  double crystalThreshold = StaticDef{}.crystalThreshold;
  bool stopAtCrystal = false;
  bool json = false;
};

/// The flags of `beadpack static`, bound to the fields above.
void declareFlags(CLI::App* sub, StaticOptions& o) {
  sub->description("Procedure S: stepwise shear stress, static friction mu_stat");
  cli::addStart(sub, o.input, o.resume, "a procedure-S run, from its last checkpoint");
  cli::addControl(sub, o.run.control, cli::kTauStep | cli::kStepBudget, "S");
  sub->add_option("--max-strain-per-increment", o.maxStrain,
                  "opt-in, not in the paper: an increment straining more than this fails at once (default: no cap)")
      ->check(cli::physical(cli::Quantity::Strain));
  sub->add_option("--flow-strain", o.flowStrain,
                  "an increment straining more than this has flowed (recorded; defines mu_first_flow)")
      ->check(cli::physical(cli::Quantity::Strain))->capture_default_str();
  sub->add_option("--crystal-threshold", o.crystalThreshold,
                  "fcc-like plus hcp-like bead fraction above which the sample counts as crystallised (Appendix C), in (0, 1)")
      ->check(cli::physical(cli::Quantity::Fraction))->capture_default_str();
  sub->add_flag("--stop-at-crystal", o.stopAtCrystal,
                "opt-in, not in the paper: end the run at the first increment that equilibrates crystallised "
                "(mu_stat is fixed by then; the crystal's own tau_max is not measured). Also allowed with --resume");
  cli::addThreads(sub, o.run.threads);
  cli::addOutput(sub, o.run.output, cli::kCheckpointEvery);
  sub->add_option("-o,--output", o.output, "output file (HDF5)");
  cli::addJson(sub, o.json);
}

nlohmann::json incrementLogJson(const std::vector<StaticIncrementRecord>& log) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : log)
    a.push_back({{"tau", r.tau}, {"steps", r.steps}, {"strain", r.strainEnd - r.strainStart},
                 {"equilibrated", r.equilibrated}, {"flowed", r.flowed},
                 {"rejammed", r.equilibrated && r.flowed}, {"fcc_fraction", r.fccFraction},
                 {"hcp_fraction", r.hcpFraction}, {"crystallised", r.crystallised},
                 {"failure", r.failure}});
  return a;
}

/// The results JSON of a run so far (complete = finished and not interrupted).
nlohmann::json staticResults(const io::RunData& run, const StaticDriver& drv, bool complete, double wall,
                             uint64_t steps) {
  const StaticSummary s = drv.summary();
  nlohmann::json curve = nlohmann::json::array();
  for (size_t k = 0; k < run.increments.size(); ++k) curve.push_back({run.incrementTau[k], run.increments[k].phi});
  nlohmann::json j{{"mu_stat", s.muStat},
                   {"mu_first_flow", s.muFirstFlow},
                   {"crystallised", s.crystallised},
                   {"mu_stat_crystal", s.muStatCrystal > 0 ? nlohmann::json(s.muStatCrystal) : nlohmann::json()},
                   {"stop_at_crystal", drv.def().stopAtCrystal},
                   {"stopped_at_crystal", s.stoppedAtCrystal},
                   {"tau_max", s.tauMax},
                   {"increments", s.equilibrated},
                   {"phi_curve", curve},
                   {"increment_log", incrementLogJson(drv.state().log)},
                   {"steps", steps},
                   {"budget_per_increment", drv.def().maxStepsPerIncrement},
                   {"max_strain_per_increment", drv.def().maxStrainPerIncrement > 0
                                                     ? nlohmann::json(drv.def().maxStrainPerIncrement)
                                                     : nlohmann::json()},
                   {"flow_strain", drv.def().flowStrain},
                   {"crystal_threshold", drv.def().crystalThreshold},
                   {"wall_seconds", wall},
                   {"complete", complete}};
  if (!run.increments.empty()) {
    const Sample& fin = run.increments.back();
    j["z_final"] = fin.z;
    j["p_n_final"] = std::vector<double>(fin.pn.begin(), fin.pn.end());
    j["F12_final"] = fin.fabric.xy;
    j["strain_final"] = fin.strain;
  }
  const auto& log = drv.state().log;
  if (drv.done() && !log.empty() && !log.back().equilibrated) {
    j["failed_at_tau"] = log.back().tau;
    j["failure"] = log.back().failure;
  }
  return j;
}

/// A fresh run: the packing, its parameters and the driver settings.
io::RunData startRun(const StaticOptions& o, StaticDef& d, io::OutputLock& lock) {
  requirePackingAndOutput(o.input, o.output);
  lock = guardOutput(o.output, {o.input});  // not a device/folder/the input; a second writer is refused
  io::RunData run = runFromPacking(o.input, "S", o.run.threads);
  run.params.control.tauStep = o.run.control.tauStep;
  run.params.control.stepBudget = o.run.control.stepBudget;
  d = staticDef(run.params);
  d.maxStrainPerIncrement = o.maxStrain;
  d.flowStrain = o.flowStrain;
  d.crystalThreshold = o.crystalThreshold;
  d.stopAtCrystal = o.stopAtCrystal;
  run.staticProgress = io::RunData::StaticProgress{d, {}};
  return run;
}

/// A run to continue in place: everything comes from the file (only the thread count may
/// change, and the run is bit-identical only with the count it started with).
io::RunData resumeRun(const StaticOptions& o, StaticDef& d, const CLI::App& sub, io::OutputLock& lock) {
  for (const char* opt : {"--dtau", "--max-steps-per-increment", "--max-strain-per-increment", "--flow-strain",
                          "--crystal-threshold", "--output"})
    if (sub.count(opt)) throw cli::InputError(std::string("--resume continues a run as it was started: ") + opt +
                                              " cannot be given with it");
  if (!o.input.empty()) throw cli::InputError("--resume continues a run in place: give no packing file");
  lock = guardOutput(o.resume);  // a second writer or resumer of the same run is refused
  io::RunData run = readRunOrFail(o.resume);
  if (run.params.control.procedure != "S" || !run.checkpoint || !run.staticProgress)
    throw cli::InputError("'" + o.resume + "' is not a resumable procedure-S run (beadpack static)");
  if (run.staticProgress->state.finished) throw cli::InputError("'" + o.resume + "' is finished: nothing to resume");
  if (sub.count("--threads")) run.params.threads = o.run.threads;
  d = run.staticProgress->def;
  // The one rule a resume may add: it cannot change μ_stat, only skip the crystal's τ_max.
  if (o.stopAtCrystal) d.stopAtCrystal = run.staticProgress->def.stopAtCrystal = true;
  return run;
}

void printIncrement(const StaticIncrementRecord& r, const Sample& s) {
  std::fprintf(stderr, "  tau = %.3f equilibrated in %llu steps (strain %+.4f%s): Phi %.5f, z %.3f, hcp %.1f %%%s\n",
               r.tau, (unsigned long long)r.steps, r.strainEnd - r.strainStart, r.flowed ? ", flowed and re-jammed" : "",
               s.phi, s.z, 100 * r.hcpFraction, r.crystallised ? "  CRYSTALLISED" : "");
}

int runStatic(const StaticOptions& o, const CLI::App& sub) {
  StaticDef d;
  io::OutputLock lock;
  io::RunData run = o.resume.empty() ? startRun(o, d, lock) : resumeRun(o, d, sub, lock);
  const std::string outPath = o.resume.empty() ? o.output : o.resume;
  installStopHandler();
  SystemDef def = systemDef(run.params);
  System sys(def, *run.checkpoint);
  StaticDriver drv(sys, d, run.staticProgress->state);
  if (!o.json || cli::stderrIsTty())
    std::fprintf(stderr,
                 "procedure S: N = %u, kappa = %g, dtau = %g, budget %.3g steps per increment%s%s%s\n", sys.size(),
                 run.params.material.kappa, d.tauStep, double(d.maxStepsPerIncrement),
                 d.maxStrainPerIncrement > 0 ? ", opt-in strain cap" : "",
                 d.stopAtCrystal ? ", opt-in stop at the first crystallised increment" : "",
                 o.resume.empty() ? "" : (", resuming at tau = " + std::to_string(drv.tau())).c_str());
  const auto t0 = std::chrono::steady_clock::now();
  const uint64_t steps0 = sys.stepCount();
  Checkpointer ckpt(outPath, o.run.output.checkpointSeconds);
  auto store = [&] {
    run.checkpoint = sys.state();
    run.staticProgress->state = drv.state();
  };
  if (o.resume.empty()) {
    store();
    ckpt.write(run);  // the output exists (and is checked writable) before the long work
  }
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  bool interrupted = false;
  {
    cli::Progress bar("procedure S", double(d.maxStepsPerIncrement));
    const uint64_t chunk = std::max<uint64_t>(d.checkEvery, 2000);
    while (true) {
      const StaticDriver::Event ev = drv.advance(chunk);
      const auto& log = drv.state().log;
      if (ev != StaticDriver::Event::Running && !log.empty() && log.back().equilibrated &&
          (run.incrementTau.empty() || run.incrementTau.back() < log.back().tau)) {
        const StaticIncrement& inc = drv.lastIncrement();
        run.increments.push_back(inc.state);
        run.incrementTau.push_back(inc.tau);
        run.snapshots.push_back(takeSnapshot(sys));  // one equilibrated configuration per τ
        bar.finish();
        if (!o.json || cli::stderrIsTty()) printIncrement(log.back(), inc.state);
      }
      store();
      if (ev == StaticDriver::Event::Finished) break;
      if (ev == StaticDriver::Event::IncrementDone) {
        run.resultsJson = staticResults(run, drv, false, wall(), sys.stepCount() - steps0).dump();
        ckpt.write(run);  // every equilibrated increment is kept
      }
      char extra[128];
      std::snprintf(extra, sizeof extra, " tau %.3f: step %.3g, strain %+.3f, max force %.1e", drv.tau(),
                    double(drv.stepsInIncrement()), drv.strainInIncrement(), drv.lastStatus().maxForce);
      bar.update(double(drv.stepsInIncrement()), extra);
      if (ckpt.due() || stopRequested()) {
        run.resultsJson = staticResults(run, drv, false, wall(), sys.stepCount() - steps0).dump();
        ckpt.write(run);
      }
      if (stopRequested()) { interrupted = true; break; }
    }
  }
  const bool noneHeld = run.increments.empty() && drv.done();
  nlohmann::json j = staticResults(run, drv, drv.done() && !interrupted, wall(), sys.stepCount() - steps0);
  j["output"] = outPath;
  j["interrupted"] = interrupted;
  finishRun(run, ckpt, j, o.json, [&] {
    const StaticSummary s = drv.summary();
    std::printf("%s: mu_stat = %.3f (tau_max %.3f, first flow above %.3f%s%s), %zu equilibrated increments, %.1f s\n",
                interrupted ? "Interrupted (checkpoint written; continue with --resume)" : "Done", s.muStat, s.tauMax,
                s.muFirstFlow, s.crystallised ? ", crystallised: mu_stat is taken before the crystal" : "",
                s.stoppedAtCrystal ? "; stopped there (--stop-at-crystal)" : "",
                s.equilibrated, wall());
    if (!run.increments.empty())
      std::printf("  Phi from %.5f (tau = 0) to %.5f (tau_max): no dilatancy\n", run.increments.front().phi,
                  run.increments.back().phi);
    std::printf("wrote %s\n", outPath.c_str());
  });
  if (noneHeld) {
    std::fprintf(stderr, "beadpack static: not even tau = 0 equilibrated within the budget of %llu steps (exit 3)\n",
                 (unsigned long long)d.maxStepsPerIncrement);
    return 3;
  }
  return interrupted ? 130 : 0;
}
}  // namespace

void addStatic(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<StaticOptions>(app, body, "static", declareFlags, runStatic);
}

}  // namespace bp::app
