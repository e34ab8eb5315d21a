// Rendering benchmark (docs/benchmarks.md, "Rendering"): ms per frame for an N = 4000 packing
// with force chains at 1280x720, offscreen (OSMesa llvmpipe), PNG encoding excluded.
//   beadpack-render-bench [--n-cells 10] [--frames 20] [--size 1280x720] [--view forces] [--png first.png] [--samples 4]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "beadpack/reference/paper.h"
#include "beadpack/render/image_io.h"
#include "beadpack/render/offscreen.h"
#include "beadpack/render/views.h"
#include "beadpack/scene.h"

int main(int argc, char** argv) {
  int cells = 10, frames = 20, w = 1280, h = 720, samples = 4;
  std::string viewName = "forces", png;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    if (a == "--n-cells") cells = std::atoi(argv[i + 1]);
    else if (a == "--frames") frames = std::atoi(argv[i + 1]);
    else if (a == "--size") std::sscanf(argv[i + 1], "%dx%d", &w, &h);
    else if (a == "--view") viewName = argv[i + 1];
    else if (a == "--png") png = argv[i + 1];
    else if (a == "--samples") samples = std::atoi(argv[i + 1]);
  }
  bp::render::View view;
  if (!bp::render::parseView(viewName, view)) {
    std::fprintf(stderr, "unknown view %s\n", viewName.c_str());
    return 2;
  }
  // A slightly compressed, jittered fcc packing: ~12 contacts per bead with a spread of forces.
  bp::Configuration conf = bp::fccLattice(cells, 0.995);
  bp::Rng rng(7);
  for (auto& p : conf.positions)
    for (int a = 0; a < 3; ++a) p[a] += 0.01 * (rng.uniform() - 0.5);
  bp::Snapshot snap;
  snap.cell = conf.cell;
  snap.cell.offset = 0.3 * snap.cell.L[0];
  snap.cell.offsetRate = 0.01 * snap.cell.L[1];
  snap.strain = 0.3;
  for (auto& p : conf.positions) {
    bp::Vec3 q = p;
    snap.cell.wrap(q);
    snap.positions.push_back(q);
    snap.velocities.push_back({0.01 * (q[1] - snap.cell.L[1] / 2) + 0.002 * (rng.uniform() - 0.5), 0, 0});
  }
  bp::MaterialDef mat;
  mat.stiffnessNumber = bp::reference::kKappa1;
  bp::render::SnapshotView sv = bp::render::analyseSnapshot(snap, bp::ContactLaw(mat), 20);
  std::vector<bp::render::BandColumn> bands;
  std::vector<bp::Sample> series;
  for (int k = 0; k < 50; ++k) {
    bp::render::BandColumn c = bp::render::bandColumn(sv);
    c.strain = 0.02 * k;
    bands.push_back(c);
    bp::Sample s;
    s.strain = 0.02 * k;
    s.mu = 0.2 + 0.02 * std::sin(k * 0.7);
    s.phi = 0.62;
    s.z = 5.5;
    series.push_back(s);
  }
  bp::render::FrameData d;
  d.info = {uint32_t(snap.positions.size()), 0.01, bp::reference::kKappa1, 0.98, "D"};
  d.snapshot = &sv;
  d.bands = bands;
  d.series = series;
  d.strain = 0.3;
  bp::render::ViewDef def;
  bp::render::RendererDef rdef;
  rdef.samples = samples;
  bp::render::OffscreenRenderer r(rdef);
  size_t chains = 0;
  for (const auto& c : sv.contacts) chains += c.force > sv.meanForce;
  // Warm-up frame (shader JIT, atlas glyphs).
  bp::render::Image first = r.render(bp::render::buildFrame(view, d, def, w, h));
  if (!png.empty()) bp::render::writePng(png, first);
  double build = 0, draw = 0;
  for (int f = 0; f < frames; ++f) {
    def.orbit = float(f);
    auto t0 = std::chrono::steady_clock::now();
    bp::render::Frame fr = bp::render::buildFrame(view, d, def, w, h);
    auto t1 = std::chrono::steady_clock::now();
    bp::render::Image img = r.render(fr);
    auto t2 = std::chrono::steady_clock::now();
    build += std::chrono::duration<double, std::milli>(t1 - t0).count();
    draw += std::chrono::duration<double, std::milli>(t2 - t1).count();
  }
  std::printf("view %s, N = %zu beads, %zu contacts, %zu chains (f > 1), %dx%d, %s\n", viewName.c_str(),
              snap.positions.size(), sv.contacts.size(), chains, w, h, r.renderer().glInfo().c_str());
  std::printf("build %.2f ms/frame, render+readback %.2f ms/frame, total %.2f ms/frame over %d frames\n",
              build / frames, draw / frames, (build + draw) / frames, frames);
  return 0;
}
