// Third-order Gear predictor-corrector: convergence order on a harmonic oscillator.
#include <gtest/gtest.h>

#include <cmath>

#include "beadpack/gear.h"

using namespace bp;

namespace {
// x'' = -ω² x, x(0) = 1, x'(0) = 0, integrated to t = T; returns |x(T) - cos ωT|.
double oscillatorError(double dt, double T) {
  const double w2 = 1.0;
  gear::Scalar g;
  g.x[0] = 1.0;
  g.x[1] = 0.0;
  g.x[2] = 0.5 * dt * dt * (-w2 * 1.0);
  g.x[3] = 0.0;  // x''' (0) = 0
  const int n = int(std::lround(T / dt));
  for (int k = 0; k < n; ++k) {
    g.predict();
    g.correct(-w2 * g.x[0], 0.5 * dt * dt);
  }
  return std::abs(g.x[0] - std::cos(n * dt));
}
}  // namespace

// The four-value ("third-order": derivatives up to x⃛) Gear corrector with coefficients
// (1/6, 5/6, 1, 1/3) for second-order equations has local error O(Δt⁵), so the position
// error at a fixed time falls as Δt⁴ (Gear 1971; Allen & Tildesley §3.2).
TEST(Gear, ConvergesAtItsTheoreticalOrderOnHarmonicOscillator) {
  const double T = 10.0;
  double e1 = oscillatorError(0.02, T), e2 = oscillatorError(0.01, T), e3 = oscillatorError(0.005, T);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  EXPECT_NEAR(p1, 4.0, 0.2) << e1 << " " << e2;
  EXPECT_NEAR(p2, 4.0, 0.2) << e2 << " " << e3;
}

namespace {
// Pendulum x'' = -sin x from x = 1 at rest, to t = 10 (third derivative 0 at t = 0).
double pendulum(double dt) {
  gear::Scalar g;
  g.x[0] = 1.0;
  g.x[2] = 0.5 * dt * dt * (-std::sin(1.0));
  const int n = int(std::lround(10.0 / dt));
  for (int k = 0; k < n; ++k) {
    g.predict();
    g.correct(-std::sin(g.x[0]), 0.5 * dt * dt);
  }
  return g.x[0];
}
}  // namespace

TEST(Gear, ConvergesAtItsTheoreticalOrderOnNonlinearPendulum) {
  const double ref = pendulum(0.0005);
  const double e1 = std::abs(pendulum(0.02) - ref), e2 = std::abs(pendulum(0.01) - ref),
               e3 = std::abs(pendulum(0.005) - ref);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.45);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.45);
}

TEST(Gear, RescaleKeepsPhysicalDerivatives) {
  gear::Scalar g;
  g.x[0] = 1; g.x[1] = 0.1; g.x[2] = 0.01; g.x[3] = 0.001;  // at dt = 0.1
  const double v = g.x[1] / 0.1, a = 2 * g.x[2] / 0.01, j = 6 * g.x[3] / 0.001;
  g.rescale(0.5);  // dt = 0.05
  EXPECT_DOUBLE_EQ(g.x[1] / 0.05, v);
  EXPECT_DOUBLE_EQ(2 * g.x[2] / 0.0025, a);
  EXPECT_NEAR(6 * g.x[3] / 0.000125, j, 1e-12);
}
