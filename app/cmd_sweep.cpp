// beadpack sweep / beadpack report: a parameter sweep of procedure D over inertial numbers
// (and seeds, or sizes), resumable point by point, with fits of Eqs. 12 and 17 (and of the
// N^{-1/2} size effects) and a markdown report with figures next to the paper's numbers.
//
// Folder layout (all under -o DIR):
//   sweep.json                      the sweep's parameters (κ, ζ, ...) and its points
//   packings/N<n>-s<seed>.h5        procedure O packings (reused when present)
//   runs/N<n>-s<seed>-I<I>.h5       procedure D runs (checkpointed; resumed when partial)
//   analysis/N<n>-s<seed>-I<I>.json the analysis of a finished run (cache)
//   static/N<n>-s<seed>.h5          procedure S runs (--static), if any
//   report.md, fig*.png             the report (`beadpack report DIR` rebuilds it)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "analysis.h"
#include "beadpack/fit.h"
#include "beadpack/procedures.h"
#include "presets.h"
#include "report_figures.h"
#include "run_common.h"

namespace fs = std::filesystem;

namespace bp::app {

namespace {

// ---------------------------------------------------------------------------------------
// The paper's numbers (Peyneau & Roux 2008), for the comparison tables and figures.
// ---------------------------------------------------------------------------------------
constexpr double kKappa1 = 39000, kKappa2 = 8400;
struct PaperMu { double inertia, mu1, err1, mu2, err2; };  // Table III, N = 4000
const PaperMu kTable3[] = {{5.6e-4, 0.1250, 0.0006, 0.1225, 0.0003}, {5.6e-3, 0.1571, 0.0004, 0.1554, 0.0003},
                           {5.6e-2, 0.2435, 0.0003, 0.2428, 0.0002}, {5.6e-1, 0.5031, 0.0009, 0.5049, 0.0004}};
struct PaperT4 { double inertia; unsigned n; double mu, dmu, mu100, phi, dphi, phi100; };  // Table IV, κ1
const PaperT4 kTable4[] = {
    {3.2e-5, 500, 0.1169, 0.3100, 0.2188, 0.6367, 0.0022, 0.6403}, {3.2e-5, 1372, 0.1101, 0.1907, 0.1609, 0.6380, 0.0015, 0.6408},
    {3.2e-5, 4000, 0.1090, 0.1245, 0.1431, 0.6387, 0.0008, 0.6404}, {3.2e-4, 500, 0.1432, 1.263, 0.8378, 0.6738, 0.0178, 0.7148},
    {3.2e-4, 1372, 0.1209, 0.1689, 0.1779, 0.6365, 0.0016, 0.6390}, {3.2e-4, 4000, 0.1197, 0.1002, 0.1519, 0.6368, 0.0010, 0.6388},
    {3.2e-3, 500, 0.1473, 0.2091, 0.2275, 0.6316, 0.0027, 0.6360}, {3.2e-3, 1372, 0.1457, 0.1293, 0.1966, 0.6322, 0.0016, 0.6346},
    {3.2e-3, 4000, 0.1458, 0.0764, 0.1752, 0.6323, 0.0009, 0.6338}, {3.2e-2, 500, 0.2112, 0.2045, 0.3317, 0.6193, 0.0025, 0.6234},
    {3.2e-2, 1372, 0.2123, 0.1197, 0.2802, 0.6197, 0.0015, 0.6223}, {3.2e-2, 4000, 0.2125, 0.0694, 0.2517, 0.6200, 0.0009, 0.6215}};
// Table IV's error bars on μ* "lie within 1e-4 and 1e-3": we take 5e-4; on Φ, 2e-4 (Table VI's).
constexpr double kTable4MuErr = 5e-4, kPaperPhiErr = 2e-4;
struct PaperFit { double p0, e0, a, ea, c, ec; };
const PaperFit kTable5[2] = {{0.101, 0.004, 0.38, 0.04, 0.40, 0.07}, {0.100, 0.003, 0.39, 0.02, 0.42, 0.03}};  // κ1, κ2
const PaperFit kTable6[2] = {{0.6398, 2e-4, 0.39, 0.01, 0.1786, 8e-4}, {0.6405, 2e-4, 0.42, 0.02, 0.2038, 3e-4}};
struct PaperStat { unsigned n, samples; double mu, sd; };  // Table VII (κ1 and κ2 aggregated)
const PaperStat kTable7[] = {{256, 4, 0.246, 0.022}, {500, 4, 0.210, 0.007}, {1372, 6, 0.169, 0.004}, {2048, 6, 0.154, 0.004},
                             {2916, 6, 0.145, 0.007}, {4000, 10, 0.136, 0.007}, {8788, 6, 0.122, 0.005}};
struct PaperPn { double inertia; double p[11]; };  // Table VIII, κ1, N = 1372, percent
const PaperPn kTable8[] = {{0.32, {30.0, 21.8, 21.8, 17.9, 7.40, 1.1, 0, 0, 0, 0, 0}},
                           {0.032, {4.0, 5.3, 9.3, 19.1, 30.0, 21.3, 8.6, 2.1, 0.3, 0, 0}},
                           {0.0032, {1.6, 1.4, 2.2, 6.7, 22.1, 28.4, 22.3, 11.2, 3.4, 0.5, 0}},
                           {3.2e-4, {1.2, 0.6, 0.6, 2.1, 15.7, 26.2, 27.0, 17.9, 7.2, 1.5, 0.1}},
                           {3.2e-5, {1.2, 0.2, 0.2, 0.6, 12.6, 24.1, 28.3, 21.1, 9.4, 2.2, 0.2}}};
const double kPnStatic[2][11] = {{1.3, 0, 0, 0, 10.8, 22.7, 29.1, 23.1, 10.2, 2.5, 0.3},
                                 {1.2, 0, 0, 0, 9.3, 21.6, 29.4, 23.7, 11.4, 3.0, 0.3}};
struct PaperF12 { double inertia, f1, f2; };  // Table IX, |F12|, N = 4000
const PaperF12 kTable9[] = {{5.6e-4, 0.0248883, 0.0229216}, {5.6e-3, 0.0368044, 0.0333569},
                            {5.6e-2, 0.0648169, 0.0594749}, {5.6e-1, 0.125109, 0.11695}};

int paperKappa(double kappa) { return std::abs(std::log(kappa / kKappa1)) <= std::abs(std::log(kappa / kKappa2)) ? 0 : 1; }
const char* kappaName(int k) { return k == 0 ? "κ1 = 39000" : "κ2 = 8400"; }
bool sameI(double a, double b) { return std::abs(a / b - 1) < 0.01; }

/// The paper's μ* at I for κ: Table IV where (I, N) match at κ1, else Table III (exact, or
/// interpolated as a power law in μ* − μ0 between the bracketing entries).
struct Ref { double value = NAN, err = NAN; std::string source; };
Ref paperMu(double I, unsigned n, double kappa) {
  const int k = paperKappa(kappa);
  if (k == 0)
    for (const auto& t : kTable4)
      if (sameI(t.inertia, I) && t.n == n) return {t.mu, kTable4MuErr, "Table IV"};
  auto mu = [&](const PaperMu& t) { return k == 0 ? t.mu1 : t.mu2; };
  auto er = [&](const PaperMu& t) { return k == 0 ? t.err1 : t.err2; };
  for (const auto& t : kTable3)
    if (sameI(t.inertia, I)) return {mu(t), er(t), "Table III"};
  for (size_t i = 0; i + 1 < std::size(kTable3); ++i) {
    const auto &a = kTable3[i], &b = kTable3[i + 1];
    if (I > a.inertia && I < b.inertia) {
      const double m0 = kTable5[k].p0, s = std::log(I / a.inertia) / std::log(b.inertia / a.inertia);
      const double v = m0 + std::exp((1 - s) * std::log(mu(a) - m0) + s * std::log(mu(b) - m0));
      return {v, (1 - s) * er(a) + s * er(b), "Table III interp."};
    }
  }
  return {NAN, NAN, "—"};
}
/// The paper's Φ at I: Table IV at κ1 where (I, N) match, else Eq. 17 with Table VI.
Ref paperPhi(double I, unsigned n, double kappa) {
  const int k = paperKappa(kappa);
  if (k == 0)
    for (const auto& t : kTable4)
      if (sameI(t.inertia, I) && t.n == n) return {t.phi, kPaperPhiErr, "Table IV"};
  const auto& f = kTable6[k];
  return {1.0 / (1.0 / f.p0 + f.c * std::pow(I, f.a)), kPaperPhiErr, I <= 0.01 ? "Eq. 17" : "Eq. 17 (I > 0.01)"};
}

// ---------------------------------------------------------------------------------------
// Options, lists, points
// ---------------------------------------------------------------------------------------
struct SweepOptions {
  std::string preset, inertia, seeds, sizes, strain, output;
  unsigned n = 1372;
  double kappa = 39000, zeta = 0.98;
  int threads = 1;
  bool statics = false, dryRun = false, noReport = false, json = false;
  double checkpointSeconds = 120;
  double discard = 1.0;  // strain always left out of the averages
  double rate = 6e6;  // assumed particle-steps/s per thread for the first estimate
};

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
    size_t pos = 0;
    double v = 0;
    try {
      v = std::stod(item, &pos);
    } catch (const std::exception&) {
      pos = 0;
    }
    if (pos != item.size() || !std::isfinite(v))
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

std::string fmtI(double I) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", I);
  return b;
}
std::string packName(unsigned n, unsigned long long seed) { return "N" + std::to_string(n) + "-s" + std::to_string(seed); }

struct Point {
  unsigned n = 0;
  unsigned long long seed = 1;
  double inertia = 0, strain = 0;
  std::string name() const { return packName(n, seed) + "-I" + fmtI(inertia); }
};

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

// ---------------------------------------------------------------------------------------
// The sweep folder
// ---------------------------------------------------------------------------------------
struct Folder {
  fs::path dir;
  fs::path manifest() const { return dir / "sweep.json"; }
  fs::path packing(unsigned n, unsigned long long s) const { return dir / "packings" / (packName(n, s) + ".h5"); }
  fs::path run(const Point& p) const { return dir / "runs" / (p.name() + ".h5"); }
  fs::path analysis(const Point& p) const { return dir / "analysis" / (p.name() + ".json"); }
  fs::path statics(unsigned n, unsigned long long s) const { return dir / "static" / (packName(n, s) + ".h5"); }
};

void writeTextAtomic(const fs::path& path, const std::string& text) { io::writeTextAtomically(path.string(), text); }

nlohmann::json readJsonFile(const fs::path& p) {
  std::ifstream f(p);
  if (!f) throw cli::InputError("cannot read " + p.string());
  auto j = nlohmann::json::parse(f, nullptr, false);
  if (j.is_discarded()) throw cli::InputError(p.string() + " is not valid JSON");
  return j;
}

/// Checks that an existing run or packing file belongs to this sweep (same N, κ, ζ, seed
/// and, for a run, I). Throws InputError (exit 2) otherwise: nothing is overwritten.
void checkBelongs(const io::RunData& d, const fs::path& path, unsigned n, unsigned long long seed, double kappa,
                  double zeta, double inertia) {
  std::string why;
  if (d.params.n != n) why = "N = " + std::to_string(d.params.n);
  else if (!near(d.params.kappa, kappa)) why = "kappa = " + fmtI(d.params.kappa);
  else if (!near(d.params.zeta, zeta)) why = "zeta = " + fmtI(d.params.zeta);
  else if (d.params.seed != seed) why = "seed = " + std::to_string(d.params.seed);
  else if (inertia > 0 && (d.params.procedure != "D" || !near(d.params.inertia, inertia)))
    why = "procedure " + d.params.procedure + ", I = " + fmtI(d.params.inertia);
  if (!why.empty())
    throw cli::InputError(path.string() + " belongs to another sweep (" + why +
                          "): use another output folder; nothing was overwritten");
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

std::vector<Point> manifestPoints(const nlohmann::json& m) {
  std::vector<Point> pts;
  for (const auto& q : m["points"])
    pts.push_back({q["n"].get<unsigned>(), q["seed"].get<unsigned long long>(), q["inertia"].get<double>(),
                   q["strain"].get<double>()});
  std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) {
    if (a.n != b.n) return a.n < b.n;
    if (a.seed != b.seed) return a.seed < b.seed;
    return a.inertia > b.inertia;
  });
  return pts;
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

double gasTimeStep(const io::RunParameters& prm, unsigned n, unsigned long long seed) {
  AssembleDef a;
  a.n = n;
  a.phi0 = prm.phi0;
  a.seed = seed;
  System s = makeGasSystem(systemDefFrom(prm), a);
  return s.timeStep();
}

io::RunParameters packingParams(unsigned n, unsigned long long seed, double kappa, double zeta, int threads) {
  io::RunParameters p;
  p.procedure = "O";
  p.n = n;
  p.kappa = kappa;
  p.zeta = zeta;
  p.seed = seed;
  p.pressure = 1.0;
  p.maxStepsPerIncrement = 20000000;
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
  AssembleDef a;
  a.n = n;
  a.phi0 = run.params.phi0;
  a.seed = seed;
  a.maxSteps = run.params.maxStepsPerIncrement;
  System sys = makeGasSystem(systemDefFrom(run.params), a);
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
    run.params.targetStrain = std::max(run.params.targetStrain, p.strain);
  } else {
    io::RunData pack = readRunOrFail(F.packing(p.n, p.seed).string());
    run.params = pack.params;
    run.params.procedure = "D";
    run.params.inertia = p.inertia;
    run.params.targetStrain = p.strain;
    run.params.pressure = 1.0;
    run.params.sampleEvery = 0;
    run.params.snapshotEveryStrain = p.strain / 5;
    run.params.threads = threads;
    run.params.source = F.packing(p.n, p.seed).string();
    run.params.version = kVersion;
    run.checkpoint = pack.checkpoint;
  }
  System sys(systemDefFrom(run.params), *run.checkpoint);
  ShearDef d;
  d.inertia = run.params.inertia;
  d.sigma22 = run.params.pressure;
  d.targetStrain = run.params.targetStrain;
  d.sampleEvery = run.params.sampleEvery;
  d.snapshotEveryStrain = run.params.snapshotEveryStrain;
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

/// Analysis of a finished run, cached in analysis/NAME.json (recomputed when the run moved on).
/// The steady part starts where `analyze` detects it, but never before `discard` (the start-up
/// transient, γ ≲ 0.2–0.5, is shorter than the detector's 5 % step in long runs).
nlohmann::json pointAnalysis(const Folder& F, const Point& p, const io::RunData& run, double discard) {
  const fs::path cache = F.analysis(p);
  const double strain = run.checkpoint ? run.checkpoint->strain : 0.0;
  if (fs::exists(cache)) {
    auto j = readJsonFile(cache);
    if (j.contains("_strain_reached") && near(j["_strain_reached"].get<double>(), strain) &&
        j.contains("_discard") && near(j["_discard"].get<double>(), discard))
      return j;
  }
  nlohmann::json j = analyzeRun(run, F.run(p).string());
  if (j["steady_from_strain"].get<double>() < discard && discard < 0.8 * strain) {
    AnalysisOptions ao;
    ao.fromStrain = discard;
    const bool detected = j["steady_detected"].get<bool>();
    j = analyzeRun(run, F.run(p).string(), ao);
    j["steady_detected"] = detected;
  }
  j["_strain_reached"] = strain;
  j["_discard"] = discard;
  if (!run.resultsJson.empty()) {
    auto r = nlohmann::json::parse(run.resultsJson, nullptr, false);
    if (!r.is_discarded()) {
      j["_wall_seconds"] = r.value("wall_seconds_total", r.value("wall_seconds", 0.0));
      j["_steps"] = r.value("steps_total", r.value("steps", uint64_t(0)));
    }
  }
  writeTextAtomic(cache, j.dump(1));
  return j;
}

// ---------------------------------------------------------------------------------------
// The report
// ---------------------------------------------------------------------------------------
struct Row {  // one (N, I), averaged over seeds
  unsigned n = 0;
  double inertia = 0;
  int seeds = 0;
  double mu = 0, muErr = 0, phi = 0, phiErr = 0, z = 0, zErr = 0, f12 = 0, f12Err = 0, f1122 = 0, f1122Err = 0,
         f33 = 0, f33Err = 0, dmu = 0, mu100 = 0, dphi = 0, strain = 0, steadyFrom = 0, wall = 0;
  bool steady = true;
  std::vector<double> pn;
  double steps = 0;
};

/// Weighted mean over seeds; error max(√(1/Σw), seed-to-seed SD/√n).
std::pair<double, double> combine(const std::vector<double>& v, const std::vector<double>& e) {
  if (v.size() == 1) return {v[0], e[0]};
  double sw = 0, swx = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const double w = 1.0 / std::max(e[i] * e[i], 1e-30);
    sw += w;
    swx += w * v[i];
  }
  const double m = swx / sw;
  double var = 0, mean = 0;
  for (double x : v) mean += x / v.size();
  for (double x : v) var += (x - mean) * (x - mean) / (v.size() - 1);
  return {m, std::max(std::sqrt(1.0 / sw), std::sqrt(var / v.size()))};
}

