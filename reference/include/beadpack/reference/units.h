// beadpack's reduced units (Peyneau & Roux 2008: lengths in bead diameters a, masses
// in bead masses m, stresses in the controlled pressure P) and the packing fraction of a cell.
#pragma once

#include <numbers>

namespace bp::units {

inline constexpr double kDiameter = 1.0;  ///< a: the bead diameter
inline constexpr double kMass = 1.0;      ///< m: the bead mass
inline constexpr double kPressure = 1.0;  ///< P: the controlled normal stress σ22 (procedures D, S)
/// Mass density ρ with m = ρ π a³ / 6 = 1: ρ = 6/π (LAMMPS `density` column, docs/interop.md).
inline constexpr double kDensity = 6.0 / std::numbers::pi;

/// Packing fraction Φ = N π a³ / (6 Ω) of N beads of diameter a in a cell of volume Ω.
/// The one definition: System::packingFraction, the measurement of a snapshot and the
/// LAMMPS importer call it.
inline double packingFraction(double n, double volume) {
  return n * std::numbers::pi * kDiameter * kDiameter * kDiameter / (6.0 * volume);
}

}  // namespace bp::units
