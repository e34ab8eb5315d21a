// The bumpy slider (paper §III E 3, Fig. 12): μ_S, μ_D, no dilatancy, energy balance, take-off.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "beadpack/toymodel/experiments.h"
#include "beadpack/toymodel/slider.h"

using namespace bp::toy;
constexpr double kPi = std::numbers::pi;

namespace {
// A def whose piston speed gives the inertia number I on a profile of height H, wavelength L.
SliderDef defAt(double I, double H, double L, double damping = 0.1, double mu0 = 0) {
  SliderDef d;
  d.damping = damping;
  d.friction = mu0;
  d.pistonVelocity = I * L / std::sqrt(d.mass * H / d.weight);
  return d;
}
}  // namespace

TEST(ToySlider, SineStaticFrictionIsPiHOverLambda) {
  for (auto [H, L] : {std::pair{0.1, 1.0}, std::pair{0.05, 2.0}}) {
    auto p = makeSineProfile(H, L);
    auto r = measureStaticFriction(p, defAt(1e-3, H, L));
    EXPECT_NEAR(r.muStatic, kPi * H / L, 1e-4);
    EXPECT_NEAR(r.muStaticExpected, kPi * H / L, 1e-12);
    // The slider lost equilibrium at the inflection point S (max slope), a quarter period
    // after the valley bottom.
    double s = std::fmod(r.position, L);
    EXPECT_NEAR(std::min(s, L - s), 0.0, 2e-3 * L);
  }
}

TEST(ToySlider, SineDynamicFrictionSlowLimitIsHOverLambda) {
  auto p = makeSineProfile(0.1, 1.0);
  auto r = measureDynamicFriction(p, defAt(1e-3, 0.1, 1.0), {2, 10});
  EXPECT_NEAR(r.inertia, 1e-3, 1e-12);
  EXPECT_NEAR(r.muDynamic / 0.1, 1.0, 0.01);
  EXPECT_GT(r.muDynamic, 0.1);  // the viscous excess is positive
  EXPECT_LT(r.muDynamic, 0.5 * kPi * 0.1);  // μ_D well below μ_S = πH/λ
  EXPECT_EQ(r.takeoffs, 0);
}

TEST(ToySlider, SawtoothDynamicEqualsStatic) {
  auto p = makeSawtoothProfile(0.1, 1.0);
  const SliderDef d = defAt(1e-4, 0.1, 1.0);
  auto st = measureStaticFriction(p, d);
  auto dy = measureDynamicFriction(p, d, {2, 10});
  EXPECT_NEAR(st.muStatic, 0.1, 1e-6);
  EXPECT_NEAR(dy.muDynamic / st.muStatic, 1.0, 0.01);
  EXPECT_EQ(dy.takeoffs, 10);  // falls off the cliff once per period
}

TEST(ToySlider, DynamicFrictionIndependentOfDamping) {
  auto p = makeSineProfile(0.1, 1.0);
  auto lo = measureDynamicFriction(p, defAt(1e-4, 0.1, 1.0, 0.05), {2, 6});
  auto hi = measureDynamicFriction(p, defAt(1e-4, 0.1, 1.0, 0.5), {2, 6});
  EXPECT_NEAR(lo.muDynamic / hi.muDynamic, 1.0, 0.01);
  EXPECT_NEAR(lo.muDynamic / 0.1, 1.0, 0.01);
  EXPECT_NEAR(hi.muDynamic / 0.1, 1.0, 0.01);
}

TEST(ToySlider, FrictionWithoutDilatancy) {
  auto p = makeSineProfile(0.1, 1.0);
  const SliderDef d = defAt(1e-3, 0.1, 1.0);
  auto r = measureDynamicFriction(p, d, {2, 8});
  // The slider climbs at ≈ V·2H/λ while pushed, but over whole periods its height is periodic.
  EXPECT_GT(r.meanRiseVelocity, 0.1 * d.pistonVelocity);
  EXPECT_LT(std::abs(r.meanVerticalVelocity), 1e-9 * d.pistonVelocity);
  EXPECT_GT(r.muDynamic, 0.09);  // and yet it has friction
}

TEST(ToySlider, StaticFrictionAngleIsPhi0PlusSlopeAngle) {
  {
    auto p = makeSineProfile(0.1, 1.0);
    auto r = measureStaticFriction(p, defAt(1e-3, 0.1, 1.0, 0.1, 0.2));
    const double expected = std::tan(std::atan(0.2) + std::atan(kPi * 0.1));
    EXPECT_NEAR(r.muStaticExpected, expected, 1e-12);
    EXPECT_NEAR(r.muStatic, expected, 1e-4);
    EXPECT_GT(r.muStatic, kPi * 0.1 + 0.2);  // more than slope + μ0 (tan of a sum)
  }
  {
    auto p = makeSawtoothProfile(0.2, 1.0);
    auto r = measureStaticFriction(p, defAt(1e-3, 0.2, 1.0, 0.1, 0.3));
    EXPECT_NEAR(r.muStatic, std::tan(std::atan(0.3) + std::atan(0.2)), 1e-4);
  }
}