std::string f4(double v, int dec = 4) {
  if (!std::isfinite(v)) return "—";
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", dec, v);
  return b;
}
std::string pm(double v, double e, int dec = 4) { return f4(v, dec) + " ± " + f4(e, dec); }
std::string sigmas(double ours, double oe, double ref, double re) {
  if (!std::isfinite(ref) || !std::isfinite(ours) || !std::isfinite(oe)) return "—";
  const double s = std::sqrt(oe * oe + (std::isfinite(re) ? re * re : 0.0));
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f σ", s > 0 ? (ours - ref) / s : 0.0);
  return b;
}
std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", v);
  return b;
}

/// Which points a fit of Eq. 12/17 uses: I ≤ 0.01 when that leaves ≥ 4 points (one degree
/// of freedom), else the 4 lowest, else all 3.
std::vector<size_t> fitSelection(const std::vector<Row>& rows, std::string& why) {
  std::vector<size_t> idx(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return rows[a].inertia < rows[b].inertia; });
  std::vector<size_t> low;
  for (size_t i : idx)
    if (rows[i].inertia <= 0.01 * (1 + 1e-9)) low.push_back(i);
  if (low.size() >= 4) {
    why = "the " + std::to_string(low.size()) + " points with I ≤ 0.01 (the paper's range)";
    return low;
  }
  if (idx.size() < 3) {
    why = "not enough points (" + std::to_string(idx.size()) + " < 3 for three parameters)";
    return {};
  }
  const size_t k = std::min<size_t>(4, idx.size());
  std::vector<size_t> sel(idx.begin(), idx.begin() + k);
  why = "the " + std::to_string(k) + " lowest I (" + fmtI(rows[sel.front()].inertia) + " … " +
        fmtI(rows[sel.back()].inertia) + "): only " + std::to_string(low.size()) +
        " point(s) have I ≤ 0.01, fewer than the 4 a three-parameter fit needs for one degree of freedom; "
        "points above I = 0.01 bias the fit (the paper notes Eq. 12 is not accurate there)";
  return sel;
}

