// The coarse-grained velocity field and the localization index (analysis layer).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "snapshot_fixture.h"
#include "beadpack/analysis/localization.h"
#include "beadpack/analysis/velocity_field.h"
#include "beadpack/scene.h"

using namespace bp;
using namespace bp::analysis;

namespace {
using fixture::snapshotOf;
// A cell of edges L with a shear rate gd (Δ̇ = gd L2) and beads at the given positions.
Snapshot cellWith(Vec3 L, double gd, std::vector<Vec3> pos) {
  Snapshot s;
  s.cell.L = L;
  s.cell.offsetRate = gd * L[1];
  s.positions = std::move(pos);
  s.velocities.assign(s.positions.size(), Vec3{0, 0, 0});
  return s;
}
// A synthetic field on n faces with the given face rates (γ̇ = 1, w = 1).
VelocityField faces(std::vector<double> r) {
  VelocityField f;
  const int n = int(r.size());
  f.L2 = n;
  f.width = 1;
  f.shearRate = 1;
  f.v1.assign(n, 0.0);
  f.faceRate = r;
  for (int k = 0; k < n; ++k) f.faceX2.push_back(k + 1.0);
  return f;
}
}  // namespace

// Spherical segments: a whole sphere, a hemisphere, a cap of height h (π h² (3R − h)/3),
// nothing outside, and the slices of a partition summing to the sphere.
TEST(SphereSlice, ExactVolumes) {
  const double R = 0.5, V = 4.0 / 3.0 * std::numbers::pi * R * R * R;
  EXPECT_NEAR(sphereSliceVolume(0.0, R, -1, 1), V, 1e-15);
  EXPECT_NEAR(sphereSliceVolume(0.0, R, 0, 1), V / 2, 1e-15);
  for (double h : {0.05, 0.2, 0.5, 0.73, 1.0}) {
    const double cap = std::numbers::pi * h * h * (3 * R - h) / 3;
    EXPECT_NEAR(sphereSliceVolume(2.0, R, 2.5 - h, 7.0), cap, 1e-14) << h;
    EXPECT_NEAR(sphereSliceVolume(2.0, R, -3.0, 1.5 + h), cap, 1e-14) << h;
  }
  EXPECT_EQ(sphereSliceVolume(0.0, R, 0.5, 1.0), 0.0);
  EXPECT_EQ(sphereSliceVolume(0.0, R, -2.0, -0.6), 0.0);
  double sum = 0;
  for (int k = -7; k < 7; ++k) sum += sphereSliceVolume(0.123, R, 0.1 * k, 0.1 * (k + 1));
  EXPECT_NEAR(sum, V, 1e-14);
}

TEST(SliceCount, RoundsAndRejects) {
  EXPECT_EQ(sliceCount(11.3, 1.0), 11);
  EXPECT_EQ(sliceCount(11.6, 1.0), 12);
  EXPECT_EQ(sliceCount(11.3, 0.5), 23);
  EXPECT_EQ(sliceCount(11.3, 5.0), 3);  // at least 3 for the central difference
  EXPECT_THROW(sliceCount(10, 0.0), std::invalid_argument);
  EXPECT_THROW(sliceCount(10, -1), std::invalid_argument);
  EXPECT_THROW(sliceCount(10, NAN), std::invalid_argument);
  EXPECT_THROW(sliceCount(10, 10.5), std::invalid_argument);
}

