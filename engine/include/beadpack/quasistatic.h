// Procedure Q: athermal quasistatic shear (AQS) at σ22 = Σ22, the I → 0 limit of procedure D
// computed directly (Maloney & Lemaître's protocol; docs/validation.md, "Procedure Q").
//
// Each step: an affine simple-shear increment Δγ of the beads, x1 += Δγ (x2 - L2/2), and of the
// Lees-Edwards offset, Δ += Δγ L2 (cell.h's convention: γ̇ > 0, σ12 < 0, μ = -σ12/σ22 > 0); then
// the enthalpy H = U + Σ22 L1 L2 L3 is minimised over the bead positions and L2 (L1, L3 fixed as
// in procedure D, Table I), U = Σ (2/5)(Ẽ/3)√a h^{5/2} the Hertz energy of Eq. 1 (-dU/dh = F_e).
// The minimiser is FIRE (Bitzek et al., PRL 97, 170201, 2006) with the FIRE 2.0 corrections
// (Guénolé et al., Comput. Mater. Sci. 175, 109584, 2020): half-step back-off and velocity reset
// when the power P = F·v turns negative, no time-step decrease during the first N_delay
// iterations, Δt_min, semi-implicit Euler. The cell DOF L2 moves in the Parrinello-Rahman way
// (scaled coordinates s2 = x2/L2 carried along, Δ fixed) with the generalised force
// -∂H/∂L2 = (Ω/L2)(σ22 - Σ22) of Eq. A5 (σ22 elastic, compression positive) and a mass M.
// Converged when procedure O's criteria hold (every bead's net force < criteria.force P a²,
// |σ22 - Σ22| < criteria.stress Σ22); a step that does not converge within the iteration budget
// is recorded as such (QuasistaticStep::min.converged = false), never passed off as equilibrated.
//
// Forces and stress come from System::setStaticConfiguration (the engine's force kernel, Verlet
// list and threads with all velocities zero: no viscous force, no kinetic stress).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "beadpack/measure.h"
#include "beadpack/procedures.h"
#include "beadpack/system.h"

