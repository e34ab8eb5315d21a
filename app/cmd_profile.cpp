// beadpack profile: the coarse-grained velocity profile v1(x2) and local shear rate of a run
// at a strain (or snapshot), instantaneous or averaged over a strain window (Figs. 4-5;
// docs/bands.md), with its localization index.
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <memory>

#include "beadpack/analysis/localization.h"
#include "beadpack/analysis/velocity_field.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct ProfileOptions {
  std::string input;
  double atStrain = NAN;  // NaN: the last snapshot that leaves room for the window
  double window = 0;
  double sliceWidth = analysis::kDefaultSliceWidth;
  long snapshot = -1;
  bool mostLocalized = false;
  bool json = false, csv = false;
};

/// The flags of `beadpack profile`, bound to the fields above.
void declareFlags(CLI::App* sub, ProfileOptions& o) {
  sub->description("Velocity profile v1(x2), local shear rate and localization of a run (Figs. 4-5)");
  sub->add_option("file", o.input, "run file with snapshots (from 'beadpack shear')")->required();
  sub->add_option("--at-strain", o.atStrain, "start at the snapshot nearest to this strain (default: the last that fits the window)")
      ->check(cli::finite());
  sub->add_option("--snapshot", o.snapshot, "start at this snapshot index instead")->check(CLI::Range(0L, 1L << 40));
  sub->add_flag("--most-localized", o.mostLocalized,
                "start at the snapshot of largest instantaneous localization, after strain 0.2 and >= 0.1 before the end (Fig. 5)");
  sub->add_option("--window", o.window, "average over this strain window after the start (0: instantaneous)")
      ->check(cli::physical(cli::Quantity::StrainStep))->capture_default_str();
  sub->add_option("--slice-width", o.sliceWidth, "slice width in units of a (slices = round(L2/width))")
      ->check(cli::inRange(0.01, 1e3))->capture_default_str();
  cli::addJson(sub, o.json, "print the profile as JSON on stdout");
  sub->add_flag("--csv", o.csv, "print the profile as CSV on stdout");
}

// The snapshot to start from when --most-localized: the largest instantaneous L among the
// snapshots that leave room after them for the window and for Fig. 5's longest window
// (kFig5Room), so that the windows 0, 0.004, 0.02 and 0.1 all start at the same instant.
constexpr double kFig5Room = 0.1;
// ... and after the start-up transient (the first snapshot of a run started at rest has all
// its shear at the Lees-Edwards face: L = 1).
constexpr double kSkipStart = 0.2;
size_t mostLocalizedSnapshot(const std::vector<Snapshot>& snaps, double window, double width) {
  size_t best = 0;
  double bestL = -1;
  const double end = snaps.back().strain, from = snaps.front().strain + std::min(kSkipStart, 0.5 * (end - snaps.front().strain));
  for (size_t i = 0; i < snaps.size(); ++i) {
    if (snaps[i].strain < from) continue;
    if (snaps[i].strain + window > end + 1e-9) break;
    if (snaps[i].cell.offsetRate == 0) continue;
    const double l = analysis::localizationIndex(snaps[i], width);
    if (std::isfinite(l) && l > bestL) bestL = l, best = i;
  }
  return best;
}

nlohmann::json fieldJson(const analysis::VelocityField& f, size_t snapshot) {
  const double L2 = f.L2, vs = f.shearRate != 0 ? 1.0 / (f.shearRate * L2) : 0.0;
  std::vector<double> x2, v1, fx2;
  for (int k = 0; k < f.slices(); ++k) {
    x2.push_back(f.x2[k] / L2);
    v1.push_back(f.v1[k] * vs);
    fx2.push_back(f.faceX2[k] / L2);
  }
  const analysis::Localization l = analysis::localization(f);
  nlohmann::json loc{{"index", l.index},  {"participation", l.participation}, {"backflow", l.backflow},
                     {"band", l.band},    {"position", l.position / L2},     {"width", l.width}};
  return {{"x2", x2},
          {"v1", v1},
          {"rate", f.rate},
          {"face_x2", fx2},
          {"face_rate", f.faceRate},
          {"strain", f.strain},
          {"window", f.window},
          {"snapshot", snapshot},
          {"snapshots_averaged", f.snapshots},
          {"slices", f.slices()},
          {"slice_width", f.width},
          {"L2", L2},
          {"shear_rate", f.shearRate},
          {"localization", loc}};
}