struct Collected {
  nlohmann::json manifest;
  double kappa = 0, zeta = 0;
  std::vector<Row> rows;       // by N then I ascending
  std::vector<std::string> pending;  // points not finished
  struct Stat { unsigned n; unsigned long long seed; double mu; bool complete; };
  std::vector<Stat> statics;
  std::map<std::string, nlohmann::json> packings;
  double wallTotal = 0, stepsTotal = 0;
};

Collected collect(const Folder& F, double discard) {
  Collected C;
  if (!fs::exists(F.manifest()))
    throw cli::InputError(F.dir.string() + " holds no sweep (no sweep.json): run 'beadpack sweep -o " +
                          F.dir.string() + "' first");
  C.manifest = readJsonFile(F.manifest());
  C.kappa = C.manifest["kappa"].get<double>();
  C.zeta = C.manifest["zeta"].get<double>();
  std::map<std::pair<unsigned, double>, std::vector<nlohmann::json>> byPoint;
  std::set<std::pair<unsigned, unsigned long long>> packs;
  for (const Point& p : manifestPoints(C.manifest)) {
    packs.insert({p.n, p.seed});
    const fs::path rp = F.run(p);
    if (!fs::exists(rp)) {
      C.pending.push_back(p.name() + ": not started");
      continue;
    }
    io::RunData run = readRunOrFail(rp.string());
    checkBelongs(run, rp, p.n, p.seed, C.kappa, C.zeta, p.inertia);
    const double reached = run.checkpoint ? run.checkpoint->strain : 0.0;
    if (reached < p.strain - 1e-9) {
      char b[128];
      std::snprintf(b, sizeof b, ": at strain %.3f of %.3f (resume with beadpack sweep)", reached, p.strain);
      C.pending.push_back(p.name() + b);
      continue;
    }
    auto j = pointAnalysis(F, p, run, discard);
    j["_strain_target"] = p.strain;
    byPoint[{p.n, p.inertia}].push_back(j);
    C.wallTotal += j.value("_wall_seconds", 0.0);
    C.stepsTotal += j.value("_steps", 0.0);
  }
  for (auto& [key, js] : byPoint) {
    Row r;
    r.n = key.first;
    r.inertia = key.second;
    r.seeds = int(js.size());
    auto comb = [&](const char* k, const char* e, double& v, double& err) {
      std::vector<double> a, b;
      for (auto& j : js) a.push_back(j[k].get<double>()), b.push_back(j[e].get<double>());
      std::tie(v, err) = combine(a, b);
    };
    auto combF = [&](const char* k, const char* e, double& v, double& err) {
      std::vector<double> a, b;
      for (auto& j : js) a.push_back(j["fabric"][k].get<double>()), b.push_back(j["fabric"][e].get<double>());
      std::tie(v, err) = combine(a, b);
    };
    comb("mu", "mu_err", r.mu, r.muErr);
    comb("phi", "phi_err", r.phi, r.phiErr);
    comb("z", "z_err", r.z, r.zErr);
    combF("F12", "F12_err", r.f12, r.f12Err);
    combF("F11_F22", "F11_F22_err", r.f1122, r.f1122Err);
    combF("F33", "F33_err", r.f33, r.f33Err);
    r.pn.assign(13, 0.0);
    for (auto& j : js) {
      r.dmu += j["dmu_over_mu"].get<double>() / js.size();
      r.mu100 += j["mu_top_percentile"].get<double>() / js.size();
      r.dphi += j["dphi_over_phi"].get<double>() / js.size();
      r.strain += j["_strain_target"].get<double>() / js.size();
      r.steadyFrom = std::max(r.steadyFrom, j["steady_from_strain"].get<double>());
      r.steady = r.steady && j["steady_detected"].get<bool>();
      r.wall += j.value("_wall_seconds", 0.0);
      r.steps += j.value("_steps", 0.0);
      for (int k = 0; k < 13; ++k) r.pn[k] += j["p_n"][k].get<double>() / js.size();
    }
    C.rows.push_back(r);
  }
  std::sort(C.rows.begin(), C.rows.end(), [](const Row& a, const Row& b) {
    return a.n != b.n ? a.n < b.n : a.inertia < b.inertia;
  });
  for (auto [n, seed] : packs) {
    const fs::path pp = F.packing(n, seed);
    if (fs::exists(pp)) {
      io::RunData d = readRunOrFail(pp.string());
      auto j = nlohmann::json::parse(d.resultsJson, nullptr, false);
      if (!j.is_discarded()) C.packings[packName(n, seed)] = j;
    }
    const fs::path sp = F.statics(n, seed);
    if (fs::exists(sp)) {
      io::RunData d = readRunOrFail(sp.string());
      auto j = nlohmann::json::parse(d.resultsJson, nullptr, false);
      if (!j.is_discarded() && j.contains("mu_stat"))
        C.statics.push_back({n, seed, j["mu_stat"].get<double>(), j.value("complete", false)});
    }
  }
  return C;
}

std::string nowText() {
  std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return b;
}

/// A log-x report figure (the common set-up of Figs. 6-16).
Figure logFigure(const fs::path& file, const std::string& title, const std::string& xLabel,
                 const std::string& yLabel, const std::string& legend) {
  Figure f;
  f.file = file.string();
  f.title = title;
  f.xLabel = xLabel;
  f.yLabel = yLabel;
  f.xLog = true;
  f.legend = legend;
  return f;
}

