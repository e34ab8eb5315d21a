// The runtime-dispatched bead kernels (engine/src/contact_kernel.cpp, gear_kernel.cpp, beadpack/simd.h):
// every instruction-set path this machine runs gives the scalar reference's forces, stress
// and trajectories bit for bit, on random overlapping contacts (with image shifts, image
// velocities and rows longer than the kernel's buffer) and on a sheared packing; and the
// forces equal the sum of ContactLaw over the contacts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "beadpack/scene.h"
#include "beadpack/simd.h"
#include "beadpack/system.h"

using namespace bp;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The paths other than the reference (may be empty on a CPU without SSE4).
std::vector<std::string> vectorPaths() {
  auto av = simd::available();
  av.pop_back();  // "scalar"
  return av;
}

// n beads uniformly at random in a cube of edge L (overlaps allowed), random velocities,
// under a Lees-Edwards offset and with moving edges, so that image shifts and image velocities
// enter the forces.
struct Random {
  PeriodicCell cell;
  std::vector<Vec3> x, v;
};
Random randomContacts(uint32_t n, double L, uint64_t seed) {
  Random r;
  r.cell.L = {L, L * 1.1, L * 0.95};
  r.cell.offset = 0.37 * L;
  r.cell.offsetRate = 0.2;
  r.cell.Ldot = {0.01, -0.02, 0.005};
  Rng rng(seed);
  for (uint32_t i = 0; i < n; ++i) {
    r.x.push_back({rng.uniform() * r.cell.L[0], rng.uniform() * r.cell.L[1], rng.uniform() * r.cell.L[2]});
    r.v.push_back({rng.normal(), rng.normal(), rng.normal()});
  }
  return r;
}

SystemDef defWith(const std::string& simdPath, int threads = 1, bool clamp = false) {
  SystemDef def;
  def.material.stiffnessNumber = 8400;
  def.material.viscousDamping = 0.98;
  def.material.clampTensile = clamp;
  def.threads = threads;
  def.simd = simdPath;
  return def;
}

void expectBitIdentical(const System& a, const System& b) {
  const auto fa = a.forces(), fb = b.forces();
  ASSERT_EQ(fa.size(), fb.size());
  size_t differ = 0;
  for (size_t i = 0; i < fa.size(); ++i)
    for (int k = 0; k < 3; ++k) differ += sameBits(fa[i][k], fb[i][k]) ? 0 : 1;
  EXPECT_EQ(differ, 0u) << "force components differing in bits: " << differ;
  const SymTensor& sa = a.observables().contactStress;
  const SymTensor& sb = b.observables().contactStress;
  EXPECT_TRUE(sameBits(sa.xx, sb.xx) && sameBits(sa.yy, sb.yy) && sameBits(sa.zz, sb.zz) &&
              sameBits(sa.xy, sb.xy) && sameBits(sa.xz, sb.xz) && sameBits(sa.yz, sb.yz))
      << sa.xy << " vs " << sb.xy;
  const SymTensor& ka = a.observables().kineticStress;
  const SymTensor& kb = b.observables().kineticStress;
  EXPECT_TRUE(sameBits(ka.xx, kb.xx) && sameBits(ka.yy, kb.yy) && sameBits(ka.zz, kb.zz) &&
              sameBits(ka.xy, kb.xy) && sameBits(ka.xz, kb.xz) && sameBits(ka.yz, kb.yz))
      << ka.xy << " vs " << kb.xy;
  EXPECT_TRUE(sameBits(a.observables().maxNetForce, b.observables().maxNetForce));
  EXPECT_EQ(a.observables().contacts, b.observables().contacts);
}

}  // namespace

TEST(Simd, PathNamesResolve) {
  const auto av = simd::available();
  ASSERT_FALSE(av.empty());
  EXPECT_EQ(av.back(), "scalar");
  EXPECT_EQ(simd::resolve("auto"), simd::best());
  EXPECT_NE(simd::best(), "sse4");
  for (const auto& p : av) EXPECT_EQ(simd::resolve(p), p);
  EXPECT_THROW(simd::resolve("avx1024"), std::invalid_argument);
  EXPECT_THROW(simd::resolve(""), std::invalid_argument);
  EXPECT_THROW(System(defWith("neon"), randomContacts(50, 6, 1).cell, randomContacts(50, 6, 1).x),
               std::invalid_argument);
  System s(defWith("auto"), randomContacts(50, 6, 1).cell, randomContacts(50, 6, 1).x);
  EXPECT_EQ(s.simdPath(), simd::best());
}

