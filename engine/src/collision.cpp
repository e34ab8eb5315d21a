#include "beadpack/collision.h"

#include <cmath>
#include <stdexcept>

#include "beadpack/system.h"

namespace bp {

double hertzMaxDeflection(double stiffnessNumber, double impactVelocity) {
  const double E = std::pow(stiffnessNumber, 1.5);
  // ½ μ V² = (2Ẽ/15) h^{5/2} with μ = m/2 = 1/2.
  return std::pow(15.0 * 0.5 * impactVelocity * impactVelocity / (4.0 * E), 0.4);
}

// Two beads approach head-on along axis 1 in a cell much larger than them, touching at
// t = 0. Δt follows Eq. 4 with F_ref the elastic peak force of the undamped collision.
// The run ends when the beads have separated; e_N from the relative velocity then.
CollisionResult simulateCollision(const CollisionDef& def) {
  if (!(def.impactVelocity > 0) || !std::isfinite(def.impactVelocity))
    throw std::invalid_argument("impact velocity must be finite and > 0");
  const double hmax = hertzMaxDeflection(def.material.stiffnessNumber, def.impactVelocity);
  ContactLaw law(def.material);
  SystemDef sd;
  sd.material = def.material;
  sd.timeStepFactor = def.timeStepFactor;
  sd.referenceForce = law.elasticForce(hmax);
  sd.skin = 0.5;
  sd.sortEvery = 0;
  PeriodicCell cell;
  cell.L = {8, 8, 8};
  const double V = def.impactVelocity;
  std::vector<Vec3> pos{{3.5, 4, 4}, {4.5, 4, 4}};
  std::vector<Vec3> vel{{0.5 * V, 0, 0}, {-0.5 * V, 0, 0}};
  System sys(sd, cell, pos, vel);
  sys.setControl(ControlDef{});

  CollisionResult res;
  res.timeStep = sys.timeStep();
  const double dt = sys.timeStep();
  // Generous bound: the elastic contact lasts ≈ 3.2 h_max / V; damping shortens it.
  const uint64_t maxSteps = uint64_t(20.0 * hmax / V / dt) + 1000;
  bool touched = false;
  double tFirst = 0, tLast = 0;
  double rPrev = 1.0;
  while (sys.stepCount() < maxSteps) {
    sys.step(1);
    auto p = sys.positions();
    Vec3 dr = p[1] - p[0];
    sys.cell().minimumImage(dr);
    const double r = norm(dr);
    const double h = 1.0 - r;
    if (h > 0) {
      if (!touched) {
        touched = true;
        // Contact began at t = 0 exactly (beads start touching).
        tFirst = 0;
      }
      res.maxDeflection = std::max(res.maxDeflection, h);
      const auto& obs = sys.observables();
      res.peakForce = std::max(res.peakForce, obs.contactStress.xx * sys.cell().volume() / r);
    } else if (touched) {
      // Linear interpolation of the moment r crossed a between the last two steps.
      const double t1 = sys.time(), t0 = t1 - dt;
      tLast = t0 + (1.0 - rPrev) / (r - rPrev) * (t1 - t0);
      break;
    }
    rPrev = r;
  }
  if (!touched) throw std::runtime_error("the beads never touched");
  if (tLast == 0) {
    // Overdamped: the approach stalls as h → 0 and F_v ∝ h^{1/4} ḣ → 0; they never part.
    res.separated = false;
    tLast = sys.time();
  }
  // Let the beads fly apart a little so that the velocity is free of contact forces.
  sys.step(2);
  auto v = sys.velocities();
  const double vrel = v[0][0] - v[1][0];  // approach speed before was V
  res.restitution = -vrel / V;
  res.contactTime = tLast - tFirst;
  res.steps = sys.stepCount();
  res.energyLoss = 1.0 - res.restitution * res.restitution;
  return res;
}

}  // namespace bp
