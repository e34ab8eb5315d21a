// LAMMPS scale-out: data files out, custom dumps back in (docs/lammps.md).
//
// Geometry. beadpack's cell is rectangular with a Lees-Edwards offset Δ of the image at
// x2 + L2; LAMMPS's triclinic box has edge vectors a = (lx, 0, 0), b = (xy, ly, 0),
// c = (xz, yz, lz). The two describe the same lattice of images when lx = L1, ly = L2,
// lz = L3, xy = Δ, xz = yz = 0 (Δ taken in [-L1/2, L1/2], LAMMPS's tilt limit). Positions
// need no transformation: a point of the rectangular cell is a valid LAMMPS coordinate
// (read_data remaps it into the parallelepiped), and a point of the parallelepiped is
// brought back into the rectangle by PeriodicCell::wrap.
//
// Units: LAMMPS `units lj` with beadpack's reduced units (a = m = P = 1): diameter 1,
// density 6/π (so m = 1), forces in P a², stresses in P, times in √(m/(aP)).
//
// Contact law (pair_style granular, LAMMPS 2021/2022). With d = 1, R_eff = 1/4 and
// m_eff = 1/2:
//   hertz k_n:   F_ne = k_n √(R_eff δ) δ = (k_n/2) δ^{3/2}  ⇒  k_n = 2Ẽ/3 (Eq. 1 exactly);
//   damping tsuji α: F_damp = α √(m_eff k_n √(R_eff δ)) δ̇ = α √(Ẽ/6) δ^{1/4} δ̇, the same
//   form as Eq. 3, F_v = ζ √(2 m c Ẽ) h^{1/4} ḣ, when α = ζ √(12 c): α = 2ζ (secant,
//   c = 1/3) or ζ√6 (tangent). LAMMPS takes α through a restitution coefficient e with
//   α(e) = 1.2728 − 4.2783e + 11.087e² − 22.348e³ + 27.467e⁴ − 18.022e⁵ + 4.8218e⁶,
//   which spans only α ∈ [0, 1.2728] for e ∈ [0, 1]; α = 1.96 (ζ = 0.98) needs the root
//   e ≈ −0.116 of that polynomial, which LAMMPS accepts (it does not check the range).
//   tsujiCoefficient() finds it; the deck states it is not a physical restitution.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "beadpack/contact.h"
#include "beadpack/measure.h"

