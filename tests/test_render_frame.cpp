// Frame builders without GL: sphere and segment counts, force chains split at periodic and
// Lees-Edwards faces, ticks, parsing, view errors.
#include <gtest/gtest.h>

#include <cmath>

#include "beadpack/render/plot.h"
#include "beadpack/render/views.h"
#include "beadpack/scene.h"
#include "snapshot_fixture.h"

using namespace bp;
using namespace bp::render;

namespace {
// A jittered, slightly compressed fcc packing of 4 m³ beads, sheared at rate 0.01.
Snapshot testSnapshot(int m = 3, double offset = 0.7) { return bp::fixture::jitteredShearedFcc(m, 3, offset, 0.25); }
ContactLaw testLaw() {
  MaterialDef m;
  m.stiffnessNumber = 8400;
  return ContactLaw(m);
}
void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-9) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << "component " << k;
}
}  // namespace

TEST(RenderFrame, SegmentInsideCellIsOnePiece) {
  PeriodicCell cell;
  cell.L = {10, 10, 10};
  cell.offset = 3;
  auto pieces = splitPeriodicSegment(cell, {5, 5, 5}, {0.5, 0.3, -0.2});
  ASSERT_EQ(pieces.size(), 1u);
  expectNear(pieces[0].first, {5, 5, 5});
  expectNear(pieces[0].second, {5.5, 5.3, 4.8});
}

TEST(RenderFrame, SegmentAcrossLeesEdwardsFaceIsSplitAtTheFaces) {
  PeriodicCell cell;
  cell.L = {10, 10, 10};
  cell.offset = 3;  // the image above is displaced by +3 along x1
  Vec3 ri{5, 9.6, 5}, branch{0.2, 0.8, 0};
  // j's image is at ri + branch = (5.2, 10.4, 5); j itself at (2.2, 0.4, 5).
  auto pieces = splitPeriodicSegment(cell, ri, branch);
  ASSERT_EQ(pieces.size(), 2u);
  expectNear(pieces[0].first, ri);
  expectNear(pieces[0].second, {5.1, 10, 5});          // leaves through the top face
  expectNear(pieces[1].first, {2.1, 0, 5});            // enters through the bottom, shifted by -Δ
  expectNear(pieces[1].second, {2.2, 0.4, 5});         // ends at r_j
  Vec3 rj = ri + branch;
  cell.wrap(rj);
  expectNear(pieces[1].second, rj);
  // The complementary piece starts on the line from r_j - branch.
  Vec3 back = rj - branch;
  double t = (0 - back[1]) / branch[1];
  expectNear(pieces[1].first, back + t * branch);
}

TEST(RenderFrame, SegmentAcrossACornerGivesOnePiecePerCell) {
  PeriodicCell cell;
  cell.L = {10, 10, 10};
  cell.offset = 2.5;
  auto pieces = splitPeriodicSegment(cell, {9.8, 9.5, 9.9}, {0.4, 0.6, 0.3});
  ASSERT_EQ(pieces.size(), 4u);  // crossings of x3 (t = 1/3), x1 (t = 1/2), x2 (t = 5/6)
  double length = 0;
  for (auto& [a, b] : pieces) {
    length += norm(b - a);
    for (const Vec3* p : {&a, &b})
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE((*p)[k], -1e-9);
        EXPECT_LE((*p)[k], cell.L[k] + 1e-9);
      }
  }
  EXPECT_NEAR(length, norm(Vec3{0.4, 0.6, 0.3}), 1e-9);
}

