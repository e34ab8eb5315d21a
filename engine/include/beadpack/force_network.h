// The force network of a snapshot and the per-bead fields drawn from it: what the renderer
// (render/views.h) and the exporters (io/export.h) both show, computed in one place.
#pragma once

#include <utility>
#include <vector>

#include "beadpack/cell.h"
#include "beadpack/contact.h"
#include "beadpack/measure.h"

namespace bp {

/// A snapshot's contacts with the per-bead summaries every view of the network uses.
struct ForceNetwork {
  std::vector<Contact> contacts;  ///< snapshotContacts(snapshot, law)
  std::vector<int> count;         ///< per bead: contacts with F_N > threshold
  std::vector<float> beadForce;   ///< per bead: mean F_N over those contacts / ⟨F_N⟩ (0 if none)
  double meanForce = 0;           ///< ⟨F_N⟩ over contacts with F_N > 0 (as normalisedForces) [P a²]
  double threshold = 0;           ///< the count's force threshold [P a²]
};

/// Contacts of `snap` (snapshotContacts) and their summaries. `threshold`: a contact counts
/// for a bead when F_N > threshold; kForceCarryingThreshold makes mean(count) = z of the
/// time series (Sample::z), 0 counts every repulsive contact (the renderer's pictures).
ForceNetwork forceNetwork(const Snapshot& snap, const ContactLaw& law, double threshold = kForceCarryingThreshold);
/// The same summaries of given contacts among n beads (contacts may be empty).
ForceNetwork forceNetwork(std::vector<Contact> contacts, size_t n, double threshold = kForceCarryingThreshold);

/// Velocity relative to the affine flow v1 = γ̇ (x2 − L2/2) of the cell (γ̇ = Δ̇/L2).
inline Vec3 nonAffineVelocity(const PeriodicCell& cell, const Vec3& r, const Vec3& v) {
  return {v[0] - cell.shearRate() * (r[1] - 0.5 * cell.L[1]), v[1], v[2]};
}

/// Splits the segment start → start + branch (start inside the primary cell) at the cell faces,
/// each piece moved by its image shift back into the primary cell. A pair across a periodic or
/// Lees-Edwards face gives two (or, across an edge or corner, three or four) pieces; a pair
/// inside the cell gives one. Uses only the cell's wrap/shiftVector.
std::vector<std::pair<Vec3, Vec3>> splitPeriodicSegment(const PeriodicCell& cell, const Vec3& start,
                                                        const Vec3& branch);

}  // namespace bp
