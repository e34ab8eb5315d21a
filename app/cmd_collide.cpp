// beadpack collide: a head-on binary collision, e_N independent of the impact speed.
#include <cstdio>
#include <memory>

#include "beadpack/collision.h"
#include "cli.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct CollideOptions {
  RunDescription::Material material;  ///< --kappa, --zeta, --damping, --clamp-tensile (cli::addMaterial)
  double velocity = 0.01;
  double delta = 0.005;  ///< the collision's own time-step factor (finer than a packing's δ)
  bool json = false;
};

/// The flags of `beadpack collide`, bound to the fields above.
void declareFlags(CLI::App* sub, CollideOptions& o) {
  sub->description("Head-on collision of two beads: restitution coefficient e_N");
  cli::addMaterial(sub, o.material, cli::kMaterial | cli::kClampTensile);
  sub->add_option("--velocity", o.velocity, "impact (relative normal) velocity, in sqrt(P a/m)... reduced units, > 0")
      ->check(cli::physical(cli::Quantity::ImpactVelocity))->capture_default_str();
  sub->add_option("--delta", o.delta, "time-step factor δ of Eq. 4 (0 < δ <= 0.2)")
      ->check(cli::inRange(1e-5, 0.2))->capture_default_str();
  cli::addJson(sub, o.json);
}

int runCollide(const CollideOptions& o) {
  CollisionDef def;
  def.material = materialDef(o.material);
  def.impactVelocity = o.velocity;
  def.timeStepFactor = o.delta;
  CollisionResult r = simulateCollision(def);
  if (o.json) {
    cli::printJson({{"restitution", r.restitution},
                    {"contact_time", r.contactTime},
                    {"separated", r.separated},
                    {"max_deflection", r.maxDeflection},
                    {"peak_force", r.peakForce},
                    {"energy_loss", r.energyLoss},
                    {"time_step", r.timeStep},
                    {"steps", r.steps},
                    {"zeta", o.material.zeta},
                    {"kappa", o.material.kappa},
                    {"velocity", o.velocity},
                    {"damping", o.material.damping}});
    return 0;
  }
  std::printf("Head-on collision of two beads (kappa = %g, zeta = %g, %s damping, impact speed %g)\n",
              o.material.kappa, o.material.zeta, o.material.damping.c_str(), o.velocity);
  std::printf("  restitution coefficient e_N  %.6g\n", r.restitution);
  if (r.separated)
    std::printf("  contact duration             %.6g  (units of sqrt(m/(aP)))\n", r.contactTime);
  else
    std::printf("  contact duration             > %.6g: the beads did not separate\n", r.contactTime);
  std::printf("  maximum deflection h/a       %.6g\n", r.maxDeflection);
  std::printf("  peak normal force            %.6g  (P a^2)\n", r.peakForce);
  std::printf("  kinetic energy dissipated    %.2f %%\n", 100.0 * r.energyLoss);
  std::printf("  time step %.3g, %llu steps\n", r.timeStep, (unsigned long long)r.steps);
  std::printf("e_N does not depend on the impact speed: try --velocity %g.\n", o.velocity * 100);
  return 0;
}
}  // namespace

void addCollide(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<CollideOptions>(app, body, "collide", declareFlags, runCollide);
}

}  // namespace bp::app
