// Shared test fixtures: small procedure-O packings on the procedure tests' material
// (fixture::kappa2Def), and a random gas compressed, then set shearing (the System, run-file and
// neighbour-list tests' dense sheared state).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>

#include "snapshot_fixture.h"
#include "beadpack/procedures.h"

namespace bp::fixture {

/// Procedure O for a small test packing: n beads from the gas of `seed`, a budget of
/// 3·10⁶ steps (ample for the few hundred beads the tests use).
inline AssembleDef smallAssembleDef(uint32_t n, uint64_t seed) {
  AssembleDef a;
  a.n = n;
  a.seed = seed;
  a.maxSteps = 3000000;
  return a;
}

/// A procedure-O packing of n beads on kappa2Def(), expected (non-fatally) to equilibrate.
inline System assembledPacking(uint32_t n, uint64_t seed) {
  const AssembleDef a = smallAssembleDef(n, seed);
  System sys = makeGasSystem(kappa2Def(), a);
  const AssembleResult r = runProcedureO(sys, a);
  EXPECT_TRUE(r.equilibrated) << "n " << n << ", seed " << seed << ": " << r.steps << " steps";
  return sys;
}

/// A random gas (n beads at packing fraction phi, from `seed`) on def, stepped `compressSteps`
/// with σ11 = σ22 = σ33 = 1 imposed, then set to shear at γ̇ = rate with σ22 = 1 (procedure D's
/// control); the caller steps it on.
inline System compressedShearingGas(const SystemDef& def, uint32_t n, double phi, uint64_t seed,
                                    uint64_t compressSteps, double rate) {
  const Configuration cfg = randomGas(n, phi, seed);
  System sys(def, cfg.cell, cfg.positions);
  sys.setControl(isotropicControl(1.0));
  sys.step(compressSteps);
  sys.setControl(shearRateControl(rate, 1.0));
  return sys;
}

}  // namespace bp::fixture
