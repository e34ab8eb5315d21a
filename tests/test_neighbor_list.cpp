// Verlet list against brute force, under Lees-Edwards offsets and edge changes; and the
// System's list staying complete while a sheared, compressing packing evolves.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>
#include <utility>

#include "beadpack/neighbor_list.h"
#include "beadpack/procedures.h"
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
      EXPECT_FALSE(nl.thinCell());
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

TEST(NeighborList, FewBinsPerAxisStillGiveTheNearestImages) {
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
  EXPECT_TRUE(nl.thinCell());
  EXPECT_EQ(listPairs(nl), bruteForcePairs(p, c, 1.2));
}

TEST(NeighborList, RejectsCellTooSmallForCutoff) {
  PeriodicCell c;
  c.L = {1.1, 5, 5};
  double x[2] = {0.1, 1.0}, y[2] = {1, 1}, z[2] = {1, 1};
  NeighborList nl;
  EXPECT_THROW(nl.build(x, y, z, 2, c, 1.2), std::invalid_argument);
}

namespace {
// Interactions (i < j, image k of j) within rc, found by trying every image in a wide range.
using ImagePairSet = std::set<std::tuple<uint32_t, uint32_t, int, int, int>>;
ImagePairSet bruteForceImagePairs(const std::vector<Vec3>& p, const PeriodicCell& c, double rc) {
  ImagePairSet s;
  for (uint32_t i = 0; i < p.size(); ++i)
    for (uint32_t j = i + 1; j < p.size(); ++j)
      for (int k1 = -4; k1 <= 4; ++k1)
        for (int k2 = -3; k2 <= 3; ++k2)
          for (int k3 = -3; k3 <= 3; ++k3) {
            const Vec3 dr = p[j] - p[i] + c.shiftVector(Image{{k1, k2, k3}});
            if (dot(dr, dr) < rc * rc) s.insert({i, j, k1, k2, k3});
          }
  return s;
}
// The list's interactions in the same form: (j, i, -k) is the same interaction as (i, j, k).
ImagePairSet listImagePairs(const NeighborList& nl) {
  ImagePairSet s;
  for (uint32_t i = 0; i < nl.size(); ++i)
    for (uint32_t q = nl.start[i]; q < nl.start[i + 1]; ++q) {
      const uint32_t j = nl.neighbor[q];
      const Image im = Image::fromCode(nl.image[q]);
      if (i < j) s.insert({i, j, im.k[0], im.k[1], im.k[2]});
      else s.insert({j, i, -im.k[0], -im.k[1], -im.k[2]});
    }
  return s;
}
}  // namespace

// A cell that flows under stress control can become thinner than two cut-offs along any
// axis (procedure S, §II B 3): a pair then interacts through several images, each listed.
TEST(NeighborList, ThinCellsListEveryImageWithinTheCutoff) {
  Rng rng(17);
  const double rc = 1.2;
  const Vec3 shapes[] = {{1.3, 7.0, 6.5}, {7.2, 1.5, 6.1}, {6.3, 6.9, 1.25}, {2.1, 1.9, 9.0}, {1.7, 2.3, 2.2}};
  for (const Vec3& L : shapes) {
    bool doubleImage = false;  // some pair listed with two images (possible at offset 0)
    for (double frac : {0.0, 0.29, 0.5, -0.41}) {
      PeriodicCell c;
      c.L = L;
      c.offset = frac * L[0];
      const uint32_t n = 120;
      std::vector<Vec3> p(n);
      std::vector<double> x(n), y(n), z(n);
      for (uint32_t i = 0; i < n; ++i) {
        p[i] = {rng.uniform() * L[0], rng.uniform() * L[1], rng.uniform() * L[2]};
        x[i] = p[i][0]; y[i] = p[i][1]; z[i] = p[i][2];
      }
      NeighborList nl;
      nl.build(x.data(), y.data(), z.data(), n, c, rc);
      EXPECT_TRUE(nl.thinCell());
      const ImagePairSet expected = bruteForceImagePairs(p, c, rc);
      const ImagePairSet got = listImagePairs(nl);
      EXPECT_EQ(got.size(), nl.pairCount()) << "an interaction listed twice";
      EXPECT_EQ(got, expected) << "L = " << L[0] << " " << L[1] << " " << L[2] << " offset " << frac;
      std::set<std::pair<uint32_t, uint32_t>> pairs;
      for (const auto& t : got) pairs.insert({std::get<0>(t), std::get<1>(t)});
      doubleImage = doubleImage || pairs.size() < got.size();
    }
    EXPECT_TRUE(doubleImage) << "no pair with two images: the case is not exercised, L = " << L[0] << " "
                             << L[1] << " " << L[2];
  }
}

