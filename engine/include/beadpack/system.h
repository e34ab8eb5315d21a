// The DEM system: N equal frictionless spheres in a Parrinello-Rahman / Lees-Edwards cell,
// integrated with the third-order Gear predictor-corrector (paper Appendix A).
//
// Usage: System sys(def, cell, positions); sys.setControl(ctrl); sys.step(1000);
//        sys.observables().stress ...
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "beadpack/cell.h"
#include "beadpack/contact.h"
#include "beadpack/gear.h"
#include "beadpack/neighbor_list.h"
#include "beadpack/types.h"

namespace bp {

namespace kernel {
struct ContactArgs;
struct ContactOut;
struct GearArgs;
struct KinematicOut;
struct CorrectorOut;
}  // namespace kernel

/// How the shear degree of freedom is driven (paper Table I).
enum class ShearControl {
  None,    ///< γ̇ = 0 (procedure O)
  Rate,    ///< constant γ̇: Δ̇ = γ̇ L2 (procedure D)
  Stress,  ///< -σ12 = τ imposed through Eq. A6 (procedure S)
};

/// Which strains and stresses are imposed (paper Table I / Table X).
struct ControlDef {
  std::array<bool, 3> stressControlled{false, false, false};  ///< edge α obeys Eq. A5
  Vec3 targetStress{1, 1, 1};  ///< Σ_α imposed on controlled edges [P]; typical 1
  ShearControl shear = ShearControl::None;  ///< shear drive
  double shearRate = 0;    ///< γ̇ for ShearControl::Rate [time unit⁻¹]; equals I in reduced units
  double shearStress = 0;  ///< τ for ShearControl::Stress: target value of -σ12 [P]
};

/// Numerical and material parameters of a system.
struct SystemDef {
  MaterialDef material;           ///< contact law (κ, ζ, damping form)
  double timeStepFactor = 0.05;   ///< δ of Eq. 4: Δt = δ √(m / K_N(F_ref)); 0.05 typical
  double referenceForce = 0;      ///< F_ref [P a²] for Δt; 0: the largest imposed stress × a² (1)
  double fixedTimeStep = 0;       ///< if > 0, Δt itself (overrides δ and F_ref; benchmarks)
  double cellMassFactor = 1.0;    ///< M = factor · N m (paper: 1; 1e-3 checked equivalent)
  double skin = 0.2;              ///< Verlet skin [a]; list cut-off a + skin
  int threads = 1;                ///< OpenMP threads; results bit-identical for a given count
  int sortEvery = 20;             ///< spatially sort beads every this many list rebuilds (0: never)
  /// Contact-kernel instruction set (beadpack/simd.h): "auto" (the best this CPU runs),
  /// "scalar" (the reference), "avx512", "avx2", "sse4". All give bit-identical results.
  std::string simd = "auto";
};

/// Quantities from the most recent force evaluation (predicted state of the last step,
/// or the current state after evaluate()).
struct Observables {
  SymTensor stress;         ///< Cauchy stress of Eq. 5, compression positive [P]
  SymTensor contactStress;  ///< contact part (1/Ω) Σ F_ij ⊗ r_ij [P]
  SymTensor kineticStress;  ///< kinetic part (1/Ω) Σ m ṽ ⊗ ṽ, ṽ relative to the affine flow [P]
  uint64_t contacts = 0;       ///< pairs with h > 0
  double maxNetForce = 0;      ///< max_i |F_i| [P a²]
  double kineticEnergy = 0;    ///< Σ_i ½ m ṽ_i² (fluctuating, mean removed) [P a³]
  double cellKineticEnergy = 0;  ///< ½ M Σ_α L̇_α² (+ ½ M Δ̇² under stress control) [P a³]
};

/// One contact (h > 0) with the force it carries; i, j are bead ids.
struct Contact {
  uint32_t i, j;   ///< bead ids (i < j not implied)
  Image image;     ///< image of j nearest to i
  Vec3 branch;     ///< r_ij from i to j's image [a]
  double distance; ///< |r_ij| [a]
  double force;    ///< F_N = F_e + F_v (> 0 repulsive) [P a²]
  double elasticForce;  ///< F_e [P a²]
};

/// Full integrator state: everything needed to continue a run bit-identically.
struct SystemState {
  uint32_t n = 0;
  std::vector<uint32_t> id;                    ///< bead id of each stored row
  std::array<std::vector<double>, 12> gear;    ///< s, Δt ṡ, Δt²/2 s̈, Δt³/6 s⃛ for axes 1..3
  std::array<gear::Scalar, 3> edges;           ///< L_α and its scaled derivatives
  gear::Scalar offset;                         ///< Δ and its scaled derivatives
  double time = 0, dt = 0, strain = 0;
  uint64_t steps = 0;
  ControlDef control;
  // Neighbour-list bookkeeping, so that a restored system rebuilds its list at the same
  // steps as the original (bit-identical continuation).
  std::array<std::vector<double>, 3> listPositions;  ///< scaled positions at the last build
  Vec3 listEdges{};          ///< L at the last build
  double listOffset = 0;     ///< Δ at the last build
  double listMaxDisp2 = 0;   ///< max squared displacement since that build
  uint64_t rebuilds = 0;     ///< list builds so far (drives the sorting schedule)
};

class System {
 public:
  /// positions: real coordinates [a] of bead id 0..N-1 (wrapped into the cell);
  /// velocities: real velocities (empty → at rest).
  System(const SystemDef& def, const PeriodicCell& cell, const std::vector<Vec3>& positions,
         const std::vector<Vec3>& velocities = {});
  /// Restores a saved state (see state()).
  System(const SystemDef& def, const SystemState& state);