int runProfile(const ProfileOptions& o) {
  if (o.json && o.csv) throw cli::InputError("--json and --csv exclude each other");
  if (!std::isfinite(o.sliceWidth) || !(o.sliceWidth > 0))
    throw cli::InputError("--slice-width must be > 0 (in units of a)");
  if (!std::isfinite(o.window) || o.window < 0) throw cli::InputError("--window must be >= 0");
  const int chosen = int(std::isfinite(o.atStrain)) + int(o.snapshot >= 0) + int(o.mostLocalized);
  if (chosen > 1) throw cli::InputError("give at most one of --at-strain, --snapshot and --most-localized");
  io::RunData run = readRunOrFail(o.input);
  const auto& snaps = run.snapshots;
  if (snaps.empty()) throw cli::InputError("'" + o.input + "' holds no snapshots");
  if (snaps[0].velocities.empty()) throw cli::InputError("'" + o.input + "' stores no velocities");
  const double first = snaps.front().strain, last = snaps.back().strain, span = last - first;
  const double L2 = snaps.front().cell.L[1];
  if (o.sliceWidth > L2)
    throw cli::InputError("--slice-width " + std::to_string(o.sliceWidth) + " exceeds the cell edge L2 = " +
                          std::to_string(L2));
  if (o.window > span + 1e-9)
    throw cli::InputError("--window " + std::to_string(o.window) + " is longer than the run's snapshots (strain " +
                          std::to_string(first) + " to " + std::to_string(last) + ")");
  const double spacing = snaps.size() > 1 ? span / double(snaps.size() - 1) : 0.0;
  size_t start = 0;
  if (o.snapshot >= 0) {
    if (size_t(o.snapshot) >= snaps.size())
      throw cli::InputError("--snapshot " + std::to_string(o.snapshot) + " is outside the file (0.." +
                            std::to_string(snaps.size() - 1) + ")");
    start = size_t(o.snapshot);
  } else if (std::isfinite(o.atStrain)) {
    const double tol = 0.5 * spacing + 1e-9;
    if (o.atStrain < first - tol || o.atStrain > last + tol)
      throw cli::InputError("--at-strain " + std::to_string(o.atStrain) + " is outside the run (snapshots from strain " +
                            std::to_string(first) + " to " + std::to_string(last) + ")");
    start = analysis::windowRange(snaps, o.atStrain, 0).first;
  } else if (o.mostLocalized) {
    if (span < kFig5Room)
      throw cli::InputError("--most-localized needs snapshots over at least 0.1 of strain");
    start = mostLocalizedSnapshot(snaps, std::max(o.window, kFig5Room), o.sliceWidth);
  } else {
    start = analysis::windowRange(snaps, last - o.window, 0).first;
  }
  if (snaps[start].strain + o.window > last + 0.25 * spacing + 1e-9)
    throw cli::InputError("the window from strain " + std::to_string(snaps[start].strain) + " over " +
                          std::to_string(o.window) + " runs past the last snapshot (" + std::to_string(last) + ")");
  if (snaps[start].cell.offsetRate == 0)
    throw cli::InputError("snapshot " + std::to_string(start) + " of '" + o.input + "' is not sheared (shear rate 0)");
  analysis::VelocityField f;
  try {
    f = analysis::windowField(snaps, snaps[start].strain, o.window, o.sliceWidth);
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
  nlohmann::json j = fieldJson(f, start);
  j["file"] = o.input;
  if (o.json) {
    cli::printJson(j);
  } else if (o.csv) {
    std::printf("x2_over_L2,v1_over_rate_L2,rate_over_shear_rate\n");
    for (int k = 0; k < f.slices(); ++k)
      std::printf("%.6f,%.6f,%.6f\n", j["x2"][k].get<double>(), j["v1"][k].get<double>(), f.rate[k]);
  } else {
    std::printf("%s: profile at strain %.4f over a window %.4f (%d snapshots), %d slices of %.3f a\n", o.input.c_str(),
                f.strain, f.window, f.snapshots, f.slices(), f.width);
    std::printf("   x2/L2    v1/(g L2)   rate/g\n");
    for (int k = 0; k < f.slices(); ++k)
      std::printf("  %6.3f   %+8.4f   %+7.3f\n", j["x2"][k].get<double>(), j["v1"][k].get<double>(), f.rate[k]);
    const auto& l = j["localization"];
    std::printf("localization L = %.3f (participation %.2f of %d faces, backflow %.3f)", l["index"].get<double>(),
                l["participation"].get<double>(), f.slices(), l["backflow"].get<double>());
    if (l["band"].get<bool>())
      std::printf("; band at x2/L2 = %.3f, width %.2f a", l["position"].get<double>(), l["width"].get<double>());
    std::printf("\n");
  }
  return 0;
}
}  // namespace

void addProfile(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<ProfileOptions>(app, body, "profile", declareFlags, runProfile);
}

}  // namespace bp::app
