// Frame description of the slider for the renderer and the GUI (no GL).
#include <gtest/gtest.h>

#include <cmath>

#include "beadpack/toymodel/slider_frame.h"

using namespace bp::toy;

TEST(ToyFrame, SawtoothWindowHasVerticalDropsAndPiston) {
  auto p = makeSawtoothProfile(0.1, 1.0);
  SliderDef d;
  d.pistonVelocity = 0.01;
  Slider s(p, d);
  s.startPiston();
  s.step(0.4 / d.pistonVelocity);  // 0.4 λ up the ramp, pushed
  FrameDef fd;
  fd.windowPeriods = 3;
  fd.samplesPerPeriod = 50;
  const SliderFrame f = buildSliderFrame(s, fd);
  EXPECT_NEAR(f.windowRight - f.windowLeft, 3.0, 1e-12);
  EXPECT_NEAR(0.5 * (f.windowLeft + f.windowRight), s.state().position.x, 1e-12);
  ASSERT_GE(f.profile.size(), 151u);
  int drops = 0;
  for (size_t i = 1; i < f.profile.size(); ++i) {
    EXPECT_GE(f.profile[i].x, f.profile[i - 1].x);
    if (f.profile[i].x == f.profile[i - 1].x) {
      ++drops;
      EXPECT_NEAR(f.profile[i - 1].y - f.profile[i].y, 0.1, 1e-9);  // a vertical drop of H
      EXPECT_NEAR(f.profile[i].x, std::round(f.profile[i].x), 1e-12);
    }
  }
  EXPECT_EQ(drops, 3);  // window [-1.1, 1.9]: drops at x = -1, 0, 1
  EXPECT_TRUE(f.hasPiston);
  EXPECT_TRUE(f.pistonTouching);
  EXPECT_DOUBLE_EQ(f.pistonX, s.state().position.x);
  EXPECT_DOUBLE_EQ(f.slider.y, p->h(s.state().position.x));
  EXPECT_EQ(f.drive.label, "P");
  EXPECT_TRUE(f.drive.visible);
  EXPECT_NEAR(f.muApplied, s.forces().piston / d.weight, 1e-15);
  EXPECT_NEAR(f.muApplied, 0.1, 0.01);  // P ≈ W h′ on the ramp
  EXPECT_NEAR(f.travel, 0.4, 1e-12);
  EXPECT_NEAR(f.muStaticExpected, 0.1, 1e-15);
  // Default scale: 0.25 λ per W.
  EXPECT_NEAR(f.weight.vector.y, -0.25, 1e-15);
  EXPECT_DOUBLE_EQ(f.weight.vector.x, 0);
  ASSERT_FALSE(f.trace.empty());
  EXPECT_DOUBLE_EQ(f.trace.back().x, s.state().position.x);
  for (const Vec2& q : f.trace) EXPECT_GE(q.x, f.windowLeft);
}

TEST(ToyFrame, ForceDriveAtRestReactionBalances) {
  auto p = makeSineProfile(0.1, 1.0);
  Slider s(p, defaultSliderDef());
  s.setForce(0.2);
  ASSERT_EQ(s.relax(3, 1e4 * s.timeScale()), RelaxOutcome::Equilibrium);
  FrameDef fd;
  fd.forceScale = 2.0;
  const SliderFrame f = buildSliderFrame(s, fd);
  EXPECT_FALSE(f.hasPiston);
  EXPECT_EQ(f.drive.label, "F");
  EXPECT_NEAR(f.drive.vector.x, 0.4, 1e-15);
  // R + W + F = 0 at equilibrium, and R leans from the vertical by atan(F/W) (Fig. 12a).
  EXPECT_NEAR(f.reaction.vector.x + f.weight.vector.x + f.drive.vector.x, 0, 1e-8);
  EXPECT_NEAR(f.reaction.vector.y + f.weight.vector.y + f.drive.vector.y, 0, 1e-8);
  EXPECT_NEAR(p->slope(f.slider.x), 0.2, 1e-8);
  EXPECT_NEAR(f.muApplied, 0.2, 1e-15);
  EXPECT_EQ(f.contact, ContactState::Slide);
}

TEST(ToyFrame, FlightHasNoReaction) {
  auto p = makeSineProfile(0.3, 1.0);
  SliderDef d;
  d.pistonVelocity = 0.6 / std::sqrt(0.3);
  Slider s(p, d);
  s.startPiston();
  bool sawFlight = false;
  for (int i = 0; i < 4000 && !sawFlight; ++i) {
    s.step(0.001 / d.pistonVelocity);
    if (s.state().contact == ContactState::Flight) {
      sawFlight = true;
      const SliderFrame f = buildSliderFrame(s);
      EXPECT_FALSE(f.reaction.visible);
      EXPECT_GT(f.slider.y, p->h(f.slider.x));
      EXPECT_EQ(f.contact, ContactState::Flight);
    }
  }
  EXPECT_TRUE(sawFlight);
  EXPECT_THROW(buildSliderFrame(s, FrameDef{0, 10, 0}), std::invalid_argument);
}