// One bead across a slice boundary gives both slices their overlapped volume; a bead
// straddling the top face puts its image (v1 − Δ̇) into slice 0, and one across the bottom
// face its image (v1 + Δ̇) into the top slice.
TEST(VelocityField, OverlapWeightsAndLeesEdwardsImages) {
  const double R = 0.5, V = 4.0 / 3.0 * std::numbers::pi * R * R * R;
  // L2 = 4, 4 slices of width 1. Bead A at x2 = 1.2 (slices 0 and 1), v1 = 3;
  // bead B at x2 = 3.9 (slice 3 and, through the top face, slice 0), v1 = 5.
  Snapshot s = cellWith({6, 4, 6}, 0.5, {{1, 1.2, 1}, {4, 3.9, 4}});
  s.velocities = {{3, 0, 0}, {5, 0, 0}};
  const double jump = s.cell.offsetRate;  // 2
  VelocityField f = velocityField(s, 4);
  ASSERT_EQ(f.slices(), 4);
  const double a0 = sphereSliceVolume(1.2, R, 0, 1), a1 = V - a0;
  const double b3 = sphereSliceVolume(3.9, R, 3, 4), b0 = V - b3;  // b0: image at x2 = −0.1
  EXPECT_NEAR(f.volume[0], a0 + b0, 1e-14);
  EXPECT_NEAR(f.volume[1], a1, 1e-14);
  EXPECT_EQ(f.volume[2], 0.0);
  EXPECT_NEAR(f.volume[3], b3, 1e-14);
  const double com = 4.0;  // mean v1 of the two beads
  EXPECT_NEAR(f.v1[0], (a0 * 3 + b0 * (5 - jump)) / (a0 + b0) - com, 1e-12);
  EXPECT_NEAR(f.v1[1], 3 - com, 1e-12);
  EXPECT_TRUE(std::isnan(f.v1[2]));
  EXPECT_NEAR(f.v1[3], 5 - com, 1e-12);
  // The mirror case: a bead at x2 = 0.1 sticks out below 0 into the top slice with v1 + Δ̇.
  Snapshot t = cellWith({6, 4, 6}, 0.5, {{1, 0.1, 1}});
  t.velocities = {{1, 0, 0}};
  VelocityField g = velocityField(t, 4);
  EXPECT_NEAR(g.volume[3], sphereSliceVolume(0.1, R, -1, 0), 1e-14);
  EXPECT_NEAR(g.v1[3] - g.v1[0], jump, 1e-12);
}

// An affine flow v1 = γ̇ (x2 − L2/2) in a random gas: local rate 1 in every slice, including
// those next to the Lees-Edwards faces, profile affine; localization ≈ 0.
TEST(VelocityField, AffineFlowHasUnitRate) {
  Configuration cfg = randomGas(3000, 0.3, 4);
  Snapshot s = snapshotOf(cfg);
  const double gd = 0.1, L2 = s.cell.L[1];
  s.cell.offsetRate = gd * L2;
  for (size_t i = 0; i < s.positions.size(); ++i) s.velocities[i] = {gd * (s.positions[i][1] - 0.5 * L2), 0, 0};
  VelocityField f = velocityFieldWidth(s, 1.5);
  EXPECT_EQ(f.slices(), sliceCount(L2, 1.5));
  double sum = 0;
  for (int k = 0; k < f.slices(); ++k) {
    EXPECT_NEAR(f.rate[k], 1.0, 0.05) << k;
    EXPECT_NEAR(f.faceRate[k], 1.0, 0.08) << k;
    sum += f.faceRate[k];
  }
  EXPECT_NEAR(sum / f.slices(), 1.0, 1e-12);  // telescoping: exactly 1 on average
  // v1 ≈ affine at the slice centre (up to the removed centre-of-mass velocity).
  EXPECT_NEAR(f.v1.back() - f.v1.front(), gd * (f.x2.back() - f.x2.front()), 0.03 * gd * L2);
  EXPECT_LT(localization(f).index, 0.01);
}

