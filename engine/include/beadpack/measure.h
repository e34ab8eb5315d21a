// Measurements of the paper (§III-IV, Appendix B, C): per-state samples, snapshots,
// contact networks, fabric, force distributions and order parameters. (The velocity field
// and shear localization are in the analysis layer: beadpack/analysis/velocity_field.h.)
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "beadpack/cell.h"
#include "beadpack/contact.h"
#include "beadpack/system.h"
#include "beadpack/types.h"

namespace bp {

/// One row of the time series (paper §III–IV, Appendix B), measured at the current state of a System.
struct Sample {
  uint64_t step = 0;      ///< time-step count
  double time = 0;        ///< t [√(m/(aP))]
  double strain = 0;      ///< accumulated shear strain γ
  SymTensor stress;       ///< σ of Eq. 5 [P]
  double mu = 0;          ///< -σ12/σ22 (positive for the imposed sense)
  double phi = 0;         ///< packing fraction Φ = Nπa³/(6Ω)
  double z = 0;           ///< coordination 2 N_c / N over force-carrying contacts (F_N > 1e-4)
  double zBackbone = 0;   ///< z* = z / (1 - p0)
  std::array<double, 13> pn{};  ///< p_n: fraction of beads with n force-carrying contacts (n ≥ 12 in the last)
  double fluctEnergy = 0; ///< δe_c = (1/2N) Σ m ṽ² (Eq. 9) [P a³], ṽ relative to the affine flow
  double kineticEnergy = 0;  ///< Σ ½ m ṽ² [P a³]
  SymTensor fabric;       ///< F = ⟨n ⊗ n⟩ over force-carrying contacts (Appendix B)
  Vec3 L{};               ///< cell edges [a]
  double offset = 0;      ///< Lees-Edwards offset Δ [a]
  double shearRate = 0;   ///< γ̇ = Δ̇/L2 at this instant
  double maxNetForce = 0; ///< max_i |F_i| [P a²]
  uint64_t contacts = 0;  ///< force-carrying contacts N_c
  /// Shear localization index of the instantaneous velocity field (docs/bands.md), filled
  /// by the analysis layer (beadpack_analysis) where a run is sheared; NaN if not measured.
  double localization = std::numeric_limits<double>::quiet_NaN();
};

/// The stress ratio μ = −σ12/σ22 of Eq. 5's stress (positive for the imposed sense of shear;
/// 0 when σ22 = 0, a gas): the one definition of Sample::mu and of every μ shown live.
inline double stressRatio(const SymTensor& stress) { return stress.yy != 0 ? -stress.xy / stress.yy : 0.0; }

/// Evaluates the System at its current state (forces recomputed there) and measures.
Sample measure(System& sys);

/// A stored configuration: enough to recompute contacts, forces, profiles, order.
struct Snapshot {
  uint64_t step = 0;
  double time = 0, strain = 0;
  PeriodicCell cell;               ///< edges, rates, offset and its rate
  std::vector<Vec3> positions;     ///< by bead id, wrapped into the cell [a]
  std::vector<Vec3> velocities;    ///< by bead id, real (including affine flow)
};
Snapshot takeSnapshot(const System& sys);

/// Contacts of a snapshot (nearest image, h > 0), forces from the contact law with the
/// stored velocities; i < j are bead ids.
std::vector<Contact> snapshotContacts(const Snapshot& snap, const ContactLaw& law);

/// Net contact force on each of n beads (by id): Σ F_N r/|r| on j, its opposite on i, in
/// the contacts' order.
std::vector<Vec3> contactNetForces(const std::vector<Contact>& contacts, size_t n);
/// contactNetForces of snapshotContacts(snap, law).
std::vector<Vec3> snapshotForces(const Snapshot& snap, const ContactLaw& law);

/// A time-series row measured on a snapshot, with the definitions of `measure` (a System's
/// row): contacts by snapshotContacts; the stress of Eq. 5, Σ F_N r n⊗n / Ω, plus the kinetic
/// part Σ m ṽ⊗ṽ / Ω (ṽ relative to the affine flow γ̇ (x2 − L2/2) e1 (nonAffineVelocity) and
/// the mean); μ, Φ, z, z*, p_n, fabric, δe_c; maxNetForce from the contacts. step, time and
/// strain are copied from the snapshot. `contactVelocities` (by id, when not empty) are the
/// velocities the contact (damping) forces are evaluated with instead of the snapshot's: for
/// a LAMMPS velocity-Verlet dump, the half-step velocities its force evaluation used
/// (io::halfStepVelocities; docs/lammps.md); the kinetic part always uses the snapshot's.
/// Used by `import-lammps`; the engine's own row (`measure`) sums the same terms in its
/// step kernel, and tests/test_io_lammps.cpp checks the two agree.
Sample measureSnapshot(const Snapshot& snap, const ContactLaw& law, const std::vector<Vec3>& contactVelocities = {});

/// A contact carries force when F_N exceeds this [P a²]: procedure O's force tolerance.
/// Below it a force cannot be told from zero in an equilibrated state (a rattler resting
/// against a neighbour), which is why equilibrated packings have p1 = p2 = p3 = 0.
inline constexpr double kForceCarryingThreshold = 1e-4;

/// Connectivity from contacts: per-bead counts of force-carrying contacts → p_n, z, z*.
struct Connectivity {
  std::vector<int> count;       ///< contacts per bead
  std::array<double, 13> pn{};  ///< fractions, n = 0..12 (last bin: n ≥ 12)
  double z = 0, zBackbone = 0, rattlers = 0;
  uint64_t contacts = 0;
};
Connectivity connectivity(const std::vector<Contact>& contacts, uint32_t n,
                          double threshold = kForceCarryingThreshold);

/// Fabric tensor ⟨n⊗n⟩ over contacts with F_N > 0; `minForce`/`maxForce` (in units of the
/// mean force ⟨F_N⟩) select a sub-network (e.g. f > 1 "strong", f < 1 "weak").
SymTensor fabricTensor(const std::vector<Contact>& contacts, double minForce = 0, double maxForce = 1e300);

/// Normalised force distribution f = F_N/⟨F_N⟩ over force-carrying contacts.
std::vector<double> normalisedForces(const std::vector<Contact>& contacts);

/// Near-neighbour network C_h (paper §IV A): pairs with gap r - a <= h.
/// z(h) = 2 N(h)/N and the fabric component F12^h, for each h in `gaps`.
struct GapNetwork {
  std::vector<double> h, z, F12;
};
GapNetwork gapNetwork(const Snapshot& snap, const std::vector<double>& gaps);

/// Bond-orientational order (Steinhardt Q4, Q6) per bead over bonds shorter than rcut.
struct BondOrder {
  std::vector<double> q4, q6;
  double fccFraction = 0;   ///< beads within ±window of (Q4, Q6) = (0.191, 0.574)
  double hcpFraction = 0;   ///< beads within ±window of (0.097, 0.485)
  bool crystallised = false; ///< fcc + hcp fraction above threshold (default 0.3)
};
BondOrder bondOrder(const Snapshot& snap, double rcut = 1.4, double window = 0.05,
                    double crystalThreshold = 0.3);

}  // namespace bp
