// Blocking error bars, steady-state detection, Kolmogorov-Smirnov.
#include <gtest/gtest.h>

#include <cmath>

#include "beadpack/scene.h"
#include "beadpack/statistics.h"

using namespace bp;

namespace {
std::vector<double> ar1(size_t n, double rho, uint64_t seed, double mean = 0.0) {
  Rng rng(seed);
  std::vector<double> x(n);
  double v = 0;
  for (size_t i = 0; i < n; ++i) {
    v = rho * v + rng.normal();
    x[i] = mean + v;
  }
  return x;
}
}  // namespace

// AR(1) with unit innovations: var(x) = 1/(1-ρ²), and the error of the mean of n values is
// √(var/n · (1+ρ)/(1-ρ)) for n ≫ correlation time.
TEST(Blocking, MatchesAnalyticErrorOfAr1Mean) {
  for (double rho : {0.0, 0.5, 0.9, 0.97}) {
    const size_t n = 1 << 20;
    auto x = ar1(n, rho, 12345 + uint64_t(rho * 100));
    const double var = 1.0 / (1 - rho * rho);
    const double expected = std::sqrt(var / n * (1 + rho) / (1 - rho));
    stats::BlockingResult b = stats::blocking(x);
    EXPECT_TRUE(b.converged) << rho;
    EXPECT_NEAR(b.error, expected, 0.10 * expected) << "rho " << rho;
    // The naive error (uncorrelated assumption) is far too small for correlated data.
    if (rho >= 0.9) {
      EXPECT_LT(stats::standardDeviation(x) / std::sqrt(double(n)), 0.5 * expected);
    }
  }
}

TEST(Statistics, TopFractionMeanAndDeviation) {
  std::vector<double> x;
  for (int i = 1; i <= 1000; ++i) x.push_back(i);
  EXPECT_DOUBLE_EQ(stats::topFractionMean(x, 0.01), 995.5);  // mean of 991..1000
  EXPECT_NEAR(stats::standardDeviation(x), 288.8194, 1e-3);
}

TEST(Statistics, SteadyStartSkipsATransient) {
  auto x = ar1(20000, 0.8, 7, 1.0);
  for (size_t i = 0; i < 4000; ++i) x[i] += 20.0 * std::exp(-double(i) / 800.0);  // decaying transient
  bool found = false;
  size_t s = stats::steadyStart({x}, 2.5, found);
  EXPECT_TRUE(found);
  EXPECT_GE(s, 2000u);
  EXPECT_LE(s, 6000u);
  auto flat = ar1(20000, 0.8, 9, 1.0);
  EXPECT_EQ(stats::steadyStart({flat}, 2.5, found), 0u);
  EXPECT_TRUE(found);
}

TEST(KolmogorovSmirnov, SameDistributionSmallShiftedLarge) {
  Rng rng(1);
  std::vector<double> a(4000), b(4000), c(4000);
  for (auto& v : a) v = rng.normal();
  for (auto& v : b) v = rng.normal();
  for (auto& v : c) v = rng.normal() + 0.3;
  auto same = stats::kolmogorovSmirnov(a, b);
  auto shifted = stats::kolmogorovSmirnov(a, c);
  EXPECT_LT(same.statistic, 0.04);
  EXPECT_GT(same.pValue, 0.01);
  EXPECT_GT(shifted.statistic, 0.08);
  EXPECT_LT(shifted.pValue, 1e-10);
}
