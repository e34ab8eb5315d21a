// Frame primitives and the 3D scenes (packing, force chains, cell outline). No GL.
#include <algorithm>
#include <cmath>

#include "beadpack/analysis/localization.h"
#include "beadpack/render/views.h"

namespace bp::render {

// --- Frame helpers ---

void Frame::fillRect(const Rect& r, const Rgba& c, bool overlay) {
  fillTriangle({r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, c, overlay);
  fillTriangle({r.x, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}, c, overlay);
}

void Frame::fillTriangle(P2 a, P2 b, P2 c, const Rgba& col, bool overlay) {
  auto& v = overlay ? overlays : fills;
  v.push_back({a, col});
  v.push_back({b, col});
  v.push_back({c, col});
}

void Frame::line(P2 a, P2 b, const Rgba& c, float w, const Rect& clip) {
  Polyline pl;
  pl.points = {a, b};
  pl.color = c;
  pl.width = w;
  pl.clip = clip;
  lines.push_back(std::move(pl));
}

void Frame::text(P2 pos, std::string s, float size, const Rgba& c, float alignX, float alignY, bool vertical) {
  Text t;
  t.pos = pos;
  t.text = std::move(s);
  t.size = size;
  t.color = c;
  t.alignX = alignX;
  t.alignY = alignY;
  t.vertical = vertical;
  texts.push_back(std::move(t));
}

// --- Snapshot analysis ---

int viewSlices(const ViewDef& def, double L2) {
  return def.slices > 0 ? std::max(3, def.slices) : analysis::sliceCount(L2, def.sliceWidth);
}

// The network part is the engine's forceNetwork (shared with the exporters), counted at F_N > 0
// as the pictures always have been (a bead resting on a neighbour with a vanishing force is not
// drawn as a rattler).
SnapshotView analyseSnapshot(const Snapshot& snap, const ContactLaw& law, int slices, bool withContacts) {
  SnapshotView sv;
  sv.snapshot = snap;
  size_t n = snap.positions.size();
  ForceNetwork net = withContacts ? forceNetwork(snap, law, 0.0) : forceNetwork({}, n, 0.0);
  sv.contacts = std::move(net.contacts);
  sv.contactCount = std::move(net.count);
  sv.beadForce = std::move(net.beadForce);
  sv.meanForce = net.meanForce;
  if (n > 0 && !snap.velocities.empty()) {
    const int k = slices > 0 ? std::max(3, slices) : analysis::sliceCount(snap.cell.L[1], analysis::kDefaultSliceWidth);
    sv.profile = analysis::velocityField(snap, k);
    sv.localization = analysis::localization(sv.profile).index;
  }
  return sv;
}

BandColumn bandColumn(const SnapshotView& sv) {
  BandColumn col;
  col.strain = sv.snapshot.strain;
  col.localRate = sv.profile.rate;
  col.localization = sv.localization;
  return col;
}

// --- Cameras and scenes ---

Camera cameraFor(CameraPreset preset, const PeriodicCell& cell, float aspect, float orbit, float zoom) {
  Camera cam;
  const Vec3& L = cell.L;
  cam.target = {float(L[0] / 2), float(L[1] / 2), float(L[2] / 2)};
  cam.fovY = 30;
  double fy = cam.fovY * M_PI / 180.0, fx = 2 * std::atan(std::tan(fy / 2) * aspect);
  double pad = 0.7;  // beads stick out of the cell by a radius
  double d = 0;
  switch (preset) {
    case CameraPreset::Oblique: {
      cam.azimuth = 35;
      cam.elevation = 25;
      double R = 0.5 * norm(L) + pad;
      d = R / std::sin(0.5 * std::min(fx, fy)) * 0.92;
      break;
    }
    case CameraPreset::Front:
      cam.azimuth = 0, cam.elevation = 0;
      d = std::max((L[1] / 2 + pad) / std::tan(fy / 2), (L[0] / 2 + pad) / std::tan(fx / 2)) + L[2] / 2;
      break;
    case CameraPreset::Side:
      cam.azimuth = 90, cam.elevation = 0;
      d = std::max((L[1] / 2 + pad) / std::tan(fy / 2), (L[2] / 2 + pad) / std::tan(fx / 2)) + L[0] / 2;
      break;
    case CameraPreset::Top:
      cam.azimuth = 0, cam.elevation = 89.5f;
      d = std::max((L[2] / 2 + pad) / std::tan(fy / 2), (L[0] / 2 + pad) / std::tan(fx / 2)) + L[1] / 2;
      break;
  }
  cam.azimuth += orbit;
  cam.distance = float(d * zoom);
  return cam;
}

namespace {
Vec3f toF(const Vec3& v) { return {float(v[0]), float(v[1]), float(v[2])}; }
const Rgba kOutline{0.25f, 0.25f, 0.28f, 1};
const Rgba kSceneBackground{0.97f, 0.97f, 0.975f, 1};

// An empty 3D panel of the snapshot's cell in viewport, seen by the view definition's camera.
Scene3D cellScene(const SnapshotView& sv, const ViewDef& def, const Rect& viewport) {
  Scene3D sc;
  sc.viewport = viewport;
  sc.background = kSceneBackground;
  sc.camera = cameraFor(def.camera, sv.snapshot.cell, viewport.w / std::max(1.0f, viewport.h), def.orbit, def.zoom);
  return sc;
}

// Bead i has at most def.rattlerContacts force-carrying contacts (none known: no rattler).
bool isRattler(const SnapshotView& sv, const ViewDef& def, size_t i) {
  return !sv.contactCount.empty() && sv.contactCount[i] <= def.rattlerContacts;
}
}  // namespace

void addCellOutline(Scene3D& scene, const PeriodicCell& cell, float radius, const Rgba& color) {
  const Vec3& L = cell.L;
  for (int a = 0; a < 3; ++a) {
    int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        Vec3 p{}, q{};
        p[b] = q[b] = i * L[b];
        p[c] = q[c] = j * L[c];
        p[a] = 0;
        q[a] = L[a];
        scene.tubes.push_back({toF(p), toF(q), radius, color});
      }
  }
}

BeadColoring beadColoring(const SnapshotView& sv, ColorBy by) {
  BeadColoring bc;
  const Snapshot& s = sv.snapshot;
  size_t n = s.positions.size();
  bc.value.assign(n, 0.0f);
  switch (by) {
    case ColorBy::NonAffineVelocity: {
      double rate = s.cell.shearRate();
      double scale = std::abs(rate) > 0 ? 1.0 / std::abs(rate) : 1.0;
      for (size_t i = 0; i < n; ++i) {
        Vec3 v = nonAffineVelocity(s.cell, s.positions[i], s.velocities.size() == n ? s.velocities[i] : Vec3{0, 0, 0});
        bc.value[i] = float(norm(v) * scale);
      }
      // Upper end of the bar: the 95th percentile, rounded up to a nice value.
      std::vector<float> sorted = bc.value;
      std::sort(sorted.begin(), sorted.end());
      double p95 = sorted.empty() ? 1.0 : sorted[size_t(0.95 * double(sorted.size() - 1))];
      if (!(p95 > 0)) p95 = 1;
      double mag = std::pow(10.0, std::floor(std::log10(p95)));
      double hi = mag;
      for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= p95) {
          hi = m * mag;
          break;
        }
      bc.lo = 0;
      bc.hi = hi;
      bc.label = std::abs(rate) > 0 ? "non-affine speed |ṽ| / (γ̇ a)" : "speed |v|";
      break;
    }
    case ColorBy::Contacts:
      for (size_t i = 0; i < n; ++i) bc.value[i] = float(sv.contactCount.empty() ? 0 : sv.contactCount[i]);
      bc.lo = 0, bc.hi = 12, bc.label = "contacts per bead";
      break;
    case ColorBy::MeanForce:
      for (size_t i = 0; i < n; ++i) bc.value[i] = sv.beadForce.empty() ? 0.0f : sv.beadForce[i];
      bc.lo = 0, bc.hi = 2, bc.label = "mean contact force / ⟨F_N⟩";
      break;
    case ColorBy::Uniform:
      bc.lo = 0, bc.hi = 1, bc.label = "";
      break;
  }
  return bc;
}