nlohmann::json writeReport(const Folder& F, const std::string& command, double discard) {
  Collected C = collect(F, discard);
  const int k = paperKappa(C.kappa);
  std::ostringstream md;
  md << "# beadpack sweep report\n\n";
  md << "Folder `" << F.dir.string() << "`, written " << nowText() << " by beadpack " << kVersion << ".\n";
  if (!command.empty()) md << "Command: `" << command << "`.\n";
  md << "\nκ = " << fmtI(C.kappa) << ", ζ = " << fmtI(C.zeta) << ", σ22 = P, procedure D from procedure-O packings. "
     << "Paper values are for " << kappaName(k) << " (the paper's stiffness level nearest to ours).\n";
  if (C.rows.empty()) md << "\n**No finished points yet.**\n";
  if (!C.pending.empty()) {
    md << "\nNot finished (left out below):\n\n";
    for (auto& s : C.pending) md << "- " << s << "\n";
  }
  if (C.wallTotal > 0)
    md << "\nCompute: " << sci(C.stepsTotal) << " steps of procedure D in " << cli::formatDuration(C.wallTotal)
       << " of wall time (packings not included).\n";

  // Packings.
  if (!C.packings.empty()) {
    md << "\n## Packings (procedure O)\n\n| packing | Φ_iso | z | z* | rattlers | equilibrated | steps |\n|---|---|---|---|---|---|---|\n";
    for (auto& [name, j] : C.packings)
      md << "| " << name << " | " << f4(j.value("phi", NAN), 5) << " | " << f4(j.value("z", NAN), 3) << " | "
         << f4(j.value("z_backbone", NAN), 3) << " | " << f4(j.value("rattlers", NAN), 4) << " | "
         << (j.value("equilibrated", false) ? "yes" : "NO") << " | " << j.value("steps", 0) << " |\n";
    md << "\nPaper: Φ_iso = 0.6397 − 0.15/√N, z* ≈ 6.0–6.2.\n";
  }

  // Points.
  md << "\n## Steady states (Table IV layout)\n\n"
     << "Averages over the steady part (detected by `analyze`, but never before strain " << f4(discard, 2) << "), error bars by blocking. Δμ/μ*, ΔΦ/Φ: standard deviations "
        "of the time series over their means; μ*,100: mean of the top percentile. 'paper': ";
  md << "Table IV where (I, N) match at κ1; else Table III (N = 4000; interpolated between its entries as a power law "
        "in μ* − μ0 when I falls between them); Φ from Eq. 17 with Table VI otherwise. Differences in units of the "
        "combined error bar (Table IV's μ* errors taken as 5e-4, the paper's Φ errors as 2e-4).\n\n";
  md << "| N | I | seeds | strain (steady from) | μ* | paper μ* | Δ | Δμ/μ* | μ*,100 | Φ | paper Φ | Δ | ΔΦ/Φ | wall |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : C.rows) {
    Ref rm = paperMu(r.inertia, r.n, C.kappa), rp = paperPhi(r.inertia, r.n, C.kappa);
    md << "| " << r.n << " | " << fmtI(r.inertia) << " | " << r.seeds << " | " << f4(r.strain, 1) << " ("
       << f4(r.steadyFrom, 2) << (r.steady ? "" : ", no trend-free window") << ") | " << pm(r.mu, r.muErr) << " | "
       << f4(rm.value) << " (" << rm.source << ") | " << sigmas(r.mu, r.muErr, rm.value, rm.err) << " | "
       << f4(r.dmu, 3) << " | " << f4(r.mu100) << " | " << pm(r.phi, r.phiErr, 5) << " | " << f4(rp.value)
       << " (" << rp.source << ") | " << sigmas(r.phi, r.phiErr, rp.value, rp.err) << " | " << f4(r.dphi, 4) << " | "
       << cli::formatDuration(r.wall) << " |\n";
  }

  // Fits per N.
  std::set<unsigned> sizes;
  for (const Row& r : C.rows) sizes.insert(r.n);
  struct FitOut { bool ok = false; fit::FitResult mu; fit::InversePowerLawFit phi; fit::FitResult f12; std::string why; double lo = 0, hi = 0; };
  std::map<unsigned, FitOut> fits;
  for (unsigned n : sizes) {
    std::vector<Row> rs;
    for (const Row& r : C.rows)
      if (r.n == n) rs.push_back(r);
    FitOut fo;
    auto sel = fitSelection(rs, fo.why);
    if (!sel.empty()) {
      std::vector<double> x, mu, me, ph, pe, f, fe;
      for (size_t i : sel) {
        x.push_back(rs[i].inertia);
        mu.push_back(rs[i].mu);
        me.push_back(std::max(rs[i].muErr, 1e-6));
        ph.push_back(rs[i].phi);
        pe.push_back(std::max(rs[i].phiErr, 1e-7));
        f.push_back(std::abs(rs[i].f12));
        fe.push_back(std::max(rs[i].f12Err, 1e-7));
      }
      try {
        fo.mu = fit::fitPowerLaw(x, mu, me);
        fo.phi = fit::fitInversePowerLaw(x, ph, pe);
        fo.f12 = fit::fitPowerLaw(x, f, fe);
        fo.ok = true;
        fo.lo = x.front();
        fo.hi = x.back();
      } catch (const std::exception& e) {
        fo.why += std::string(" — fit failed: ") + e.what();
      }
    }
    fits[n] = fo;
  }
  md << "\n## Fits of Eq. 12 and Eq. 17 (Tables V, VI)\n\n"
        "Weighted least squares (Eigen Levenberg-Marquardt, analytic Jacobian; weights 1/σ² from the blocking error "
        "bars). Errors: √diag((JᵀWJ)⁻¹) × max(1, √(χ²/dof)). With dof = 0 the curve passes through the points and the "
        "errors only propagate the error bars.\n\n";
  for (auto& [n, fo] : fits) {
    md << "### N = " << n << "\n\nFitted on " << fo.why << ".\n\n";
    if (!fo.ok) continue;
    std::vector<Row> rs;
    for (const Row& r : C.rows)
      if (r.n == n) rs.push_back(r);
    const auto& m = fo.mu;
    const auto& t5 = kTable5[k];
    md << "| Eq. 12: μ* = μ0 + c I^α | ours | paper (Table V, " << kappaName(k) << ") | Δ |\n|---|---|---|---|\n";
    md << "| μ0 | " << pm(m.params[0], m.scaledErrors[0]) << " | " << pm(t5.p0, t5.e0, 3) << " | "
       << sigmas(m.params[0], m.scaledErrors[0], t5.p0, t5.e0) << " |\n";
    md << "| α | " << pm(m.params[2], m.scaledErrors[2], 3) << " | " << pm(t5.a, t5.ea, 2) << " | "
       << sigmas(m.params[2], m.scaledErrors[2], t5.a, t5.ea) << " |\n";
    md << "| c | " << pm(m.params[1], m.scaledErrors[1], 3) << " | " << pm(t5.c, t5.ec, 2) << " | "
       << sigmas(m.params[1], m.scaledErrors[1], t5.c, t5.ec) << " |\n";
    md << "| χ²/dof | " << f4(m.chi2, 2) << " / " << m.dof << " | | |\n";
    bool wild = !m.converged || m.params[2] <= 0 || m.params[2] > 3;
    for (double e : m.scaledErrors) wild = wild || !std::isfinite(e);
    if (wild) md << "\n**This fit is not constrained by the data** (" << m.message << "; α outside (0, 3] or an undetermined "
                    "parameter): the points do not resolve three parameters — do not use μ0 from it.\n";
    const double phi0 = std::atan(m.params[0]) * 180 / M_PI;
    md << "\nφ0* = atan μ0 = " << f4(phi0, 2) << "° (paper 5.76° ± 0.22°).\n\n";
    const auto& p = fo.phi;
    const auto& t6 = kTable6[k];
    md << "| Eq. 17: 1/Φ = 1/Φ0 + e I^ν | ours | paper (Table VI, " << kappaName(k) << ") | Δ |\n|---|---|---|---|\n";
    md << "| Φ0 | " << pm(p.y0, p.y0ScaledErr, 4) << " | " << pm(t6.p0, t6.e0, 4) << " | "
       << sigmas(p.y0, p.y0ScaledErr, t6.p0, t6.e0) << " |\n";
    md << "| ν | " << pm(p.inverse.params[2], p.inverse.scaledErrors[2], 3) << " | " << pm(t6.a, t6.ea, 2) << " | "
       << sigmas(p.inverse.params[2], p.inverse.scaledErrors[2], t6.a, t6.ea) << " |\n";
    md << "| e | " << pm(p.inverse.params[1], p.inverse.scaledErrors[1], 4) << " | " << pm(t6.c, t6.ec, 4) << " | "
       << sigmas(p.inverse.params[1], p.inverse.scaledErrors[1], t6.c, t6.ec) << " |\n";
    md << "| χ²/dof | " << f4(p.inverse.chi2, 2) << " / " << p.inverse.dof << " | | |\n";
    {
      // How μ0 and Φ0 move with the fit range (an honest view of the extrapolation).
      std::vector<size_t> idx(rs.size());
      for (size_t i = 0; i < rs.size(); ++i) idx[i] = i;
      std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return rs[a].inertia < rs[b].inertia; });
      if (idx.size() >= 3) {
        md << "\nSensitivity to the fit range:\n\n| points (lowest I first) | μ0 | α | c | χ²/dof | Φ0 | ν |\n|---|---|---|---|---|---|---|\n";
        for (size_t m = 3; m <= idx.size(); ++m) {
          std::vector<double> x, y, e, ph, pe;
          for (size_t q = 0; q < m; ++q) {
            const Row& r = rs[idx[q]];
            x.push_back(r.inertia), y.push_back(r.mu), e.push_back(std::max(r.muErr, 1e-6));
            ph.push_back(r.phi), pe.push_back(std::max(r.phiErr, 1e-7));
          }
          try {
            auto a = fit::fitPowerLaw(x, y, e);
            auto b = fit::fitInversePowerLaw(x, ph, pe);
            md << "| " << m << ": I ≤ " << fmtI(x.back()) << " | " << pm(a.params[0], a.scaledErrors[0]) << " | "
               << pm(a.params[2], a.scaledErrors[2], 2) << " | " << pm(a.params[1], a.scaledErrors[1], 2) << " | "
               << f4(a.chi2, 1) << " / " << a.dof << " | " << pm(b.y0, b.y0ScaledErr) << " | "
               << pm(b.inverse.params[2], b.inverse.scaledErrors[2], 2) << " |\n";
          } catch (const std::exception& ex) {
            md << "| " << m << " | fit failed: " << ex.what() << " | | | | | |\n";
          }
        }
      }
    }
    md << "\n−F12 = F0 + c' I^α' on the same points: F0 = " << pm(fo.f12.params[0], fo.f12.scaledErrors[0])
       << ", α' = " << pm(fo.f12.params[2], fo.f12.scaledErrors[2], 2) << " (paper: F12 → −0.0165 ± 0.0007 (κ1), "
       << "−0.0156 ± 0.0007 (κ2), exponent ≈ 0.36).\n\n";
  }

  // Table III layout: μ* by I next to the paper's entries.
  md << "## μ* against Table III (N = 4000 in the paper)\n\n| I | N | μ* ours | κ1 paper | κ2 paper | Δ vs " << kappaName(k)
     << " |\n|---|---|---|---|---|---|\n";
  for (const Row& r : C.rows) {
    Ref a = paperMu(r.inertia, 4000, kKappa1), b = paperMu(r.inertia, 4000, kKappa2);
    const Ref& own = k == 0 ? a : b;
    md << "| " << fmtI(r.inertia) << " | " << r.n << " | " << pm(r.mu, r.muErr) << " | " << f4(a.value) << " ("
       << a.source << ") | " << f4(b.value) << " (" << b.source << ") | " << sigmas(r.mu, r.muErr, own.value, own.err)
       << " |\n";
  }

  // Table VIII: connectivity.
  md << "\n## Connectivity p_n in % (Table VIII layout; paper rows: κ1, N = 1372)\n\n| I | N | source | z |";
  for (int i = 0; i <= 10; ++i) md << " p" << i << " |";
  md << "\n|---|---|---|---|";
  for (int i = 0; i <= 10; ++i) md << "---|";
  md << "\n";
  for (const Row& r : C.rows) {
    md << "| " << fmtI(r.inertia) << " | " << r.n << " | ours | " << pm(r.z, r.zErr, 3) << " |";
    for (int i = 0; i <= 10; ++i) md << " " << f4(100 * r.pn[i], 1) << " |";
    md << "\n";
    for (const auto& t : kTable8)
      if (sameI(t.inertia, r.inertia)) {
        double z = 0;
        for (int i = 0; i <= 10; ++i) z += i * t.p[i] / 100;
        md << "| " << fmtI(t.inertia) << " | 1372 | paper | " << f4(z, 3) << " |";
        for (int i = 0; i <= 10; ++i) md << " " << f4(t.p[i], 1) << " |";
        md << "\n";
      }
  }
  md << "| static | 4000 | paper (S, " << kappaName(k) << ") | | ";
  for (int i = 0; i <= 10; ++i) md << f4(kPnStatic[k][i], 1) << " | ";
  md << "\n\n(The paper's D rows are for κ1; it reports z decreasing with growing κ (§IV A), so a softer κ gives a larger z.)\n";

  // Fabric (Table IX).
  md << "\n## Fabric (Fig. 16, Table IX)\n\n| N | I | F12 | F11 − F22 | F33 − 1/3 | paper −F12 (Table IX, N = 4000) |\n|---|---|---|---|---|---|\n";
  for (const Row& r : C.rows) {
    std::string ref = "—";
    for (const auto& t : kTable9)
      if (sameI(t.inertia, r.inertia)) ref = f4(k == 0 ? t.f1 : t.f2);
    md << "| " << r.n << " | " << fmtI(r.inertia) << " | " << pm(r.f12, r.f12Err) << " | " << pm(r.f1122, r.f1122Err)
       << " | " << pm(r.f33, r.f33Err) << " | " << ref << " |\n";
  }

  // Size effects (Table IV / VII, Eqs. 11, 14, 20).
  std::map<double, std::vector<const Row*>> byI;
  for (const Row& r : C.rows) byI[r.inertia].push_back(&r);
  bool anySize = false;
  std::ostringstream sz;
  for (auto& [I, rs] : byI) {
    if (rs.size() < 2) continue;
    anySize = true;
    std::vector<double> n, mu, me, ph, pe, dm, dme;
    for (const Row* r : rs) {
      n.push_back(r->n);
      mu.push_back(r->mu);
      me.push_back(std::max(r->muErr, 1e-6));
      ph.push_back(r->phi);
      pe.push_back(std::max(r->phiErr, 1e-7));
      dm.push_back(r->dmu);
      dme.push_back(std::max(0.05 * r->dmu, 1e-6));  // ~5 % uncertainty on a standard deviation
    }
    auto a = fit::fitSizeEffect(n, mu, me), b = fit::fitSizeEffect(n, ph, pe), c = fit::fitSizeEffect(n, dm, dme);
    sz << "| " << fmtI(I) << " | " << rs.size() << " | μ*∞ = " << pm(a.params[0], a.scaledErrors[0]) << ", d = "
       << pm(a.params[1], a.scaledErrors[1], 3) << " | Φ∞ = " << pm(b.params[0], b.scaledErrors[0], 4) << ", k = "
       << pm(-b.params[1], b.scaledErrors[1], 3) << " | (Δμ/μ*)∞ = " << pm(c.params[0], c.scaledErrors[0], 3)
       << ", A = " << pm(c.params[1], c.scaledErrors[1], 2) << " |\n";
  }
  if (anySize)
    md << "\n## Size effects: X = X∞ + d N^{-1/2} (Eqs. 11, 14, 20)\n\n| I | sizes | μ* | Φ (Φ∞ − k N^{-1/2}) | Δμ/μ* |\n|---|---|---|---|---|\n"
       << sz.str()
       << "\nPaper (I = 3.2e-5, κ1): Δμ/μ* = (7.6 ± 0.7) N^{-1/2} (Eq. 11); Φ = 0.6398 − 0.070 N^{-1/2} (Eqs. 14-15). "
          "The Δμ/μ* fit assumes 5 % errors on the standard deviations.\n";

  // Static (Table VII).
  if (!C.statics.empty()) {
    std::map<unsigned, std::vector<double>> st;
    for (auto& s : C.statics) st[s.n].push_back(s.mu);
    md << "\n## Static friction μ_stat (procedure S, Table VII)\n\n| N | samples | ⟨μ_stat⟩ | Δμ_stat | paper ⟨μ_stat⟩ | paper Δμ_stat |\n|---|---|---|---|---|---|\n";
    std::vector<double> n, m, e;
    for (auto& [N, v] : st) {
      double mean = 0, sd = 0;
      for (double x : v) mean += x / v.size();
      for (double x : v) sd += v.size() > 1 ? (x - mean) * (x - mean) / (v.size() - 1) : 0.0;
      sd = std::sqrt(sd);
      std::string pr = "—", ps = "—";
      for (auto& t : kTable7)
        if (t.n == N) pr = f4(t.mu, 3), ps = f4(t.sd, 3);
      md << "| " << N << " | " << v.size() << " | " << f4(mean, 3) << " | " << (v.size() > 1 ? f4(sd, 3) : "—") << " | "
         << pr << " | " << ps << " |\n";
      n.push_back(N);
      m.push_back(mean);
      e.push_back(v.size() > 1 ? std::max(sd / std::sqrt(double(v.size())), 1e-3) : 0.007);
    }
    if (n.size() >= 2) {
      auto f = fit::fitSizeEffect(n, m, e);
      md << "\nEq. 20: μ_stat = μ∞ + d N^{-1/2}: μ∞ = " << pm(f.params[0], f.scaledErrors[0], 3) << ", d = "
         << pm(f.params[1], f.scaledErrors[1], 2) << " (paper 0.091 ± 0.009, 2.87 ± 0.32).\n";
    }
  }

  // Figures.
  std::vector<Figure> figs;
  auto fitCurve = [](const std::function<double(double)>& f, double lo, double hi) {
    FigureSeries s;
    for (int i = 0; i <= 80; ++i) {
      const double x = lo * std::pow(hi / lo, i / 80.0);
      s.x.push_back(x);
      s.y.push_back(f(x));
    }
    s.line = true;
    s.markers = false;
    return s;
  };
  double Ilo = 1e300, Ihi = 0;
  for (const Row& r : C.rows) Ilo = std::min(Ilo, r.inertia), Ihi = std::max(Ihi, r.inertia);
  if (!C.rows.empty()) {
    const double xlo = std::min(Ilo, 1e-3) / 1.5, xhi = std::max(Ihi, 0.3) * 1.5;
    auto perN = [&](auto value, auto err, int color0, std::vector<FigureSeries>& out) {
      int c = color0;
      for (unsigned n : sizes) {
        FigureSeries s;
        for (const Row& r : C.rows)
          if (r.n == n) s.x.push_back(r.inertia), s.y.push_back(value(r)), s.yErr.push_back(err(r));
        s.label = "beadpack N = " + std::to_string(n) + ", κ = " + fmtI(C.kappa);
        s.color = c++;
        if (c == 5) c = 1;
        out.push_back(s);
      }
    };
    const unsigned nFit = *sizes.rbegin();
    // Fig. 6
    Figure f6 =
        logFigure(F.dir / "fig6-mu-vs-I.png",
                  "Fig. 6: macroscopic friction μ* vs inertial number I", "I", "μ*", "top-left");
    perN([](const Row& r) { return r.mu; }, [](const Row& r) { return r.muErr; }, 1, f6.series);
    {
      FigureSeries p;
      for (const auto& t : kTable3) p.x.push_back(t.inertia), p.y.push_back(k == 0 ? t.mu1 : t.mu2);
      p.label = std::string("paper Table III (N = 4000, ") + kappaName(k) + ")";
      p.color = 5;
      f6.series.push_back(p);
      auto t5 = kTable5[k];
      FigureSeries e = fitCurve([t5](double I) { return t5.p0 + t5.c * std::pow(I, t5.a); }, xlo, xhi);
      e.label = "paper Eq. 12, Table V";
      e.color = 5;
      e.dash = 8;
      f6.series.push_back(e);
      if (fits[nFit].ok) {
        auto prm = fits[nFit].mu.params;
        FigureSeries g = fitCurve([prm](double I) { return fit::powerLawValue(I, prm); }, xlo, xhi);
        g.label = "our Eq. 12 fit (I ≤ " + fmtI(fits[nFit].hi) + ")";
        g.color = 2;
        f6.series.push_back(g);
      }
    }
    figs.push_back(f6);
    // Fig. 8
    Figure f8 = logFigure(F.dir / "fig8-phi-vs-I.png", "Fig. 8: packing fraction Φ vs I", "I", "Φ",
                          "bottom-left");
    perN([](const Row& r) { return r.phi; }, [](const Row& r) { return r.phiErr; }, 1, f8.series);
    {
      auto t6 = kTable6[k];
      FigureSeries e = fitCurve([t6](double I) { return 1.0 / (1.0 / t6.p0 + t6.c * std::pow(I, t6.a)); }, xlo, xhi);
      e.label = "paper Eq. 17, Table VI";
      e.color = 5;
      e.dash = 8;
      f8.series.push_back(e);
      FigureSeries p;
      for (const auto& t : kTable4)
        if (t.n == 1372) p.x.push_back(t.inertia), p.y.push_back(t.phi);
      p.label = "paper Table IV (N = 1372, κ1)";
      p.color = 5;
      f8.series.push_back(p);
      if (fits[nFit].ok) {
        auto prm = fits[nFit].phi.inverse.params;
        FigureSeries g = fitCurve([prm](double I) { return 1.0 / fit::powerLawValue(I, prm); }, xlo, xhi);
        g.label = "our Eq. 17 fit";
        g.color = 2;
        f8.series.push_back(g);
      }
    }
    figs.push_back(f8);
    // Fig. 13
    Figure f13 = logFigure(F.dir / "fig13-z-vs-I.png", "Fig. 13: coordination number z vs I", "I",
                           "z", "bottom-left");
    perN([](const Row& r) { return r.z; }, [](const Row& r) { return r.zErr; }, 1, f13.series);
    {
      FigureSeries p;
      for (const auto& t : kTable8) {
        double z = 0;
        for (int i = 0; i <= 10; ++i) z += i * t.p[i] / 100;
        p.x.push_back(t.inertia);
        p.y.push_back(z);
      }
      p.label = "paper Table VIII (N = 1372, κ1)";
      p.color = 5;
      p.line = true;
      p.dash = 6;
      f13.series.push_back(p);
    }
    figs.push_back(f13);
    // Fig. 16
    Figure f16 = logFigure(F.dir / "fig16-fabric-vs-I.png",
                           "Fig. 16: fabric anisotropy vs I (N = " + std::to_string(nFit) + ")",
                           "I", "fabric", "bottom-left");
    f16.includeZeroY = true;
    {
      FigureSeries a, b, c;
      for (const Row& r : C.rows)
        if (r.n == nFit) {
          a.x.push_back(r.inertia), a.y.push_back(r.f12), a.yErr.push_back(r.f12Err);
          b.x.push_back(r.inertia), b.y.push_back(r.f1122), b.yErr.push_back(r.f1122Err);
          c.x.push_back(r.inertia), c.y.push_back(r.f33), c.yErr.push_back(r.f33Err);
        }
      a.label = "F12";
      a.color = 2;
      b.label = "F11 − F22";
      b.color = 1;
      c.label = "F33 − 1/3";
      c.color = 4;
      FigureSeries p;
      for (const auto& t : kTable9) p.x.push_back(t.inertia), p.y.push_back(-(k == 0 ? t.f1 : t.f2));
      p.label = "paper −|F12| (Table IX, N = 4000)";
      p.color = 5;
      f16.series = {a, b, c, p};
      if (fits[nFit].ok) {
        auto prm = fits[nFit].f12.params;
        FigureSeries g = fitCurve([prm](double I) { return -fit::powerLawValue(I, prm); }, xlo, xhi);
        g.label = "our fit −(F0 + c I^α)";
        g.color = 2;
        g.dash = 6;
        f16.series.push_back(g);
      }
    }
    figs.push_back(f16);
    // Fig. 7 (when several sizes)
    if (sizes.size() >= 2) {
      Figure f7 =
          logFigure(F.dir / "fig7-dmu-vs-N.png", "Fig. 7: Δμ/μ* vs N", "N", "Δμ/μ*", "top-right");
      f7.yLog = true;
      int c = 1;
      for (auto& [I, rs] : byI) {
        if (rs.size() < 2) continue;
        FigureSeries s;
        for (const Row* r : rs) s.x.push_back(r->n), s.y.push_back(r->dmu);
        s.label = "beadpack I = " + fmtI(I);
        s.color = c++;
        s.line = true;
        if (c == 5) c = 1;
        f7.series.push_back(s);
      }
      FigureSeries e = fitCurve([](double N) { return 7.6 / std::sqrt(N); }, 200, 1e4);
      e.label = "paper Eq. 11: 7.6 N^-1/2 (I = 3.2e-5)";
      e.color = 5;
      e.dash = 8;
      f7.series.push_back(e);
      figs.push_back(f7);
    }
    // Fig. 10 (when static runs are there)
    if (!C.statics.empty()) {
      Figure f10 = logFigure(F.dir / "fig10-mustat-vs-N.png",
                             "Fig. 10: static friction μ_stat vs N", "N", "μ_stat", "top-right");
      FigureSeries s, p;
      for (auto& st : C.statics) s.x.push_back(st.n), s.y.push_back(st.mu);
      s.label = "beadpack procedure S";
      s.color = 1;
      for (auto& t : kTable7) p.x.push_back(t.n), p.y.push_back(t.mu), p.yErr.push_back(t.sd);
      p.label = "paper Table VII";
      p.color = 5;
      FigureSeries e = fitCurve([](double N) { return 0.091 + 2.87 / std::sqrt(N); }, 200, 1e4);
      e.label = "paper Eq. 20";
      e.color = 5;
      e.dash = 8;
      f10.series = {s, p, e};
      if (fits[nFit].ok) {
        FigureSeries m0 = fitCurve([v = fits[nFit].mu.params[0]](double) { return v; }, 200, 1e4);
        m0.label = "our μ0 (Eq. 12)";
        m0.color = 2;
        m0.dash = 4;
        f10.series.push_back(m0);
      }
      figs.push_back(f10);
    }
  }
  std::string why;
  md << "\n## Figures\n\n";
  if (figs.empty()) {
    md << "None yet (no finished points).\n";
  } else if (renderFigures(figs, why)) {
    for (auto& f : figs) md << "![" << f.title << "](" << fs::path(f.file).filename().string() << ")\n\n";
  } else {
    md << "Not rendered: " << why << ".\n";
  }
  md << "\n## Caveats\n\n"
        "- The paper's μ0 comes from I down to 1e-5 at N = 4000; a sweep whose lowest I is ~3e-3 constrains μ0 only "
        "through the extrapolation of Eq. 12, and μ0, c and α are strongly correlated there.\n"
        "- Table III/VI values are for N = 4000; Table IV shows N = 1372 and 4000 agree within the error bars for "
        "I ≥ 3.2e-3.\n";
  writeTextAtomic(F.dir / "report.md", md.str());

  // The same results for programs: DIR/report.json, and stdout with --json.
  nlohmann::json out{{"folder", F.dir.string()}, {"kappa", C.kappa}, {"zeta", C.zeta}, {"pending", C.pending},
                     {"points", nlohmann::json::array()}, {"fits", nlohmann::json::object()},
                     {"steps", C.stepsTotal}, {"wall_seconds", C.wallTotal}};
  for (const Row& r : C.rows)
    out["points"].push_back({{"n", r.n}, {"inertia", r.inertia}, {"seeds", r.seeds}, {"mu", r.mu}, {"mu_err", r.muErr},
                             {"phi", r.phi}, {"phi_err", r.phiErr}, {"z", r.z}, {"z_err", r.zErr}, {"F12", r.f12},
                             {"F12_err", r.f12Err}, {"dmu_over_mu", r.dmu}, {"strain", r.strain},
                             {"steady_from", r.steadyFrom}, {"steady", r.steady}, {"wall_seconds", r.wall}});
  for (auto& [n, fo] : fits) {
    nlohmann::json f{{"ok", fo.ok}, {"range", fo.why}};
    if (fo.ok) {
      const auto& m = fo.mu;
      f["mu0"] = m.params[0]; f["mu0_err"] = m.scaledErrors[0];
      f["c"] = m.params[1]; f["c_err"] = m.scaledErrors[1];
      f["alpha"] = m.params[2]; f["alpha_err"] = m.scaledErrors[2];
      f["mu_chi2"] = m.chi2; f["mu_dof"] = m.dof;
      f["phi0"] = fo.phi.y0; f["phi0_err"] = fo.phi.y0ScaledErr;
      f["nu"] = fo.phi.inverse.params[2]; f["nu_err"] = fo.phi.inverse.scaledErrors[2];
      f["inertia_min"] = fo.lo; f["inertia_max"] = fo.hi;
    }
    out["fits"][std::to_string(n)] = f;
  }
  writeTextAtomic(F.dir / "report.json", out.dump(1) + "\n");
  return out;
}