// Random overlapping beads: about 1.5 contacts per bead at every depth up to h ≈ a, with
// random approach rates (tensile forces too), with and without the tensile clamp.
TEST(Simd, RandomContactsMatchScalarBitForBit) {
  for (bool clamp : {false, true}) {
    const Random r = randomContacts(1500, 14, 7);
    System ref(defWith("scalar", 1, clamp), r.cell, r.x, r.v);
    ASSERT_GT(ref.observables().contacts, 1000u);
    for (const auto& p : vectorPaths()) {
      SCOPED_TRACE(p + (clamp ? " clamped" : ""));
      System s(defWith(p, 1, clamp), r.cell, r.x, r.v);
      EXPECT_EQ(s.simdPath(), p);
      expectBitIdentical(ref, s);
    }
  }
}

// 700 beads in a ball of radius 0.3 a (every pair in contact): rows of hundreds of pairs,
// longer than the kernel's 256-contact buffer, so rows are split across buffer flushes.
TEST(Simd, LongRowsMatchScalarBitForBit) {
  Random r = randomContacts(700, 4, 11);
  Rng rng(3);
  for (auto& x : r.x) {
    Vec3 u{rng.normal(), rng.normal(), rng.normal()};
    const double s = 0.3 * std::cbrt(rng.uniform()) / norm(u);
    x = Vec3{2.0, 2.2, 1.9} + s * u;
  }
  for (int threads : {1, 2}) {
    System ref(defWith("scalar", threads), r.cell, r.x, r.v);
    ASSERT_EQ(ref.observables().contacts, 700u * 699u / 2);
    for (const auto& p : vectorPaths()) {
      SCOPED_TRACE(p + " threads " + std::to_string(threads));
      expectBitIdentical(ref, System(defWith(p, threads), r.cell, r.x, r.v));
    }
  }
}

// The kernel against the contact law: each bead's force is the sum over its contacts of
// ContactLaw::normalForce along the branch vector (System::contacts evaluates the law pair by
// pair), to round-off.
TEST(Simd, ForcesEqualContactLawSum) {
  const Random r = randomContacts(1200, 12, 5);
  for (const auto& p : simd::available()) {
    SCOPED_TRACE(p);
    System s(defWith(p), r.cell, r.x, r.v);
    std::vector<Vec3> sum(s.size(), Vec3{0, 0, 0});
    double fmax = 0;
    for (const Contact& c : s.contacts()) {
      const Vec3 g = (c.force / c.distance) * c.branch;
      sum[c.j] = sum[c.j] + g;
      sum[c.i] = sum[c.i] - g;
      fmax = std::max(fmax, std::abs(c.force));
    }
    const auto f = s.forces();
    double worst = 0;
    for (uint32_t i = 0; i < s.size(); ++i) worst = std::max(worst, norm(f[i] - sum[i]));
    EXPECT_LT(worst, 1e-12 * fmax) << "fmax " << fmax;
    EXPECT_GT(fmax, 0);
  }
}

// A jittered fcc sheared at constant σ22 (its own initial σ22) for 400 steps (list rebuilds,
// sorting, the cell responding to the stress): equal state hashes on every path, for one, two
// and three threads (500 beads in three parts: every part ends with beads that do not fill a
// vector, which the Gear passes of gear_kernel.cpp do on one-lane vectors).
TEST(Simd, ShearedPackingTrajectoryIdenticalOnEveryPath) {
  Configuration c = fccLattice(5, 0.995);
  Rng rng(21);
  std::vector<Vec3> v;
  for (auto& x : c.positions) {
    for (int a = 0; a < 3; ++a) {
      x[a] += 0.01 * rng.normal();
      x[a] -= c.cell.L[a] * std::floor(x[a] / c.cell.L[a]);
    }
    v.push_back({rng.normal(), rng.normal(), rng.normal()});
  }
  ControlDef ctl;
  ctl.stressControlled = {false, true, false};
  ctl.shear = ShearControl::Rate;
  ctl.shearRate = 0.2;
  ctl.targetStress[1] = System(defWith("scalar"), c.cell, c.positions).observables().stress.yy;
  ASSERT_GT(ctl.targetStress[1], 0);
  for (int threads : {1, 2, 3}) {
    System ref(defWith("scalar", threads), c.cell, c.positions, v);
    ref.setControl(ctl);
    ref.step(400);
    ASSERT_GT(ref.rebuilds(), 1u) << "dt " << ref.timeStep() << " strain " << ref.shearStrain();
    for (const auto& p : vectorPaths()) {
      SCOPED_TRACE(p + " threads " + std::to_string(threads));
      System s(defWith(p, threads), c.cell, c.positions, v);
      s.setControl(ctl);
      s.step(400);
      EXPECT_EQ(s.stateHash(), ref.stateHash());
      expectBitIdentical(ref, s);
    }
  }
}