Scene3D buildPackingScene(const SnapshotView& sv, const ViewDef& def, const Rect& viewport) {
  Scene3D sc = cellScene(sv, def, viewport);
  const Snapshot& s = sv.snapshot;
  BeadColoring bc = beadColoring(sv, def.colorBy);
  size_t n = s.positions.size();
  sc.spheres.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const bool rattler = isRattler(sv, def, i);
    if (rattler && def.hideRattlers) continue;
    Rgba c = def.colorBy == ColorBy::Uniform ? Rgba{0.55f, 0.62f, 0.75f, 1}
                                             : mapColor(ColorMap::Viridis, (bc.value[i] - bc.lo) / (bc.hi - bc.lo));
    if (rattler) c = {0.86f, 0.86f, 0.86f, 1};  // dimmed: pale grey, carries no force
    sc.spheres.push_back({toF(s.positions[i]), 0.5f, c});
  }
  addCellOutline(sc, s.cell, 0.04f, kOutline);
  return sc;
}

Scene3D buildForceScene(const SnapshotView& sv, const ViewDef& def, const Rect& viewport) {
  Scene3D sc = cellScene(sv, def, viewport);
  const Snapshot& s = sv.snapshot;
  size_t n = s.positions.size();
  sc.spheres.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const bool rattler = isRattler(sv, def, i);
    if (rattler && def.hideRattlers) continue;
    sc.spheres.push_back({toF(s.positions[i]), def.ghostRadius, rattler ? Rgba{0.9f, 0.9f, 0.9f, 1} : Rgba{0.72f, 0.72f, 0.74f, 1}});
  }
  if (sv.meanForce > 0) {
    double span = std::max(1e-9, def.forceColorMax - def.forceThreshold);
    for (const Contact& c : sv.contacts) {
      double f = c.force / sv.meanForce;
      if (!(f > def.forceThreshold)) continue;
      Rgba col = mapColor(ColorMap::Viridis, (f - def.forceThreshold) / span);
      float r = std::min(0.3f, def.chainRadius * float(std::sqrt(f)));
      for (auto& [a, b] : splitPeriodicSegment(s.cell, s.positions[c.i], c.branch))
        sc.tubes.push_back({toF(a), toF(b), r, col});
    }
  }
  addCellOutline(sc, s.cell, 0.04f, kOutline);
  return sc;
}

}  // namespace bp::render
