#include "run_common.h"
#include "shear_start.h"

#include <cmath>
#include <csignal>
#include <filesystem>

#include "beadpack/reference/paper.h"

namespace bp::app {

namespace {
volatile std::sig_atomic_t gStop = 0;
void onSignal(int) { gStop = 1; }
}  // namespace

RunDescription packingDescription() {
  RunDescription d;
  d.control.procedure = "O";
  // The command-level default of a packing's κ: the paper's κ1 (its main series, Tables III-IX;
  // docs/cli.md, "Defaults"). A packing fixes κ for every run sheared from it.
  d.material.kappa = reference::kKappa1;
  d.control.stepBudget = defaultStepBudget("O");
  return d;
}

void installStopHandler() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stopRequested() { return gStop != 0; }

io::RunData readRunOrFail(const std::string& path) {
  try {
    return io::readUsableRunFile(path);
  } catch (const io::FileError& e) {
    throw cli::InputError(e.what());
  }
}

void requireOutputFolder(const std::string& path, const std::vector<std::string>& inputs) {
  io::checkOutputFile(path, inputs);
}

io::OutputLock guardOutput(const std::string& path, const std::vector<std::string>& inputs) {
  io::checkOutputFile(path, inputs);
  return io::OutputLock(path);
}

bool Checkpointer::due() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= interval_;
}

void Checkpointer::write(const io::RunData& run) {
  // A state that became non-finite is never written over the last good checkpoint.
  if (const std::string why = io::nonFiniteIn(run); !why.empty()) {
    std::error_code ec;
    throw cli::NotReachedError("the simulation state became non-finite (" + why + "); " +
                               (std::filesystem::exists(path_, ec) ? "the last good checkpoint in '" + path_ + "' is kept"
                                                                   : std::string("nothing was written")));
  }
  io::writeRunFile(path_, run);
  last_ = std::chrono::steady_clock::now();
}

bool Checkpointer::checkpointAndContinue(io::RunData& run, const System& s) {
  const auto& st = s.observables().stress;
  if (!std::isfinite(st.xx + st.yy + st.zz + st.xy + st.xz + st.yz) || !std::isfinite(s.packingFraction())) {
    std::error_code ec;
    throw cli::NotReachedError("the stress became non-finite at strain " + std::to_string(s.shearStrain()) +
                               "; " + (std::filesystem::exists(path_, ec) ? "the last good checkpoint in '" + path_ + "' is kept"
                                                                      : std::string("nothing was written")));
  }
  return checkpointAndContinue(run, [&s] { return s.state(); });
}

bool Checkpointer::checkpointAndContinue(io::RunData& run, const std::function<SystemState()>& state) {
  if (due()) {
    run.checkpoint = state();
    write(run);
  }
  return !stopRequested();
}

bool isEquilibratedPacking(const io::RunData& d) {
  if (d.params.control.procedure != "O" || !d.checkpoint || d.resultsJson.empty()) return false;
  auto j = nlohmann::json::parse(d.resultsJson, nullptr, false);
  return !j.is_discarded() && j.value("equilibrated", false);
}

void requirePackingAndOutput(const std::string& input, const std::string& output) {
  if (input.empty()) throw cli::InputError("give a packing file (from 'beadpack prepare') or --resume RUN");
  if (output.empty()) throw cli::InputError("give an output file with -o");
}

io::RunData runFromPacking(const std::string& input, const std::string& procedure, int threads, bool force,
                           bool canForce) {
  io::RunData pack = readRunOrFail(input);
  if (!force && !isEquilibratedPacking(pack))
    throw cli::InputError("'" + input + "' is not an equilibrated packing from procedure O" +
                          (canForce ? " (--force to shear it anyway)" : ""));
  if (!pack.checkpoint) throw cli::InputError("'" + input + "' holds no checkpoint (state) to shear");
  io::RunData run;
  run.params = pack.params;
  run.params.control.procedure = procedure;
  run.params.threads = threads;
  run.params.source = input;
  run.params.version = kVersion;
  run.checkpoint = pack.checkpoint;
  return run;
}

double staticFrictionOf(const std::string& path) {
  io::RunData run = readRunOrFail(path);
  if (run.params.control.procedure != "S") throw cli::InputError("'" + path + "' is not a procedure-S run (beadpack static)");
  auto j = nlohmann::json::parse(run.resultsJson.empty() ? "{}" : run.resultsJson, nullptr, false);
  if (j.is_discarded() || !j.value("complete", false) || !j.contains("mu_stat"))
    throw cli::InputError("'" + path + "' did not reach tau_max (procedure S incomplete)");
  return j["mu_stat"].get<double>();
}

nlohmann::json stateSummary(const Sample& s) {
  nlohmann::json j;
  j["phi"] = s.phi;
  j["z"] = s.z;
  j["z_backbone"] = s.zBackbone;
  j["rattlers"] = s.pn[0];
  j["p_n"] = std::vector<double>(s.pn.begin(), s.pn.end());
  j["stress"] = {{"xx", s.stress.xx}, {"yy", s.stress.yy}, {"zz", s.stress.zz},
                 {"xy", s.stress.xy}, {"xz", s.stress.xz}, {"yz", s.stress.yz}};
  j["mu"] = s.mu;
  j["fabric"] = {{"F12", s.fabric.xy}, {"F11_F22", s.fabric.xx - s.fabric.yy}, {"F33", s.fabric.zz - 1.0 / 3.0}};
  j["max_net_force"] = s.maxNetForce;
  j["contacts"] = s.contacts;
  j["strain"] = s.strain;
  j["steps"] = s.step;
  return j;
}

System affineStart(const SystemDef& def, const System& sys, double shearRate) {
  SystemState st = sys.state();
  const double L1 = st.edges[0].value(), L2 = st.edges[1].value(), dt = st.dt;
  for (size_t row = 0; row < st.gear[0].size(); ++row)
    st.gear[3][row] = dt * shearRate * L2 * (st.gear[1][row] - 0.5) / L1;
  st.offset.x[1] = dt * shearRate * L2;
  return System(def, st);
}

}  // namespace bp::app
