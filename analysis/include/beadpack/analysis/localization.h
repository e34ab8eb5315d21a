// A dimensionless measure of shear localization on the velocity field (docs/bands.md).
//
// On the n face rates r_k (velocity_field.h; they average to 1) take the positive parts
// p_k = max(r_k, 0) and their participation ratio PR = (Σ p)² / Σ p² (1 <= PR <= n: the
// effective number of faces that carry the shear). The localization index is
//     L = (n − PR) / (n − 1):
// 0 exactly for the affine profile (all r_k = 1), 1 when all the shear sits at one face
// (one slice boundary: a velocity step), in between as the shear concentrates. A backward
// (negative) rate carries no forward shear: it is clipped, which can only raise L, and the
// clipped amount is reported separately as `backflow` = Σ max(−r, 0) / n.
//
// A band is reported when PR <= n/2 (the shear carried by at most half of the cell): its
// width is PR · w and its position the periodic (circular) centroid of the faces weighted by
// p_k².
#pragma once

#include "beadpack/analysis/velocity_field.h"

namespace bp::analysis {

struct Localization {
  double index = 0;          ///< L = (n − PR)/(n − 1), in [0, 1]
  double participation = 0;  ///< PR over the positive face rates [faces]
  double backflow = 0;       ///< Σ max(−r_k, 0) / n: backward shear clipped out of L
  int slices = 0;            ///< n
  bool band = false;         ///< PR <= n/2
  double position = 0;       ///< band centre x2 [a], in [0, L2) (only meaningful if band)
  double width = 0;          ///< band width PR · w [a]
};

Localization localization(const VelocityField& f);

/// L of the instantaneous field of one snapshot at a slice width [a] (what `shear` stores
/// with every time-series row).
double localizationIndex(const Snapshot& snap, double width = kDefaultSliceWidth);
/// The same for the current state of a running system (the `shear` and `demo` rows).
double localizationIndex(const System& sys, double width = kDefaultSliceWidth);

}  // namespace bp::analysis
