// The System: lattice stress (Eq. 5), determinism, stress control (Eq. A5).
#include <gtest/gtest.h>

#include <cmath>

#include "beadpack/procedures.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"
#include "packing_fixture.h"

using namespace bp;

namespace {
// A configuration at rest on the default SystemDef.
System atRest(const Configuration& cfg) { return System(SystemDef{}, cfg.cell, cfg.positions); }

// σ = P I to within tol: the three normal stresses P, the three shear stresses zero.
void expectIsotropicStress(const SymTensor& s, double P, double tol) {
  EXPECT_NEAR(s.xx, P, tol);
  EXPECT_NEAR(s.yy, P, tol);
  EXPECT_NEAR(s.zz, P, tol);
  EXPECT_NEAR(s.xy, 0, tol);
  EXPECT_NEAR(s.xz, 0, tol);
  EXPECT_NEAR(s.yz, 0, tol);
}
}  // namespace

// Simple cubic, spacing d < a: 6 contacts per bead with h = a - d.
// σ = (1/Ω) Σ_pairs F d n⊗n = (F/d²) I (N pairs per axis, Ω = N d³).
TEST(System, StressOfCompressedSimpleCubicLattice) {
  const double d = 0.999;
  System sys = atRest(simpleCubicLattice(5, d));
  const double F = sys.contactLaw().elasticForce(1 - d);
  expectIsotropicStress(sys.observables().stress, F / (d * d), 1e-12 * F);
  EXPECT_EQ(sys.observables().contacts, 3u * 125);
  EXPECT_LT(sys.observables().maxNetForce, 1e-10);
}

// fcc, nearest-neighbour distance d: 12 contacts per bead, Σ n⊗n = 4 I over them,
// Ω per bead = d³/√2, so P = 2√2 F / d².
TEST(System, StressOfCompressedFccLatticeUnderShearOffset) {
  const double d = 0.998;
  const Configuration cfg = fccLattice(3, d);
  System sys = atRest(cfg);
  const double F = sys.contactLaw().elasticForce(1 - d);
  const double P = 2 * std::sqrt(2.0) * F / (d * d);
  expectIsotropicStress(sys.observables().stress, P, 1e-11 * P);
  EXPECT_EQ(sys.observables().contacts, 6u * cfg.positions.size());
}

// Equal stress with the lattice seen through a Lees-Edwards offset of a whole number of
// lattice periods (the images line up again).
TEST(System, LatticeStressInvariantUnderOffsetOfLatticePeriods) {
  const double d = 0.999;
  Configuration cfg = simpleCubicLattice(5, d);
  cfg.cell.offset = 2 * d;
  System sys = atRest(cfg);
  const double F = sys.contactLaw().elasticForce(1 - d);
  EXPECT_NEAR(sys.observables().stress.yy, F / (d * d), 1e-12 * F);
  EXPECT_EQ(sys.observables().contacts, 3u * 125);
}

namespace {
uint64_t runHash(int threads, uint64_t steps) {
  SystemDef def;
  def.threads = threads;
  def.material.stiffnessNumber = 8400;
  System sys = fixture::compressedShearingGas(def, 400, 0.35, 2024, steps / 2, 0.05);
  sys.step(steps / 2);
  return sys.stateHash();
}
}  // namespace

TEST(System, DeterministicStateHashAfter10kSteps) {
  EXPECT_EQ(runHash(1, 10000), runHash(1, 10000));
  EXPECT_EQ(runHash(2, 10000), runHash(2, 10000));
  EXPECT_NE(runHash(1, 10000), runHash(1, 9998));  // the hash does see the state
}

TEST(System, SavedStateContinuesBitIdentically) {
  Configuration cfg = randomGas(300, 0.35, 9);
  SystemDef def;
  System a(def, cfg.cell, cfg.positions);
  a.setControl(isotropicControl(1.0));
  a.step(3000);
  System b(def, a.state());
  a.step(2000);
  b.step(2000);
  EXPECT_EQ(a.stateHash(), b.stateHash());
}

// Eq. A5: a crystal whose stress exceeds the target expands until σ_αα = Σ_α.
TEST(System, StressControlRelaxesCrystalToTarget) {
  SystemDef def;
  def.material.viscousDamping = 0.9;
  // Start at twice the target pressure: 2√2 F/d² = 2.
  const double F0 = 2.0 / (2 * std::sqrt(2.0));
  const double h0 = std::cbrt(std::pow(3 * F0 / ContactLaw(def.material).youngModulus, 2.0));
  Configuration cfg = fccLattice(3, 1 - h0);
  System sys(def, cfg.cell, cfg.positions);
  sys.setControl(isotropicControl(1.0));
  EXPECT_NEAR(sys.observables().stress.xx, 2.0, 1e-2);
  sys.step(10000);
  const auto& s = sys.observables().stress;
  EXPECT_NEAR(s.xx, 1.0, 1e-6);
  EXPECT_NEAR(s.yy, 1.0, 1e-6);
  EXPECT_NEAR(s.zz, 1.0, 1e-6);
  // The lattice spacing then satisfies 2√2 F(a - d)/d² = 1.
  const double d = sys.cell().L[0] / 3 / std::sqrt(2.0);
  EXPECT_NEAR(2 * std::sqrt(2.0) * sys.contactLaw().elasticForce(1 - d) / (d * d), 1.0, 1e-5);
}

TEST(System, ConstantShearRateGivesMonotonicStrain) {
  System sys = fixture::compressedShearingGas(SystemDef{}, 300, 0.35, 4, 5000, 0.1);
  double prev = sys.shearStrain();
  const double t0 = sys.time();
  for (int k = 0; k < 20; ++k) {
    sys.step(100);
    EXPECT_GT(sys.shearStrain(), prev);
    prev = sys.shearStrain();
  }
  EXPECT_NEAR(sys.shearStrain(), 0.1 * (sys.time() - t0), 1e-9);
}