// ---------------------------------------------------------------------------------------
// beadpack sweep
// ---------------------------------------------------------------------------------------
int runSweep(const SweepOptions& o0, const std::set<std::string>& given, const std::string& command) {
  SweepOptions o = o0;
  std::vector<double> inertia;
  std::vector<unsigned long long> seeds{1};
  std::vector<unsigned> sizes;
  std::string strain = "auto";
  if (!o.preset.empty()) {
    Preset pr = loadPreset(o.preset);
    if (pr.packing.n && !given.count("--n")) o.n = *pr.packing.n;
    if (pr.packing.kappa && !given.count("--kappa")) o.kappa = *pr.packing.kappa;
    if (pr.packing.zeta && !given.count("--zeta")) o.zeta = *pr.packing.zeta;
    inertia = pr.sweep.inertia;
    if (!pr.sweep.seeds.empty()) seeds = pr.sweep.seeds;
    sizes = pr.sweep.sizes;
    if (pr.sweep.strain) strain = *pr.sweep.strain;
    if (pr.packing.seed && pr.sweep.seeds.empty()) seeds = {*pr.packing.seed};
  }
  if (given.count("--inertia")) inertia = parseList<double>(o.inertia, "--inertia");
  for (double I : inertia) {
    const cli::QuantityRange r = cli::rangeOf(cli::Quantity::Inertia);
    if (I < r.lo || I > r.hi)
      throw cli::InputError("--inertia: " + std::to_string(I) + " is outside the meaningful range of an inertial number, [" +
                            CLI::detail::to_string(r.lo) + ", " + CLI::detail::to_string(r.hi) + "]");
  }
  if (given.count("--seeds")) seeds = parseList<unsigned long long>(o.seeds, "--seeds");
  if (given.count("--sizes")) {
    if (given.count("--n")) throw cli::InputError("give either --n or --sizes, not both");
    sizes = parseList<unsigned>(o.sizes, "--sizes");
  }
  if (given.count("--strain")) strain = trim(o.strain);
  if (inertia.empty()) throw cli::InputError("--inertia: give a list of inertial numbers (e.g. 0.1,0.01) or a --preset with [sweep] inertia");
  for (double I : inertia)
    if (!(I > 0) || I > 10) throw cli::InputError("--inertia: " + fmtI(I) + " must be in (0, 10]");
  for (unsigned n : sizes)
    if (n < 2) throw cli::InputError("--sizes: N must be >= 2");
  if (sizes.empty()) sizes = {o.n};
  double fixedStrain = 0;
  if (strain != "auto") {
    size_t pos = 0;
    try {
      fixedStrain = std::stod(strain, &pos);
    } catch (const std::exception&) {
      pos = 0;
    }
    if (pos != strain.size() || !(fixedStrain > 0) || !std::isfinite(fixedStrain) || fixedStrain > 1e4)
      throw cli::InputError("--strain: '" + strain + "' is neither 'auto' nor a number > 0");
  }
  if (o.output.empty()) throw cli::InputError("give the sweep folder with -o DIR");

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
  for (unsigned n : sizes)
    for (auto s : seeds)
      for (double I : inertia) pts.push_back({n, s, I, fixedStrain > 0 ? fixedStrain : autoStrain(I)});

  // Check everything already there before touching anything.
  nlohmann::json manifest = mergeManifest(F, o.kappa, o.zeta, pts);
  std::vector<PointState> states;
  std::map<std::pair<unsigned, unsigned long long>, bool> packReady;
  io::RunParameters prm0 = packingParams(2, 1, o.kappa, o.zeta, o.threads);
  for (const Point& p : pts) {
    const fs::path pp = F.packing(p.n, p.seed);
    if (!packReady.count({p.n, p.seed})) {
      bool ready = false;
      if (fs::exists(pp)) {
        io::RunData d = readRunOrFail(pp.string());
        checkBelongs(d, pp, p.n, p.seed, o.kappa, o.zeta, 0);
        ready = isEquilibratedPacking(d);
      }
      packReady[{p.n, p.seed}] = ready;
    }
    PointState st;
    st.p = p;
    const fs::path rp = F.run(p);
    if (fs::exists(rp)) {
      io::RunData d = readRunOrFail(rp.string());
      checkBelongs(d, rp, p.n, p.seed, o.kappa, o.zeta, p.inertia);
      if (!d.checkpoint) throw cli::InputError(rp.string() + " has no checkpoint: remove it to rerun this point");
      st.exists = true;
      st.strainNow = d.checkpoint->strain;
      st.dt = d.checkpoint->dt;
      // A point asked for with a shorter strain than already reached is done (never truncated).
      st.p.strain = std::max(p.strain, d.params.targetStrain);
      for (auto& q : manifest["points"])
        if (q["n"].get<unsigned>() == p.n && q["seed"].get<unsigned long long>() == p.seed &&
            near(q["inertia"].get<double>(), p.inertia))
          st.p.strain = std::max(st.p.strain, q["strain"].get<double>());
      st.done = st.strainNow >= st.p.strain - 1e-9;
    }
    if (st.dt == 0) st.dt = gasTimeStep(prm0, p.n, p.seed);
    st.stepsLeft = st.done ? 0 : estimateShearSteps(st.dt, p.inertia, st.p.strain - st.strainNow);
    states.push_back(st);
  }
  // Cheap points first.
  std::stable_sort(states.begin(), states.end(), [](const PointState& a, const PointState& b) {
    if (a.p.n != b.p.n) return a.p.n < b.p.n;
    return a.p.inertia > b.p.inertia;
  });

  // Plan and estimate.
  double work = 0;  // particle-steps
  int nDone = 0, nPartial = 0, nNew = 0, nPack = 0;
  for (auto& [key, ready] : packReady)
    if (!ready) {
      ++nPack;
      work += 1.1e6 * std::sqrt(o.kappa / 39000.0) * key.first;  // procedure O: ~1e6 steps at κ1
    }
  for (auto& s : states) {
    work += double(s.stepsLeft) * s.p.n;
    (s.done ? nDone : s.exists ? nPartial : nNew)++;
  }
  const double rate = o.rate * o.threads;
  std::fprintf(stderr, "sweep %s: %zu points (%d done, %d to resume, %d new), %d packing(s) to prepare\n",
               o.output.c_str(), states.size(), nDone, nPartial, nNew, nPack);
  for (auto& s : states)
    std::fprintf(stderr, "  %-22s strain %6.2f%s  %s\n", s.p.name().c_str(), s.p.strain,
                 s.done ? "  done" : s.exists ? "  (resume)" : "",
                 s.done ? "" : (std::to_string(s.stepsLeft) + " steps").c_str());
  std::fprintf(stderr, "estimated %s at %.2g particle-steps/s (%d thread%s)%s\n", cli::formatDuration(work / rate).c_str(),
               rate, o.threads, o.threads > 1 ? "s" : "", o.statics ? ", procedure S (--static) not included" : "");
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

  double doneWork = 0;
  cli::Progress bar("sweep", std::max(work, 1.0));
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  int failed = 0;
  std::set<std::pair<unsigned, unsigned long long>> badPacks;
  // Packings.
  for (auto& [key, ready] : packReady) {
    if (ready || stopRequested()) continue;
    std::fprintf(stderr, "preparing %s (procedure O) ...\n", packName(key.first, key.second).c_str());
    nlohmann::json sum;
    const bool ok = preparePacking(F.packing(key.first, key.second), key.first, key.second, o.kappa, o.zeta, o.threads,
                                   o.checkpointSeconds, sum);
    doneWork += 1.1e6 * std::sqrt(o.kappa / 39000.0) * key.first;
    std::fprintf(stderr, "  %s: Phi %.5f, z %.3f, %llu steps, %s\n", ok ? "equilibrated" : "NOT equilibrated",
                 sum.value("phi", 0.0), sum.value("z", 0.0), (unsigned long long)sum.value("steps", uint64_t(0)),
                 cli::formatDuration(sum.value("wall_seconds", 0.0)).c_str());
    if (!ok) {
      badPacks.insert(key);
      if (!stopRequested()) ++failed;
    }
  }
  // Points.
  int k = 0;
  const int todo = nPartial + nNew;
  for (auto& s : states) {
    if (s.done) continue;
    if (stopRequested()) break;
    ++k;
    if (badPacks.count({s.p.n, s.p.seed})) {
      std::fprintf(stderr, "[%d/%d] %s: skipped (packing not equilibrated)\n", k, todo, s.p.name().c_str());
      continue;
    }
    const double left = std::max(work - doneWork, 0.0);
    const double measured = doneWork > 0 && elapsed() > 5 ? doneWork / elapsed() : rate;
    std::fprintf(stderr, "[%d/%d] %s: strain %.2f -> %.2f, %llu steps (~%s); sweep left ~%s\n", k, todo,
                 s.p.name().c_str(), s.strainNow, s.p.strain, (unsigned long long)s.stepsLeft,
                 cli::formatDuration(double(s.stepsLeft) * s.p.n / measured).c_str(),
                 cli::formatDuration(left / measured).c_str());
    nlohmann::json res;
    const double span = s.p.strain - s.strainNow, base = doneWork;
    const double pw = double(s.stepsLeft) * s.p.n;
    const bool ok = shearPoint(F, s.p, o.threads, o.checkpointSeconds,
                               [&](double dg, double mu) {
                                 char extra[96];
                                 std::snprintf(extra, sizeof extra, " %s strain %.3f mu %.3f", s.p.name().c_str(),
                                               s.strainNow + dg, mu);
                                 bar.update(base + pw * std::min(1.0, dg / span), extra);
                               },
                               res);
    bar.finish();
    doneWork = base + pw;
    std::fprintf(stderr, "       %s at strain %.3f in %s (%.2e particle-steps/s)\n",
                 ok ? "reached" : "stopped", res["strain"].get<double>(),
                 cli::formatDuration(res["wall_seconds"].get<double>()).c_str(), res["particle_steps_per_s"].get<double>());
    if (ok) {
      io::RunData run = readRunOrFail(F.run(s.p).string());
      try {
        auto j = pointAnalysis(F, s.p, run, o.discard);
        std::fprintf(stderr, "       mu* = %.4f ± %.4f, Phi = %.5f ± %.5f, z = %.3f\n", j["mu"].get<double>(),
                     j["mu_err"].get<double>(), j["phi"].get<double>(), j["phi_err"].get<double>(), j["z"].get<double>());
      } catch (const cli::InputError& e) {
        std::fprintf(stderr, "       analysis failed: %s\n", e.what());
      }
    }
  }
  // Static runs (procedure S) on each packing, as a child `beadpack static`.
  if (o.statics && !stopRequested()) {
    fs::create_directories(F.dir / "static");
    std::string self;
    std::error_code ec;
    self = fs::read_symlink("/proc/self/exe", ec).string();
    if (self.empty()) self = "beadpack";
    for (auto& [key, ready] : packReady) {
      if (badPacks.count(key) || stopRequested()) continue;
      const fs::path sp = F.statics(key.first, key.second);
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
      const std::string cmd =
          resume ? "'" + self + "' static --resume '" + sp.string() + "' --json > '" + sp.string() + ".json'"
                 : "'" + self + "' static '" + F.packing(key.first, key.second).string() + "' --threads " +
                       std::to_string(o.threads) + " --json -o '" + sp.string() + "' > '" + sp.string() + ".json'";
      const int rc = std::system(cmd.c_str());
      if (rc != 0) std::fprintf(stderr, "  procedure S failed (rc %d)\n", rc), ++failed;
    }
  }
  if (stopRequested()) {
    std::fprintf(stderr, "interrupted after %s: checkpoint written; run the same command to resume\n",
                 cli::formatDuration(elapsed()).c_str());
    return 130;
  }
  if (!o.noReport) {
    nlohmann::json j = writeReport(F, command, o.discard);
    std::fprintf(o.json ? stderr : stdout, "wrote %s (sweep took %s)\n", (F.dir / "report.md").string().c_str(),
                 cli::formatDuration(elapsed()).c_str());
    if (o.json) cli::printJson(j);
  }
  return failed ? 3 : 0;
}

