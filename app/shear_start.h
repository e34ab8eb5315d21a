// How procedure D starts the beads (`beadpack shear --start`, `beadpack demo`).
#pragma once

#include "beadpack/system.h"

namespace bp::app {

/// The default of `shear --start` (and of `demo`): the affine start (docs/validation.md,
/// "Starting procedure D").
inline constexpr bool kAffineStartDefault = true;

/// `shear --start affine`: the system with its beads on the affine flow v1 = γ̇ (x2 − L2/2)
/// that the Lees-Edwards images move with (as the exported LAMMPS deck starts), instead of
/// at rest (an impulsive start at the x2 faces): scaled velocities ṡ1 = v1 / L1 and the
/// offset rate Δ̇ = γ̇ L2. Call after setControl (the state keeps that Δt).
System affineStart(const SystemDef& def, const System& sys, double shearRate);

}  // namespace bp::app
