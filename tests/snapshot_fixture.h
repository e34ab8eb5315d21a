// Shared test fixtures: small lattice-based Snapshots (the render tests' sheared fcc, the
// LAMMPS tests' shaken, overlapping fcc, a configuration at rest) and the procedure tests'
// material.
#pragma once

#include <cstdint>

#include "beadpack/measure.h"
#include "beadpack/reference/paper.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"

namespace bp::fixture {

/// A configuration as a snapshot at rest (velocities zero).
inline Snapshot snapshotOf(const Configuration& c) {
  Snapshot s;
  s.cell = c.cell;
  s.positions = c.positions;
  s.velocities.assign(c.positions.size(), Vec3{0, 0, 0});
  return s;
}

/// The procedure tests' material: the paper's softer stiffness level κ2 and ζ = 0.98.
inline SystemDef kappa2Def() {
  SystemDef d;
  d.material.stiffnessNumber = reference::kKappa2;
  d.material.viscousDamping = 0.98;
  return d;
}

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

/// A dense disordered configuration: an fcc lattice of 4 m³ beads at nearest-neighbour
/// distance `spacing` (< 1: squeezed into overlap), shaken by a Gaussian of σ = 0.01 per axis,
/// in a cell with Lees-Edwards offset offsetFraction · L1; if velocitySigma > 0, Gaussian
/// velocities of that σ (drawn after each bead's shake).
inline Snapshot shakenFcc(int m, double spacing, uint64_t seed, double offsetFraction, double velocitySigma) {
  Configuration c = fccLattice(m, spacing);
  Rng rng(seed);
  Snapshot s;
  s.cell = c.cell;
  s.cell.offset = offsetFraction * c.cell.L[0];
  for (Vec3 r : c.positions) {
    for (int a = 0; a < 3; ++a) r[a] += 0.01 * rng.normal();
    s.cell.wrap(r);
    s.positions.push_back(r);
    if (velocitySigma > 0)
      s.velocities.push_back({velocitySigma * rng.normal(), velocitySigma * rng.normal(), velocitySigma * rng.normal()});
  }
  return s;
}

}  // namespace bp::fixture