TEST(ToySlider, EnergyBalanceCloses) {
  struct Case { std::shared_ptr<const Profile> p; SliderDef d; };
  const Case cases[] = {
      {makeSineProfile(0.1, 1.0), defAt(1e-3, 0.1, 1.0)},
      {makeSineProfile(0.1, 1.0), defAt(0.05, 0.1, 1.0, 0.3, 0.15)},  // Coulomb friction
      {makeSawtoothProfile(0.1, 1.0), defAt(0.02, 0.1, 1.0)},         // drops and landings
      {makeSineProfile(0.3, 1.0), defAt(0.6, 0.3, 1.0, 0.05)},        // take-offs
  };
  for (const auto& c : cases) {
    auto r = measureDynamicFriction(c.p, c.d, {1, 4});
    EXPECT_LT(r.energyBalanceError, 1e-6) << c.p->describe();
    EXPECT_NEAR(r.work, r.dissipated + r.energyChange, 1e-6 * r.work);
    EXPECT_GT(r.dissipated, 0.5 * r.work);
  }
  // Step by step, losses never go negative.
  Slider s(makeSawtoothProfile(0.1, 1.0), defAt(0.05, 0.1, 1.0));
  s.startPiston();
  double last = 0;
  for (int i = 0; i < 200; ++i) {
    s.step(0.05 * s.profile().wavelength() / s.def().pistonVelocity);
    EXPECT_GE(s.state().impactLoss, last - 1e-15);
    last = s.state().impactLoss;
  }
  EXPECT_LT(s.energyBalanceError(), 1e-6);
}

TEST(ToySlider, SteepProfileAtHighVelocityTakesOff) {
  auto p = makeSineProfile(0.3, 1.0);
  // Pushed over a crest of curvature (H/2)(2π/λ)² at speed V, N < 0 once I_toy > 1/(π√2) ≈ 0.225.
  auto fast = measureDynamicFriction(p, defAt(0.3, 0.3, 1.0), {1, 5});
  EXPECT_EQ(fast.takeoffs, 5);  // one flight over every crest
  auto below = measureDynamicFriction(p, defAt(0.2, 0.3, 1.0), {1, 5});
  EXPECT_EQ(below.takeoffs, 0);
  auto slow = measureDynamicFriction(p, defAt(1e-3, 0.3, 1.0), {1, 5});
  EXPECT_EQ(slow.takeoffs, 0);
}

TEST(ToySlider, PistonIsUnilateral) {
  Slider s(makeSineProfile(0.1, 1.0), defAt(1e-2, 0.1, 1.0));
  s.startPiston();
  double maxLead = 0, minP = 1e9;
  const double dt = 0.002 / s.def().pistonVelocity;
  for (int i = 0; i < 2000; ++i) {
    s.step(dt);
    const auto f = s.forces();
    minP = std::min(minP, f.piston);
    maxLead = std::max(maxLead, s.state().position.x - s.state().pistonX);
    EXPECT_GE(s.state().position.x - s.state().pistonX, -1e-9);
  }
  EXPECT_GE(minP, -1e-12);   // never pulls
  EXPECT_GT(maxLead, 0.1);   // the slider runs ahead down the slopes
}

TEST(ToySlider, UndampedMotionConservesEnergy) {
  SliderDef d;
  d.damping = 0;
  auto p = makeSineProfile(0.1, 1.0);
  Slider s(p, d, p->stats().lowestX + 0.2);
  const double E0 = s.mechanicalEnergy();
  s.step(200 * s.timeScale());
  EXPECT_NEAR(s.mechanicalEnergy(), E0, 1e-8 * d.weight * 0.1);  // ~45 oscillations
  EXPECT_NE(s.state().position.x, p->stats().lowestX + 0.2);
}

TEST(ToySlider, CopiesStepIdentically) {
  Slider a(makeSawtoothProfile(0.1, 1.0), defAt(0.05, 0.1, 1.0));
  a.startPiston();
  Slider b = a;
  for (int i = 0; i < 50; ++i) {
    a.step(0.37);
    b.step(0.37);
  }
  EXPECT_EQ(a.state().position.x, b.state().position.x);
  EXPECT_EQ(a.state().position.y, b.state().position.y);
  EXPECT_EQ(a.state().driveWork, b.state().driveWork);
  EXPECT_EQ(a.state().takeoffs, b.state().takeoffs);
}

TEST(ToySlider, UserProfilesMatchAnalyticValues) {
  // A single-hump two-harmonic Fourier profile, and a spline table of a sine.
  auto f = makeFourierProfile({0.0, 0.05, 0.0, 0.01}, 1.0);
  ASSERT_EQ(f->stats().humps, 1);
  const double H = f->peakToTrough();
  const SliderDef d = defAt(1e-4, H, 1.0);
  EXPECT_NEAR(measureStaticFriction(f, d).muStatic, f->stats().maxSlope, 1e-4);
  EXPECT_NEAR(measureDynamicFriction(f, d, {2, 5}).muDynamic / H, 1.0, 0.01);

  std::vector<double> x, h;
  for (int i = 0; i <= 48; ++i) {
    x.push_back(i / 48.0);
    h.push_back(0.05 * std::sin(2 * kPi * i / 48.0));
  }
  h.back() = h.front();
  auto t = makeTableProfile(x, h);
  EXPECT_NEAR(measureStaticFriction(t, d).muStatic, kPi * 0.1, 1e-3);
  EXPECT_NEAR(measureDynamicFriction(t, d, {2, 5}).muDynamic / 0.1, 1.0, 0.01);
}

TEST(ToySlider, RejectsWedgingFriction) {
  EXPECT_THROW(Slider(makeSawtoothProfile(0.5, 1.0), defAt(1e-3, 0.5, 1.0, 0.1, 2.5)),
               std::invalid_argument);
}