std::string joinArgs() {
  std::ifstream f("/proc/self/cmdline", std::ios::binary);
  std::string s, a;
  bool first = true;
  while (std::getline(f, a, '\0')) {
    if (first) { s = "beadpack"; first = false; continue; }
    s += " " + a;
  }
  return s;
}

}  // namespace

void addSweep(CLI::App& app, cli::CommandBody& body) {
  auto o = std::make_shared<SweepOptions>();
  auto* sub = app.add_subcommand("sweep", "Sweep procedure D over inertial numbers (or sizes), resumable; fits and report");
  sub->add_option("--preset", o->preset, "take the lists from a preset's [sweep] and [packing] tables (flags override)");
  sub->add_option("--inertia", o->inertia, "comma-separated inertial numbers, e.g. 0.3,0.1,0.032,0.01,0.0032");
  sub->add_option("--n", o->n, "number of beads")->check(CLI::Range(2u, 10000000u))->capture_default_str();
  sub->add_option("--sizes", o->sizes, "comma-separated N values (instead of --n), e.g. 500,1372,4000");
  sub->add_option("--kappa", o->kappa, "stiffness number κ")->check(cli::physical(cli::Quantity::Kappa))->capture_default_str();
  sub->add_option("--zeta", o->zeta, "viscous damping ζ")->check(cli::physical(cli::Quantity::Zeta))->capture_default_str();
  sub->add_option("--seeds", o->seeds, "comma-separated packing seeds (default 1)");
  sub->add_option("--strain", o->strain, "strain per point: 'auto' (10 (I/0.0032)^0.2 within [5, 30]) or a number");
  sub->add_option("--threads", o->threads, "OpenMP threads")->check(CLI::Range(1, 256))->capture_default_str();
  sub->add_option("--checkpoint-every", o->checkpointSeconds, "seconds between checkpoints")
      ->check(cli::physical(cli::Quantity::Seconds))->capture_default_str();
  sub->add_option("--rate", o->rate, "assumed particle-steps/s per thread for the first time estimate")
      ->check(cli::inRange(1e3, 1e12))->capture_default_str();
  sub->add_option("--discard", o->discard, "strain left out of every average, at least (the start-up transient)")
      ->check(cli::physical(cli::Quantity::StrainStep))->capture_default_str();
  sub->add_flag("--static", o->statics, "also run procedure S on each packing (Table VII, Fig. 10)");
  sub->add_flag("--dry-run", o->dryRun, "check the input, print the plan and the time estimate, run nothing");
  sub->add_flag("--no-report", o->noReport, "do not write the report at the end");
  sub->add_flag("--json", o->json, "print the report's results (points, fits; also DIR/report.json) as JSON on stdout");
  sub->add_option("-o,--output", o->output, "sweep folder (created; reused to resume or extend)")->required();
  sub->callback([o, sub, &body] {
    std::set<std::string> given;
    for (const char* f : {"--inertia", "--n", "--sizes", "--kappa", "--zeta", "--seeds", "--strain"})
      if (sub->count(f) > 0) given.insert(f);
    const std::string cmd = joinArgs();
    body = [o, given, cmd] { return runSweep(*o, given, cmd); };
  });
}

