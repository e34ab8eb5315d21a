// Verlet neighbour list with a skin, built from cell lists (binning), correct across the
// Lees-Edwards boundary. Half list in CSR form: each pair once, under its smaller row — or
// its larger row when the pair crosses the x2 boundary (balances threads' slabs).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "beadpack/cell.h"

namespace bp {

class NeighborList {
 public:
  /// Pairs (i, j, image k) within `cutoff` (centre distance), positions given in real
  /// coordinates inside the primary cell, from bins of width >= cutoff. When every edge
  /// exceeds 2 cutoff each pair has one image, the nearest; in a thinner cell a pair is
  /// listed once per image within the cut-off. Requires min(L) > cutoff and |Δ| <= L1/2 (see
  /// PeriodicCell::withCanonicalOffset); throws std::invalid_argument otherwise.
  void build(const double* x, const double* y, const double* z, uint32_t n, const PeriodicCell& cell,
             double cutoff);
  /// build()'s condition on the cell: every edge longer than the cut-off.
  static bool fits(const PeriodicCell& cell, double cutoff) {
    return std::min({cell.L[0], cell.L[1], cell.L[2]}) > cutoff;
  }

  uint32_t size() const { return n_; }
  uint64_t pairCount() const { return neighbor.size(); }
  /// true if the last build had fewer than 3 bins along some axis (a thin cell: a pair may
  /// then be listed with several images).
  bool thinCell() const { return thinCell_; }
  /// Heap bytes held (list and bin scratch).
  size_t memoryBytes() const {
    return start.capacity() * 4 + neighbor.capacity() * 4 + image.capacity() +
           (binStart_.capacity() + binBeads_.capacity()) * 4;
  }

  std::vector<uint32_t> start;     ///< CSR row offsets, size N + 1
  std::vector<uint32_t> neighbor;  ///< j of each pair (row i)
  std::vector<uint8_t> image;      ///< Image::code() of j's image nearest to i

 private:
  uint32_t n_ = 0;
  bool thinCell_ = false;
  std::vector<uint32_t> binStart_, binBeads_;  // scratch for the cell list
};

}  // namespace bp
