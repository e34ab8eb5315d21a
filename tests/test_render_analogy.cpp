// The analogy view without GL (paper §III E 3): the stress drops it marks, the strain → travel
// mapping, the slider whose piston follows the strain, and the frame builder (primitive
// counts, markers at the drops of a synthetic μ(γ) series, the slider's falls).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "beadpack/render/analogy.h"
#include "beadpack/render/views.h"
#include "beadpack/scene.h"
#include "beadpack/toymodel/profile.h"
#include "beadpack/toymodel/slider_frame.h"
#include "series_fixture.h"
#include "snapshot_fixture.h"

using namespace bp;
using namespace bp::render;

namespace {
using bp::fixture::sawSeries;

Snapshot testSnapshot() { return bp::fixture::jitteredShearedFcc(3, 5, 0.5, 0.3); }

std::vector<Sample> samplesOf(const std::vector<double>& mu, double dStrain) {
  std::vector<Sample> out(mu.size());
  for (size_t i = 0; i < mu.size(); ++i) {
    out[i].strain = dStrain * double(i);
    out[i].stress.yy = 1.0;
    out[i].stress.xy = -mu[i];  // imposed sense: σ12 < 0 (ARCHITECTURE.md)
    out[i].mu = mu[i];
    out[i].phi = 0.62 + 0.001 * std::cos(double(i));
  }
  return out;
}

// Vertical lines of a colour: their x positions, sorted.
std::vector<float> markerXs(const Frame& f, const Rgba& c, float xMin, float xMax) {
  std::vector<float> xs;
  for (const Polyline& l : f.lines)
    if (l.points.size() == 2 && l.color.r == c.r && l.color.g == c.g && l.color.b == c.b &&
        l.points[0].x == l.points[1].x && l.points[0].x >= xMin && l.points[0].x < xMax)
      xs.push_back(l.points[0].x);
  std::sort(xs.begin(), xs.end());
  return xs;
}
}  // namespace

// The view marks the drops of analysis/stress_drops.h under its noise rule ...
TEST(AnalogyStressDrops, ADynamicSeriesGetsTheNoiseRule) {
  auto mu = sawSeries(100, {20, 45, 71});
  auto view = analogyStressDrops(mu);
  auto rule = analysis::detectStressDrops({.mu = mu}, analysis::noiseRule(mu, StressDropDef{}.sigmas, StressDropDef{}.minRelative));
  ASSERT_EQ(view.size(), 3u);
  ASSERT_EQ(view.size(), rule.size());
  for (size_t k = 0; k < view.size(); ++k) {
    EXPECT_EQ(view[k].begin, rule[k].begin);
    EXPECT_EQ(view[k].end, rule[k].end);
  }
  // With no floor every fall of a wiggly series is marked.
  for (size_t i = 0; i < mu.size(); ++i) mu[i] += 0.003 * std::sin(2.3 * double(i));
  StressDropDef loose;
  loose.minRelative = 0;
  loose.sigmas = 0;
  EXPECT_EQ(analogyStressDrops(mu).size(), 3u);
  EXPECT_GT(analogyStressDrops(mu, loose).size(), 3u);
}

// ... and a procedure-Q run's drops are analyze's (StressDropDef::given): returned as given,
// inside the series the caller passes (a frame's prefix), with no test of their own.
TEST(AnalogyStressDrops, GivenDropsReplaceTheDetector) {
  auto mu = sawSeries(100, {20, 45, 71});
  StressDropDef def;
  // Two tiny falls that the noise rule would never pass, one big one, one past the end.
  std::vector<analysis::StressDrop> given(4);
  const size_t rows[4][2] = {{5, 6}, {33, 35}, {45, 46}, {99, 120}};
  for (size_t k = 0; k < 4; ++k) given[k].begin = rows[k][0], given[k].end = rows[k][1];
  def.given = given;
  auto d = analogyStressDrops(mu, def);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].begin, 5u);
  EXPECT_EQ(d[0].end, 6u);
  EXPECT_EQ(d[1].begin, 33u);
  EXPECT_EQ(d[1].end, 35u);
  EXPECT_EQ(d[2].begin, 45u);
  // A frame's prefix of the series: only the drops whose last row it holds.
  auto prefix = analogyStressDrops(std::span<const double>(mu).first(35), def);
  ASSERT_EQ(prefix.size(), 1u);
  EXPECT_EQ(prefix[0].begin, 5u);
  // Given and empty: no drop, even where the noise rule finds three.
  def.given = std::vector<analysis::StressDrop>{};
  EXPECT_TRUE(analogyStressDrops(mu, def).empty());
  EXPECT_EQ(analogyStressDrops(mu).size(), 3u);
}