namespace bp::io {

/// A LAMMPS file that cannot be used (missing, foreign, truncated, non-numeric, missing
/// columns, inconsistent atom counts). what() is one line naming the file and the problem.
struct LammpsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A real with 17 significant digits ("%.17g"): what LAMMPS reads back exactly.
std::string exactNumber(double v);

/// Tsuji's α(e) polynomial as LAMMPS evaluates it (pair_granular.cpp).
double tsujiAlpha(double e);
/// The e with tsujiAlpha(e) = alpha on the decreasing branch e <= 1 (bisection, then Newton;
/// |tsujiAlpha(e) − alpha| ≲ 1e-15 alpha). alpha in [0, ~10].
double tsujiCoefficient(double alpha);

/// pair_style granular coefficients equivalent to a beadpack material (see above).
struct GranularCoefficients {
  double kn = 0;     ///< hertz k_n = 2Ẽ/3 [P a^-2 in lj units]
  double alpha = 0;  ///< Tsuji damping prefactor α = ζ √(12 c)
  double e = 0;      ///< the "restitution coefficient" handed to LAMMPS: tsujiAlpha(e) = α
};
GranularCoefficients granularCoefficients(const MaterialDef& material);

/// The LAMMPS data file text (atom_style sphere; `Atoms # sphere`: id type diameter density
/// x y z; `Velocities`: id vx vy vz 0 0 0) of a snapshot: ids are bead id + 1, all reals
/// written with 17 significant digits (exact round trip). The box is [0, L) with
/// xy = Δ reduced to [-L1/2, L1/2]; velocities are written when the snapshot has them.
std::string lammpsDataText(const Snapshot& snap, const std::string& title);
/// Writes lammpsDataText to path (atomically: path.tmp then rename). Throws LammpsError.
void writeLammpsData(const std::string& path, const Snapshot& snap, const std::string& title);

/// A parsed data file (the subset written above: sphere atoms, optional velocities, an
/// orthogonal or xy-tilted box). Positions by bead id (LAMMPS id − 1), exactly as written.
struct LammpsData {
  PeriodicCell cell;              ///< L = box lengths, offset = xy (box origin moved to 0)
  Vec3 origin{};                  ///< xlo, ylo, zlo
  std::vector<Vec3> positions;    ///< as written (not wrapped), relative to the file's frame
  std::vector<Vec3> velocities;   ///< empty when the file has no Velocities section
  std::vector<double> diameters, densities;
};
LammpsData readLammpsData(const std::string& path);

/// One frame of a LAMMPS custom dump (`ITEM: TIMESTEP`, optional `ITEM: TIME`,
/// `ITEM: NUMBER OF ATOMS`, `ITEM: BOX BOUNDS [xy xz yz] pp pp pp`, `ITEM: ATOMS id x y z
/// vx vy vz ...`; columns found by name, extra columns ignored, x/xs/xu accepted).
struct DumpFrame {
  uint64_t step = 0;
  double time = -1;             ///< from ITEM: TIME, −1 when absent
  bool firstInFile = false;     ///< the first frame of its file: a run's setup output
  /// Written by `beadpack export --format lammps-dump` (it has the columns contacts and
  /// rattler): positions, velocities and box of one instant, not LAMMPS's after-step output.
  bool stateDump = false;
  double lo[3] = {0, 0, 0};     ///< xlo, ylo, zlo (bounds converted back from *_bound)
  double hi[3] = {0, 0, 0};
  double xy = 0, xz = 0, yz = 0;
  std::vector<Vec3> positions;  ///< by id − 1 (ids must be exactly 1..N)
  std::vector<Vec3> velocities; ///< by id − 1; empty when the dump has no vx vy vz
  std::vector<Vec3> forces;     ///< by id − 1; empty when the dump has no fx fy fz
  Vec3 length() const { return {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}; }
};

/// Every frame of a dump file. Throws LammpsError for a missing, empty, foreign or
/// truncated file, non-numeric fields, missing id/x/y/z columns, duplicate or out-of-range
/// ids, a tilt in xz or yz (not a Lees-Edwards cell), or `expectN` (> 0) ≠ frame atoms.
/// Box bounds and tilts are parsed and combined in long double, so that the bounds written by
/// writeLammpsDumpFrame (io/export.h) give back the box edges bit-exactly.
std::vector<DumpFrame> readLammpsDump(const std::string& path, uint32_t expectN = 0);

/// The unwrapped (accumulated) xy tilt of successive frames: LAMMPS flips the tilt by
/// ±lx when it passes ±lx/2 (fix deform flip yes); a jump between frames is reduced by the
/// nearest multiple of lx, so the increment per frame must stay below lx/2 (dump at least
/// once per unit strain). The first value is the first frame's xy.
std::vector<double> unwrapTilt(const std::vector<DumpFrame>& frames);

/// A beadpack snapshot of a frame: cell L = box lengths, offset = xy, offsetRate given
/// (γ̇ L2), positions relative to (xlo, ylo, zlo) wrapped into the rectangular cell,
/// velocities as dumped plus the Lees-Edwards image velocity of the wrap.
Snapshot frameToSnapshot(const DumpFrame& frame, double offsetRate);

/// The velocities a velocity-Verlet integrator (LAMMPS fix nve/sphere, nph/sphere) used to
/// evaluate the forces dumped with a frame: v(t − Δt/2) = v(t) − (Δt/2) f(t)/m (m = 1), in
/// the snapshot's frame (same wrap and Lees-Edwards image velocity as frameToSnapshot).
/// Empty when the frame has no forces or no velocities. (The measurement of an imported
/// snapshot is the engine's bp::measureSnapshot, beadpack/measure.h, given these as the
/// contact velocities.)
std::vector<Vec3> halfStepVelocities(const DumpFrame& frame, double offsetRate, double dt);


}  // namespace bp::io
