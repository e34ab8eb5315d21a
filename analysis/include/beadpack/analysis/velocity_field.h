// The coarse-grained velocity field v1(x2) of a sheared packing and its local shear rate
// (paper §III A 2, Figs. 4-5): the one definition the CLI (`beadpack profile`, `shear`,
// `analyze`), the renderer (band map, profile view) and the GUI use. docs/bands.md.
//
// Slices: the cell is cut into n = round(L2 / width) slices along x2, in fractional
// coordinates x2/L2 (so that snapshots with slightly different L2 share the slices). A bead
// contributes to every slice its sphere (diameter a = 1) overlaps, weighted by the
// overlapped volume (exact spherical-segment volumes, sphereSliceVolume). Across the x2
// faces the Lees-Edwards image is used: the part of a bead sticking out above L2 sits in the
// bottom slices with v1 − Δ̇, the part below 0 in the top slices with v1 + Δ̇.
//
// Local rate: v1 is periodic up to the jump v1(x2 + L2) = v1(x2) + Δ̇. Face rates
// (v1[k+1] − v1[k]) / w sit on the n slice boundaries (the face between slice n−1 and the
// image of slice 0 uses the jump); the slice-centred rate is the mean of the two face rates
// next to it, i.e. the central difference (v1[k+1] − v1[k−1]) / 2w. Both are divided by γ̇,
// and both average to exactly 1 over the cell (the differences telescope to Δ̇).
#pragma once

#include <span>
#include <vector>

#include "beadpack/measure.h"

namespace bp::analysis {

/// Volume of the part of a sphere of radius R centred at z that lies between the planes
/// lo <= x <= hi (0 if they miss it; 4/3 π R³ if they contain it).
double sphereSliceVolume(double z, double R, double lo, double hi);

/// Default slice width [a]: one bead diameter.
inline constexpr double kDefaultSliceWidth = 1.0;

/// The most slices a field may have (a slice far thinner than a bead holds no information).
inline constexpr int kMaxSlices = 10000;

/// Number of slices for an edge L2 and a requested width: round(L2 / width), at least 3
/// (the central difference needs three). Throws std::invalid_argument if width <= 0,
/// is not finite, exceeds L2 or gives more than kMaxSlices slices.
int sliceCount(double L2, double width);

/// v1(x2) on slices and its local rate, instantaneous or averaged over a strain window.
struct VelocityField {
  double L2 = 0;          ///< mean edge L2 over the snapshots used [a]
  double width = 0;       ///< slice width L2 / n [a]
  double shearRate = 0;   ///< γ̇ = Δ̇ / L2 (mean over the snapshots) used for normalisation
  double offsetRate = 0;  ///< Δ̇, the Lees-Edwards jump of v1 across the x2 faces (mean)
  double strain = 0;      ///< γ at the first snapshot used
  double window = 0;      ///< strain from the first to the last snapshot used (0: instantaneous)
  int snapshots = 0;      ///< snapshots averaged
  std::vector<double> x2;        ///< slice centres [a]
  std::vector<double> v1;        ///< volume-weighted mean v1 per slice, centre-of-mass v1 removed
  std::vector<double> volume;    ///< bead volume in each slice (per snapshot, averaged) [a³]
  std::vector<double> rate;      ///< slice-centred local rate (∂v1/∂x2)/γ̇ (central difference)
  std::vector<double> faceX2;    ///< upper face of slice k: (k+1) w [a]
  std::vector<double> faceRate;  ///< (v1[k+1] − v1[k]) / (w γ̇) at faceX2[k] (k = n−1: LE image)
  int slices() const { return int(v1.size()); }
};

/// Instantaneous field of one snapshot with `slices` slices (>= 3).
VelocityField velocityField(const Snapshot& snap, int slices);
/// The same with the slice count from a width [a] (sliceCount).
VelocityField velocityFieldWidth(const Snapshot& snap, double width = kDefaultSliceWidth);

/// The average of instantaneous fields with the same slice count (v1 and volume averaged
/// slice by slice, γ̇ and L2 averaged, rates recomputed from the averaged v1). Throws
/// std::invalid_argument if empty or the slice counts differ.
VelocityField averageFields(std::span<const VelocityField> fields);

/// Index range [first, last] of the snapshots used for a window of `window` strain starting
/// at the snapshot nearest to `atStrain` (window 0: that snapshot alone). Snapshots are in
/// strain order. Throws std::invalid_argument when there are none.
struct SnapshotRange {
  size_t first = 0, last = 0;
};
SnapshotRange windowRange(std::span<const Snapshot> snaps, double atStrain, double window);

/// The field averaged over the snapshots of windowRange, with the slice count fixed by the
/// first of them and `width`.
VelocityField windowField(std::span<const Snapshot> snaps, double atStrain, double window,
                          double width = kDefaultSliceWidth);

}  // namespace bp::analysis
