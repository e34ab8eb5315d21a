// Profiles of the slider toy model: analytic stats, Fourier, spline table, parsing errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "beadpack/toymodel/profile.h"

using namespace bp::toy;
constexpr double kPi = std::numbers::pi;

TEST(ToyProfile, SineStats) {
  auto p = makeSineProfile(0.2, 2.0);
  EXPECT_DOUBLE_EQ(p->peakToTrough(), 0.2);
  EXPECT_NEAR(p->stats().maxSlope, kPi * 0.2 / 2.0, 1e-15);
  EXPECT_NEAR(p->stats().totalRise, 0.2, 1e-15);
  EXPECT_NEAR(p->h(p->stats().lowestX), -0.1, 1e-15);
  EXPECT_NEAR(p->h(0.5 + 7 * 2.0), 0.1, 1e-12);  // periodic
  EXPECT_NEAR(p->slope(0.0), kPi * 0.2 / 2.0, 1e-15);
  EXPECT_FALSE(p->hasDrop());
}

TEST(ToyProfile, SawtoothDropSides) {
  auto p = makeSawtoothProfile(0.1, 1.0);
  EXPECT_TRUE(p->hasDrop());
  EXPECT_NEAR(p->h(0.0), -0.05, 1e-15);                           // foot: low side
  EXPECT_NEAR(p->h(std::nextafter(3.0, 0.0)), 0.05, 1e-12);        // just left of a drop: top
  EXPECT_NEAR(p->h(3.0), -0.05, 1e-12);
  EXPECT_DOUBLE_EQ(p->slope(0.37), 0.1);
  EXPECT_DOUBLE_EQ(p->curvature(0.37), 0.0);
  EXPECT_DOUBLE_EQ(p->stats().maxSlope, 0.1);
  EXPECT_DOUBLE_EQ(p->stats().totalRise, 0.1);
}

TEST(ToyProfile, FourierOneHarmonicIsASine) {
  auto f = makeFourierProfile({0.0, 0.05}, 1.0);  // 0.05 sin(2πx)
  auto s = makeSineProfile(0.1, 1.0);
  EXPECT_NEAR(f->peakToTrough(), 0.1, 1e-12);
  EXPECT_NEAR(f->stats().maxSlope, s->stats().maxSlope, 1e-12);
  EXPECT_NEAR(f->stats().totalRise, 0.1, 1e-12);
  EXPECT_EQ(f->stats().humps, 1);
  for (double x : {0.1, 0.33, 0.9}) EXPECT_NEAR(f->h(x), s->h(x), 1e-15);
}

TEST(ToyProfile, FourierTwoHarmonicsStatsMatchBruteForce) {
  auto f = makeFourierProfile({0.02, 0.05, 0.0, 0.03}, 1.0);
  double lo = 1e9, hi = -1e9, smax = -1e9;
  for (int i = 0; i < 200000; ++i) {
    double x = i / 200000.0;
    lo = std::min(lo, f->h(x));
    hi = std::max(hi, f->h(x));
    smax = std::max(smax, f->slope(x));
  }
  EXPECT_NEAR(f->peakToTrough(), hi - lo, 1e-9);
  EXPECT_NEAR(f->stats().maxSlope, smax, 1e-8);
  EXPECT_GE(f->stats().maxSlope, smax);  // refined, never below the samples
  EXPECT_GE(f->stats().totalRise, f->peakToTrough() - 1e-12);
}

TEST(ToyProfile, TableSplineReproducesASine) {
  std::vector<double> x, h;
  const int n = 64;
  for (int i = 0; i <= n; ++i) {
    x.push_back(0.5 + double(i) / n);  // one period, not starting at 0
    h.push_back(0.05 * std::sin(2 * kPi * (0.5 + double(i) / n)));
  }
  h.back() = h.front();
  auto t = makeTableProfile(x, h);
  auto s = makeSineProfile(0.1, 1.0);
  EXPECT_DOUBLE_EQ(t->wavelength(), 1.0);
  for (double xx = -1.3; xx < 2.0; xx += 0.0137) {
    EXPECT_NEAR(t->h(xx), s->h(xx), 2e-7) << xx;
    EXPECT_NEAR(t->slope(xx), s->slope(xx), 5e-5) << xx;
  }
  // C² across the seam of the period.
  const double e = 1e-9;
  EXPECT_NEAR(t->slope(0.5 - e), t->slope(0.5 + e), 1e-7);
  EXPECT_NEAR(t->curvature(0.5 - e), t->curvature(0.5 + e), 1e-6);
  EXPECT_NEAR(t->stats().maxSlope, kPi * 0.1, 1e-4);
}

TEST(ToyProfile, TableRejectsNotOnePeriodAndTooShort) {
  EXPECT_THROW(makeTableProfile({0, 0.3, 0.6, 1.0}, {0, 0.1, -0.1, 0.05}), std::invalid_argument);
  EXPECT_THROW(makeTableProfile({0, 0.5, 1.0}, {0, 0.1, 0}), std::invalid_argument);
  EXPECT_THROW(makeTableProfile({0, 0.5, 0.4, 1.0}, {0, 0.1, -0.1, 0}), std::invalid_argument);
}

TEST(ToyProfile, ParseSpecs) {
  EXPECT_EQ(parseProfileSpec("sine").kind, "sine");
  EXPECT_EQ(parseProfileSpec("sawtooth").kind, "sawtooth");
  auto d = parseProfileSpec("fourier:0.01,0.05,0,0.02");
  ASSERT_EQ(d.coefficients.size(), 4u);
  EXPECT_DOUBLE_EQ(d.coefficients[1], 0.05);
  for (const char* bad : {"fourier:", "fourier:0.1", "fourier:0.1,x", "fourier:0.1,nan",
                          "fourier:0.1,0.2,", "fourier:1e999,0", "bumpy", "table:"})
    EXPECT_THROW(parseProfileSpec(bad), std::invalid_argument) << bad;
  EXPECT_THROW(makeProfile(parseProfileSpec("fourier:0,0")), std::invalid_argument);
  EXPECT_THROW(makeSineProfile(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(makeSineProfile(0.1, -1.0), std::invalid_argument);
  EXPECT_THROW(makeSawtoothProfile(NAN, 1.0), std::invalid_argument);
}

TEST(ToyProfile, ReadTableCsv) {
  const std::string path = std::string(BEADPACK_BINARY_DIR) + "/toy_profile_test.csv";
  {
    std::ofstream out(path);
    out << "x,h\n# one period\n0,0\n0.25,0.05\n0.5,0\n0.75,-0.05\n1,0\n";
  }
  std::vector<double> x, h;
  readProfileTable(path, x, h);
  ASSERT_EQ(x.size(), 5u);
  EXPECT_DOUBLE_EQ(h[1], 0.05);
  {
    std::ofstream out(path);
    out << "0,0\n0.25,abc\n";
  }
  EXPECT_THROW(readProfileTable(path, x, h), std::invalid_argument);
  EXPECT_THROW(readProfileTable(path + ".missing", x, h), std::invalid_argument);
}
