// The Lees-Edwards periodic cell: minimum image, wrap, image velocities.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "beadpack/cell.h"
#include "beadpack/scene.h"

using namespace bp;

namespace {
// Nearest image by brute force over shifts k in [-3, 3]³.
Vec3 bruteForceImage(const PeriodicCell& c, const Vec3& dr) {
  Vec3 best = dr;
  double bestD = 1e300;
  for (int k1 = -3; k1 <= 3; ++k1)
    for (int k2 = -3; k2 <= 3; ++k2)
      for (int k3 = -3; k3 <= 3; ++k3) {
        Vec3 s = c.shiftVector(Image{{k1, k2, k3}});
        Vec3 d = dr + s;
        if (dot(d, d) < bestD) { bestD = dot(d, d); best = d; }
      }
  return best;
}
}  // namespace

TEST(PeriodicCell, MinimumImageMatchesBruteForceUnderShear) {
  PeriodicCell c;
  c.L = {7.3, 6.1, 5.7};
  Rng rng(42);
  for (double frac : {0.0, 0.3, 0.5, 0.99, 17.37 /* many wraps */, -4.81}) {
    c.offset = frac * c.L[0];
    for (int t = 0; t < 2000; ++t) {
      // Points in the cell; separations then cover every image row.
      Vec3 a{rng.uniform() * c.L[0], rng.uniform() * c.L[1], rng.uniform() * c.L[2]};
      Vec3 b{rng.uniform() * c.L[0], rng.uniform() * c.L[1], rng.uniform() * c.L[2]};
      Vec3 dr = b - a;
      Vec3 bf = bruteForceImage(c, dr);
      Vec3 mi = dr;
      c.minimumImage(mi);
      // Exact whenever the nearest image is within half the smallest edge (the contract);
      // beyond that the brute force may find a different but equally valid image.
      if (norm(bf) < 0.5 * 5.7) {
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(mi[k], bf[k], 1e-12) << "offset " << frac;
      }
      EXPECT_LE(std::abs(mi[1]), 0.5 * c.L[1] + 1e-12);
      EXPECT_LE(std::abs(mi[0]), 0.5 * c.L[0] + 1e-12);
    }
  }
}

TEST(PeriodicCell, WrapBringsPointsInsideAndIsAnImage) {
  PeriodicCell c;
  c.L = {5, 4, 3};
  c.offset = 1.7;
  Rng rng(7);
  for (int t = 0; t < 1000; ++t) {
    Vec3 r{(rng.uniform() - 0.5) * 40, (rng.uniform() - 0.5) * 40, (rng.uniform() - 0.5) * 40};
    Vec3 w = r;
    Image im = c.wrap(w);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(w[k], 0.0);
      EXPECT_LT(w[k], c.L[k]);
    }
    Vec3 back = r + c.shiftVector(im);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], w[k], 1e-12);
  }
}

// The image above (k2 = +1) moves with +Δ̇ along 1: a bead just above the top face seen
// from just below the bottom face approaches with the shear flow's velocity jump.
TEST(PeriodicCell, ImageVelocityJumpHasShearSign) {
  PeriodicCell c;
  c.L = {5, 4, 3};
  c.offsetRate = 0.4;  // γ̇ = 0.1 > 0: v1 grows with x2
  EXPECT_DOUBLE_EQ(c.shearRate(), 0.1);
  Vec3 top{1, 3.9, 1}, bottom{1, 0.1, 1};
  Vec3 dr = bottom - top;  // from the top bead to the bottom one
  Image im = c.minimumImage(dr);
  EXPECT_EQ(im.k[1], 1);  // the bottom bead's nearest image is the one above
  EXPECT_NEAR(dr[1], 0.2, 1e-12);
  Vec3 dv = c.shiftVelocity(im);
  // Affine flow v1 = γ̇ x2: the image at x2 = 4.1 moves at +γ̇ L2 relative to its original.
  EXPECT_DOUBLE_EQ(dv[0], 0.4);
  EXPECT_DOUBLE_EQ(c.scaledShiftRate(im)[0], 0.4 / 5);
}

TEST(PeriodicCell, ImageCodesRoundTrip) {
  std::set<int> codes;
  for (int a = -2; a <= 2; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int d = -1; d <= 1; ++d) {
        Image im{{a, b, d}};
        Image back = Image::fromCode(im.code());
        EXPECT_EQ(back.k, im.k);
        EXPECT_LT(im.code(), kImageCodes);
        codes.insert(im.code());
      }
  EXPECT_EQ(int(codes.size()), kImageCodes);
  EXPECT_EQ(Image{}.code(), 22);
}