  /// Choose what is imposed; re-evaluates Δt when the stress level changes.
  void setControl(const ControlDef& control);
  const ControlDef& control() const { return control_; }

  /// Advance n time steps.
  void step(uint64_t n = 1);
  /// Forces, stress and observables at the current state (no time advance).
  void evaluate();
  /// For energy minimisers (procedure Q, engine/include/beadpack/quasistatic.h): puts the beads
  /// at `positions` (real, by bead id) in a cell with `cell`'s edges and offset, all velocities
  /// and cell rates zero (so the viscous forces and the kinetic stress vanish), and evaluates:
  /// forces() and observables() are then the elastic ones. The neighbour list is rebuilt only
  /// when the Verlet criterion requires it; a rebuild wraps the beads into the cell (read
  /// positions() back to stay in the same images and avoid needless rebuilds). An offset that
  /// differs from the stored one by a multiple of L1 (the same images) is kept as stored.
  void setStaticConfiguration(const PeriodicCell& cell, const std::vector<Vec3>& positions);

  // ---- state ----
  uint32_t size() const { return n_; }
  double time() const { return time_; }
  uint64_t stepCount() const { return steps_; }
  double timeStep() const { return dt_; }
  /// Accumulated shear strain γ = ∫ Δ̇/L2 dt (monotonic under a constant positive rate).
  double shearStrain() const { return strain_; }
  /// Current (corrected) cell: edges, rates, Lees-Edwards offset.
  PeriodicCell cell() const;
  /// Cell mass M of Eqs. A5, A6.
  double cellMass() const { return cellMass_; }
  /// Packing fraction Φ = N π a³ / (6 Ω).
  double packingFraction() const;
  const SystemDef& def() const { return def_; }
  /// The contact-kernel path in use (SystemDef::simd resolved: never "auto").
  const std::string& simdPath() const { return simdPath_; }
  const ContactLaw& contactLaw() const { return law_; }
  const Observables& observables() const { return obs_; }
  /// Number of list rebuilds so far.
  uint64_t rebuilds() const { return rebuilds_; }
  /// Pairs in the half Verlet list (within a + skin at the last build).
  uint64_t listPairs() const { return list_.pairCount(); }
  /// Heap bytes held by the system's arrays (state, buffers, neighbour list and bins).
  size_t memoryBytes() const;

  /// Real positions wrapped into the primary cell, indexed by bead id.
  std::vector<Vec3> positions() const;
  /// Real velocities (including affine parts), indexed by bead id.
  std::vector<Vec3> velocities() const;
  /// Net force on each bead from the last evaluation, indexed by bead id.
  std::vector<Vec3> forces() const;
  /// The same into `out` (resized to N): no allocation when called in a loop.
  void forces(std::vector<Vec3>& out) const;
  /// All contacts (h > 0) at the current state, forces evaluated there.
  std::vector<Contact> contacts() const;

  /// A copy of the full integrator state (for checkpoints).
  SystemState state() const;
  /// 64-bit FNV-1a hash of the integrator state (determinism tests).
  uint64_t stateHash() const;

  /// Wall-clock seconds spent in the phases of step(): forces, integration, neighbour list.
  struct PhaseTimes { double forces = 0, integrate = 0, neighbor = 0; };
  const PhaseTimes& phaseTimes() const { return phase_; }
  void resetPhaseTimes() { phase_ = {}; }

