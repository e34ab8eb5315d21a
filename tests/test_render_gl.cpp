// The GL renderer on OSMesa: small golden frames (tolerance), identical input ⇒ identical PNG
// bytes, and a short MP4 with the requested frame count and size (ffprobe).
//
// Goldens live in tests/golden/*.png. Regenerate after an intended change of the drawing with
//   BEADPACK_UPDATE_GOLDEN=1 ./tests/test_render_gl
// (then look at the PNGs before committing them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "beadpack/render/image_io.h"
#include "beadpack/render/movie.h"
#include "beadpack/render/offscreen.h"
#include "beadpack/render/views.h"
#include "beadpack/scene.h"
#include "beadpack/toymodel/profile.h"
#include "beadpack/toymodel/slider_frame.h"
#include "snapshot_fixture.h"

using bp::Configuration, bp::ContactLaw, bp::MaterialDef, bp::Rng, bp::Sample, bp::Snapshot, bp::fccLattice;
using namespace bp::render;
namespace fs = std::filesystem;

namespace {
OffscreenRenderer& renderer() {
  static OffscreenRenderer r;
  return r;
}

Snapshot smallSnapshot() { return bp::fixture::jitteredShearedFcc(3, 11, 0.8, 0.4, 0.002); }

struct Fixture {
  SnapshotView sv;
  std::vector<Sample> series;
  std::vector<BandColumn> bands;
  FrameData data;
  Fixture() {
    MaterialDef m;
    sv = analyseSnapshot(smallSnapshot(), ContactLaw(m), 8);
    for (int k = 0; k < 12; ++k) {
      Sample s;
      s.strain = 0.05 * k;
      s.mu = 0.2 + 0.01 * (k % 3);
      s.phi = 0.62 + 0.001 * k;
      s.z = 5.6 - 0.02 * k;
      series.push_back(s);
      BandColumn c;
      c.strain = s.strain;
      for (int j = 0; j < 8; ++j) c.localRate.push_back(j == (k / 3) % 8 ? 3.0 : 0.6);  // a moving band
      bands.push_back(c);
    }
    data.info = {uint32_t(sv.snapshot.positions.size()), 0.01, 8400, 0.98, "D"};
    data.snapshot = &sv;
    data.series = series;
    data.bands = bands;
    data.strain = 0.4;
  }
};

void checkGolden(const std::string& name, const Image& img) {
  std::string path = std::string(BEADPACK_SOURCE_DIR) + "/tests/golden/" + name;
  const char* update = std::getenv("BEADPACK_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    writePng(path, img);
    return;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " missing: run with BEADPACK_UPDATE_GOLDEN=1 to create it";
  Image golden = readPng(path);
  ImageDiff d = compareImages(img, golden, 24);
  EXPECT_TRUE(d.sameSize) << name;
  // Tolerance for other llvmpipe versions: a few pixels may differ at edges.
  EXPECT_LT(d.fractionOver, 0.01) << name << ": max channel difference " << d.maxDiff;
  if (d.fractionOver >= 0.01) writePng(std::string(BEADPACK_BINARY_DIR) + "/tests/" + name + ".actual.png", img);
}

/// One view of the fixture's data, rendered and checked against golden `name`.
void checkGoldenView(const std::string& name, View view, const FrameData& data, double forceThreshold = ViewDef{}.forceThreshold,
                     int width = 320, int height = 200) {
  ViewDef def;
  def.forceThreshold = forceThreshold;
  checkGolden(name, renderer().render(buildFrame(view, data, def, width, height)));
}
}  // namespace

TEST(RenderGl, GoldenPacking) { checkGoldenView("packing_small.png", View::Packing, Fixture().data); }

TEST(RenderGl, GoldenForces) { checkGoldenView("forces_small.png", View::Forces, Fixture().data, 0.8); }

TEST(RenderGl, GoldenBands) { checkGoldenView("bands_small.png", View::Bands, Fixture().data); }

TEST(RenderGl, GoldenAnalogy) {
  // The packing of the fixture beside its equivalent slider (μ_S = 0.21, μ_D = 0.14), a
  // synthetic μ(γ) that rises and drops three times, the piston aligned to the drops.
  Fixture fx;
  std::vector<Sample> series;
  double mu = 0.15;
  for (int k = 0; k < 60; ++k) {
    Sample s;
    s.strain = 0.005 * k;
    s.stress.yy = 1;
    s.stress.xy = -mu;
    s.phi = 0.62 + 0.002 * std::sin(0.3 * k);
    series.push_back(s);
    mu += (k == 14 || k == 32 || k == 50) ? -0.05 : 0.0025;
  }
  std::vector<double> mus, drops;
  for (const Sample& s : series) mus.push_back(shearStressRatio(s));
  for (const bp::analysis::StressDrop& d : analogyStressDrops(mus)) drops.push_back(series[d.begin].strain);
  ASSERT_EQ(drops.size(), 3u);
  auto profile = bp::toy::makeEquivalentProfile(0.21, 0.14, 1.0);
  StrainToTravel map = chooseStrainToTravel(drops, 0, 0, 0.05, 1.0, profile->stats().lowestX, crestPosition(*profile));
  AnalogySlider slider(profile, bp::toy::defaultSliderDef(), map);
  slider.follow(series.back().strain);
  bp::toy::SliderFrame sf = bp::toy::buildSliderFrame(slider.slider());
  AnalogyData ad;
  ad.history = &slider.history();
  ad.mapping = map;
  ad.muStatic = 0.21;
  ad.muDynamic = 0.14;
  ad.slider = "equivalent slider";
  fx.data.series = series;
  fx.data.strain = series.back().strain;
  fx.data.slider = &sf;
  fx.data.analogy = &ad;
  checkGoldenView("analogy_small.png", View::Analogy, fx.data, 0.8, 640, 360);
}

TEST(RenderGl, IdenticalInputGivesIdenticalPngBytes) {
  Fixture fx;
  ViewDef def;
  Frame f = buildFrame(View::Dashboard, fx.data, def, 640, 360);
  auto a = encodePng(renderer().render(f));
  auto b = encodePng(renderer().render(f));
  EXPECT_EQ(a, b);
  // A frame of another size in between must not change the result.
  renderer().render(buildFrame(View::Profile, fx.data, def, 200, 150));
  auto c = encodePng(renderer().render(buildFrame(View::Dashboard, fx.data, def, 640, 360)));
  EXPECT_EQ(a, c);
}

TEST(RenderGl, RendersTheFrameSize) {
  Fixture fx;
  ViewDef def;
  Image img = renderer().render(buildFrame(View::Series, fx.data, def, 333, 211));
  EXPECT_EQ(img.width, 333);
  EXPECT_EQ(img.height, 211);
  EXPECT_EQ(img.rgb.size(), size_t(333 * 211 * 3));
}

TEST(RenderGl, ShortMovieHasRequestedFramesAndSize) {
  // ffmpeg is a dependency (tools/install-deps installs it): its absence is a failure, not a skip.
  ASSERT_TRUE(ffmpegAvailable()) << "ffmpeg not found in PATH";
  Fixture fx;
  ViewDef def;
  std::string dir = std::string(BEADPACK_BINARY_DIR) + "/tests";
  fs::create_directories(dir);
  std::string path = dir + "/render_test_movie.mp4";
  fs::remove(path);
  {
    MovieWriter mw(path, 160, 120);
    for (int k = 0; k < 7; ++k) {
      def.orbit = 10.0f * float(k);
      mw.add(renderer().render(buildFrame(View::Packing, fx.data, def, 160, 120)));
    }
    EXPECT_FALSE(fs::exists(path));  // only published on finish
    mw.finish();
  }
  ASSERT_TRUE(fs::exists(path));
  std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                    "stream=nb_read_frames,width,height,pix_fmt,codec_name -of default=noprint_wrappers=1 '" + path + "'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  EXPECT_NE(out.find("nb_read_frames=7"), std::string::npos) << out;
  EXPECT_NE(out.find("width=160"), std::string::npos) << out;
  EXPECT_NE(out.find("height=120"), std::string::npos) << out;
  EXPECT_NE(out.find("codec_name=h264"), std::string::npos) << out;
  EXPECT_NE(out.find("pix_fmt=yuv420p"), std::string::npos) << out;
  fs::remove(path);
}

TEST(RenderGl, AbortedOutputsLeaveNothing) {
  std::string dir = std::string(BEADPACK_BINARY_DIR) + "/tests/render_abort_frames";
  fs::remove_all(dir);
  {
    PngSequenceWriter w(dir);
    Image img{32, 32, std::vector<uint8_t>(32 * 32 * 3, 128)};
    w.add(img);
    w.add(img);
    EXPECT_TRUE(fs::exists(w.framePath(1)));
  }  // destroyed without finish(): removed
  EXPECT_FALSE(fs::exists(dir));
  if (ffmpegAvailable()) {
    std::string path = std::string(BEADPACK_BINARY_DIR) + "/tests/render_abort.mp4";
    {
      MovieWriter mw(path, 32, 32);
      mw.add(Image{32, 32, std::vector<uint8_t>(32 * 32 * 3, 50)});
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".part.mp4"));
  }
  EXPECT_THROW(PngSequenceWriter("/nonexistent-folder-xyz/frames"), OutputError);
}
