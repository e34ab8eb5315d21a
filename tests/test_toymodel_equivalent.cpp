// The equivalent slider of a packing (paper Fig. 12b, §III E 3): built from (μ_S, μ_D), its
// simulated static and dynamic friction come back to the packing's values within 2 %.
#include <gtest/gtest.h>

#include <cmath>

#include "beadpack/toymodel/experiments.h"
#include "beadpack/toymodel/profile.h"

using namespace bp::toy;

namespace {
SliderDef slowDef(double H, double L) {
  SliderDef d;
  d.damping = 0.1;
  d.pistonVelocity = 1e-3 * L / std::sqrt(d.mass * H / d.weight);  // I_toy = 1e-3
  return d;
}
}  // namespace

TEST(EquivalentSlider, ShapeHasTheRequestedSlopeFractionAndDrop) {
  auto p = makeEquivalentProfile(0.21, 0.15, 1.0);
  EXPECT_TRUE(p->hasDrop());
  EXPECT_NEAR(p->peakToTrough(), 0.15, 1e-12);           // H = μ_D λ
  EXPECT_NEAR(p->stats().maxSlope, 0.21, 1e-12);         // s = μ_S
  EXPECT_NEAR(p->h(1.0 - 1e-9) - p->h(0.0), 0.15, 1e-8);  // total rise over a period
  // Rising fraction f = μ_D/μ_S: flat before 1 - f (away from the rounded corner), ramp after.
  const double f = 0.15 / 0.21;
  EXPECT_DOUBLE_EQ(p->slope(0.5 * (1 - f)), 0.0);
  EXPECT_DOUBLE_EQ(p->slope(1 - f + 0.05), 0.21);
  // The slope never exceeds μ_S and is continuous across the rounded corner.
  double prev = p->slope(0.0);
  for (int k = 1; k < 10000; ++k) {
    const double s = p->slope(k * 1e-4);
    EXPECT_LE(s, 0.21 + 1e-12);
    EXPECT_LT(std::abs(s - prev), 0.01);
    prev = s;
  }
}

TEST(EquivalentSlider, RoundTripThroughTheSliderWithinTwoPercent) {
  const double cases[5][2] = {{0.21, 0.15}, {0.169, 0.1457}, {0.3, 0.1}, {0.25, 0.2184}, {0.3, 0.28}};
  for (auto& c : cases) {
    auto p = makeEquivalentProfile(c[0], c[1], 1.0);
    const SliderDef d = slowDef(p->peakToTrough(), 1.0);
    StaticFrictionResult st = measureStaticFriction(p, d);
    DynamicResult dy = measureDynamicFriction(p, d, {2, 8});
    EXPECT_NEAR(st.muStatic / c[0], 1.0, 0.02) << c[0] << " " << c[1];
    EXPECT_NEAR(dy.muDynamic / c[1], 1.0, 0.02) << c[0] << " " << c[1];
    EXPECT_NEAR(dy.meanVerticalVelocity, 0.0, 1e-9) << "friction without dilatancy";
  }
}

TEST(EquivalentSlider, EqualCoefficientsGiveTheSawtooth) {
  auto p = makeEquivalentProfile(0.2, 0.2, 1.0);
  auto saw = makeSawtoothProfile(0.2, 1.0);
  for (double x : {0.1, 0.37, 0.8, 1.6}) EXPECT_NEAR(p->h(x), saw->h(x), 1e-12);
}

TEST(EquivalentSlider, RejectsDynamicAboveStaticAndNonPositive) {
  EXPECT_THROW(makeEquivalentProfile(0.1, 0.2, 1.0), std::invalid_argument);
  EXPECT_THROW(makeEquivalentProfile(0.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(makeEquivalentProfile(0.2, -0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(makeEquivalentProfile(NAN, 0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(parseProfileSpec("equivalent:0.2"), std::invalid_argument);
  EXPECT_EQ(parseProfileSpec("equivalent:0.2,0.1").kind, "equivalent");
}
