// Fits of the paper's laws: recover known parameters from synthetic noisy data, and check
// that the reported parameter errors match the scatter of repeated fits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "beadpack/fit.h"

using namespace bp::fit;

namespace {
const std::vector<double> kI{0.3, 0.1, 0.032, 0.01, 0.0032, 0.001, 3.2e-4, 1e-4, 3.2e-5};

struct Scatter {
  double mean = 0, sd = 0;
};
Scatter scatter(const std::vector<double>& v) {
  Scatter s;
  for (double x : v) s.mean += x;
  s.mean /= v.size();
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / (v.size() - 1));
  return s;
}
}  // namespace

TEST(Fit, PowerLawExactData) {
  std::vector<double> y;
  for (double I : kI) y.push_back(0.101 + 0.40 * std::pow(I, 0.38));
  FitResult r = fitPowerLaw(kI, y, {});
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.params[0], 0.101, 1e-7);
  EXPECT_NEAR(r.params[1], 0.40, 1e-6);
  EXPECT_NEAR(r.params[2], 0.38, 1e-6);
  EXPECT_LT(r.chi2, 1e-20);
  EXPECT_EQ(r.dof, int(kI.size()) - 3);
}

TEST(Fit, PowerLawNoisyRecoversParametersAndErrors) {
  // Eq. 12 with the paper's κ1 parameters, I <= 0.01 (six points), σ = 0.001.
  std::vector<double> x(kI.begin() + 3, kI.end());
  const double sig = 0.001;
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> noise(0.0, sig);
  std::vector<double> s(x.size(), sig);
  std::vector<double> p0, p1, p2, e0, e1, e2, chi;
  for (int rep = 0; rep < 400; ++rep) {
    std::vector<double> y;
    for (double I : x) y.push_back(0.101 + 0.40 * std::pow(I, 0.38) + noise(rng));
    FitResult r = fitPowerLaw(x, y, s);
    ASSERT_TRUE(r.converged) << r.message;
    p0.push_back(r.params[0]); p1.push_back(r.params[1]); p2.push_back(r.params[2]);
    e0.push_back(r.errors[0]); e1.push_back(r.errors[1]); e2.push_back(r.errors[2]);
    chi.push_back(r.chi2);
  }
  // Unbiased to well within the scatter; reported errors ≈ scatter (±25 %: the model is
  // nonlinear, errors vary from fit to fit); <χ²> ≈ dof.
  auto S0 = scatter(p0), S1 = scatter(p1), S2 = scatter(p2);
  EXPECT_NEAR(S0.mean, 0.101, 0.3 * S0.sd);
  EXPECT_NEAR(S2.mean, 0.38, 0.3 * S2.sd);
  EXPECT_NEAR(scatter(e0).mean / S0.sd, 1.0, 0.25);
  EXPECT_NEAR(scatter(e1).mean / S1.sd, 1.0, 0.25);
  EXPECT_NEAR(scatter(e2).mean / S2.sd, 1.0, 0.25);
  EXPECT_NEAR(scatter(chi).mean, double(x.size() - 3), 0.5);
}

TEST(Fit, InversePowerLawForPhi) {
  // Eq. 17 with Table VI (κ1): Φ0 = 0.6398, e = 0.1786, ν = 0.39; σ_Φ = 2e-4.
  const double sig = 2e-4;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sig);
  std::vector<double> x(kI.begin() + 2, kI.end()), s(x.size(), sig), phi0, err;
  for (int rep = 0; rep < 300; ++rep) {
    std::vector<double> y;
    for (double I : x) y.push_back(1.0 / (1.0 / 0.6398 + 0.1786 * std::pow(I, 0.39)) + noise(rng));
    InversePowerLawFit r = fitInversePowerLaw(x, y, s);
    ASSERT_TRUE(r.inverse.converged);
    phi0.push_back(r.y0);
    err.push_back(r.y0Err);
  }
  auto S = scatter(phi0);
  EXPECT_NEAR(S.mean, 0.6398, 0.3 * S.sd);
  EXPECT_NEAR(scatter(err).mean / S.sd, 1.0, 0.25);
}

TEST(Fit, SizeEffectIsLinear) {
  // Eq. 20-21: μ_stat = 0.091 + 2.87/√N at the paper's sizes, σ = 0.005.
  const std::vector<double> N{500, 1372, 2048, 2916, 4000, 8788};
  const double sig = 0.005;
  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(0.0, sig);
  std::vector<double> s(N.size(), sig), a, b, ea, eb;
  for (int rep = 0; rep < 400; ++rep) {
    std::vector<double> y;
    for (double n : N) y.push_back(0.091 + 2.87 / std::sqrt(n) + noise(rng));
    FitResult r = fitSizeEffect(N, y, s);
    ASSERT_TRUE(r.converged) << r.message;
    a.push_back(r.params[0]); b.push_back(r.params[1]);
    ea.push_back(r.errors[0]); eb.push_back(r.errors[1]);
  }
  auto A = scatter(a), B = scatter(b);
  EXPECT_NEAR(A.mean, 0.091, 0.3 * A.sd);
  EXPECT_NEAR(B.mean, 2.87, 0.3 * B.sd);
  // Linear model: the covariance is exact, so errors are the same for every fit.
  EXPECT_NEAR(ea[0] / A.sd, 1.0, 0.15);
  EXPECT_NEAR(eb[0] / B.sd, 1.0, 0.15);
  EXPECT_NEAR(ea[0], ea[1], 1e-12);
}

TEST(Fit, ScaledErrorsGrowWithExcessScatter) {
  // Error bars 10× too small: χ²/dof ≈ 100, scaled errors ≈ 10× the raw ones.
  const std::vector<double> N{500, 1000, 1372, 2000, 4000, 8000};
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> y, s(N.size(), 0.001);
  for (double n : N) y.push_back(0.1 + 2.0 / std::sqrt(n) + noise(rng));
  FitResult r = fitSizeEffect(N, y, s);
  EXPECT_GT(r.reducedChi2(), 10.0);
  EXPECT_NEAR(r.scaledErrors[0] / r.errors[0], std::sqrt(r.reducedChi2()), 1e-9);
}

TEST(Fit, BadInput) {
  EXPECT_THROW(fitPowerLaw({0.1, 0.01}, {0.2, 0.15}, {}), std::invalid_argument);            // too few points
  EXPECT_THROW(fitPowerLaw({0.1, 0.0, 0.01}, {0.2, 0.1, 0.15}, {}), std::invalid_argument);  // x <= 0
  EXPECT_THROW(fitSizeEffect({500, 1000}, {0.2, 0.15}, {0.01, 0.0}), std::invalid_argument);  // σ = 0
  EXPECT_THROW(fitSizeEffect({500, 1000}, {0.2}, {}), std::invalid_argument);                 // lengths
  EXPECT_THROW(fitSizeEffect({500, 1000}, {0.2, NAN}, {}), std::invalid_argument);
}

TEST(Fit, ExactlyDeterminedHasZeroDof) {
  std::vector<double> x{0.1, 0.032, 0.01}, y;
  for (double I : x) y.push_back(0.1 + 0.4 * std::pow(I, 0.4));
  FitResult r = fitPowerLaw(x, y, {0.001, 0.001, 0.001});
  EXPECT_EQ(r.dof, 0);
  EXPECT_NEAR(r.params[0], 0.1, 1e-6);
  EXPECT_EQ(r.scaledErrors, r.errors);
}
