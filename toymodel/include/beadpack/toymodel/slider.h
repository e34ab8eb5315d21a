// The bumpy slider (paper §III E 3, Fig. 12): a point of mass M and weight W on a
// periodic profile x2 = h(x1), unilateral contact (it can take off, fly and land inelastically),
// a viscous force against the tangential motion, optional Coulomb friction μ0, driven by a
// horizontal force F or by a unilateral piston at velocity V.
//
// Integration is event-aware: an adaptive Dormand–Prince 5(4) step, and every change of contact
// (take-off, landing, piston catch/release, stick, wall) located by bisection inside the step.
// Energy is book-kept in the same quadrature, so work = ΔE + dissipation to the solver tolerance.
#pragma once

#include <array>
#include <deque>
#include <limits>
#include <memory>

#include "beadpack/toymodel/profile.h"

namespace bp::toy {

/// A 2D vector (x1 horizontal, x2 vertical).
struct Vec2 {
  double x = 0;  ///< horizontal component
  double y = 0;  ///< vertical component
};

/// State of the slider's contact with the surface (not the engine's bp::Contact, a bead pair).
enum class ContactState {
  Flight,  ///< off the surface, ballistic
  Slide,   ///< on the surface, moving (or at rest without friction)
  Stick,   ///< on the surface at rest, held by Coulomb friction (μ0 > 0)
  Corner,  ///< at rest at the foot of a vertical drop, held against the cliff face
};
/// Name of a contact state ("flight", "slide", "stick", "corner").
const char* contactName(ContactState c);

/// What pushes the slider horizontally.
enum class Drive {
  None,    ///< nothing: free motion on the profile
  Force,   ///< a constant horizontal force F (setForce)
  Piston,  ///< a unilateral piston at velocity V (startPiston)
};

/// Slider parameters. Units: SI, but only the ratios matter (the CLI uses M = W = 1).
struct SliderDef {
  double mass = 1.0;             ///< M [kg]; typical 1
  double weight = 1.0;           ///< W [N]; gravity g = W/M; typical 1
  double damping = 0.1;          ///< c [-]: viscous force −γ v_t with γ = c M/t0, t0 = √(MH/W); 0.05–1
  double friction = 0.0;         ///< μ0 = tan φ0 [-], Coulomb friction at the surface; typical 0–0.5
  double pistonVelocity = 1e-3;  ///< V [m/s], piston speed; I_toy = (V/λ)√(MH/W); typical 1e-4–1
  double tolerance = 1e-10;      ///< [-] local error per step, relative to λ, H, √(gH)+V and WH
  double maxStepTravel = 0.02;   ///< [-] largest horizontal travel per internal step, in λ
  int traceLength = 400;         ///< [-] number of recent positions kept for the trajectory trace
};
/// The defaults above (Box2D style).
SliderDef defaultSliderDef();

/// Where the slider is and what has happened to it so far.
struct SliderState {
  double time = 0;             ///< t [s]
  Vec2 position;               ///< (x1, x2) [m]; x1 is the unbounded travel, x2 = h(x1) on the surface
  Vec2 velocity;               ///< (v1, v2) [m/s]
  ContactState contact = ContactState::Slide;  ///< contact with the surface
  bool pushed = false;         ///< the piston touches the slider (piston drive)
  double pistonX = 0;          ///< piston position x_p [m] (the slider stays at x1 ≥ x_p)
  double force = 0;            ///< F [N], the applied horizontal force (force drive)
  double driveWork = 0;        ///< work of F or of the piston since t = 0, impulses included [J]
  double viscousLoss = 0;      ///< ∫ γ v_t² dt [J]
  double frictionLoss = 0;     ///< ∫ μ0 N |v_t| dt [J]
  double impactLoss = 0;       ///< kinetic energy lost in landings, piston catches and wall hits [J]
  double integralV1 = 0;       ///< ∫ v1 dt [m]
  double integralV2 = 0;       ///< ∫ v2 dt [m]
  double integralSpeed2 = 0;   ///< ∫ |v|² dt [m²/s]
  long takeoffs = 0;           ///< times the slider left the surface (incl. off a drop) [-]
  long landings = 0;           ///< times it landed [-]
  long pistonCatches = 0;      ///< times the piston caught up with it [-]
};

/// Forces on the slider now [N].
struct SliderForces {
  Vec2 weight;        ///< (0, −W)
  Vec2 drive;         ///< (F, 0) or (P, 0), P ≥ 0 the piston force
  Vec2 reaction;      ///< total contact reaction of the surface (normal + friction + wall) R
  Vec2 viscous;       ///< viscous force −γ v_t along the tangent
  double normal = 0;  ///< N, normal component of the surface reaction (0 in flight)
  double piston = 0;  ///< P, piston force (0 if not touching)
};

/// Outcome of a re-equilibration under a constant force (see Slider::relax).
enum class RelaxOutcome {
  Equilibrium,  ///< came to rest
  Runaway,      ///< travelled further than allowed: no equilibrium ahead
  Timeout,      ///< still moving when the time ran out (treated as no equilibrium)
};

/// The slider model. Copyable (a copy continues identically: deterministic).
class Slider {
 public:
  /// A slider at rest at x0 on the surface (NaN: the lowest point of the profile).
  /// Throws std::invalid_argument on bad parameters, or if μ0·max h′ ≥ 1 (the piston would
  /// wedge the slider: φ0 + ψ ≥ 90°).
  Slider(std::shared_ptr<const Profile> profile, const SliderDef& def = defaultSliderDef(),
         double x0 = std::numeric_limits<double>::quiet_NaN());