namespace bp {

/// Hertz elastic energy U = Σ_contacts (2/5) F_e h = (2/5)(Ẽ/3)√a h^{5/2} [P a³] of the System's
/// current configuration (positions only; velocities play no part).
double elasticEnergy(const System& sys);

/// The generalised force on L2 at fixed scaled positions and fixed Δ: -∂H/∂L2 = (Ω/L2)(σ22 - Σ22)
/// [P a²], σ22 from the last evaluation (the elastic stress when the velocities are zero).
double cellForce(const System& sys, double sigma22);

/// FIRE 2.0 parameters (Guénolé et al. 2020, Table 1, except the time steps: here in units of
/// t_c = √(m / K_N(Σ22 a²)), the contact time scale of Eq. 4).
struct FireDef {
  double dtInitial = 0.1;   ///< Δt at the start of each minimisation [t_c]
  double dtMax = 0.5;       ///< Δt_max [t_c] (semi-implicit Euler is stable to ~2/ω_max ≈ 0.5 t_c)
  double dtMin = 0.002;     ///< Δt_min [t_c]
  int nDelay = 20;          ///< N_delay: P > 0 iterations before Δt may grow
  double fInc = 1.1, fDec = 0.5;
  double alphaStart = 0.25, fAlpha = 0.99;
  int nNegativeMax = 2000;  ///< consecutive P ≤ 0 iterations before giving up
  /// Mass of the L2 degree of freedom in units of N m a²/L2² (with it the uniform-strain mode
  /// has about the frequency of a single bead's: neither the slowest nor the stiffest mode).
  double cellMass = 1.0;
};

/// What FIRE works on: bead positions by id, in the images the System stores them in (kept
/// in step with its neighbour-list rebuilds), and the cell (edges, offset; rates zero).
struct StaticConfiguration {
  PeriodicCell cell;
  std::vector<Vec3> positions;
};

/// The System's current configuration made static (velocities zero) and evaluated there.
StaticConfiguration staticConfiguration(System& sys);
/// Puts q into the System (setStaticConfiguration, which evaluates); after a list rebuild q
/// takes the wrapped positions back.
void applyStatic(System& sys, StaticConfiguration& q);

struct MinimizeResult {
  bool converged = false;
  uint64_t iterations = 0;  ///< force evaluations after the first
  double maxForce = 0;      ///< max_i |F_i| at the end [P a²]
  double stressError = 0;   ///< |σ22 - Σ22| / Σ22 at the end
  std::string failure;      ///< why it stopped unconverged ("" if converged)
};

/// Minimises H = U + Σ22 Ω over q's positions and L2 (FIRE 2.0, see the top of this file) until
/// crit.force and crit.stress hold (crit.kinetic is not used: there is no dynamics) or
/// maxIterations force evaluations are spent. displacement (optional, by id, accumulated):
/// the non-affine part of each bead's motion (the FIRE moves, without the L2 rescaling).
MinimizeResult minimizeEnthalpy(System& sys, StaticConfiguration& q, double sigma22, const EquilibriumCriteria& crit,
                                const FireDef& fire, uint64_t maxIterations,
                                std::vector<Vec3>* displacement = nullptr);

/// The affine simple-shear increment: x1 += Δγ (x2 - L2/2), Δ += Δγ L2.
void affineShear(StaticConfiguration& q, double dgamma);

struct QuasistaticDef {
  double sigma22 = 1.0;         ///< Σ22 imposed on L2 [P]
  double strainStep = 1e-4;     ///< Δγ per step
  double targetStrain = 1.0;    ///< accumulated strain at which to stop
  uint64_t maxIterations = 200000;  ///< FIRE budget per step
  EquilibriumCriteria criteria;     ///< force and stress tolerances (procedure O's by default)
  FireDef fire;
  double moveThreshold = 0.01;  ///< a bead "moved" in a step if its non-affine displacement exceeds this [a]
};

/// One equilibrated (or budget-exhausted) step of procedure Q.
struct QuasistaticStep {
  uint64_t index = 0;      ///< 0: the initial minimisation; k: after k increments
  double strain = 0;       ///< accumulated γ
  MinimizeResult min;
  double energy = 0;       ///< U [P a³]
  double enthalpy = 0;     ///< U + Σ22 Ω [P a³]
  uint32_t moved = 0;      ///< beads whose non-affine displacement in this step exceeded moveThreshold
  double maxDisplacement = 0;  ///< the largest non-affine displacement in this step [a]
  Sample sample;           ///< measured at the minimum (step = index, time = strain)
};

/// The ControlDef procedure Q records in checkpoints: L2 under Σ22, no shear drive.
ControlDef quasistaticControl(double sigma22);

/// The steppable procedure-Q driver. Construct on a System from procedure O (startStrain 0,
/// startIndex 0; call relax() once for row 0) or on a restored Q checkpoint (its strain and
/// step index, then advance() directly).
class QuasistaticDriver {
 public:
  QuasistaticDriver(System& sys, const QuasistaticDef& d, double startStrain = 0, uint64_t startIndex = 0);
  /// Minimises at the current strain without an increment (the starting state, row 0).
  QuasistaticStep relax();
  /// Up to maxSteps increments, each followed by a minimisation; onStep after each (return false
  /// to stop). Returns the steps done.
  uint64_t advance(uint64_t maxSteps, const std::function<bool(const QuasistaticStep&)>& onStep = {});
  bool done() const;
  double strain() const { return strain_; }
  uint64_t index() const { return index_; }
  /// Fraction of the strain from the start to the target done so far, in [0, 1].
  double progress() const;
  /// The System's state with strain and step count set to Q's (for checkpoints).
  SystemState state() const;
  const QuasistaticDef& def() const { return def_; }

 private:
  QuasistaticStep finishStep(const MinimizeResult& m);

  System& sys_;
  QuasistaticDef def_;
  StaticConfiguration q_;
  std::vector<Vec3> disp_;
  double strain_, startStrain_;
  uint64_t index_;
};

}  // namespace bp
