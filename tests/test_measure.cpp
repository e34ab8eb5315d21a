// Measurements: bond order of perfect lattices, gap network, connectivity, profiles.
#include <gtest/gtest.h>

#include <cmath>

#include "snapshot_fixture.h"
#include "beadpack/measure.h"
#include "beadpack/scene.h"

using namespace bp;

namespace {
using fixture::snapshotOf;
}  // namespace

TEST(BondOrder, PerfectFccAndHcpGiveKnownValues) {
  BondOrder fcc = bondOrder(snapshotOf(fccLattice(3, 1.0)));
  for (size_t i = 0; i < fcc.q4.size(); ++i) {
    EXPECT_NEAR(fcc.q4[i], 0.19094, 1e-4);
    EXPECT_NEAR(fcc.q6[i], 0.57452, 1e-4);
  }
  EXPECT_DOUBLE_EQ(fcc.fccFraction, 1.0);
  EXPECT_TRUE(fcc.crystallised);
  BondOrder hcp = bondOrder(snapshotOf(hcpLattice(3, 1.0)));
  for (size_t i = 0; i < hcp.q4.size(); ++i) {
    EXPECT_NEAR(hcp.q4[i], 0.09722, 1e-4);
    EXPECT_NEAR(hcp.q6[i], 0.48476, 1e-4);
  }
  EXPECT_DOUBLE_EQ(hcp.hcpFraction, 1.0);
}

TEST(BondOrder, RandomGasIsNotCrystalline) {
  BondOrder b = bondOrder(snapshotOf(randomGas(500, 0.35, 2)));
  EXPECT_FALSE(b.crystallised);
  EXPECT_LT(b.fccFraction, 0.05);
}

// fcc with nearest neighbours at d = 1: 12 at gap 0, next shell (6) at √2 - 1 ≈ 0.414.
// Simple cubic with spacing 1.1: 6 at gap 0.1, 12 at 1.1√2 - 1 ≈ 0.556.
TEST(GapNetwork, LatticeIsAStepFunction) {
  Configuration sc = simpleCubicLattice(6, 1.1);
  GapNetwork g = gapNetwork(snapshotOf(sc), {0.0, 0.05, 0.0999, 0.1001, 0.2, 0.3});
  EXPECT_DOUBLE_EQ(g.z[0], 0.0);
  EXPECT_DOUBLE_EQ(g.z[1], 0.0);
  EXPECT_DOUBLE_EQ(g.z[2], 0.0);
  EXPECT_DOUBLE_EQ(g.z[3], 6.0);
  EXPECT_DOUBLE_EQ(g.z[4], 6.0);
  EXPECT_DOUBLE_EQ(g.z[5], 6.0);
  EXPECT_NEAR(g.F12[4], 0.0, 1e-12);
}

TEST(Connectivity, CountsForceCarryingContactsOfCompressedLattice) {
  Configuration cfg = fccLattice(3, 0.999);
  Snapshot s = snapshotOf(cfg);
  MaterialDef m;
  auto contacts = snapshotContacts(s, ContactLaw(m));
  EXPECT_EQ(contacts.size(), 6u * cfg.positions.size());
  Connectivity c = connectivity(contacts, uint32_t(cfg.positions.size()));
  EXPECT_DOUBLE_EQ(c.z, 12.0);
  EXPECT_DOUBLE_EQ(c.pn[12], 1.0);
  EXPECT_DOUBLE_EQ(c.rattlers, 0.0);
  SymTensor F = fabricTensor(contacts);
  EXPECT_NEAR(F.xx, 1.0 / 3, 1e-12);
  EXPECT_NEAR(F.xy, 0.0, 1e-12);
  auto f = normalisedForces(contacts);
  for (double x : f) EXPECT_NEAR(x, 1.0, 1e-12);
}

