// The periodic simulation cell with a Lees-Edwards offset: the one place that knows
// about images. Everything else asks it for minimum images, wraps and image velocities.
#pragma once

#include <array>
#include <cmath>

#include "beadpack/types.h"

namespace bp {

/// A rectangular periodic cell [0,L1) x [0,L2) x [0,L3) that never tilts (paper §II B).
/// Periodic along 1 and 3. Along 2 the image at x2 + L2 is displaced by the Lees-Edwards
/// offset Δ along 1 and moves with velocity dΔ/dt along 1 relative to the primary cell.
/// Convention: positive Δ̇ means v1 grows with x2 (shear rate γ̇ = Δ̇/L2 > 0); the shear
/// stress σ12 (compression positive) is then negative and μ = -σ12/σ22.
///
/// The image k = (k1, k2, k3) of a point r is r + k1 L1 e1 + k2 (Δ e1 + L2 e2) + k3 L3 e3.
struct PeriodicCell {
  Vec3 L{1, 1, 1};     ///< edge lengths L1, L2, L3 [a]
  Vec3 Ldot{0, 0, 0};  ///< edge rates dL/dt [a / time unit]; images move with them
  double offset = 0;      ///< Lees-Edwards offset Δ of the image at x2 + L2, along 1 [a]
  double offsetRate = 0;  ///< dΔ/dt [a / time unit]

  /// Ω = L1 L2 L3 [a³].
  double volume() const { return L[0] * L[1] * L[2]; }
  /// Δ/L2, the shear strain carried by the current offset (wraps with Δ; see System for
  /// the accumulated strain).
  double offsetStrain() const { return offset / L[1]; }
  /// The shear rate γ̇ = Δ̇ / L2 of the affine flow v1 = γ̇ (x2 - L2/2).
  double shearRate() const { return offsetRate / L[1]; }

  /// Displacement of image k: k1 L1 e1 + k2 (Δ e1 + L2 e2) + k3 L3 e3.
  Vec3 shiftVector(const Image& im) const {
    return {im.k[0] * L[0] + im.k[1] * offset, im.k[1] * L[1], im.k[2] * L[2]};
  }
  /// Velocity of image k relative to the primary cell (d/dt of shiftVector).
  Vec3 shiftVelocity(const Image& im) const {
    return {im.k[0] * Ldot[0] + im.k[1] * offsetRate, im.k[1] * Ldot[1], im.k[2] * Ldot[2]};
  }

  /// Replaces dr = r_j - r_i by its nearest image dr + shiftVector(k) and returns k.
  /// Exact nearest image whenever |result| < min(L)/2 (the neighbour search ensures that).
  Image minimumImage(Vec3& dr) const;

  /// Brings the point r into the primary cell and returns the image applied
  /// (r ← r + shiftVector(k)); a velocity follows with shiftVelocity(k).
  Image wrap(Vec3& r) const;

  /// Scaled-coordinate versions (s = L⁻¹ r, the Parrinello-Rahman variables):
  /// the change of s (and of ds/dt) when a bead is moved to image k.
  Vec3 scaledShift(const Image& im) const {
    return {im.k[0] + im.k[1] * offset / L[0], double(im.k[1]), double(im.k[2])};
  }
  Vec3 scaledShiftRate(const Image& im) const {
    // d/dt (Δ/L1) = Δ̇/L1 - Δ L̇1/L1²
    return {im.k[1] * (offsetRate / L[0] - offset * Ldot[0] / (L[0] * L[0])), 0.0, 0.0};
  }

  /// The same cell with Δ reduced to [-L1/2, L1/2] (Δ and Δ ± L1 give the same images).
  PeriodicCell withCanonicalOffset() const {
    PeriodicCell c = *this;
    c.offset -= L[0] * std::round(offset / L[0]);
    return c;
  }

  /// Table of shiftVector / shiftVelocity for the image codes (see Image::code()).
  void shiftTables(ImageTable& shift, ImageTable& velocity) const;
};

}  // namespace bp
