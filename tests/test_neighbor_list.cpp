// Verlet list against brute force, under Lees-Edwards offsets and edge changes; and the
// System's list staying complete while a sheared, compressing packing evolves.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "beadpack/neighbor_list.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"

using namespace bp;

namespace {
using PairSet = std::set<std::pair<uint32_t, uint32_t>>;

PairSet bruteForcePairs(const std::vector<Vec3>& p, const PeriodicCell& c, double rc) {
  PairSet s;
  for (uint32_t i = 0; i < p.size(); ++i)
    for (uint32_t j = i + 1; j < p.size(); ++j) {
      Vec3 dr = p[j] - p[i];
      c.minimumImage(dr);
      if (dot(dr, dr) < rc * rc) s.insert({i, j});
    }
  return s;
}

PairSet listPairs(const NeighborList& nl) {
  PairSet s;
  for (uint32_t i = 0; i < nl.size(); ++i)
    for (uint32_t p = nl.start[i]; p < nl.start[i + 1]; ++p)
      s.insert({std::min(i, nl.neighbor[p]), std::max(i, nl.neighbor[p])});
  return s;
}
}  // namespace

TEST(NeighborList, EqualsBruteForceUnderShearOffsetsAndEdgeChanges) {
  Rng rng(3);
  for (double Lx : {6.1, 7.9}) {
    for (double frac : {0.0, 0.13, 0.5, 0.77, 0.99, 3.4}) {
      PeriodicCell c;
      c.L = {Lx, 5.3 + 0.3 * frac, 6.7};
      c.offset = frac * c.L[0];
      c = c.withCanonicalOffset();
      std::vector<Vec3> p(400);
      for (auto& r : p) r = {rng.uniform() * c.L[0], rng.uniform() * c.L[1], rng.uniform() * c.L[2]};
      std::vector<double> x(p.size()), y(p.size()), z(p.size());
      for (size_t i = 0; i < p.size(); ++i) { x[i] = p[i][0]; y[i] = p[i][1]; z[i] = p[i][2]; }
      const double rc = 1.2;
      NeighborList nl;
      nl.build(x.data(), y.data(), z.data(), uint32_t(p.size()), c, rc);
      EXPECT_TRUE(nl.usedBins());
      PairSet expected = bruteForcePairs(p, c, rc);
      PairSet got = listPairs(nl);
      EXPECT_EQ(got.size(), nl.pairCount()) << "duplicate pairs";
      EXPECT_EQ(got, expected) << "offset fraction " << frac;
      // Stored image codes reproduce the nearest-image separation.
      for (uint32_t i = 0; i < nl.size(); ++i)
        for (uint32_t q = nl.start[i]; q < nl.start[i + 1]; ++q) {
          const uint32_t j = nl.neighbor[q];
          Vec3 dr = p[j] - p[i] + c.shiftVector(Image::fromCode(nl.image[q]));
          EXPECT_LT(norm(dr), rc);
        }
    }
  }
}

TEST(NeighborList, BruteForceFallbackForSmallCells) {
  PeriodicCell c;
  c.L = {3.0, 2.9, 3.1};
  c.offset = 1.1;
  Rng rng(5);
  std::vector<Vec3> p(30);
  for (auto& r : p) r = {rng.uniform() * c.L[0], rng.uniform() * c.L[1], rng.uniform() * c.L[2]};
  std::vector<double> x(30), y(30), z(30);
  for (int i = 0; i < 30; ++i) { x[i] = p[i][0]; y[i] = p[i][1]; z[i] = p[i][2]; }
  NeighborList nl;
  nl.build(x.data(), y.data(), z.data(), 30, c, 1.2);
  EXPECT_FALSE(nl.usedBins());
  EXPECT_EQ(listPairs(nl), bruteForcePairs(p, c, 1.2));
}

TEST(NeighborList, RejectsCellTooSmallForCutoff) {
  PeriodicCell c;
  c.L = {2.0, 5, 5};
  double x[2] = {0.1, 1.0}, y[2] = {1, 1}, z[2] = {1, 1};
  NeighborList nl;
  EXPECT_THROW(nl.build(x, y, z, 2, c, 1.2), std::invalid_argument);
}

// Between rebuilds the System relies on the skin criterion. Shear a dense gas hard (many
// offset wraps) while L2 breathes under stress control, and check every geometric contact
// found by brute force is one the engine knows.
TEST(NeighborList, SystemNeverMissesAContactUnderShearAndCompression) {
  Configuration cfg = randomGas(300, 0.35, 11);
  SystemDef def;
  def.material.stiffnessNumber = 1000;
  def.skin = 0.15;
  System sys(def, cfg.cell, cfg.positions);
  ControlDef ctl;
  ctl.stressControlled = {true, true, true};
  ctl.targetStress = {5, 5, 5};
  sys.setControl(ctl);
  sys.step(6000);  // compress into contact
  EXPECT_GT(sys.observables().contacts, 300u);
  ctl.stressControlled = {false, true, false};
  ctl.shear = ShearControl::Rate;
  ctl.shearRate = 0.5;
  sys.setControl(ctl);
  for (int round = 0; round < 8; ++round) {
    sys.step(400);
    PeriodicCell c = sys.cell();
    auto p = sys.positions();
    PairSet geometric = bruteForcePairs(p, c, 1.0);
    PairSet engine;
    for (const Contact& ct : sys.contacts()) engine.insert({std::min(ct.i, ct.j), std::max(ct.i, ct.j)});
    EXPECT_EQ(engine, geometric) << "round " << round << " strain " << sys.shearStrain();
  }
  EXPECT_GT(sys.shearStrain(), 0.5);
  EXPECT_GT(sys.rebuilds(), 5u);
}