// The System in a thin cell: every geometric contact, through every image, is one the
// engine knows (same pair, same branch vector), and the contact forces balance.
TEST(NeighborList, SystemInAThinCellFindsContactsThroughEveryImage) {
  Configuration cfg = randomGas(60, 0.3, 4);
  const double V = cfg.cell.volume();
  // Squash the cubic gas cell into a slab 1.6 thick along 3, same volume, beads rescaled.
  const Vec3 L0 = cfg.cell.L;
  PeriodicCell c = cfg.cell;
  c.L = {std::sqrt(V / 1.6), std::sqrt(V / 1.6), 1.6};
  for (auto& r : cfg.positions)
    for (int a = 0; a < 3; ++a) r[a] *= c.L[a] / L0[a];
  SystemDef def;
  def.material.stiffnessNumber = 1000;
  System sys(def, c, cfg.positions);
  ControlDef ctl;  // σ11 = σ22 = 2 (the slab's thin edge L3 stays as it is), then the shear
  ctl.stressControlled = {true, true, false};
  ctl.targetStress = {2, 2, 2};
  sys.setControl(ctl);
  sys.step(3000);
  sys.setControl(shearRateControl(0.3, 2.0));
  size_t doubleImage = 0;
  for (int round = 0; round < 6; ++round) {
    sys.step(300);
    const PeriodicCell cc = sys.cell();
    ASSERT_LT(cc.L[2], 2.0);
    const auto p = sys.positions();
    // Geometric contacts (i < j, branch vector to j's image) by brute force over images.
    std::vector<std::pair<std::pair<uint32_t, uint32_t>, Vec3>> geometric;
    for (const auto& t : bruteForceImagePairs(p, cc, 1.0)) {
      const uint32_t i = std::get<0>(t), j = std::get<1>(t);
      geometric.push_back({{i, j}, p[j] - p[i] + cc.shiftVector(Image{{std::get<2>(t), std::get<3>(t), std::get<4>(t)}})});
    }
    const auto engine = sys.contacts();
    EXPECT_EQ(engine.size(), geometric.size()) << "round " << round;
    std::set<std::pair<uint32_t, uint32_t>> pairs;
    for (const auto& [ij, dr] : geometric) {
      bool found = false;
      for (const Contact& ct : engine) {
        const bool same = ct.i == ij.first && ct.j == ij.second, swapped = ct.i == ij.second && ct.j == ij.first;
        if ((same && norm(ct.branch - dr) < 1e-9) || (swapped && norm(ct.branch + dr) < 1e-9)) found = true;
      }
      EXPECT_TRUE(found) << "round " << round << ": contact " << ij.first << "-" << ij.second << " missed";
      if (!pairs.insert(ij).second) ++doubleImage;
    }
    Vec3 total{0, 0, 0};
    for (const Vec3& f : sys.forces()) total = total + f;
    EXPECT_LT(norm(total), 1e-9 * (1 + double(engine.size())));
  }
  EXPECT_GT(doubleImage, 0u) << "no pair in contact through two images: the thin case is not exercised";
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
  sys.setControl(isotropicControl(5.0));
  sys.step(6000);  // compress into contact
  EXPECT_GT(sys.observables().contacts, 300u);
  sys.setControl(shearRateControl(0.5, 5.0));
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
