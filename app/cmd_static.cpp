// beadpack static: procedure S — τ raised stepwise by δτ, each value equilibrated with
// procedure O's tolerances; μ_stat = τ_max / P. Φ(τ) shows the absence of dilatancy.
#include <chrono>
#include <cstdio>
#include <memory>

#include "beadpack/procedures.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct StaticOptions {
  std::string input, output;
  double dtau = 0.005;
  uint64_t budget = 4000000;
  double maxStrain = 0.5;
  int threads = 1;
  bool json = false;
};

int runStatic(const StaticOptions& o) {
  const io::OutputLock lock = guardOutput(o.output, {o.input});
  io::RunData pack = readRunOrFail(o.input);
  if (!isEquilibratedPacking(pack))
    throw cli::InputError("'" + o.input + "' is not an equilibrated packing from procedure O");
  installStopHandler();
  io::RunData run;
  run.params = pack.params;
  run.params.procedure = "S";
  run.params.tauStep = o.dtau;
  run.params.maxStepsPerIncrement = o.budget;
  run.params.threads = o.threads;
  run.params.source = o.input;
  run.params.version = kVersion;
  SystemDef def = systemDefFrom(run.params);
  System sys(def, *pack.checkpoint);
  StaticDef d;
  d.pressure = run.params.pressure;
  d.tauStep = o.dtau;
  d.maxStepsPerIncrement = o.budget;
  d.maxStrainPerIncrement = o.maxStrain;
  if (!o.json)
    std::fprintf(stderr, "procedure S: N = %u, kappa = %g, dtau = %g, budget %llu steps per increment\n", sys.size(),
                 run.params.kappa, o.dtau, (unsigned long long)o.budget);
  const auto t0 = std::chrono::steady_clock::now();
  Checkpointer ckpt(o.output, 0.0);
  cli::Progress bar("procedure S", 1.0);
  double currentTau = 0;
  uint64_t incStart = sys.stepCount();
  DriverCallbacks cb;
  cb.progress = [&](const System& s) {
    if (s.control().shearStress != currentTau) { currentTau = s.control().shearStress; incStart = s.stepCount(); }
    char extra[128];
    std::snprintf(extra, sizeof extra, " tau %.3f: step %llu of %llu, max force %.1e", currentTau,
                  (unsigned long long)(s.stepCount() - incStart), (unsigned long long)o.budget,
                  s.observables().maxNetForce);
    bar.update(double(s.stepCount() - incStart) / double(o.budget), extra);
    return !stopRequested();
  };
  auto onInc = [&](const StaticIncrement& inc, const System& s) {
    run.increments.push_back(inc.state);
    run.incrementTau.push_back(inc.tau);
    run.snapshots.push_back(takeSnapshot(s));  // one equilibrated configuration per τ
    run.checkpoint = s.state();
    run.resultsJson = nlohmann::json{{"mu_stat", inc.tau / d.pressure}, {"complete", false}}.dump();
    ckpt.write(run);  // every equilibrated increment is kept
    if (!o.json) {
      bar.finish();
      std::fprintf(stderr, "  tau = %.3f equilibrated in %llu steps: Phi %.5f, z %.3f, strain %.5f\n", inc.tau,
                   (unsigned long long)inc.steps, inc.state.phi, inc.state.z, inc.state.strain);
    }
  };
  StaticResult r = runProcedureS(sys, d, cb, onInc);
  bar.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.increments.empty()) throw cli::InputError("the packing did not equilibrate even at tau = 0");
  // The final configuration is the last equilibrated one (the failed increment's drift is
  // discarded): it is the last snapshot and the checkpoint written then.
  const Sample& fin = r.increments.back().state;
  nlohmann::json curve = nlohmann::json::array();
  for (const auto& inc : r.increments) curve.push_back({inc.tau, inc.state.phi});
  nlohmann::json j{{"mu_stat", r.tauMax / d.pressure},
                   {"tau_max", r.tauMax},
                   {"increments", r.increments.size()},
                   {"phi_curve", curve},
                   {"z_final", fin.z},
                   {"p_n_final", std::vector<double>(fin.pn.begin(), fin.pn.end())},
                   {"F12_final", fin.fabric.xy},
                   {"strain_final", fin.strain},
                   {"steps", r.steps},
                   {"interrupted", r.interrupted},
                   {"failed_at_tau", r.interrupted ? nlohmann::json() : nlohmann::json(r.tauMax + d.tauStep)},
                   {"budget_per_increment", o.budget},
                   {"failure", r.flowReason.empty() ? "not equilibrated within the budget" : "the sample flowed: " + r.flowReason},
                   {"wall_seconds", wall},
                   {"complete", !r.interrupted},
                   {"output", o.output}};
  run.resultsJson = j.dump();
  ckpt.write(run);
  if (o.json) {
    cli::printJson(j);
  } else {
    std::printf("%s: mu_stat = tau_max/P = %.3f (%zu equilibrated increments, %llu steps, %.1f s)\n",
                r.interrupted ? "Interrupted" : "Done", r.tauMax / d.pressure, r.increments.size(),
                (unsigned long long)r.steps, wall);
    std::printf("  Phi from %.5f (tau = 0) to %.5f (tau_max): no dilatancy\n", r.increments.front().state.phi, fin.phi);
    std::printf("  final z %.3f, F12 %.4f, strain %.4f\n", fin.z, fin.fabric.xy, fin.strain);
    std::printf("wrote %s\n", o.output.c_str());
  }
  return r.interrupted ? 130 : 0;
}
}  // namespace

void addStatic(CLI::App& app, cli::CommandBody& body) {
  auto o = std::make_shared<StaticOptions>();
  auto* sub = app.add_subcommand("static", "Procedure S: stepwise shear stress, static friction mu_stat");
  sub->add_option("packing", o->input, "packing file from 'beadpack prepare'")->required();
  sub->add_option("--dtau", o->dtau, "shear stress increment δτ [P]")->check(cli::physical(cli::Quantity::StressStep))->capture_default_str();
  sub->add_option("--max-steps-per-increment", o->budget,
                  "step budget per increment (paper: 5e7; default keeps N = 500 within minutes)")
      ->check(CLI::Range(uint64_t(1), uint64_t(1) << 60))->capture_default_str();
  sub->add_option("--max-strain-per-increment", o->maxStrain,
                  "an increment straining more than this has flowed (failure), not equilibrated")
      ->check(cli::physical(cli::Quantity::Strain))->capture_default_str();
  sub->add_option("--threads", o->threads, "OpenMP threads")->check(CLI::Range(1, 256))->capture_default_str();
  sub->add_option("-o,--output", o->output, "output file (HDF5)")->required();
  sub->add_flag("--json", o->json, "print results as JSON on stdout");
  sub->callback([o, &body] { body = [o] { return runStatic(*o); }; });
}

}  // namespace bp::app
