// Shared test fixture: a jittered, slightly compressed fcc lattice sheared at γ̇ = 0.01, as a
// measurement Snapshot (the render tests' standard input).
#pragma once

#include <cstdint>

#include "beadpack/measure.h"
#include "beadpack/scene.h"

namespace bp::fixture {

/// 4 m³ beads at nearest-neighbour distance 0.99, each coordinate jittered by ±0.005; the
/// Lees-Edwards offset and strain as given, velocities the affine shear 0.01 (x2 − L2/2) plus,
/// if velocityNoise > 0, a uniform ±velocityNoise/2 on v1 (drawn after the bead's jitter).
inline Snapshot jitteredShearedFcc(int m, uint64_t seed, double offset, double strain, double velocityNoise = 0) {
  Configuration conf = fccLattice(m, 0.99);
  Rng rng(seed);
  Snapshot s;
  s.cell = conf.cell;
  s.cell.offset = offset;
  s.cell.offsetRate = 0.01 * s.cell.L[1];
  s.strain = strain;
  for (auto p : conf.positions) {
    for (int a = 0; a < 3; ++a) p[a] += 0.01 * (rng.uniform() - 0.5);
    s.cell.wrap(p);
    s.positions.push_back(p);
    double v1 = 0.01 * (p[1] - s.cell.L[1] / 2);
    if (velocityNoise > 0) v1 += velocityNoise * (rng.uniform() - 0.5);
    s.velocities.push_back({v1, 0, 0});
  }
  return s;
}

}  // namespace bp::fixture