TEST(StrainToTravel, LinearMapAndItsInverse) {
  StrainToTravel m;
  m.strain0 = 0.1;
  m.strainPeriod = 0.04;
  m.wavelength = 2;
  EXPECT_DOUBLE_EQ(m.travel(0.1), 0);
  EXPECT_DOUBLE_EQ(m.travel(0.05), 0);  // the piston waits before γ0
  EXPECT_NEAR(m.travel(0.18), 4.0, 1e-12);  // two wavelengths
  EXPECT_NEAR(m.strain(m.travel(0.37)), 0.37, 1e-12);
}

TEST(StrainToTravel, PeriodFromTheDropsAndFirstCrestOnTheFirstDrop) {
  const std::vector<double> drops = {0.20, 0.26, 0.33, 0.38};
  const double L = 1, startX = 0.3, crest = 0.9;
  StrainToTravel m = chooseStrainToTravel(drops, 0.0, 0, 0.05, L, startX, crest);
  EXPECT_NEAR(m.strainPeriod, (0.38 - 0.20) / 3, 1e-12);
  // The slider reaches startX + travel = the first crest ahead (0.9) at the first drop.
  EXPECT_NEAR(startX + m.travel(drops[0]), crest, 1e-12);
  // A start past the crest: the next crest, one wavelength on.
  StrainToTravel m2 = chooseStrainToTravel(drops, 0.0, 0, 0.05, L, 0.95, crest);
  EXPECT_NEAR(0.95 + m2.travel(drops[0]), crest + L, 1e-12);
  // A given period wins; one or no drop: the fallback.
  EXPECT_DOUBLE_EQ(chooseStrainToTravel(drops, 0.0, 0.1, 0.05, L, startX, crest).strainPeriod, 0.1);
  EXPECT_DOUBLE_EQ(chooseStrainToTravel(std::vector<double>{0.2}, 0.0, 0, 0.05, L, startX, crest).strainPeriod, 0.05);
  StrainToTravel none = chooseStrainToTravel({}, 0.07, 0, 0.05, L, startX, crest);
  EXPECT_DOUBLE_EQ(none.strain0, 0.07);
  EXPECT_THROW(chooseStrainToTravel(drops, 0.0, 0, 0, L, startX, crest), std::invalid_argument);
}

TEST(AnalogySlider, FallsAtTheDropsItWasAlignedTo) {
  // The equivalent slider of μ_S = 0.2, μ_D = 0.14; drops every 0.05 of strain from 0.12.
  auto profile = toy::makeEquivalentProfile(0.2, 0.14, 1.0);
  const std::vector<double> drops = {0.12, 0.17, 0.22, 0.27};
  StrainToTravel m = chooseStrainToTravel(drops, 0.0, 0, 0.05, 1.0, profile->stats().lowestX, crestPosition(*profile));
  EXPECT_NEAR(m.strainPeriod, 0.05, 1e-12);
  AnalogySlider a(profile, toy::defaultSliderDef(), m);
  EXPECT_NEAR(a.startX(), profile->stats().lowestX, 1e-12);
  for (int k = 0; k <= 30; ++k) a.follow(0.01 * k);
  const SliderHistory& h = a.history();
  ASSERT_EQ(h.falls.size(), drops.size());
  for (size_t k = 0; k < drops.size(); ++k)
    EXPECT_NEAR(h.falls[k], m.travel(drops[k]), 1.0 / 64) << "fall " << k;  // within two sub-steps
  // History: one row per sub-step, travel increasing to x(0.3); the push on the ramp is μ_S·W.
  ASSERT_EQ(h.travel.size(), h.force.size());
  ASSERT_EQ(h.travel.size(), h.height.size());
  EXPECT_TRUE(std::is_sorted(h.travel.begin(), h.travel.end()));
  EXPECT_DOUBLE_EQ(h.travel.back(), m.travel(0.30));
  const double maxF = *std::max_element(h.force.begin(), h.force.end());
  EXPECT_NEAR(maxF, 0.2, 0.02);
  // No dilatancy: the height comes back after each period.
  const double hMax = *std::max_element(h.height.begin(), h.height.end());
  const double hMin = *std::min_element(h.height.begin(), h.height.end());
  EXPECT_NEAR(hMax - hMin, profile->peakToTrough(), 0.03 * profile->peakToTrough());
  a.follow(0.1);  // backwards: nothing happens
  EXPECT_EQ(a.history().travel.size(), h.travel.size());
}

