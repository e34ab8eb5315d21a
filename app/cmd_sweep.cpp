// beadpack sweep: a parameter sweep of procedure D over inertial numbers
// (and seeds, or sizes), resumable point by point, with fits of Eqs. 12 and 17 (and of the
// N^{-1/2} size effects) and a markdown report with figures next to the paper's numbers.
//
// This file is the sweep runner and its subcommand; the folder and its points are
// app/sweep.h (sweep_folder.cpp), the report's tables sweep_report.cpp, its figures
// sweep_figures.cpp, `beadpack report` cmd_report.cpp.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>

#include "beadpack/procedures.h"
#include "beadpack/reference/paper.h"
#include "presets.h"
#include "quasistatic.h"
#include "run_common.h"
#include "sweep.h"

namespace bp::app {

namespace {

using namespace sweep;

// ---------------------------------------------------------------------------------------
// Options, lists, points
// ---------------------------------------------------------------------------------------
struct SweepOptions {
  std::string preset, inertia, seeds, sizes, strain, output;
  /// N, κ, ζ, threads and the checkpoint cadence: a packing's description (prepare's defaults).
  RunDescription run = packingDescription();
  bool statics = false, dryRun = false, noReport = false, json = false;
  // --quasistatic: procedure Q (beadpack quasistatic) on each packing, the I = 0 point.
  bool quasistatic = false;
  double qDgamma = 1e-3, qStrain = 0.5;
  double discard = 1.0;  // strain always left out of the averages
  double rate = kFirstEstimateRate;  // assumed particle-steps/s per thread for the first estimate
};

/// The flags of `beadpack sweep`, bound to the fields above.
void declareFlags(CLI::App* sub, SweepOptions& o) {
  sub->description("Sweep procedure D over inertial numbers (or sizes), resumable; fits and report");
  sub->add_option("--preset", o.preset, "take the lists from a preset's [sweep], [cell] and [material] tables (flags override)");
  sub->add_option("--inertia", o.inertia, "comma-separated inertial numbers, e.g. 0.3,0.1,0.032,0.01,0.0032");
  cli::addCell(sub, o.run.cell, cli::kN);
  sub->add_option("--sizes", o.sizes, "comma-separated N values (instead of --n), e.g. 500,1372,4000");
  cli::addMaterial(sub, o.run.material, cli::kKappa | cli::kZeta);
  sub->add_option("--seeds", o.seeds, "comma-separated packing seeds (default 1)");
  sub->add_option("--strain", o.strain, "strain per point: 'auto' (10 (I/0.0032)^0.2 within [5, 30]) or a number");
  cli::addThreads(sub, o.run.threads);
  cli::addOutput(sub, o.run.output, cli::kCheckpointEvery);
  sub->add_option("--rate", o.rate, "assumed particle-steps/s per thread for the first time estimate")
      ->check(cli::inRange(1e3, 1e12))->capture_default_str();
  sub->add_option("--discard", o.discard, "strain left out of every average, at least (the start-up transient)")
      ->check(cli::physical(cli::Quantity::StrainStep))->capture_default_str();
  sub->add_flag("--static", o.statics, "also run procedure S on each packing (Table VII, Fig. 10)");
  sub->add_flag("--quasistatic", o.quasistatic,
                "also run procedure Q (beadpack quasistatic) on each packing: the I = 0 point of the report and its fits");
  sub->add_option("--q-dgamma", o.qDgamma, "--quasistatic: strain step of procedure Q (0 < dgamma <= 0.01)")
      ->check(cli::finite())->capture_default_str();
  sub->add_option("--q-strain", o.qStrain, "--quasistatic: strain of each Q run (at least 40 steps; averaged from min(0.2, 0.4 strain))")
      ->check(cli::physical(cli::Quantity::Strain))->capture_default_str();
  sub->add_flag("--dry-run", o.dryRun, "check the input, print the plan and the time estimate, run nothing");
  sub->add_flag("--no-report", o.noReport, "do not write the report at the end");
  cli::addJson(sub, o.json, "print the report's results (points, fits; also DIR/report.json) as JSON on stdout");
  sub->add_option("-o,--output", o.output, "sweep folder (created; reused to resume or extend)")->required();
}

/// `text` read whole as a double (std::stod); false when it is not a number or has a tail.
bool parseWhole(const std::string& text, double& v) {
  size_t pos = 0;
  try {
    v = std::stod(text, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  return pos == text.size();
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace((unsigned char)s.back())) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace((unsigned char)s[i])) ++i;
  return s.substr(i);
}

template <class T>
std::vector<T> parseList(const std::string& text, const char* flag) {
  std::vector<T> out;
  if (trim(text).empty()) throw cli::InputError(std::string(flag) + ": empty list");
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    if (item.empty()) throw cli::InputError(std::string(flag) + ": empty entry in '" + text + "'");
    double v = 0;
    if (!parseWhole(item, v) || !std::isfinite(v))
      throw cli::InputError(std::string(flag) + ": '" + item + "' is not a number");
    if (!(v > 0)) throw cli::InputError(std::string(flag) + ": " + item + " must be > 0");
    if constexpr (std::is_integral_v<T>) {
      if (v != std::floor(v) || v > 1e15) throw cli::InputError(std::string(flag) + ": '" + item + "' is not a whole number");
    }
    for (const T& o : out)
      if ((std::is_integral_v<T> && double(o) == v) || (!std::is_integral_v<T> && std::abs(double(o) / v - 1) < 1e-9))
        throw cli::InputError(std::string(flag) + ": duplicate value " + item);
    out.push_back(T(v));
  }
  return out;
}

/// Strain for I when --strain auto: 10 at I = 0.0032, ∝ I^0.2 (so a point costs ∝ I^-0.8),
/// within [5, 30], rounded to 0.1.
double autoStrain(double I) { return std::round(10 * std::clamp(10.0 * std::pow(I / 0.0032, 0.2), 5.0, 30.0)) / 10; }

/// Adds the Q runs to the manifest's "quasistatic" list (a longer strain extends an entry; a
/// different Δγ for the same packing is refused: one Q run per packing).
void mergeQManifest(nlohmann::json& m, const std::vector<QPoint>& qs) {
  if (!m.contains("quasistatic")) m["quasistatic"] = nlohmann::json::array();
  for (const QPoint& q : qs) {
    bool found = false;
    for (auto& e : m["quasistatic"])
      if (e["n"].get<unsigned>() == q.n && e["seed"].get<unsigned long long>() == q.seed) {
        found = true;
        if (!near(e["dgamma"].get<double>(), q.dgamma))
          throw cli::InputError("the Q run of " + packName(q.n, q.seed) + " in this folder has --q-dgamma " +
                                fmtI(e["dgamma"].get<double>()) + " (this one: " + fmtI(q.dgamma) +
                                "): give that value or use another output folder");
        e["strain"] = std::max(e["strain"].get<double>(), q.strain);
      }
    if (!found) m["quasistatic"].push_back({{"n", q.n}, {"seed", q.seed}, {"dgamma", q.dgamma}, {"strain", q.strain}});
  }
}

/// The sweep's manifest: checks an existing one against κ and ζ and merges the points.
nlohmann::json mergeManifest(const Folder& F, double kappa, double zeta, const std::vector<Point>& pts) {
  nlohmann::json m;
  if (fs::exists(F.manifest())) {
    m = readJsonFile(F.manifest());
    if (!m.contains("kappa") || !m.contains("zeta") || !m.contains("points"))
      throw cli::InputError(F.manifest().string() + " is not a beadpack sweep manifest");
    if (!near(m["kappa"].get<double>(), kappa) || !near(m["zeta"].get<double>(), zeta))
      throw cli::InputError(F.dir.string() + " holds a sweep with kappa = " + fmtI(m["kappa"].get<double>()) +
                            ", zeta = " + fmtI(m["zeta"].get<double>()) + " (this one: kappa = " + fmtI(kappa) +
                            ", zeta = " + fmtI(zeta) + "): use another output folder");
  } else {
    m = {{"beadpack_sweep", 1}, {"kappa", kappa}, {"zeta", zeta}, {"sigma22", 1.0}, {"points", nlohmann::json::array()}};
  }
  for (const Point& p : pts) {
    bool found = false;
    for (auto& q : m["points"])
      if (q["n"].get<unsigned>() == p.n && q["seed"].get<unsigned long long>() == p.seed &&
          near(q["inertia"].get<double>(), p.inertia)) {
        found = true;
        q["strain"] = std::max(q["strain"].get<double>(), p.strain);
      }
    if (!found) m["points"].push_back({{"n", p.n}, {"seed", p.seed}, {"inertia", p.inertia}, {"strain", p.strain}});
  }
  return m;
}

// ---------------------------------------------------------------------------------------
// Running the points
// ---------------------------------------------------------------------------------------
struct PointState {
  Point p;
  double strainNow = 0;  // reached so far (0 = nothing yet)
  bool exists = false, done = false;
  double dt = 0;         // time step
  uint64_t stepsLeft = 0;
};

double gasTimeStep(const RunDescription& prm, unsigned n, unsigned long long seed) {
  RunDescription d = prm;
  d.cell.n = n;
  d.cell.seed = seed;
  System s = makeGasSystem(systemDef(d), assembleDef(d));
  return s.timeStep();
}

/// A sweep packing's description: `prepare`'s (packingDescription) with the sweep's N, seed,
/// κ, ζ and threads.
RunDescription packingParams(unsigned n, unsigned long long seed, double kappa, double zeta, int threads) {
  RunDescription p = packingDescription();
  p.cell.n = n;
  p.material.kappa = kappa;
  p.material.zeta = zeta;
  p.cell.seed = seed;
  p.threads = threads;
  p.version = kVersion;
  return p;
}

/// Procedure O into `path` (from scratch; a packing left unequilibrated by an interruption
/// is redone). Returns false when it did not equilibrate (or was interrupted).
bool preparePacking(const fs::path& path, unsigned n, unsigned long long seed, double kappa, double zeta, int threads,
                    double checkpointSeconds, nlohmann::json& summary) {
  io::RunData run;
  run.params = packingParams(n, seed, kappa, zeta, threads);
  const AssembleDef a = assembleDef(run.params);
  System sys = makeGasSystem(systemDef(run.params), a);
  Checkpointer ckpt(path.string(), checkpointSeconds);
  DriverCallbacks cb;
  cb.progress = [&](const System&) { return !stopRequested(); };
  const auto t0 = std::chrono::steady_clock::now();
  AssembleResult r = runProcedureO(sys, a, cb);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Sample s = measure(sys);
  run.series = {s};
  run.snapshots = {takeSnapshot(sys)};
  run.checkpoint = sys.state();
  summary = stateSummary(s);
  summary["steps"] = r.steps;
  summary["equilibrated"] = r.equilibrated;
  summary["interrupted"] = r.interrupted;
  summary["wall_seconds"] = wall;
  summary["n"] = n;
  summary["kappa"] = kappa;
  summary["zeta"] = zeta;
  summary["seed"] = seed;
  run.resultsJson = summary.dump();
  ckpt.write(run);
  return r.equilibrated;
}

/// Procedure D for one point: new from the packing, or resumed from its checkpoint.
/// Returns true when the target strain was reached. `onProgress(strainDone)` per 500 steps.
bool shearPoint(const Folder& F, const Point& p, int threads, double checkpointSeconds,
                const std::function<void(double, double)>& onProgress, nlohmann::json& result) {
  io::RunData run;
  const fs::path out = F.run(p);
  const bool resume = fs::exists(out);
  if (resume) {
    run = readRunOrFail(out.string());
    if (!run.checkpoint) throw cli::InputError(out.string() + " has no checkpoint to resume from");
    run.params.control.targetStrain = std::max(run.params.control.targetStrain, p.strain);
  } else {
    io::RunData pack = readRunOrFail(F.packing(p.n, p.seed).string());
    run.params = pack.params;
    run.params.control.procedure = "D";
    run.params.control.inertia = p.inertia;
    run.params.control.targetStrain = p.strain;
    run.params.control.pressure = 1.0;  // σ22 = P, the reduced unit
    run.params.output.sampleEvery = 0;
    run.params.output.snapshotEveryStrain = p.strain / 5;
    run.params.threads = threads;
    run.params.source = F.packing(p.n, p.seed).string();
    run.params.version = kVersion;
    run.checkpoint = pack.checkpoint;
  }
  System sys(systemDef(run.params), *run.checkpoint);
  const ShearDef d = shearDef(run.params);
  if (!resume) {
    sys.setControl(shearRateControl(d.inertia, d.sigma22));
    run.snapshots.push_back(takeSnapshot(sys));
  }
  const double start = sys.shearStrain();
  Checkpointer ckpt(out.string(), checkpointSeconds);
  DriverCallbacks cb;
  cb.progressEvery = 500;
  cb.sample = [&](const Sample& s) { run.series.push_back(s); };
  cb.snapshot = [&](const System& s) { run.snapshots.push_back(takeSnapshot(s)); };
  cb.progress = [&](const System& s) {
    const auto& st = s.observables().stress;
    onProgress(s.shearStrain() - start, st.yy != 0 ? -st.xy / st.yy : 0.0);
    return ckpt.checkpointAndContinue(run, s);
  };
  const auto t0 = std::chrono::steady_clock::now();
  ShearResult r = runProcedureD(sys, d, cb);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (run.snapshots.empty() || run.snapshots.back().step != sys.stepCount()) run.snapshots.push_back(takeSnapshot(sys));
  run.checkpoint = sys.state();
  double wallTotal = wall;
  uint64_t stepsTotal = r.steps;
  if (resume && !run.resultsJson.empty()) {
    auto old = nlohmann::json::parse(run.resultsJson, nullptr, false);
    if (!old.is_discarded()) {
      wallTotal += old.value("wall_seconds_total", old.value("wall_seconds", 0.0));
      stepsTotal += old.value("steps_total", old.value("steps", uint64_t(0)));
    }
  }
  result = {{"strain", sys.shearStrain()}, {"target_strain", d.targetStrain}, {"steps", r.steps},
            {"interrupted", r.interrupted}, {"wall_seconds", wall}, {"wall_seconds_total", wallTotal},
            {"steps_total", stepsTotal}, {"output", out.string()},
            {"particle_steps_per_s", wall > 0 ? double(r.steps) * sys.size() / wall : 0.0}};
  run.resultsJson = result.dump();
  ckpt.write(run);
  return !r.interrupted && sys.shearStrain() >= d.targetStrain - 1e-12;
}

// ---------------------------------------------------------------------------------------
// beadpack sweep
// ---------------------------------------------------------------------------------------
/// The sweep's lists after the preset's [cell], [material] and [sweep] tables and the flags over them.
struct SweepLists {
  std::vector<double> inertia;
  std::vector<unsigned long long> seeds{1};
  std::vector<unsigned> sizes;
  double fixedStrain = 0;  // > 0: --strain given as a number; 0: auto
};

/// A fixed --strain, or 0 for "auto".
double parseStrain(const std::string& strain) {
  if (strain == "auto") return 0;
  double v = 0;
  if (!parseWhole(strain, v) || !(v > 0) || !std::isfinite(v) || v > 1e4)
    throw cli::InputError("--strain: '" + strain + "' is neither 'auto' nor a number > 0");
  return v;
}

/// Resolves and checks every list (the preset may also set o.run.cell.n, o.run.material.kappa, o.run.material.zeta).
SweepLists resolveLists(SweepOptions& o, const std::set<std::string>& given) {
  SweepLists l;
  std::string strain = "auto";
  if (!o.preset.empty()) {
    Preset pr = loadPreset(o.preset);
    if (pr.sets("n") && !given.count("--n")) o.run.cell.n = pr.run.cell.n;
    if (pr.sets("kappa") && !given.count("--kappa")) o.run.material.kappa = pr.run.material.kappa;
    if (pr.sets("zeta") && !given.count("--zeta")) o.run.material.zeta = pr.run.material.zeta;
    l.inertia = pr.sweep.inertia;
    if (!pr.sweep.seeds.empty()) l.seeds = pr.sweep.seeds;
    l.sizes = pr.sweep.sizes;
    if (pr.sweep.strain) strain = *pr.sweep.strain;
    if (pr.sets("seed") && pr.sweep.seeds.empty()) l.seeds = {pr.run.cell.seed};
  }
  if (given.count("--inertia")) l.inertia = parseList<double>(o.inertia, "--inertia");
  for (double I : l.inertia) {
    const cli::QuantityRange r = cli::rangeOf(cli::Quantity::Inertia);
    if (I < r.lo || I > r.hi)
      throw cli::InputError("--inertia: " + std::to_string(I) + " is outside the meaningful range of an inertial number, [" +
                            CLI::detail::to_string(r.lo) + ", " + CLI::detail::to_string(r.hi) + "]");
  }
  if (given.count("--seeds")) l.seeds = parseList<unsigned long long>(o.seeds, "--seeds");
  if (given.count("--sizes")) {
    if (given.count("--n")) throw cli::InputError("give either --n or --sizes, not both");
    l.sizes = parseList<unsigned>(o.sizes, "--sizes");
  }
  if (given.count("--strain")) strain = trim(o.strain);
  if (l.inertia.empty()) throw cli::InputError("--inertia: give a list of inertial numbers (e.g. 0.1,0.01) or a --preset with [sweep] inertia");
  for (double I : l.inertia)
    if (!(I > 0) || I > 10) throw cli::InputError("--inertia: " + fmtI(I) + " must be in (0, 10]");
  for (unsigned n : l.sizes)
    if (n < 2) throw cli::InputError("--sizes: N must be >= 2");
  if (l.sizes.empty()) l.sizes = {o.run.cell.n};
  l.fixedStrain = parseStrain(strain);
  if (o.output.empty()) throw cli::InputError("give the sweep folder with -o DIR");
  return l;
}

/// Procedure O's cost on an N-bead packing for the estimate, in particle-steps: ~1e6 steps
/// at κ1, ∝ √κ.
double packingWork(double kappa, unsigned n) { return 1.1e6 * std::sqrt(kappa / reference::kKappa1) * n; }

/// FIRE iterations per procedure-Q step, for the estimate: ≈ 3000 + 13 N at Δγ = 1e-3, ∝ √Δγ
/// (the means of docs/validation.md's procedure-Q runs: N = 500 and 1372 at 1e-3, N = 500 at
/// 1e-4; N = 100: ≈ 4000). A FIRE iteration costs about one step of procedure D (one force
/// evaluation).
double qIterationsPerStep(unsigned n, double dgamma) { return (3000.0 + 13.0 * n) * std::sqrt(dgamma / 1e-3); }

using PackKey = std::pair<unsigned, unsigned long long>;

/// A procedure-Q run of the sweep: the strain reached so far and the steps left.
struct QState {
  QPoint q;
  double strainNow = 0;
  bool exists = false, done = false;
  uint64_t stepsLeft = 0;
  /// Estimated cost in particle-steps (FIRE iterations × N).
  double work() const { return double(stepsLeft) * qIterationsPerStep(q.n, q.dgamma) * q.n; }
};

/// A sweep in progress: its points and packings, the work planned and done.
struct SweepRun {
  const SweepOptions& o;
  Folder F;
  std::vector<PointState> states;
  std::vector<QState> qstates;
  int nQDone = 0;
  bool childInterrupted = false;  // a child (beadpack quasistatic) stopped on SIGINT/SIGTERM
  std::map<PackKey, bool> packReady;  // packing (N, seed) → equilibrated and on disk
  std::set<PackKey> badPacks;         // packings that did not equilibrate
  double work = 0, doneWork = 0;      // particle-steps
  int nDone = 0, nPartial = 0, nNew = 0, nPack = 0, failed = 0;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
  double rate() const { return o.rate * o.run.threads; }
  SweepRun(const SweepOptions& opts, const Folder& folder) : o(opts), F(folder) {}
};

/// Checks every packing and run already in the folder (before anything is touched) and
/// fills R.states and R.packReady.
void checkExisting(SweepRun& R, const std::vector<Point>& pts, const nlohmann::json& manifest) {
  const SweepOptions& o = R.o;
  RunDescription prm0 = packingParams(2, 1, o.run.material.kappa, o.run.material.zeta, o.run.threads);
  for (const Point& p : pts) {
    const fs::path pp = R.F.packing(p.n, p.seed);
    if (!R.packReady.count({p.n, p.seed})) {
      bool ready = false;
      if (fs::exists(pp)) {
        io::RunData d = readRunOrFail(pp.string());
        checkBelongs(d, pp, p.n, p.seed, o.run.material.kappa, o.run.material.zeta, 0);
        ready = isEquilibratedPacking(d);
      }
      R.packReady[{p.n, p.seed}] = ready;
    }
    PointState st;
    st.p = p;
    const fs::path rp = R.F.run(p);
    if (fs::exists(rp)) {
      io::RunData d = readRunOrFail(rp.string());
      checkBelongs(d, rp, p.n, p.seed, o.run.material.kappa, o.run.material.zeta, p.inertia);
      if (!d.checkpoint) throw cli::InputError(rp.string() + " has no checkpoint: remove it to rerun this point");
      st.exists = true;
      st.strainNow = d.checkpoint->strain;
      st.dt = d.checkpoint->dt;
      // A point asked for with a shorter strain than already reached is done (never truncated).
      st.p.strain = std::max(p.strain, d.params.control.targetStrain);
      for (auto& q : manifest["points"])
        if (q["n"].get<unsigned>() == p.n && q["seed"].get<unsigned long long>() == p.seed &&
            near(q["inertia"].get<double>(), p.inertia))
          st.p.strain = std::max(st.p.strain, q["strain"].get<double>());
      st.done = st.strainNow >= st.p.strain - 1e-9;
    }
    if (st.dt == 0) st.dt = gasTimeStep(prm0, p.n, p.seed);
    st.stepsLeft = st.done ? 0 : estimateShearSteps(st.dt, p.inertia, st.p.strain - st.strainNow);
    R.states.push_back(st);
  }
  // Cheap points first.
  std::stable_sort(R.states.begin(), R.states.end(), [](const PointState& a, const PointState& b) {
    if (a.p.n != b.p.n) return a.p.n < b.p.n;
    return a.p.inertia > b.p.inertia;
  });
}

/// --quasistatic: checks the Q run of every packing already in the folder (procedure Q, same
/// N, κ, ζ, seed, Δγ; refused otherwise, nothing touched) and fills R.qstates. A run already
/// past the strain asked for is done (never truncated), as the D points.
void checkExistingQ(SweepRun& R, const std::vector<QPoint>& qs, const nlohmann::json& manifest) {
  const SweepOptions& o = R.o;
  for (const QPoint& q : qs) {
    QState st;
    st.q = q;
    for (const QPoint& m : manifestQPoints(manifest))
      if (m.n == q.n && m.seed == q.seed) st.q.strain = std::max(st.q.strain, m.strain);
    const fs::path qp = R.F.quasistatic(q);
    if (fs::exists(qp)) {
      io::RunData d = readRunOrFail(qp.string());
      checkBelongsQ(d, qp, q, o.run.material.kappa, o.run.material.zeta);
      st.exists = true;
      st.strainNow = d.checkpoint->strain;
      st.q.strain = std::max(st.q.strain, d.params.control.targetStrain);
      st.done = st.strainNow >= st.q.strain - 1e-9;
    }
    const double steps = std::ceil((st.q.strain - st.strainNow) / q.dgamma - 1e-6);
    cli::requireStepEstimate(steps, "quasistatic strain steps of " + q.name());
    st.stepsLeft = st.done ? 0 : uint64_t(std::max(0.0, steps));
    R.qstates.push_back(st);
  }
}

/// The plan and the time estimate, on stderr.
void planAndEstimate(SweepRun& R) {
  const SweepOptions& o = R.o;
  for (auto& [key, ready] : R.packReady)
    if (!ready) {
      ++R.nPack;
      R.work += packingWork(o.run.material.kappa, key.first);
    }
  for (auto& s : R.states) {
    R.work += double(s.stepsLeft) * s.p.n;
    (s.done ? R.nDone : s.exists ? R.nPartial : R.nNew)++;
  }
  int qPartial = 0, qNew = 0;
  for (auto& q : R.qstates) {
    R.work += q.work();
    (q.done ? R.nQDone : q.exists ? qPartial : qNew)++;
  }
  const double rate = R.rate();
  std::fprintf(stderr, "sweep %s: %zu points (%d done, %d to resume, %d new), %d packing(s) to prepare\n",
               o.output.c_str(), R.states.size(), R.nDone, R.nPartial, R.nNew, R.nPack);
  for (auto& s : R.states)
    std::fprintf(stderr, "  %-22s strain %6.2f%s  %s\n", s.p.name().c_str(), s.p.strain,
                 s.done ? "  done" : s.exists ? "  (resume)" : "",
                 s.done ? "" : (std::to_string(s.stepsLeft) + " steps").c_str());
  if (!R.qstates.empty())
    std::fprintf(stderr, "procedure Q (I = 0): %zu run(s) (%d done, %d to resume, %d new)\n", R.qstates.size(),
                 R.nQDone, qPartial, qNew);
  for (auto& q : R.qstates) {
    char est[96] = "";
    if (!q.done)
      std::snprintf(est, sizeof est, "%llu steps of dgamma %g, ~%.2g FIRE iterations", (unsigned long long)q.stepsLeft,
                    q.q.dgamma, double(q.stepsLeft) * qIterationsPerStep(q.q.n, q.q.dgamma));
    std::fprintf(stderr, "  %-22s strain %6.3f%s  %s\n", q.q.name().c_str(), q.q.strain,
                 q.done ? "  done" : q.exists ? "  (resume)" : "", est);
  }
  std::fprintf(stderr, "estimated %s at %.2g particle-steps/s (%d thread%s)%s\n", cli::formatDuration(R.work / rate).c_str(),
               rate, o.run.threads, o.run.threads > 1 ? "s" : "", o.statics ? ", procedure S (--static) not included" : "");
}

/// Procedure O on every packing not yet equilibrated.
void preparePackings(SweepRun& R) {
  const SweepOptions& o = R.o;
  for (auto& [key, ready] : R.packReady) {
    if (ready || stopRequested()) continue;
    std::fprintf(stderr, "preparing %s (procedure O) ...\n", packName(key.first, key.second).c_str());
    nlohmann::json sum;
    const bool ok = preparePacking(R.F.packing(key.first, key.second), key.first, key.second, o.run.material.kappa, o.run.material.zeta, o.run.threads,
                                   o.run.output.checkpointSeconds, sum);
    R.doneWork += packingWork(o.run.material.kappa, key.first);
    std::fprintf(stderr, "  %s: Phi %.5f, z %.3f, %llu steps, %s\n", ok ? "equilibrated" : "NOT equilibrated",
                 sum.value("phi", 0.0), sum.value("z", 0.0), (unsigned long long)sum.value("steps", uint64_t(0)),
                 cli::formatDuration(sum.value("wall_seconds", 0.0)).c_str());
    if (!ok) {
      R.badPacks.insert(key);
      if (!stopRequested()) ++R.failed;
    }
  }
}

/// Procedure D on one point (the k-th of `todo`), then its analysis.
void runOnePoint(SweepRun& R, const PointState& s, int k, int todo, cli::Progress& bar) {
  const SweepOptions& o = R.o;
  const double left = std::max(R.work - R.doneWork, 0.0);
  const double measured = R.doneWork > 0 && R.elapsed() > 5 ? R.doneWork / R.elapsed() : R.rate();
  std::fprintf(stderr, "[%d/%d] %s: strain %.2f -> %.2f, %llu steps (~%s); sweep left ~%s\n", k, todo,
               s.p.name().c_str(), s.strainNow, s.p.strain, (unsigned long long)s.stepsLeft,
               cli::formatDuration(double(s.stepsLeft) * s.p.n / measured).c_str(),
               cli::formatDuration(left / measured).c_str());
  nlohmann::json res;
  const double span = s.p.strain - s.strainNow, base = R.doneWork;
  const double pw = double(s.stepsLeft) * s.p.n;
  const bool ok = shearPoint(R.F, s.p, o.run.threads, o.run.output.checkpointSeconds,
                             [&](double dg, double mu) {
                               char extra[96];
                               std::snprintf(extra, sizeof extra, " %s strain %.3f mu %.3f", s.p.name().c_str(),
                                             s.strainNow + dg, mu);
                               bar.update(base + pw * std::min(1.0, dg / span), extra);
                             },
                             res);
  bar.finish();
  R.doneWork = base + pw;
  std::fprintf(stderr, "       %s at strain %.3f in %s (%.2e particle-steps/s)\n",
               ok ? "reached" : "stopped", res["strain"].get<double>(),
               cli::formatDuration(res["wall_seconds"].get<double>()).c_str(), res["particle_steps_per_s"].get<double>());
  if (!ok) return;
  io::RunData run = readRunOrFail(R.F.run(s.p).string());
  try {
    const CachedAnalysis a = pointAnalysis(R.F, s.p, run, o.discard);
    const analysis::SteadyState& st = a.steady();
    std::fprintf(stderr, "       mu* = %.4f ± %.4f, Phi = %.5f ± %.5f, z = %.3f\n", st.mu.mean, st.mu.error, st.phi.mean,
                 st.phi.error, st.z.mean);
  } catch (const cli::InputError& e) {
    std::fprintf(stderr, "       analysis failed: %s\n", e.what());
  }
}

/// Procedure D on every unfinished point whose packing is ready (until a stop request).
void runPoints(SweepRun& R, cli::Progress& bar) {
  int k = 0;
  const int todo = R.nPartial + R.nNew;
  for (auto& s : R.states) {
    if (s.done) continue;
    if (stopRequested()) break;
    ++k;
    if (R.badPacks.count({s.p.n, s.p.seed})) {
      std::fprintf(stderr, "[%d/%d] %s: skipped (packing not equilibrated)\n", k, todo, s.p.name().c_str());
      continue;
    }
    runOnePoint(R, s, k, todo, bar);
  }
}

/// This executable (so that a child runs the same build).
std::string selfExe() {
  std::error_code ec;
  std::string self = fs::read_symlink("/proc/self/exe", ec).string();
  return self.empty() ? "beadpack" : self;
}

/// Runs `beadpack ARGS...` (this executable) as a child with stdout into `stdoutFile` (stderr,
/// the child's progress, stays ours) and waits for it. A stop request of ours (SIGINT/SIGTERM
/// to this process only) is passed on as SIGINT, so the child checkpoints and exits 130, as
/// it does on a terminal's Ctrl-C. Returns the child's exit code (128 + signal if killed).
int runSelf(const std::vector<std::string>& args, const fs::path& stdoutFile) {
  std::vector<std::string> argv{selfExe()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, stdoutFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, argv[0].c_str(), &fa, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  bool forwarded = false;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (stopRequested() && !forwarded) kill(pid, SIGINT), forwarded = true;
    usleep(50000);
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
}

/// Static runs (procedure S) on each packing, as a child `beadpack static` (resumed from its
/// checkpoint when one is there).
void runStatics(SweepRun& R) {
  const SweepOptions& o = R.o;
  fs::create_directories(R.F.dir / "static");
  for (auto& [key, ready] : R.packReady) {
    if (R.badPacks.count(key) || stopRequested()) continue;
    const fs::path sp = R.F.statics(key.first, key.second);
    bool resume = false;
    if (fs::exists(sp)) {
      io::RunData d = readRunOrFail(sp.string());
      auto j = nlohmann::json::parse(d.resultsJson, nullptr, false);
      if (!j.is_discarded() && j.value("complete", false)) continue;
      resume = d.staticProgress && d.checkpoint && !d.staticProgress->state.finished;
      if (!resume) fs::remove(sp);  // written before procedure S could resume: restart it
    }
    std::fprintf(stderr, "procedure S on %s%s ...\n", packName(key.first, key.second).c_str(),
                 resume ? " (resumed from its checkpoint)" : "");
    const std::vector<std::string> args =
        resume ? std::vector<std::string>{"static", "--resume", sp.string(), "--json"}
               : std::vector<std::string>{"static", R.F.packing(key.first, key.second).string(), "--threads",
                                          std::to_string(o.run.threads), "--json", "-o", sp.string()};
    const int rc = runSelf(args, sp.string() + ".json");
    if (rc == 130) R.childInterrupted = true;
    else if (rc != 0) std::fprintf(stderr, "  procedure S failed (rc %d)\n", rc), ++R.failed;
  }
}

/// Procedure Q on each packing (--quasistatic): `beadpack quasistatic` as a child — the same
/// command, driver and run file as by hand — new from the packing, or `--resume`d from its
/// checkpoint up to the strain asked for. Exit 3 (steps that did not converge within the FIRE
/// budget) keeps the run: the report counts those steps. Then the run's analysis.
void runQuasistaticRuns(SweepRun& R) {
  const SweepOptions& o = R.o;
  fs::create_directories(R.F.dir / "quasistatic");
  for (QState& s : R.qstates) {
    if (s.done) continue;
    if (stopRequested() || R.childInterrupted) break;
    if (R.badPacks.count({s.q.n, s.q.seed})) {
      std::fprintf(stderr, "procedure Q on %s: skipped (packing not equilibrated)\n", packName(s.q.n, s.q.seed).c_str());
      continue;
    }
    const fs::path qp = R.F.quasistatic(s.q);
    const std::string strain = fmtI(s.q.strain), threads = std::to_string(o.run.threads),
                      every = fmtI(o.run.output.checkpointSeconds);
    std::vector<std::string> args{"quasistatic"};
    if (s.exists)
      args.insert(args.end(), {"--resume", qp.string()});
    else
      args.insert(args.end(), {R.F.packing(s.q.n, s.q.seed).string(), "--dgamma", fmtI(s.q.dgamma), "-o", qp.string()});
    args.insert(args.end(), {"--strain", strain, "--threads", threads, "--checkpoint-every", every, "--json"});
    std::fprintf(stderr, "procedure Q on %s: strain %.4f -> %.4f, %llu steps of %g (~%s)%s\n",
                 packName(s.q.n, s.q.seed).c_str(), s.strainNow, s.q.strain, (unsigned long long)s.stepsLeft,
                 s.q.dgamma, cli::formatDuration(s.work() / R.rate()).c_str(), s.exists ? ", resumed" : "");
    const int rc = runSelf(args, qp.string() + ".json");
    R.doneWork += s.work();
    if (rc == 130) {
      R.childInterrupted = true;
      break;
    }
    if (rc != 0 && rc != 3) {
      std::fprintf(stderr, "  procedure Q failed (rc %d)\n", rc);
      ++R.failed;
      continue;
    }
    if (rc == 3) std::fprintf(stderr, "  some steps did not converge within the FIRE budget (kept, counted in the report)\n");
    try {
      io::RunData run = readRunOrFail(qp.string());
      const CachedAnalysis a = qAnalysis(R.F, s.q, run);
      const analysis::SteadyState& st = a.steady();
      std::fprintf(stderr, "  mu_Q = %.4f ± %.4f, Phi_Q = %.5f ± %.5f, z = %.3f (from strain %.3f)\n", st.mu.mean,
                   st.mu.error, st.phi.mean, st.phi.error, st.z.mean, st.window.fromStrain);
    } catch (const cli::InputError& e) {
      std::fprintf(stderr, "  analysis failed: %s\n", e.what());
    }
  }
}

/// --q-dgamma and --q-strain: only with --quasistatic; Δγ in (0, 0.01] as `beadpack
/// quasistatic` requires; at least kQMinSteps steps (the average needs rows after the start-up).
void checkQOptions(const SweepOptions& o, const std::set<std::string>& given) {
  for (const char* f : {"--q-dgamma", "--q-strain"})
    if (given.count(f) && !o.quasistatic) throw cli::InputError(std::string(f) + " belongs to --quasistatic");
  if (!o.quasistatic) return;
  requireQuasistaticStrainStep(o.qDgamma, "--q-dgamma");
  if (!(o.qStrain >= kQMinSteps * o.qDgamma * (1 - 1e-9)))
    throw cli::InputError("--q-strain " + fmtI(o.qStrain) + " is fewer than " + fmtI(kQMinSteps) +
                          " steps of --q-dgamma " + fmtI(o.qDgamma) + " (the average of a Q run needs them)");
}

int runSweep(const SweepOptions& o0, const std::set<std::string>& given, const std::string& command) {
  SweepOptions o = o0;
  checkQOptions(o, given);
  const SweepLists lists = resolveLists(o, given);
  Folder F{fs::path(o.output)};
  // The output guard (io/output_guard.h), dry run included: a folder or a new name whose
  // parent accepts it; the manifest and report must be regular files or new; one sweep at a
  // time per folder (lock on its manifest).
  io::checkOutputFolder(o.output, false);
  if (fs::is_directory(F.dir))
    for (const fs::path& f : {F.manifest(), F.dir / "report.md", F.dir / "report.json"}) io::checkOutputFile(f.string());
  io::OutputLock sweepLock;
  if (fs::is_directory(F.dir)) sweepLock = io::OutputLock(F.manifest().string());
  std::vector<Point> pts;
  for (unsigned n : lists.sizes)
    for (auto s : lists.seeds)
      for (double I : lists.inertia) pts.push_back({n, s, I, lists.fixedStrain > 0 ? lists.fixedStrain : autoStrain(I)});

  std::vector<QPoint> qs;
  if (o.quasistatic)
    for (unsigned n : lists.sizes)
      for (auto s : lists.seeds) qs.push_back({n, s, o.qDgamma, o.qStrain});

  // Check everything already there before touching anything.
  nlohmann::json manifest = mergeManifest(F, o.run.material.kappa, o.run.material.zeta, pts);
  mergeQManifest(manifest, qs);
  SweepRun R(o, F);
  checkExisting(R, pts, manifest);
  checkExistingQ(R, qs, manifest);
  planAndEstimate(R);
  if (o.dryRun) return 0;

  if (!fs::is_directory(F.dir)) {
    io::checkOutputFolder(o.output, true);
    sweepLock = io::OutputLock(F.manifest().string());
  }
  fs::create_directories(F.dir / "packings");
  fs::create_directories(F.dir / "runs");
  fs::create_directories(F.dir / "analysis");
  manifest["last_command"] = command;
  writeTextAtomic(F.manifest(), manifest.dump(1));
  installStopHandler();

  cli::Progress bar("sweep", std::max(R.work, 1.0));
  R.t0 = std::chrono::steady_clock::now();
  preparePackings(R);
  runPoints(R, bar);
  if (!stopRequested()) runQuasistaticRuns(R);
  if (o.statics && !stopRequested() && !R.childInterrupted) runStatics(R);
  if (stopRequested() || R.childInterrupted) {
    std::fprintf(stderr, "interrupted after %s: checkpoint written; run the same command to resume\n",
                 cli::formatDuration(R.elapsed()).c_str());
    return 130;
  }
  if (!o.noReport) {
    nlohmann::json j = writeReport(F, command, o.discard);
    std::fprintf(o.json ? stderr : stdout, "wrote %s (sweep took %s)\n", (F.dir / "report.md").string().c_str(),
                 cli::formatDuration(R.elapsed()).c_str());
    if (o.json) cli::printJson(j);
  }
  return R.failed ? 3 : 0;
}

// The sweep as the command line asks it: the list flags given override the preset's.
int runSweepCommand(const SweepOptions& o, const CLI::App& sub) {
  std::set<std::string> given;
  for (const char* f : {"--inertia", "--n", "--sizes", "--kappa", "--zeta", "--seeds", "--strain", "--q-dgamma", "--q-strain"})
    if (sub.count(f) > 0) given.insert(f);
  return runSweep(o, given, cli::commandLine());
}

}  // namespace

void addSweep(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<SweepOptions>(app, body, "sweep", declareFlags, runSweepCommand);
}

}  // namespace bp::app