TEST(RenderFrame, ForceChainAcrossLeesEdwardsBoundaryIsTwoTubes) {
  Snapshot s;
  s.cell.L = {10, 10, 10};
  s.cell.offset = 3;
  s.positions = {{5, 9.7, 5}, {2.2, 0.25, 5}};  // j's image (5.2, 10.25, 5): overlapping
  s.velocities = {{0, 0, 0}, {0, 0, 0}};
  SnapshotView sv = analyseSnapshot(s, testLaw(), 4);
  ASSERT_EQ(sv.contacts.size(), 1u);
  ViewDef def;
  def.forceThreshold = 0.5;  // the single contact has f = 1
  Scene3D sc = buildForceScene(sv, def, {0, 0, 100, 100});
  EXPECT_EQ(sc.spheres.size(), 2u);
  ASSERT_EQ(sc.tubes.size(), 12u + 2u);  // cell outline + the split chain
  bool top = false, bottom = false;
  for (size_t k = 12; k < sc.tubes.size(); ++k)
    for (const Vec3f* p : {&sc.tubes[k].a, &sc.tubes[k].b}) {
      top = top || std::abs((*p)[1] - 10.0f) < 1e-4f;
      bottom = bottom || std::abs((*p)[1]) < 1e-4f;
    }
  EXPECT_TRUE(top);
  EXPECT_TRUE(bottom);
}

TEST(RenderFrame, PackingSceneCountsAndRattlers) {
  Snapshot s = testSnapshot();
  SnapshotView sv = analyseSnapshot(s, testLaw(), 6);
  ViewDef def;
  Scene3D sc = buildPackingScene(sv, def, {0, 0, 640, 480});
  EXPECT_EQ(sc.spheres.size(), s.positions.size());
  EXPECT_EQ(sc.tubes.size(), 12u);
  // Make bead 0 a rattler: hidden or drawn pale.
  sv.contactCount[0] = 0;
  size_t rattlers = 0;
  for (int c : sv.contactCount) rattlers += c == 0;
  Scene3D dimmed = buildPackingScene(sv, def, {0, 0, 640, 480});
  EXPECT_EQ(dimmed.spheres.size(), s.positions.size());
  EXPECT_NEAR(dimmed.spheres[0].color.r, dimmed.spheres[0].color.b, 1e-6);  // grey
  def.hideRattlers = true;
  Scene3D hidden = buildPackingScene(sv, def, {0, 0, 640, 480});
  EXPECT_EQ(hidden.spheres.size(), s.positions.size() - rattlers);
}

TEST(RenderFrame, ForceSceneDrawsOnlyStrongContacts) {
  Snapshot s = testSnapshot();
  SnapshotView sv = analyseSnapshot(s, testLaw(), 6);
  ASSERT_GT(sv.contacts.size(), s.positions.size());  // compressed fcc: many contacts
  ViewDef def;
  Scene3D sc = buildForceScene(sv, def, {0, 0, 640, 480});
  size_t strong = 0, pieces = 0;
  for (const Contact& c : sv.contacts)
    if (c.force / sv.meanForce > def.forceThreshold) {
      ++strong;
      pieces += splitPeriodicSegment(s.cell, s.positions[c.i], c.branch).size();
    }
  EXPECT_GT(strong, 0u);
  EXPECT_LT(strong, sv.contacts.size());
  EXPECT_EQ(sc.tubes.size(), 12u + pieces);
  EXPECT_GT(pieces, strong);  // some chains cross the faces and are split, none dropped
}

