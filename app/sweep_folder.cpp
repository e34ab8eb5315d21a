// The sweep folder (app/sweep.h): names, the files' checks, the cached analysis of a point.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

#include "analysis.h"
#include "run_common.h"
#include "sweep.h"

namespace bp::app::sweep {

std::string fmtI(double I) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", I);
  return b;
}
std::string packName(unsigned n, unsigned long long seed) { return "N" + std::to_string(n) + "-s" + std::to_string(seed); }

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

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
  if (d.params.cell.n != n) why = "N = " + std::to_string(d.params.cell.n);
  else if (!near(d.params.material.kappa, kappa)) why = "kappa = " + fmtI(d.params.material.kappa);
  else if (!near(d.params.material.zeta, zeta)) why = "zeta = " + fmtI(d.params.material.zeta);
  else if (d.params.cell.seed != seed) why = "seed = " + std::to_string(d.params.cell.seed);
  else if (inertia > 0 && (d.params.control.procedure != "D" || !near(d.params.control.inertia, inertia)))
    why = "procedure " + d.params.control.procedure + ", I = " + fmtI(d.params.control.inertia);
  if (!why.empty())
    throw cli::InputError(path.string() + " belongs to another sweep (" + why +
                          "): use another output folder; nothing was overwritten");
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

namespace {
/// The typed form of a cached document (CachedAnalysis).
CachedAnalysis fromCache(const nlohmann::json& j, const fs::path& cache) {
  return {analysisFromJson(j, cache.string()), j.value("_wall_seconds", 0.0), j.value("_steps", 0.0)};
}

/// The cached analysis in `cache` if it was made at this strain and window start, else the
/// analysis of `run` from `analyse` (cached). The run's results add the wall time and steps.
CachedAnalysis cachedAnalysis(const fs::path& cache, const io::RunData& run, double discard,
                              const std::function<nlohmann::json()>& analyse) {
  const double strain = run.checkpoint ? run.checkpoint->strain : 0.0;
  if (fs::exists(cache)) {
    auto j = readJsonFile(cache);
    if (j.contains("_strain_reached") && near(j["_strain_reached"].get<double>(), strain) &&
        j.contains("_discard") && near(j["_discard"].get<double>(), discard))
      return fromCache(j, cache);
  }
  nlohmann::json j = analyse();
  j["_strain_reached"] = strain;
  j["_discard"] = discard;
  if (!run.resultsJson.empty()) {
    auto r = nlohmann::json::parse(run.resultsJson, nullptr, false);
    if (!r.is_discarded()) {
      j["_wall_seconds"] = r.value("wall_seconds_total", r.value("wall_seconds", r.value("wall_s", 0.0)));
      j["_steps"] = r.value("steps_total", r.value("steps", uint64_t(0)));
    }
  }
  writeTextAtomic(cache, j.dump(1));
  return fromCache(j, cache);
}
}  // namespace

/// Analysis of a finished run, cached in analysis/NAME.json (recomputed when the run moved on).
/// The steady part starts where `analyze` detects it, but never before `discard` (the start-up
/// transient, γ ≲ 0.2–0.5, is shorter than the detector's 5 % step in long runs).
CachedAnalysis pointAnalysis(const Folder& F, const Point& p, const io::RunData& run, double discard) {
  const double strain = run.checkpoint ? run.checkpoint->strain : 0.0;
  return cachedAnalysis(F.analysis(p), run, discard, [&] {
    const std::string file = F.run(p).string();
    analysis::RunAnalysis a = analyzeRun(run, file);
    if (a.steady.value().window.fromStrain < discard && discard < 0.8 * strain) {
      AnalysisOptions ao;
      ao.fromStrain = discard;
      const bool detected = a.steady->window.detected;
      a = analyzeRun(run, file, ao);
      a.steady.value().window.detected = detected;  // reported: whether the detector found a window
    }
    return toJson(a, file);
  });
}

std::vector<QPoint> manifestQPoints(const nlohmann::json& m) {
  std::vector<QPoint> qs;
  if (!m.contains("quasistatic")) return qs;
  for (const auto& q : m["quasistatic"])
    qs.push_back({q["n"].get<unsigned>(), q["seed"].get<unsigned long long>(), q["dgamma"].get<double>(),
                  q["strain"].get<double>()});
  std::sort(qs.begin(), qs.end(), [](const QPoint& a, const QPoint& b) {
    return a.n != b.n ? a.n < b.n : a.seed < b.seed;
  });
  return qs;
}

void checkBelongsQ(const io::RunData& d, const fs::path& path, const QPoint& q, double kappa, double zeta) {
  checkBelongs(d, path, q.n, q.seed, kappa, zeta, 0);
  if (d.params.control.procedure != "Q")
    throw cli::InputError(path.string() + " is a procedure-" + d.params.control.procedure +
                          " run, not procedure Q: use another output folder; nothing was overwritten");
  if (!near(d.params.control.strainStep, q.dgamma))
    throw cli::InputError(path.string() + " was sheared with --q-dgamma " + fmtI(d.params.control.strainStep) + " (this sweep: " +
                          fmtI(q.dgamma) + "): give that value or use another output folder; nothing was overwritten");
  if (!d.checkpoint || !d.columns.count("iterations"))
    throw cli::InputError(path.string() + " has no procedure-Q checkpoint: remove it to rerun this Q run");
}

/// Averaged from qWindowStart (a fixed window, as docs/validation.md's procedure-Q runs: the
/// steady-part detector is made for D's long, noisy series), with the stress drops and the
/// minimiser's cost that `analyze` adds for Q runs.
CachedAnalysis qAnalysis(const Folder& F, const QPoint& q, const io::RunData& run) {
  const double strain = run.checkpoint ? run.checkpoint->strain : 0.0;
  const double from = qWindowStart(strain);
  return cachedAnalysis(F.analysis(q), run, from, [&] {
    AnalysisOptions ao;
    ao.fromStrain = from;
    const std::string file = F.quasistatic(q).string();
    analysis::RunAnalysis a = analyzeRun(run, file, ao);
    a.steady.value().window.detected = true;  // a fixed window, not a detection
    return toJson(a, file);
  });
}

}  // namespace bp::app::sweep
