// The sweep folder of `beadpack sweep` / `beadpack report`: its layout, its points and the
// cached analysis of each finished point. Shared by the sweep runner (cmd_sweep.cpp), the
// report tables (cmd_sweep_report.cpp) and the figures (cmd_sweep_figures.cpp).
//
// Folder layout (all under -o DIR):
//   sweep.json                      the sweep's parameters (κ, ζ, ...) and its points
//   packings/N<n>-s<seed>.h5        procedure O packings (reused when present)
//   runs/N<n>-s<seed>-I<I>.h5       procedure D runs (checkpointed; resumed when partial)
//   analysis/N<n>-s<seed>-I<I>.json the analysis of a finished run (cache)
//   static/N<n>-s<seed>.h5          procedure S runs (--static), if any
//   quasistatic/N<n>-s<seed>.h5     procedure Q runs (--quasistatic), if any: I = 0
//   analysis/N<n>-s<seed>-Q.json    the analysis of a Q run (cache)
//   report.md, fig*.png             the report (`beadpack report DIR` rebuilds it)
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis.h"
#include "beadpack/io/run_file.h"
#include "quasistatic.h"

namespace bp::app::sweep {

namespace fs = std::filesystem;

/// I (or any number) as "%g": the form used in file names and tables.
std::string fmtI(double I);
/// "N<n>-s<seed>": a packing's name.
std::string packName(unsigned n, unsigned long long seed);
/// Equal to a relative 1e-9.
bool near(double a, double b);

/// One (N, seed, I) point of a sweep and the strain it is sheared to.
struct Point {
  unsigned n = 0;
  unsigned long long seed = 1;
  double inertia = 0, strain = 0;
  std::string name() const { return packName(n, seed) + "-I" + fmtI(inertia); }
};

/// One procedure-Q run of a sweep (--quasistatic): athermal quasistatic shear of packing
/// (N, seed) in steps Δγ to `strain` — the I = 0 point (docs/validation.md, "Procedure Q").
struct QPoint {
  unsigned n = 0;
  unsigned long long seed = 1;
  double dgamma = 0, strain = 0;
  std::string name() const { return packName(n, seed) + "-Q"; }
};

/// The strain steps a Q run of `strain` must have at least, so that its window holds the
/// 16 rows an average needs (analyze's minimum) with room: 40.
constexpr double kQMinSteps = 40;

struct Folder {
  fs::path dir;
  fs::path manifest() const { return dir / "sweep.json"; }
  fs::path packing(unsigned n, unsigned long long s) const { return dir / "packings" / (packName(n, s) + ".h5"); }
  fs::path run(const Point& p) const { return dir / "runs" / (p.name() + ".h5"); }
  fs::path analysis(const Point& p) const { return dir / "analysis" / (p.name() + ".json"); }
  fs::path statics(unsigned n, unsigned long long s) const { return dir / "static" / (packName(n, s) + ".h5"); }
  fs::path quasistatic(const QPoint& q) const { return dir / "quasistatic" / (packName(q.n, q.seed) + ".h5"); }
  fs::path analysis(const QPoint& q) const { return dir / "analysis" / (q.name() + ".json"); }
};

void writeTextAtomic(const fs::path& path, const std::string& text);
/// A JSON file, or cli::InputError.
nlohmann::json readJsonFile(const fs::path& p);

/// Checks that an existing run or packing file belongs to this sweep (same N, κ, ζ, seed
/// and, for a run (inertia > 0), I). Throws InputError (exit 2) otherwise: nothing is overwritten.
void checkBelongs(const io::RunData& d, const fs::path& path, unsigned n, unsigned long long seed, double kappa,
                  double zeta, double inertia);

/// The points of a manifest, by N, then seed, then I descending.
std::vector<Point> manifestPoints(const nlohmann::json& manifest);

/// The procedure-Q runs of a manifest (its "quasistatic" list; none in older manifests), by N
/// then seed.
std::vector<QPoint> manifestQPoints(const nlohmann::json& manifest);

/// Checks that an existing Q run belongs to this sweep (checkBelongs, procedure Q, the same Δγ).
void checkBelongsQ(const io::RunData& d, const fs::path& path, const QPoint& q, double kappa, double zeta);

/// A run's analysis as the sweep caches it: analysis/NAME.json holds app::toJson's document
/// and the run's own cost (keys with a leading '_'); read back typed (app::analysisFromJson).
struct CachedAnalysis {
  analysis::RunAnalysis analysis;  ///< with `steady` (procedures D and Q) and, for Q, `quasistatic`
  double wallSeconds = 0;          ///< the run's wall time over its sessions [s] (0: not recorded)
  double steps = 0;                ///< its time steps (0: not recorded)
  const analysis::SteadyState& steady() const { return analysis.steady.value(); }
};

/// Analysis of a Q run, cached in analysis/NAME-Q.json, averaged from qWindowStart (quasistatic.h).
CachedAnalysis qAnalysis(const Folder& F, const QPoint& q, const io::RunData& run);

/// Analysis of a finished run, cached in analysis/NAME.json (recomputed when the run moved on).
CachedAnalysis pointAnalysis(const Folder& F, const Point& p, const io::RunData& run, double discard);

/// Writes DIR/report.md (with its figures) and DIR/report.json from the finished runs;
/// returns report.json's content. `command` is quoted in the report.
nlohmann::json writeReport(const Folder& F, const std::string& command, double discard);

}  // namespace bp::app::sweep