  /// Force drive with force F [N] (may be changed at any time; a stuck slider is re-checked).
  void setForce(double force);
  /// Piston drive: the piston is placed at the slider, moves at V and pushes it from now on.
  void startPiston();

  /// Advances by dt [s] (internally adaptive and event-aware).
  void step(double dt);
  /// Advances to time t [s] (no-op if t ≤ now).
  void advanceTo(double t);
  /// Force drive: integrate until the slider is at rest (Equilibrium), has travelled more than
  /// maxTravel wavelengths (Runaway) or maxTime [s] has passed (Timeout).
  RelaxOutcome relax(double maxTravel, double maxTime);

  /// State now.
  const SliderState& state() const { return s_; }
  /// Forces now.
  SliderForces forces() const;
  /// E = ½M|v|² + W x2 [J].
  double mechanicalEnergy() const;
  /// Work done minus ΔE minus all losses since t = 0, over the work [-] (≈ solver tolerance).
  double energyBalanceError() const;
  /// Running μ: drive work / (W × piston travel) since startPiston [-] (0 before).
  double runningFriction() const;
  /// Piston travel V (t − t_start) with the piston drive, else x1 − x1(0) [m].
  double travel() const;
  /// t0 = √(MH/W) [s], the time to fall a height of order H.
  double timeScale() const { return t0_; }
  /// γ = c M / t0 [kg/s].
  double viscosity() const { return gamma_; }
  /// I_toy = (V/λ) t0 [-].
  double inertiaNumber() const;
  /// The drive in use.
  Drive drive() const { return drive_; }
  const Profile& profile() const { return *profile_; }
  std::shared_ptr<const Profile> profilePtr() const { return profile_; }
  const SliderDef& def() const { return def_; }
  /// Recent positions, oldest first (at most def().traceLength).
  const std::deque<Vec2>& trace() const { return trace_; }

 private:
  using Y = std::array<double, 10>;  // x, y, vx, vy, work, viscous, friction, ∫vx, ∫vy, ∫|v|²
  Y pack() const;
  void unpack(const Y& y);
  Y rhs(double t, const Y& y) const;
  Y dopri(double t, const Y& y, double h, double* err) const;
  unsigned events(double t, const Y& y) const;
  int dropCrossing(const Y& a, const Y& b) const;
  double pistonAt(double t) const { return pistonOrigin_ + def_.pistonVelocity * (t - pistonStart_); }
  double pistonForce(double x) const;
  double normalForce(double x, double u, double fh) const;
  void resolve();
  void applyDrop(int direction);
  void catchPiston();
  void stopIfStuck();
  void substep(double tEnd);
  void record(bool force);
  void snapToPiston();

  std::shared_ptr<const Profile> profile_;
  SliderDef def_;
  Drive drive_ = Drive::None;
  double t0_ = 0, gamma_ = 0, g_ = 0, lambda_ = 0;
  double slideDir_ = 1;  // direction of sliding assumed by Coulomb friction (+1/−1)
  double pistonOrigin_ = 0, pistonStart_ = 0;
  double hTry_ = 0;      // next step size to try [s]
  double energy0_ = 0;   // E at t = 0 (or at startPiston: see runningFriction)
  double workAtPiston_ = 0;
  double startX_ = 0;     // x1 at construction [m]
  SliderState s_;
  std::deque<Vec2> trace_;
};

}  // namespace bp::toy
