// Stress drops: the plastic events (rearrangements) of a μ(γ) series (paper §III E 3: the
// packing's counterpart of the slider's fall). The one definition, used by procedure Q's
// analysis (`beadpack analyze`, analysis/run_analysis.h) and by the analogy view
// (render/analogy.h) on procedure-D series:
//
//   a stress drop is a maximal run of consecutive steps k−1 → k over each of which μ fell by
//   more than `stepFall` (both samples finite), whose total fall μ(begin) − μ(end) exceeds
//   `minFall`.
//
// The two uses differ only in the rule's numbers: procedure Q's series is noiseless between
// events, so a fixed fall per step marks them (`fixedStepRule`); a dynamic series is noisy, so
// every fall counts as a step and the whole run must stand out of the noise (`noiseRule`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace bp::analysis {

/// The two numbers of the definition above.
struct StressDropRule {
  double stepFall = 0;  ///< a step belongs to a drop if μ fell over it by more than this [-]
  double minFall = -std::numeric_limits<double>::infinity();  ///< a drop counts if its fall exceeds this [-]
};

/// Procedure Q (`analyze --drop-threshold`): every step whose μ fell by more than `threshold`
/// is plastic; consecutive plastic steps are one drop, with no test on the total.
StressDropRule fixedStepRule(double threshold);

/// A noisy (dynamic) series: any fall is a step, and the run's total fall must exceed both
/// `sigmas` standard deviations of all finite increments of mu and `minRelative` × the mean
/// |μ| of its finite samples. With fewer than two finite increments no drop passes.
StressDropRule noiseRule(std::span<const double> mu, double sigmas = 2.5, double minRelative = 0.02);

/// One drop: series rows and what changed over it.
struct StressDrop {
  size_t begin = 0, end = 0;  ///< rows: the state before the drop and the last row of it
  double strain = 0;          ///< strain at the start of the drop (0 without a strain column)
  double dmu = 0;             ///< μ(begin) − μ(end) > 0
  double energyReleased = 0;  ///< U(begin) − U(end) [P a³] (may be < 0 for small drops: loading goes on)
  uint32_t moved = 0;         ///< the largest per-step count of moved beads over the drop
};

/// The series a detection reads: mu, and optionally (empty span: absent) the strain, the
/// energy U and the moved-bead count of each row, each as long as mu.
struct DropSeries {
  std::span<const double> mu{}, strain{}, energy{}, moved{};
};

/// The drops of a series under a rule, in row order. Throws std::invalid_argument if a
/// column that is given differs in length from mu.
std::vector<StressDrop> detectStressDrops(const DropSeries& series, const StressDropRule& rule);

/// The drops that lie inside the first `rows` rows (their last row among them): a frame that
/// sees a series up to its strain shows the drops of the whole series that it holds.
std::vector<StressDrop> dropsWithin(std::span<const StressDrop> drops, size_t rows);

}  // namespace bp::analysis
