// The binary head-on collision of two beads: the classroom demonstration that Hertz
// elasticity with the damping of Eq. 3 gives a restitution coefficient e_N that does not
// depend on the impact speed.
#pragma once

#include <cstdint>

#include "beadpack/contact.h"

namespace bp {

struct CollisionDef {
  MaterialDef material;          ///< κ, ζ, damping form
  double impactVelocity = 0.01;  ///< relative normal velocity before contact [√(P a / m)... reduced]
  double timeStepFactor = 0.005; ///< δ of Eq. 4 with F_ref the elastic peak force
};

struct CollisionResult {
  double restitution = 0;    ///< e_N = -(relative normal velocity after)/(before)
  double contactTime = 0;    ///< duration of the contact (h > 0) [√(m/(aP))]
  double maxDeflection = 0;  ///< largest h = a - r during contact [a]
  double peakForce = 0;      ///< largest F_N [P a²]
  double timeStep = 0;       ///< Δt used
  uint64_t steps = 0;        ///< time steps simulated
  double energyLoss = 0;     ///< 1 - e_N², fraction of the kinetic energy dissipated
  bool separated = true;     ///< false: the beads were still touching at the end (e_N ≈ 0,
                             ///< contactTime = simulated duration)
};

/// Simulates the collision with the engine's System (two beads in a large periodic cell).
CollisionResult simulateCollision(const CollisionDef& def);

/// Elastic (ζ = 0) Hertz estimate of the largest deflection for impact speed V:
/// ½ (m/2) V² = (2Ẽ/15) h^{5/2}.
double hertzMaxDeflection(double stiffnessNumber, double impactVelocity);

}  // namespace bp