TEST(AnalogySlider, PaperFits) {
  EXPECT_NEAR(paperStaticFriction(1372), 0.091 + 2.87 / std::sqrt(1372.0), 1e-12);
  EXPECT_GT(paperStaticFriction(500), paperStaticFriction(4000));
  EXPECT_NEAR(paperDynamicFriction(0), 0.101, 1e-12);
  EXPECT_LT(paperDynamicFriction(1e-3), paperDynamicFriction(1e-2));
}

struct AnalogyFixture {
  std::vector<size_t> after = {15, 33, 51};  // equal spacing: the falls meet every drop
  std::vector<double> mu = sawSeries(66, after);  // ends before a fourth fall (γ = 0.345)
  std::vector<Sample> series = samplesOf(mu, 0.005);
  SnapshotView sv;
  std::shared_ptr<const toy::Profile> profile = toy::makeEquivalentProfile(0.21, 0.14, 1.0);
  std::unique_ptr<AnalogySlider> slider;
  toy::SliderFrame frame;
  AnalogyData ad;
  FrameData data;
  std::vector<double> dropStrains;
  AnalogyFixture() {
    MaterialDef m;
    m.stiffnessNumber = 8400;
    sv = analyseSnapshot(testSnapshot(), ContactLaw(m), 6);
    for (const analysis::StressDrop& d : analogyStressDrops(mu)) dropStrains.push_back(series[d.begin].strain);
    StrainToTravel map = chooseStrainToTravel(dropStrains, 0, 0, 0.05, 1.0, profile->stats().lowestX,
                                              crestPosition(*profile));
    slider = std::make_unique<AnalogySlider>(profile, toy::defaultSliderDef(), map);
    slider->follow(series.back().strain);
    frame = toy::buildSliderFrame(slider->slider());
    ad.history = &slider->history();
    ad.mapping = map;
    ad.muStatic = 0.21;
    ad.muDynamic = 0.14;
    ad.slider = "equivalent slider";
    data.info = {108, 0.02, 8400, 0.98, "D"};
    data.snapshot = &sv;
    data.series = series;
    data.strain = series.back().strain;
    data.slider = &frame;
    data.analogy = &ad;
  }
};