TEST(RenderFrame, ViewsBuildAndNeedTheirData) {
  Snapshot s = testSnapshot();
  SnapshotView sv = analyseSnapshot(s, testLaw(), 6);
  std::vector<Sample> series(10);
  std::vector<BandColumn> bands;
  for (int k = 0; k < 10; ++k) {
    series[k].strain = 0.1 * k;
    series[k].mu = 0.2;
    series[k].phi = 0.63;
    series[k].z = 6;
    BandColumn c = bandColumn(sv);
    c.strain = 0.1 * k;
    bands.push_back(c);
  }
  FrameData d;
  d.snapshot = &sv;
  d.series = series;
  d.bands = bands;
  ViewDef def;
  for (View v : {View::Packing, View::Forces, View::Profile, View::Bands, View::Series, View::Dashboard}) {
    Frame f = buildFrame(v, d, def, 640, 360);
    EXPECT_EQ(f.width, 640);
    EXPECT_FALSE(f.texts.empty()) << viewName(v);  // every view is labelled
  }
  Frame dash = buildFrame(View::Dashboard, d, def, 1280, 720);
  EXPECT_EQ(dash.scenes.size(), 2u);  // packing + forces
  Frame bandsFrame = buildFrame(View::Bands, d, def, 640, 360);
  EXPECT_GE(bandsFrame.fills.size(), 10u * 6u * 6u);  // one quad (6 vertices) per cell
  FrameData empty;
  EXPECT_THROW(buildFrame(View::Packing, empty, def, 640, 360), ViewError);
  EXPECT_THROW(buildFrame(View::Bands, empty, def, 640, 360), ViewError);
  // The series view at frame 0 (no samples yet): axes and a note, not an error.
  Frame noSamples = buildFrame(View::Series, empty, def, 640, 360);
  bool note = false;
  for (const auto& t : noSamples.texts) note = note || t.text.find("no samples yet") != std::string::npos;
  EXPECT_TRUE(note);
  EXPECT_THROW(buildFrame(View::Slider, empty, def, 640, 360), ViewError);
}

TEST(RenderFrame, ParseNames) {
  View v;
  EXPECT_TRUE(parseView("bands", v));
  EXPECT_EQ(v, View::Bands);
  EXPECT_FALSE(parseView("nope", v));
  ColorBy c;
  EXPECT_TRUE(parseColorBy("contacts", c));
  EXPECT_EQ(c, ColorBy::Contacts);
  CameraPreset p;
  EXPECT_TRUE(parseCameraPreset("front", p));
  EXPECT_NE(viewNames().find("dashboard"), std::string::npos);
}

TEST(RenderFrame, NiceTicksAndLabels) {
  auto t = niceTicks(0.178, 0.222, 2);
  ASSERT_GE(t.size(), 2u);
  EXPECT_NEAR(t[1] - t[0], 0.02, 1e-12);
  EXPECT_EQ(formatTick(0.2, 0.02), "0.20");
  EXPECT_EQ(formatTick(0.25, 0.25), "0.25");
  EXPECT_EQ(formatTick(-0.0, 0.5), "0.0");
  EXPECT_EQ(formatTick(3, 1), "3");
  auto u = niceTicks(0, 1, 5);
  EXPECT_EQ(u.size(), 6u);
  // A span below the values' rounding level (a constant series) returns, without ticks
  // (it used to loop forever: v += step did not advance v).
  EXPECT_TRUE(niceTicks(0.63, std::nextafter(std::nextafter(0.63, 1.0), 1.0), 5).empty());
}

TEST(RenderFrame, NearlyConstantSeriesPlots) {
  // Φ of an imported run with a fixed box: equal up to the last bits. The series view must
  // build (it hung in niceTicks).
  std::vector<Sample> series(5);
  for (int k = 0; k < 5; ++k) {
    series[k].strain = 0.1 * k;
    series[k].mu = 0.2;
    series[k].phi = k % 2 ? 0.63 : std::nextafter(0.63, 1.0);
    series[k].z = 6;
  }
  FrameData d;
  d.series = series;
  Frame f = buildFrame(View::Series, d, ViewDef{}, 640, 360);
  EXPECT_FALSE(f.texts.empty());
}

TEST(RenderFrame, ColorMapsEndpoints) {
  Rgba lo = mapColor(ColorMap::Viridis, 0), hi = mapColor(ColorMap::Viridis, 1);
  EXPECT_NEAR(lo.r, 0.267, 1e-3);
  EXPECT_NEAR(hi.g, 0.906, 1e-3);
  Rgba mid = mapColor(ColorMap::CoolWarm, 0.5);
  EXPECT_NEAR(mid.r, mid.b, 1e-6);  // the diverging map is neutral at its centre
}
