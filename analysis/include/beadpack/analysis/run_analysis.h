// The analysis of a whole run, typed: what `beadpack analyze` reports (docs/ARCHITECTURE.md,
// "analysis/"). For a sheared run (procedure D, Q or imported): the steady part of the series
// (given, procedure Q's fixed window, or detected), its averages with blocking error bars
// (stats::blocking), connectivity, fabric (paper Appendix B), localization (docs/bands.md),
// the microstructure of the snapshots in it (force distribution and sub-network fabrics of
// §IV, the gap network of §IV D, bond order of Appendix C) and, for procedure Q, the
// minimiser's cost and the stress drops. For procedure S: the state at every equilibrated τ
// (Fig. 11, §IV A) and μ_stat from the driver's log. For a packing (procedure O): its last state.
//
// The layer sees engine types only (no HDF5, no JSON): RunInput is a non-owning view of a run
// that the app builds from io::RunData (app/analysis.h, analysisInput), and RunAnalysis is
// turned into `beadpack analyze --json`'s document by app::toJson at the edge.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "beadpack/analysis/stress_drops.h"
#include "beadpack/contact.h"
#include "beadpack/measure.h"
#include "beadpack/procedures.h"

namespace bp::analysis {

/// A run too short or empty to analyse; what() is one line naming the run (its `label`).
struct AnalysisError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The strain from which a procedure-Q run is averaged when no window is given (the sweep's
/// I = 0 point, the analogy view's μ_D): min(0.2, 0.4 × the strain reached) — the window of
/// docs/validation.md's Q runs (γ ≥ 0.2 of 0.5), kept inside short runs. A fixed window, not
/// a detection: the steady-part detector is made for procedure D's long, noisy series.
/// Less 1e-9, so that the row at that strain (accumulated step by step in floating point) is in.
inline double qWindowStart(double strainReached) { return std::min(0.2, 0.4 * strainReached) - 1e-9; }

/// The fewest series rows an average is taken over (the whole run, and after --from-strain).
inline constexpr size_t kMinSteadySamples = 16;

struct RunAnalysisOptions {
  double fromStrain = -1;       ///< start of the steady part (< 0: procedure Q's window, or detected)
  int forceBins = 20;           ///< bins of the force distribution
  double forceMax = 5.0;        ///< upper end of the force histogram [<F_N>]
  bool microstructure = true;   ///< also analyse the snapshots (force distribution, fabric, bond order)
  double dropThreshold = 1e-4;  ///< procedure Q: a step whose μ falls by more than this is plastic
};

/// What the analysis reads of a run: views into storage the caller keeps alive during the call.
struct RunInput {
  std::string label;          ///< names the run in error messages (a file name)
  std::string procedure;      ///< "O", "D", "S", "Q" or "imported"
  uint32_t n = 0;             ///< beads
  MaterialDef material;       ///< the contact law of the snapshots' forces
  double pressure = 1.0;      ///< P [P]: σ11/P, σ33/P
  double inertia = 0;         ///< I of procedure D (0: δe_c is scaled by the sample's own γ̇)
  double strainStep = 0;      ///< Δγ of procedure Q
  std::span<const Sample> series;
  std::span<const Snapshot> snapshots;
  std::span<const Sample> increments;     ///< procedure S: the state at each equilibrated τ
  std::span<const double> incrementTau;   ///< τ of each increment [P]
  const StaticDef* staticDef = nullptr;              ///< procedure S driver (null in older files)
  const StaticDriverState* staticState = nullptr;    ///< with staticDef
  /// Procedure Q's per-row columns (empty: not stored, read as zeros).
  std::span<const double> iterations, converged, energy, movedBeads;
};

/// A blocking estimate (stats::blocking): the mean and its error bar.
struct Estimate {
  double mean = 0, error = 0;
};

/// Deviatoric parts of a fabric tensor F (Appendix B): F12, F11 − F22, F33 − 1/3.
struct FabricAnisotropy {
  double f12 = 0, f11MinusF22 = 0, f33MinusThird = 0;
};

struct FabricEstimate {
  Estimate f12, f11MinusF22, f33MinusThird;
};

/// Normal forces f = F_N / <F_N> over force-carrying contacts of the snapshots.
struct ForceDistribution {
  std::vector<double> binCentres;  ///< forceBins bins of width forceMax / forceBins
  std::vector<double> density;     ///< probability density: Σ density × width = 1 − fractionAboveRange
  double fractionAboveRange = 0;   ///< forces outside [0, forceMax)
  double f2 = 0, f3 = 0;           ///< <f²>, <f³>
  size_t contacts = 0;             ///< forces counted
};

/// Gap network (§IV D): z(h) and F12(h) of pairs closer than h, averaged over snapshots.
struct GapProfile {
  std::vector<double> h, z, f12;
};

struct BondOrderSummary {
  double q4Mean = 0, q6Mean = 0, fccFraction = 0, hcpFraction = 0;
  bool crystallised = false;  ///< any snapshot crystallised
};

struct Microstructure {
  ForceDistribution forces;
  FabricAnisotropy strong;  ///< the strong sub-network, f above 1 (fabricTensor(contacts, 1, ∞))
  FabricAnisotropy weak;    ///< the weak one, f below 1 (fabricTensor(contacts, 0, 1))
  GapProfile gaps;
  BondOrderSummary bondOrder;
  size_t snapshotsUsed = 0;
};

/// Which rule set the start of the steady part.
enum class SteadyRule { FromStrain, QWindow, Detected };

struct SteadyWindow {
  size_t start = 0;        ///< first series row of the steady part
  double fromStrain = 0;   ///< strain of that row
  bool detected = true;    ///< the detector found a trend-free window (false for Q's window)
  SteadyRule rule = SteadyRule::Detected;
  size_t samples = 0;      ///< rows from `start` on
  double strainFirst = 0, strainLast = 0;  ///< strain range of the whole series
};

/// Shear localization index over the steady part (docs/bands.md).
struct LocalizationEstimate {
  Estimate index;
  bool fromSnapshots = false;  ///< false: the stored series; true: recomputed from snapshots
  size_t samples = 0;
};

/// Averages over the steady part of a sheared run. μ = −σ12/σ22 as stored in Sample::mu.
struct SteadyState {
  SteadyWindow window;
  Estimate mu, phi, z, fluctEnergy, sigma11, sigma33;  ///< δe_c / (m a² γ̇²); σ11/P, σ33/P
  double dmuOverMu = 0;       ///< standard deviation of μ over its mean
  double muTopPercentile = 0; ///< mean of μ's top 1 %
  double dphiOverPhi = 0;
  std::array<double, 13> pn{};
  FabricEstimate fabric;
  std::optional<LocalizationEstimate> localization;  ///< none when nothing could be measured
  double inertia = 0;         ///< the run's I
};

/// Sorted-sample description of a set of stress-drop sizes.
struct SizeStats {
  double mean = 0, median = 0, max = 0, total = 0;
};

/// FIRE iterations per step, elastic steps and plastic ones (inside a drop) apart.
struct IterationStats {
  double elasticMean = 0, plasticMean = 0;
  size_t elasticSteps = 0, plasticSteps = 0, notConverged = 0;
};

struct StressDropSummary {
  double thresholdDmu = 0;
  size_t count = 0;           ///< drops starting in the steady part
  size_t countWholeRun = 0;
  double perUnitStrain = 0;   ///< count over the steady part's strain span
  std::optional<SizeStats> dmu, energyReleasedPerBead, movedBeads;  ///< none without drops
  std::vector<double> histogramEdges;  ///< Δμ bins: 4 per decade from 1e-5
  std::vector<int> histogramCounts;
};

/// Procedure Q: the minimiser's cost and the stress drops (plastic events).
struct QuasistaticAnalysis {
  IterationStats window;    ///< rows of the steady part
  IterationStats wholeRun;  ///< transient included
  double strainStep = 0;
  StressDropSummary drops;
};

/// One equilibrated τ of procedure S; `log` when the driver's record is stored.
struct StaticIncrementState {
  double tau = 0;  ///< NaN when the file has no τ for it
  double phi = 0, z = 0, zBackbone = 0, strain = 0;
  std::array<double, 4> p{};  ///< p0 … p3
  struct Log {
    uint64_t steps = 0;
    double strain = 0;  ///< strain over the increment
    bool flowed = false;
    double hcpFraction = 0, fccFraction = 0;
    bool crystallised = false;
  };
  std::optional<Log> log;
};

/// Procedure S's driver summary (summarizeStatic) and what the increments say beside it.
struct StaticDriverResult {
  double muStat = 0, muFirstFlow = 0;
  bool stoppedAtCrystal = false, crystallised = false;
  std::optional<double> muStatCrystal;  ///< none unless an equilibrated increment was crystalline
  size_t rejammedIncrements = 0;
  double phiRandomMin = 0, phiRandomMax = 0;  ///< Φ over the random-packing increments
  bool runFinished = false;
};

struct StaticAnalysis {
  std::vector<StaticIncrementState> increments;
  bool p123ZeroAtEveryIncrement = true;  ///< §IV A: p1 = p2 = p3 = 0 in equilibrium
  double phiMin = 0, phiMax = 0;
  std::optional<StaticDriverResult> driver;  ///< none in files from before the driver
};

struct RunAnalysis {
  std::string procedure;
  uint32_t n = 0;
  std::optional<StaticAnalysis> statics;        ///< procedure S with increments
  std::optional<SteadyState> steady;            ///< procedures D, Q, imported
  std::optional<Sample> state;                  ///< otherwise: the last state
  std::optional<Microstructure> microstructure; ///< when asked for and snapshots are there
  std::optional<QuasistaticAnalysis> quasistatic;  ///< procedure Q
};

/// The analysis of a run. Throws AnalysisError when a sheared run has too few series rows
/// (fewer than kMinSteadySamples, also after fromStrain) or a packing holds no state.
RunAnalysis analyzeRun(const RunInput& run, const RunAnalysisOptions& o = {});

/// The steady part of a procedure-D series held in memory (a live run: the GUI's shear
/// lessons, `beadpack demo`) with analyzeRun's rule and averages, so that a live μ* is the μ*
/// `beadpack analyze` reports for the same series. Throws AnalysisError below kMinSteadySamples rows.
SteadyState liveSteadyState(std::span<const Sample> series, double inertia, double pressure = 1.0);

/// A procedure-Q run's stress drops as `analyze` counts them: analysis::fixedStepRule(threshold)
/// on the series' strain and μ with the run's energy and moved-bead columns (zeros when absent).
std::vector<StressDrop> quasistaticStressDrops(const RunInput& run, double threshold);

/// Force distribution, fabrics of the strong and weak sub-networks, gap network and bond order,
/// averaged over the snapshots (at least one).
Microstructure microstructure(std::span<const Snapshot* const> snaps, const ContactLaw& law, int bins, double fmax);

}  // namespace bp::analysis
