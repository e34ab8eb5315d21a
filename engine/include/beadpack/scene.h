// Scene builders shared by tests, benchmarks, the CLI and the GUI: random gases, lattices.
#pragma once

#include <cstdint>
#include <vector>

#include "beadpack/cell.h"
#include "beadpack/types.h"

namespace bp {

/// Initial configuration: a cell and bead positions (real coordinates, inside the cell).
struct Configuration {
  PeriodicCell cell;
  std::vector<Vec3> positions;
  std::vector<Vec3> velocities;  ///< empty: at rest
};

/// Portable deterministic RNG (SplitMix64 seeding of xoshiro256**): same numbers on every
/// platform and standard library, unlike std::uniform_real_distribution.
class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next();
  /// Uniform in [0, 1).
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  /// Standard normal (Box-Muller).
  double normal();

 private:
  uint64_t s_[4];
};

/// Random non-overlapping "gas" of n beads of diameter 1 in a cubic cell at packing
/// fraction phi (random sequential addition; phi ≤ 0.35 recommended). Procedure O's start.
Configuration randomGas(uint32_t n, double phi, uint64_t seed);
/// The same in a box of edges proportional to `aspect` (L1 : L2 : L3; {1,1,1}: the cube,
/// bead for bead identical to the three-argument form). Throws std::invalid_argument for a
/// non-positive or non-finite aspect, or an edge below 2 a.
Configuration randomGas(uint32_t n, double phi, uint64_t seed, const Vec3& aspect);

/// Face-centred cubic lattice of m³ unit cells (4 m³ beads), nearest-neighbour distance d.
Configuration fccLattice(int m, double d);
/// Hexagonal close packed lattice, nearest-neighbour distance d: m×m×m cells of 4 beads
/// (orthorhombic cell a × √3 a × 2√(2/3) a... in axes 1, 3, 2: layers stacked along 2).
Configuration hcpLattice(int m, double d);
/// Simple cubic lattice of m³ beads with spacing d.
Configuration simpleCubicLattice(int m, double d);

}  // namespace bp