TEST(RenderAnalogy, PrimitivesMarkersAndTitle) {
  AnalogyFixture fx;
  ASSERT_EQ(fx.dropStrains.size(), fx.after.size());
  ViewDef def;
  def.forceThreshold = 0.8;
  const int W = 1280, H = 720;
  Frame f = buildFrame(View::Analogy, fx.data, def, W, H);
  // One 3D scene (the packing's force chains), with chains and the ghost beads.
  ASSERT_EQ(f.scenes.size(), 1u);
  EXPECT_GT(f.scenes[0].tubes.size(), 12u);  // more than the 12 cell edges
  EXPECT_EQ(f.scenes[0].spheres.size(), fx.sv.snapshot.positions.size());
  EXPECT_LT(f.scenes[0].viewport.x + f.scenes[0].viewport.w, W / 2.0f + 1);  // left half
  // The packing's drops: one marker per drop on each of the two left plots.
  auto left = markerXs(f, kStressDropColor, 0, W / 2.0f);
  ASSERT_EQ(left.size(), 2 * fx.after.size());
  // ... at x linear in the drop strains (same x in both stacked plots).
  std::vector<float> top;
  for (size_t k = 0; k < left.size(); k += 2) {
    EXPECT_NEAR(left[k], left[k + 1], 0.01f);
    top.push_back(left[k]);
  }
  const double b = (top[1] - top[0]) / (fx.dropStrains[1] - fx.dropStrains[0]);
  EXPECT_GT(b, 0);
  for (size_t k = 2; k < top.size(); ++k)
    EXPECT_NEAR(top[k], top[0] + b * (fx.dropStrains[k] - fx.dropStrains[0]), 0.05) << "drop " << k;
  // The slider's falls on its two plots; and the packing's drops mapped to travel beside them.
  const auto& falls = fx.slider->history().falls;
  ASSERT_EQ(falls.size(), fx.after.size());
  auto fallXs = markerXs(f, kSliderFallColor, W / 2.0f, float(W));
  EXPECT_EQ(fallXs.size(), 2 * falls.size());
  auto mapped = markerXs(f, kStressDropColor, W / 2.0f, float(W));
  ASSERT_EQ(mapped.size(), 2 * fx.after.size());
  // Aligned: each fall within a few pixels of its drop (sub-step λ/128), and both sides use the
  // same strain scale (the right plots span the same strain range in travel units).
  for (size_t k = 0; k < fallXs.size(); ++k) EXPECT_NEAR(fallXs[k], mapped[k], 3.0f) << k;
  EXPECT_NEAR(mapped[2] - mapped[0], top[1] - top[0], 0.5f);
  // Title: N, I, μ_S, μ_D and f = μ_D/μ_S.
  bool title = false;
  for (const Text& t : f.texts)
    if (t.text.find("N = 108") != std::string::npos && t.text.find("μ_S = 0.210") != std::string::npos &&
        t.text.find("μ_D = 0.140") != std::string::npos && t.text.find("f = μ_D/μ_S = 0.67") != std::string::npos)
      title = true;
  EXPECT_TRUE(title);
}

TEST(RenderAnalogy, NeedsItsParts) {
  AnalogyFixture fx;
  ViewDef def;
  FrameData d = fx.data;
  d.analogy = nullptr;
  EXPECT_THROW(buildFrame(View::Analogy, d, def, 640, 360), ViewError);
  d = fx.data;
  d.snapshot = nullptr;
  EXPECT_THROW(buildFrame(View::Analogy, d, def, 640, 360), ViewError);
  View v;
  ASSERT_TRUE(parseView("analogy", v));
  EXPECT_EQ(v, View::Analogy);
  EXPECT_NE(viewNames().find("analogy"), std::string::npos);
  // A series without drops: no drop markers at all.
  std::vector<double> flat(40, 0.2);
  auto s = samplesOf(flat, 0.01);
  d = fx.data;
  d.series = s;
  Frame f = buildFrame(View::Analogy, d, def, 640, 360);
  EXPECT_TRUE(markerXs(f, kStressDropColor, 0, 640).empty());
}

TEST(RenderAnalogy, GivenDropsAreTheMarkers) {
  AnalogyFixture fx;
  ViewDef def;
  const int W = 1280, H = 720;
  AnalogyData a = *fx.data.analogy;
  std::vector<analysis::StressDrop> given(2);  // not the fixture's sawtooth drops
  given[0].begin = 10, given[0].end = 11;
  given[1].begin = 30, given[1].end = 32;
  a.drops.given = given;
  FrameData d = fx.data;
  d.analogy = &a;
  Frame f = buildFrame(View::Analogy, d, def, W, H);
  EXPECT_EQ(markerXs(f, kStressDropColor, 0, W / 2.0f).size(), 2u * 2u);  // two drops, two plots each
}
