#include "beadpack/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bp {

// Cell-list construction of the half Verlet list, valid in thin cells.
// Bins: nb_α = max(1, floor(L_α / cutoff)) per axis (bin width w_α >= cutoff). For bead i
// and each image row k2 ∈ {-1, 0, 1} along 2, j's image k = (k1, k2, k3) sits at
// r_j + k1 L1 e1 + k2 (Δ e1 + L2 e2) + k3 L3 e3; it can be within the cut-off only if it lies
// in the box of half-width r_c around r_i. Along 2 the box is shifted by -k2 L2 and clipped
// to the cell (k2 is explicit); along 1 it is shifted by -k2 Δ, and along 1 and 3 the box is
// scanned in unwrapped bin indices u: bin u mod nb_α holds image k_α = floor(u / nb_α) of
// its beads. Every (j, k) is then visited at most once, and a pair is listed with every image
// within the cut-off: one (the nearest) when every edge exceeds 2 r_c, up to two per axis in a
// thinner cell (a cell that flows under stress control can change shape a long way, §II B 3).
// Edges must exceed r_c, so that no bead meets its own image and |k1| <= 2, |k2|, |k3| <= 1.
// Each interaction (i, j, k) ≡ (j, i, -k) is kept once: under the smaller row when k2 = 0,
// under the larger row when it crosses the x2 boundary (k2 ≠ 0). With rows sorted in x2
// slabs (System::sortBeads) and split among threads by slab, each thread then owns the pairs
// across one slab face, not the first thread both (balance). Rows are sorted by (j, image).
void NeighborList::build(const double* x, const double* y, const double* z, uint32_t n,
                         const PeriodicCell& cell, double cutoff) {
  if (!fits(cell, cutoff)) {
    const double minL = std::min({cell.L[0], cell.L[1], cell.L[2]});
    throw std::invalid_argument("cell edge " + std::to_string(minL) +
                                " is too small for the neighbour cut-off " + std::to_string(cutoff) +
                                " (needs > cut-off)");
  }
  if (std::abs(cell.offset) > 0.5 * cell.L[0] * (1 + 1e-12))
    throw std::invalid_argument("Lees-Edwards offset must be reduced to [-L1/2, L1/2] before a list build");
  n_ = n;
  start.assign(n + 1, 0);
  neighbor.clear();
  image.clear();
  const double rc = cutoff, rc2 = cutoff * cutoff;

  int nb[3];
  for (int a = 0; a < 3; ++a) nb[a] = std::max(1, int(std::floor(cell.L[a] / cutoff)));
  thinCell_ = nb[0] < 3 || nb[1] < 3 || nb[2] < 3;
  const double w[3] = {cell.L[0] / nb[0], cell.L[1] / nb[1], cell.L[2] / nb[2]};
  auto binOf = [&](double c, int a) {
    int b = int(std::floor(c / w[a]));
    b %= nb[a];
    if (b < 0) b += nb[a];
    return b;
  };
  auto floorDiv = [](int u, int m) { return u >= 0 ? u / m : -((-u + m - 1) / m); };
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
    for (int k2 = -1; k2 <= 1; ++k2) {
      // Rows along 2 (no wrap: the image row is k2), columns along 1 and 3 (unwrapped).
      const double py = y[i] - k2 * cell.L[1], px = x[i] - k2 * cell.offset;
      const int r0 = std::max(0, int(std::floor((py - rc) / w[1])));
      const int r1 = std::min(nb[1] - 1, int(std::floor((py + rc) / w[1])));
      if (r0 > r1) continue;
      const int u0 = int(std::floor((px - rc) / w[0])), u1 = int(std::floor((px + rc) / w[0]));
      const int v0 = int(std::floor((z[i] - rc) / w[2])), v1 = int(std::floor((z[i] + rc) / w[2]));
      for (int row = r0; row <= r1; ++row)
        for (int v = v0; v <= v1; ++v) {
          const int k3 = floorDiv(v, nb[2]), c3 = v - k3 * nb[2];
          for (int u = u0; u <= u1; ++u) {
            const int k1 = floorDiv(u, nb[0]), c1 = u - k1 * nb[0];
            const uint32_t b = flat(c1, row, c3);
            for (uint32_t p = binStart_[b]; p < binStart_[b + 1]; ++p) {
              const uint32_t j = binBeads_[p];
              if (!(k2 != 0 ? j < i : j > i)) continue;
              // The separation to image k, in the order of operations of minimumImage.
              Vec3 dr{x[j] - x[i], y[j] - y[i], z[j] - z[i]};
              dr[1] += k2 * cell.L[1];
              dr[0] += k2 * cell.offset;
              dr[0] += k1 * cell.L[0];
              dr[2] += k3 * cell.L[2];
              if (dot(dr, dr) < rc2) {
                neighbor.push_back(j);
                image.push_back(Image{{k1, k2, k3}}.code());
              }
            }
          }
        }
    }
    // Keep each row sorted by (j, image): better locality, and independent of the bin scan.
    const uint32_t s0 = start[i];
    const uint32_t len = uint32_t(neighbor.size()) - s0;
    if (len > 1) {
      // Insertion sort; rows are short.
      for (uint32_t a = s0 + 1; a < s0 + len; ++a) {
        const uint32_t j = neighbor[a];
        const uint8_t im = image[a];
        uint32_t b = a;
        while (b > s0 && (neighbor[b - 1] > j || (neighbor[b - 1] == j && image[b - 1] > im))) {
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