 private:
  // Per-thread partial sums of one step (padded to a cache line: no false sharing).
  struct alignas(64) KinematicSums { double u[3] = {0, 0, 0}; double uu[6] = {0, 0, 0, 0, 0, 0}; };
  struct alignas(64) ContactSums { double s[6] = {0, 0, 0, 0, 0, 0}; uint64_t contacts = 0; };
  struct alignas(64) CorrectorMax { double force2 = 0, disp2 = 0; };
  // A padded (x, y, z, 0) record: a position or velocity at the evaluation point (what the
  // contact kernel reads for j, one 32-byte load), or a force.
  struct alignas(32) Force4 { double x, y, z, pad; };
  using Point4 = Force4;

  void init(const PeriodicCell& cell);
  void updateTimeStep();
  void setTimeStep(double dt);
  PeriodicCell predictedCell() const;
  // The per-thread pieces of a step; [b, e) is the thread's bead range.
  template <bool Predict>
  void kinematicsRange(const PeriodicCell& c, uint32_t b, uint32_t e, KinematicSums& acc);
  void forceRows(const ImageTable& S, const ImageTable& V, int part, ContactSums& acc);
  void forceRowsSimd(int part, ContactSums& acc);
  kernel::GearArgs gearArgs(const PeriodicCell& c, uint32_t b, uint32_t e);
  template <bool Correct>
  void reduceRange(const PeriodicCell& c, uint32_t b, uint32_t e, CorrectorMax& acc);
  template <bool Integrate>
  void beadPasses(const PeriodicCell& c, std::chrono::steady_clock::time_point* marks);
  void finishObservables(const PeriodicCell& c, const std::vector<KinematicSums>& kin,
                         const std::vector<ContactSums>& con);
  void rebuild();
  void buildList();  // list from sb_, Lbuild_, offsetBuild_
  void sortBeads();
  bool listNeedsRebuild() const;
  void partitionRows();

  SystemDef def_;
  ContactLaw law_;
  std::string simdPath_ = "scalar";
  void (*contactFn_)(const kernel::ContactArgs&, kernel::ContactOut&) = nullptr;  ///< nullptr: scalar
  void (*predictFn_)(const kernel::GearArgs&, bool, kernel::KinematicOut&) = nullptr;  ///< nullptr: scalar
  void (*correctFn_)(const kernel::GearArgs&, bool, kernel::CorrectorOut&) = nullptr;  ///< nullptr: scalar
  alignas(64) double shift4_[kImageCodes][4] = {};     ///< padded image shifts for contactFn_
  alignas(64) double velocity4_[kImageCodes][4] = {};  ///< padded image velocities for contactFn_
  ControlDef control_;
  uint32_t n_ = 0;
  int threads_ = 1;
  double cellMass_ = 1;
  double dt_ = 0, time_ = 0, strain_ = 0;
  uint64_t steps_ = 0, rebuilds_ = 0;

  // Structure of arrays, one entry per stored row (rows are permuted by spatial sorting;
  // id_[row] is the bead id).
  std::vector<uint32_t> id_;
  std::array<std::vector<double>, 3> s_, s1_, s2_, s3_;  ///< Gear values of scaled positions
  std::vector<Point4> pos4_, vel4_;         ///< real positions, velocities at the evaluation point
  std::vector<std::vector<Force4>> fbuf_;   ///< per-thread force buffers (kept zero between steps)
  std::vector<Force4> force_;               ///< net contact forces [P a²] (sum of the buffers)
  std::vector<double*> fbufPtr_;            ///< fbuf_[u].data(), for the dispatched Gear pass
  std::array<std::vector<double>, 3> sb_;   ///< scaled positions at the last list build
  std::array<std::vector<double>, 3> xs_;   ///< scratch: real positions for the list build
  std::vector<KinematicSums> kinSums_;
  std::vector<ContactSums> conSums_;
  std::vector<CorrectorMax> corMax_;
  std::vector<uint32_t> rowBegin_;  ///< force-loop row partition per thread (size threads+1)

  std::array<gear::Scalar, 3> edge_;  ///< L_α
  gear::Scalar offset_;               ///< Lees-Edwards Δ
  Vec3 Lbuild_{};                     ///< edges at the last list build
  double offsetBuild_ = 0;            ///< Δ at the last list build
  double maxDisp2_ = 0;               ///< max squared displacement since the build (last step)

  NeighborList list_;
  Observables obs_;
  PhaseTimes phase_;
};

}  // namespace bp