void addReport(CLI::App& app, cli::CommandBody& body) {
  auto dir = std::make_shared<std::string>();
  auto discard = std::make_shared<double>(1.0);
  auto json = std::make_shared<bool>(false);
  auto* sub = app.add_subcommand("report", "Rebuild DIR/report.md and its figures from a sweep's finished runs");
  sub->add_flag("--json", *json, "print the results (points, fits; also DIR/report.json) as JSON on stdout");
  sub->add_option("dir", *dir, "sweep folder (from beadpack sweep)")->required();
  sub->add_option("--discard", *discard, "strain left out of every average, at least (the start-up transient)")
      ->check(cli::physical(cli::Quantity::StrainStep))->capture_default_str();
  sub->callback([dir, discard, json, &body] {
    body = [dir, discard, json] {
      Folder F{fs::path(*dir)};
      if (!fs::is_directory(F.dir)) throw cli::InputError("'" + *dir + "' is not a folder");
      for (const fs::path& f : {F.dir / "report.md", F.dir / "report.json"}) io::checkOutputFile(f.string());
      nlohmann::json j = writeReport(F, joinArgs(), *discard);
      std::fprintf(*json ? stderr : stdout, "wrote %s\n", (F.dir / "report.md").string().c_str());
      if (*json) cli::printJson(j);
      return 0;
    };
  });
}

}  // namespace bp::app