// A velocity step (plug flow: the lower half at −Δ̇/2, the upper half at +Δ̇/2, the LE jump
// Δ̇ closing the cycle) with no bead across the step: all the shear sits at two faces;
// with the step at the LE face only (all beads at rest) it sits at one face → L = 1.
TEST(Localization, StepProfilesLocalize) {
  const double gd = 0.2;
  std::vector<Vec3> pos;
  for (int k = 0; k < 6; ++k)  // beads centred in slices of width 1 (x2 = k + 0.5, R = 0.5)
    for (int j = 0; j < 4; ++j) pos.push_back({0.5 + j, k + 0.5, 0.5 + j});
  Snapshot rest = cellWith({4, 6, 4}, gd, pos);
  Localization l = localization(velocityField(rest, 6));
  EXPECT_NEAR(l.index, 1.0, 1e-12);
  EXPECT_NEAR(l.participation, 1.0, 1e-12);
  EXPECT_TRUE(l.band);
  EXPECT_NEAR(l.width, 1.0, 1e-12);
  EXPECT_NEAR(std::min(l.position, 6.0 - l.position), 0.0, 1e-9);  // at the x2 = L2 ≡ 0 face
  EXPECT_EQ(l.backflow, 0.0);
}

// The limits and the handling of negative rates.
TEST(Localization, LimitsAndBackflow) {
  EXPECT_NEAR(localization(faces({1, 1, 1, 1, 1})).index, 0.0, 1e-15);
  EXPECT_NEAR(localization(faces({5, 0, 0, 0, 0})).index, 1.0, 1e-15);
  Localization two = localization(faces({0, 2.5, 2.5, 0, 0}));
  EXPECT_NEAR(two.participation, 2.0, 1e-12);
  EXPECT_NEAR(two.index, 3.0 / 4.0, 1e-12);
  EXPECT_TRUE(two.band);
  EXPECT_NEAR(two.position, 2.5, 1e-9);  // between the faces at x2 = 2 and 3
  EXPECT_NEAR(two.width, 2.0, 1e-12);
  // Monotone: concentrating the same total shear raises L.
  const double a = localization(faces({1.5, 1.5, 1, 0.5, 0.5})).index;
  const double b = localization(faces({2.5, 1.5, 0.5, 0.25, 0.25})).index;
  EXPECT_GT(a, 0.0);
  EXPECT_GT(b, a);
  // A backward face: clipped (counted in backflow), L stays in [0, 1].
  Localization back = localization(faces({3, 1, -1, 1, 1}));
  EXPECT_NEAR(back.backflow, 1.0 / 5, 1e-15);
  EXPECT_NEAR(back.participation, 36.0 / 12.0, 1e-12);
  EXPECT_GE(back.index, 0.0);
  EXPECT_LE(back.index, 1.0);
  EXPECT_FALSE(localization(faces({1.2, 1.1, 0.9, 0.8, 1.0})).band);
  EXPECT_TRUE(std::isnan(localization(faces({0, 0, 0})).index));  // no shear: undefined
}

// Window averages: the fields of the snapshots in [γ, γ + Δγ] (nearest start), rates from
// the averaged profile.
TEST(VelocityField, WindowAverage) {
  std::vector<Snapshot> snaps;
  Configuration cfg = randomGas(800, 0.3, 7);
  for (int i = 0; i < 6; ++i) {
    Snapshot s = snapshotOf(cfg);
    s.strain = 0.002 * i + 1e-6 * (i % 2);
    s.cell.offsetRate = 0.1 * s.cell.L[1];
    for (size_t b = 0; b < s.positions.size(); ++b) s.velocities[b] = {double(i), 0, 0};
    snaps.push_back(s);
  }
  SnapshotRange r = windowRange(snaps, 0.0041, 0.004);
  EXPECT_EQ(r.first, 2u);
  EXPECT_EQ(r.last, 4u);
  EXPECT_EQ(windowRange(snaps, 0.0041, 0).last, 2u);
  EXPECT_EQ(windowRange(snaps, 0.0, 1.0).last, 5u);
  VelocityField f = windowField(snaps, 0.0041, 0.004, 1.0);
  EXPECT_EQ(f.snapshots, 3);
  EXPECT_NEAR(f.window, snaps[4].strain - snaps[2].strain, 1e-15);
  VelocityField g = velocityFieldWidth(snaps[3], 1.0);  // same positions: same field (com removed)
  for (int k = 0; k < f.slices(); ++k) EXPECT_NEAR(f.v1[k], g.v1[k], 1e-12);
}
