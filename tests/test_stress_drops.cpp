// The one definition of a stress drop (analysis/stress_drops.h): procedure Q's fixed step rule
// (analyze) and the noise rule of a dynamic series (the analogy view), both through
// analysis::detectStressDrops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "beadpack/analysis/stress_drops.h"
#include "series_fixture.h"

using namespace bp::analysis;

namespace {
using bp::fixture::sawSeries;

std::vector<StressDrop> noiseDrops(const std::vector<double>& mu, double sigmas = 2.5, double minRelative = 0.02) {
  return detectStressDrops({.mu = mu}, noiseRule(mu, sigmas, minRelative));
}
}  // namespace

TEST(StressDrops, NoiseRuleFindsTheSharpFallsOfASawtooth) {
  const std::vector<size_t> after = {20, 45, 71};
  auto mu = sawSeries(100, after);
  auto drops = noiseDrops(mu);
  ASSERT_EQ(drops.size(), after.size());
  for (size_t k = 0; k < after.size(); ++k) {
    // The fall is the increment after index `after`: the drop starts at that sample (or the one
    // before, when a wiggle already points down).
    EXPECT_GE(drops[k].begin + 1, after[k]);
    EXPECT_LE(drops[k].begin, after[k]);
    EXPECT_GT(drops[k].end, drops[k].begin);
    EXPECT_EQ(drops[k].dmu, mu[drops[k].begin] - mu[drops[k].end]);
    EXPECT_GT(drops[k].dmu, 0.04);
    EXPECT_EQ(drops[k].strain, 0.0);  // no strain column given
  }
}

TEST(StressDrops, NoiseRuleIgnoresARiseAndSmallNoise) {
  std::vector<double> rise, noise;
  for (int i = 0; i < 50; ++i) rise.push_back(0.1 + 0.001 * i);
  EXPECT_TRUE(noiseDrops(rise).empty());
  // Noise of relative amplitude 0.5 %: every fall is below 2 % of the mean.
  for (int i = 0; i < 50; ++i) noise.push_back(0.2 * (1 + 0.005 * std::sin(2.3 * i)));
  EXPECT_TRUE(noiseDrops(noise).empty());
  // ... but counted once the relative floor is lowered (the σ test alone is not met by every
  // wiggle, so fewer drops than wiggles).
  auto d = noiseDrops(noise, 0.5, 0);
  EXPECT_FALSE(d.empty());
  EXPECT_LT(d.size(), 25u);
  // Fewer than two finite increments: the rule passes nothing.
  EXPECT_TRUE(std::isinf(noiseRule(std::vector<double>{0.3, 0.1}).minFall));
  EXPECT_TRUE(noiseDrops({0.3, 0.1}).empty());
}

TEST(StressDrops, NonFiniteSamplesBreakRunsUnderEitherRule) {
  auto mu = sawSeries(60, {30});
  auto clean = noiseDrops(mu);
  ASSERT_EQ(clean.size(), 1u);
  mu[clean[0].end] = NAN;  // the fall now ends at a hole: the run stops before it
  for (const StressDrop& d : noiseDrops(mu)) {
    EXPECT_TRUE(std::isfinite(mu[d.begin]));
    EXPECT_TRUE(std::isfinite(mu[d.end]));
  }
  // The fixed rule too (a NaN is never a fall), and the detection ends.
  std::vector<double> q{0.10, 0.11, NAN, 0.05, 0.04, 0.05};
  auto d = detectStressDrops({.mu = q}, fixedStepRule(1e-3));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].begin, 3u);
  EXPECT_EQ(d[0].end, 4u);
}

// Procedure Q's rule: every step whose μ fell by more than the threshold is plastic, and
// consecutive plastic steps are one drop, with the energy released and the most beads moved.
TEST(StressDrops, FixedStepRuleMergesConsecutiveFalls) {
  std::vector<double> g{0, 1, 2, 3, 4, 5, 6}, mu{0.10, 0.11, 0.12, 0.09, 0.07, 0.08, 0.0795};
  std::vector<double> U{1, 2, 3, 1.5, 1.0, 1.2, 1.19}, mv{0, 0, 0, 10, 30, 0, 0};
  auto d = detectStressDrops({.mu = mu, .strain = g, .energy = U, .moved = mv}, fixedStepRule(1e-3));
  ASSERT_EQ(d.size(), 1u);  // the fall of 5e-4 at the end is below the threshold
  EXPECT_EQ(d[0].begin, 2u);
  EXPECT_EQ(d[0].end, 4u);
  EXPECT_EQ(d[0].strain, 2.0);
  EXPECT_NEAR(d[0].dmu, 0.05, 1e-12);
  EXPECT_NEAR(d[0].energyReleased, 2.0, 1e-12);
  EXPECT_EQ(d[0].moved, 30u);
  // A lower threshold counts the last fall as well.
  EXPECT_EQ(detectStressDrops({.mu = mu}, fixedStepRule(1e-4)).size(), 2u);
  // A column of another length is an error.
  std::vector<double> shortColumn{0, 1};
  EXPECT_THROW(detectStressDrops({.mu = mu, .energy = shortColumn}, fixedStepRule(1e-3)), std::invalid_argument);
}

// The two rules are one definition: the noise rule is a fixed rule with stepFall 0 and a floor
// on the total; with no floor the two agree on a series whose falls are all above the threshold.
TEST(StressDrops, TheRulesShareOneDefinition) {
  auto mu = sawSeries(100, {20, 45, 71});
  for (size_t i = 0; i < mu.size(); ++i) mu[i] += 0.003 * std::sin(2.3 * double(i));  // small falls too
  const StressDropRule noise = noiseRule(mu);
  EXPECT_EQ(noise.stepFall, 0.0);
  EXPECT_GT(noise.minFall, 0.0);
  auto any = detectStressDrops({.mu = mu}, fixedStepRule(0));  // every fall, however small
  auto big = detectStressDrops({.mu = mu}, noise);
  EXPECT_EQ(big.size(), 3u);
  EXPECT_GT(any.size(), big.size());
  for (const StressDrop& b : big)
    EXPECT_TRUE(std::any_of(any.begin(), any.end(), [&](const StressDrop& a) { return a.begin == b.begin && a.end == b.end; }));
}

TEST(StressDrops, DropsWithinAPrefix) {
  std::vector<StressDrop> all(3);
  all[0].begin = 5, all[0].end = 6;
  all[1].begin = 33, all[1].end = 35;
  all[2].begin = 99, all[2].end = 120;
  auto in = dropsWithin(all, 35);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].begin, 5u);
  EXPECT_EQ(dropsWithin(all, 36).size(), 2u);
  EXPECT_TRUE(dropsWithin(all, 0).empty());
}
