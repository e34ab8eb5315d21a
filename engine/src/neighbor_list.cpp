#include "beadpack/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bp {

// Cell-list construction of the half Verlet list.
// Bins: nb_α = floor(L_α / cutoff) per axis (bin width w_α >= cutoff). For bead i in bin
// (b1, b2, b3) the candidates lie in rows b2-1..b2+1. A row reached across the x2 boundary
// belongs to the image displaced by ±Δ along 1, so the three columns scanned there are
// centred on the bin of x1_i ∓ Δ instead of b1: [x - w, x + w] is always covered.
// Each pair is kept once, with the image code given by the nearest image: under its smaller
// row, except a pair that crosses the x2 boundary (image k2 ≠ 0), kept under its larger row.
// With rows sorted in x2 slabs (System::sortBeads) and split among threads by slab, each
// thread then owns the pairs across one slab face, not the first thread both (balance).
void NeighborList::build(const double* x, const double* y, const double* z, uint32_t n,
                         const PeriodicCell& cell, double cutoff) {
  const double minL = std::min({cell.L[0], cell.L[1], cell.L[2]});
  if (!(minL > 2.0 * cutoff)) {
    throw std::invalid_argument("cell edge " + std::to_string(minL) +
                                " is too small for the neighbour cut-off " + std::to_string(cutoff) +
                                " (needs > 2 × cut-off)");
  }
  if (std::abs(cell.offset) > 0.5 * cell.L[0] * (1 + 1e-12))
    throw std::invalid_argument("Lees-Edwards offset must be reduced to [-L1/2, L1/2] before a list build");
  n_ = n;
  start.assign(n + 1, 0);
  neighbor.clear();
  image.clear();
  const double rc2 = cutoff * cutoff;

  auto tryPair = [&](uint32_t i, uint32_t j) {
    Vec3 dr{x[j] - x[i], y[j] - y[i], z[j] - z[i]};
    Image im = cell.minimumImage(dr);
    if (dot(dr, dr) < rc2) {
      neighbor.push_back(j);
      image.push_back(im.code());
    }
  };

  int nb[3];
  for (int a = 0; a < 3; ++a) nb[a] = int(std::floor(cell.L[a] / cutoff));
  usedBins_ = nb[0] >= 3 && nb[1] >= 3 && nb[2] >= 3;
  if (!usedBins_) {
    for (uint32_t i = 0; i < n; ++i) {
      start[i] = uint32_t(neighbor.size());
      for (uint32_t j = 0; j < n; ++j) {
        if (j == i) continue;
        Vec3 dr{x[j] - x[i], y[j] - y[i], z[j] - z[i]};
        const Image im = cell.minimumImage(dr);
        if ((im.k[1] != 0 ? j < i : j > i) && dot(dr, dr) < rc2) {
          neighbor.push_back(j);
          image.push_back(im.code());
        }
      }
    }
    start[n] = uint32_t(neighbor.size());
    return;
  }

  const double w[3] = {cell.L[0] / nb[0], cell.L[1] / nb[1], cell.L[2] / nb[2]};
  auto binOf = [&](double c, int a) {
    int b = int(std::floor(c / w[a]));
    b %= nb[a];
    if (b < 0) b += nb[a];
    return b;
  };
  const uint32_t nbins = uint32_t(nb[0]) * nb[1] * nb[2];
  auto flat = [&](int b0, int b1, int b2) { return (uint32_t(b1) * nb[2] + b2) * nb[0] + b0; };

  // Counting sort of beads into bins.
  binStart_.assign(nbins + 1, 0);
  std::vector<uint32_t> beadBin(n);
  for (uint32_t i = 0; i < n; ++i) {
    beadBin[i] = flat(binOf(x[i], 0), binOf(y[i], 1), binOf(z[i], 2));
    ++binStart_[beadBin[i] + 1];
  }
  for (uint32_t b = 0; b < nbins; ++b) binStart_[b + 1] += binStart_[b];
  binBeads_.resize(n);
  {
    std::vector<uint32_t> fill(binStart_.begin(), binStart_.end() - 1);
    for (uint32_t i = 0; i < n; ++i) binBeads_[fill[beadBin[i]]++] = i;
  }

  neighbor.reserve(size_t(n) * 8);
  image.reserve(size_t(n) * 8);
  for (uint32_t i = 0; i < n; ++i) {
    start[i] = uint32_t(neighbor.size());
    const int b1 = binOf(y[i], 1), b2 = binOf(z[i], 2);
    for (int d1 = -1; d1 <= 1; ++d1) {
      int r1 = b1 + d1;
      double x1 = x[i];
      const bool across = r1 < 0 || r1 >= nb[1];  // the pair crosses the x2 boundary (k2 ≠ 0)
      if (r1 < 0) { r1 += nb[1]; x1 += cell.offset; }       // row below: image at -L2 shifted by -Δ
      else if (r1 >= nb[1]) { r1 -= nb[1]; x1 -= cell.offset; }  // row above: image shifted by +Δ
      const int c0 = binOf(x1, 0);
      for (int d0 = -1; d0 <= 1; ++d0) {
        const int r0 = ((c0 + d0) % nb[0] + nb[0]) % nb[0];
        for (int d2 = -1; d2 <= 1; ++d2) {
          const int r2 = ((b2 + d2) % nb[2] + nb[2]) % nb[2];
          const uint32_t b = flat(r0, r1, r2);
          for (uint32_t p = binStart_[b]; p < binStart_[b + 1]; ++p) {
            const uint32_t j = binBeads_[p];
            if (across ? j < i : j > i) tryPair(i, j);
          }
        }
      }
    }
    // Keep each row sorted by j: better locality, and order-independent of the bin scan.
    const uint32_t s0 = start[i];
    const uint32_t len = uint32_t(neighbor.size()) - s0;
    if (len > 1) {
      // Insertion sort of (j, image) by j; rows are short.
      for (uint32_t a = s0 + 1; a < s0 + len; ++a) {
        uint32_t j = neighbor[a];
        uint8_t im = image[a];
        uint32_t b = a;
        while (b > s0 && neighbor[b - 1] > j) {
          neighbor[b] = neighbor[b - 1];
          image[b] = image[b - 1];
          --b;
        }
        neighbor[b] = j;
        image[b] = im;
      }
    }
  }
  start[n] = uint32_t(neighbor.size());
}

}  // namespace bp
