// The views: panels (plots, 3D panels with colour bars) composed into frames. No GL.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "beadpack/analysis/localization.h"
#include "beadpack/render/plot.h"
#include "beadpack/render/views.h"

namespace bp::render {

namespace {
const Rgba kInk{0.12f, 0.12f, 0.12f, 1};
const Rgba kBlue{0.12f, 0.35f, 0.70f, 1};
const Rgba kRed{0.80f, 0.15f, 0.12f, 1};
const Rgba kGreen{0.10f, 0.55f, 0.25f, 1};
const Rgba kOrange{0.90f, 0.50f, 0.05f, 1};
const Rgba kGrey{0.45f, 0.45f, 0.45f, 1};

struct Named {
  const char* name;
  int value;
};
constexpr Named kViews[] = {{"packing", int(View::Packing)}, {"forces", int(View::Forces)},
                            {"profile", int(View::Profile)}, {"bands", int(View::Bands)},
                            {"series", int(View::Series)},   {"slider", int(View::Slider)},
                            {"dashboard", int(View::Dashboard)}, {"analogy", int(View::Analogy)}};
constexpr Named kColorBy[] = {{"velocity", int(ColorBy::NonAffineVelocity)}, {"contacts", int(ColorBy::Contacts)},
                              {"force", int(ColorBy::MeanForce)}, {"uniform", int(ColorBy::Uniform)}};
constexpr Named kCameras[] = {{"oblique", int(CameraPreset::Oblique)}, {"front", int(CameraPreset::Front)},
                              {"side", int(CameraPreset::Side)}, {"top", int(CameraPreset::Top)}};

template <size_t N>
const char* nameOf(const Named (&t)[N], int v) {
  for (auto& e : t)
    if (e.value == v) return e.name;
  return "?";
}
/// Sets v to the enumerator named s in t; false (v untouched) for an unknown name.
template <class Enum, size_t N>
bool parse(const Named (&t)[N], const std::string& s, Enum& v) {
  for (auto& e : t)
    if (s == e.name) {
      v = Enum(e.value);
      return true;
    }
  return false;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A 3D panel with a caption above and a colour bar on the right.
void add3DPanel(Frame& f, const Rect& rect, Scene3D scene, const std::string& caption, const ColorBar* bar,
                float fs) {
  float top = caption.empty() ? 0 : 1.9f * fs;
  float right = bar ? 6.0f * fs : 0;
  scene.viewport = {rect.x, rect.y + top, rect.w - right, rect.h - top};
  f.scenes.push_back(std::move(scene));
  if (!caption.empty()) f.text({rect.x + 0.5f * fs, rect.y + 1.35f * fs}, caption, 1.15f * fs, kInk, 0, 1);
  if (bar) {
    ColorBar b = *bar;
    b.rect = {rect.x + rect.w - right + 0.8f * fs, rect.y + top + 0.12f * (rect.h - top), 0.9f * fs,
              0.76f * (rect.h - top)};
    b.fontSize = fs;
    addColorBar(f, b);
  }
}

}  // namespace

void addPackingPanel(Frame& f, const Rect& rect, const SnapshotView& sv, const ViewDef& def, float fs,
                     const std::string& caption) {
  Scene3D sc = buildPackingScene(sv, def, rect);
  if (def.colorBy == ColorBy::Uniform) {
    add3DPanel(f, rect, std::move(sc), caption, nullptr, fs);
    return;
  }
  BeadColoring bc = beadColoring(sv, def.colorBy);
  ColorBar bar;
  bar.map = ColorMap::Viridis;
  bar.label = bc.label;
  bar.ticks = linearTicks(bc.lo, bc.hi, def.colorBy == ColorBy::Contacts ? 6 : 4);
  sc.viewport = rect;  // re-fitted by add3DPanel; keep camera aspect close to the final one
  add3DPanel(f, rect, std::move(sc), caption, &bar, fs);
}

void addForcePanel(Frame& f, const Rect& rect, const SnapshotView& sv, const ViewDef& def, float fs,
                   const std::string& caption) {
  Scene3D sc = buildForceScene(sv, def, rect);
  ColorBar bar;
  bar.map = ColorMap::Viridis;
  bar.label = "f = F_N / ⟨F_N⟩";
  double lo = def.forceThreshold, hi = def.forceColorMax;
  bar.ticks = linearTicks(lo, hi, 4);
  add3DPanel(f, rect, std::move(sc), caption, &bar, fs);
}

namespace {
std::string strainCaption(const char* what, double strain) { return std::string(what) + fmt("   γ = %.3f", strain); }

float fontFor(int height, float base) { return std::clamp(float(height) / 720.0f * base, 8.0f, 48.0f); }
}  // namespace

const char* viewName(View v) { return nameOf(kViews, int(v)); }
bool parseView(const std::string& name, View& v) { return parse(kViews, name, v); }
std::string viewNames() {
  std::string s;
  for (auto& e : kViews) s += (s.empty() ? "" : ", ") + std::string(e.name);
  return s;
}
bool viewNeedsSnapshot(View v) {
  return v == View::Packing || v == View::Forces || v == View::Profile || v == View::Bands || v == View::Dashboard ||
         v == View::Analogy;
}
const char* colorByName(ColorBy c) { return nameOf(kColorBy, int(c)); }
bool parseColorBy(const std::string& name, ColorBy& c) { return parse(kColorBy, name, c); }
const char* cameraPresetName(CameraPreset c) { return nameOf(kCameras, int(c)); }
bool parseCameraPreset(const std::string& name, CameraPreset& c) { return parse(kCameras, name, c); }

double shearStressRatio(const Sample& s) { return s.stress.yy != 0 ? std::abs(s.stress.xy) / s.stress.yy : NAN; }

std::string analogyTitleLine(const RunInfo& info, double muS, double muD, double strain) {
  std::string s = "N = " + std::to_string(info.n);
  s += "    I = " + fmt("%.3g", info.inertia);
  s += "    μ_S = " + (muS > 0 ? fmt("%.3f", muS) : std::string("—"));
  s += "    μ_D = " + (muD > 0 ? fmt("%.3f", muD) : std::string("—"));
  s += "    f = μ_D/μ_S = " + (muS > 0 && muD > 0 ? fmt("%.2f", muD / muS) : std::string("—"));
  s += "    γ = " + fmt("%.3f", strain);
  return s;
}

std::string titleLine(const RunInfo& info, double strain) {
  std::string s = "N = " + std::to_string(info.n);
  s += "    I = " + fmt("%.3g", info.inertia);
  s += "    κ = " + fmt("%.6g", info.kappa);
  s += "    ζ = " + fmt("%.3g", info.zeta);
  s += "    γ = " + fmt("%.3f", strain);
  if (!info.procedure.empty()) s += "    procedure " + info.procedure;
  return s;
}

// --- Plot panels ---

namespace {
// A field's slice values v1 / (γ̇ L2) against x2 / L2 (v1 / [√(aP/m)] against x2 without shear).
Curve profileCurve(const analysis::VelocityField& p, bool normalised) {
  Curve c;
  const double vs = normalised ? 1.0 / (p.shearRate * p.L2) : 1.0, xs = p.L2 > 0 ? 1.0 / p.L2 : 1.0;
  for (size_t k = 0; k < p.x2.size(); ++k) {
    c.y.push_back(p.x2[k] * xs);
    c.x.push_back(k < p.v1.size() ? p.v1[k] * vs : NAN);
  }
  return c;
}
}  // namespace

void addProfilePanel(Frame& f, const Rect& rect, const analysis::VelocityField& p, float fs,
                     std::span<const analysis::VelocityField> windows) {
  PlotDef def;
  def.rect = rect;
  def.fontSize = fs;
  const double L2 = p.L2;
  const bool normalised = std::abs(p.shearRate) > 0 && L2 > 0;
  const analysis::Localization loc = analysis::localization(p);
  def.title = windows.empty() ? "Velocity profile (cf. Fig. 4)" : "Velocity profile, then averaged (cf. Fig. 5)";
  if (std::isfinite(loc.index)) def.title += fmt("   L = %.2f", loc.index);
  Curve sim = profileCurve(p, normalised), aff;
  sim.color = kBlue;
  sim.markers = true;
  sim.width = 2;
  sim.label = windows.empty() ? "slice mean ⟨v₁⟩ (" + std::to_string(p.slices()) + " × " + fmt("%.2f a)", p.width) : "instantaneous";
  aff.color = kRed;
  aff.dash = 8;
  aff.width = 1.6f;
  aff.label = "affine γ̇ (x₂ − L₂/2)";
  if (normalised) {
    aff.y = {0.0, 1.0};
    aff.x = {-0.5, 0.5};
  }
  def.x.label = normalised ? "v₁ / (γ̇ L₂)" : "v₁  [√(aP/m)]";
  def.y.label = L2 > 0 ? "x₂ / L₂" : "x₂";
  def.y.autoRange = false;
  def.y.min = 0;
  def.y.max = 1;
  def.x.includeZero = true;
  def.curves = {aff, sim};
  // Fig. 5: the profiles averaged over growing strain windows from the same instant.
  const Rgba windowColors[] = {kRed, kGreen, kInk, kOrange};
  const float windowDash[] = {3, 7, 0, 11};
  for (size_t w = 0; w < windows.size(); ++w) {
    Curve c = profileCurve(windows[w], normalised);
    c.color = windowColors[w % 4];
    c.dash = windowDash[w % 4];
    c.width = 1.8f;
    c.label = fmt("mean over Δγ = %.3g", windows[w].window);
    def.curves.push_back(std::move(c));
  }
  if (normalised) {
    def.x.autoRange = false;
    double m = 0.6;
    for (const Curve& c : def.curves)
      for (double v : c.x)
        if (std::isfinite(v)) m = std::max(m, std::abs(v) * 1.1);
    m = std::ceil(m * 10) / 10;
    def.x.min = -m;
    def.x.max = m;
  }
  def.legend = Legend::TopLeft;
  PlotArea pa = addPlot(f, def);
  if (loc.band && L2 > 0) {  // the band: its centre (dotted) and its width (shaded)
    const double y = loc.position / L2, h = 0.5 * loc.width / L2;
    for (double yy : {y - h, y + h}) {
      const double yc = yy - std::floor(yy);
      f.line(pa.map(pa.x0, yc), pa.map(pa.x1, yc), {0.55f, 0.02f, 0.10f, 0.55f}, 1.0f);
    }
    f.text(pa.map(pa.x1, y - std::floor(y)), "band ", 0.9f * fs, {0.55f, 0.02f, 0.10f, 1}, 1.0f, 0.5f);
  }
}

void addBandsPanel(Frame& f, const Rect& rect, std::span<const BandColumn> bands, double strainEnd,
                   const ViewDef&, float fs) {
  PlotDef def;
  def.rect = rect;
  def.fontSize = fs;
  def.title = "Local shear rate, space-time (cf. Figs. 4-5)";
  if (!bands.empty() && std::isfinite(bands.back().localization))
    def.title += fmt("   L = %.2f", bands.back().localization);
  def.grid = false;
  def.legend = Legend::None;
  def.rightMargin = 7.0f * fs;
  def.x.label = "strain γ";
  def.y.label = "x₂ / L₂";
  def.y.autoRange = false;
  def.y.min = 0, def.y.max = 1;
  def.x.autoRange = false;
  double s0 = bands.empty() ? 0 : bands.front().strain, s1 = bands.empty() ? 1 : bands.back().strain;
  if (strainEnd > s1) s1 = strainEnd;
  double ds = bands.size() > 1 ? (bands.back().strain - bands.front().strain) / double(bands.size() - 1) : 0.1;
  if (!(ds > 0)) ds = 0.1;
  def.x.min = s0 - ds / 2;
  def.x.max = std::max(s1 + ds / 2, def.x.min + 1e-6);
  PlotArea pa = addPlot(f, def);
  for (size_t c = 0; c < bands.size(); ++c) {
    double left = c == 0 ? bands[c].strain - ds / 2 : 0.5 * (bands[c - 1].strain + bands[c].strain);
    double right = c + 1 == bands.size() ? bands[c].strain + ds / 2 : 0.5 * (bands[c].strain + bands[c + 1].strain);
    size_t n = bands[c].localRate.size();
    for (size_t k = 0; k < n; ++k) {
      P2 a = pa.map(left, double(k + 1) / double(n)), b = pa.map(right, double(k) / double(n));
      f.fillRect({a.x, a.y, b.x - a.x + 0.5f, b.y - a.y + 0.5f}, localRateColor(bands[c].localRate[k]));
    }
  }
  // Signed, linear colour bar: negative (backward) rates, 0 (rigid) and 1 (affine) distinct.
  ColorBar bar;
  bar.map = ColorMap::LocalRate;
  bar.rect = {pa.area.x + pa.area.w + 1.2f * fs, pa.area.y + 0.05f * pa.area.h, 0.9f * fs, 0.9f * pa.area.h};
  bar.fontSize = fs;
  bar.label = "local rate / γ̇";
  for (int v = int(kLocalRateMin); v <= int(kLocalRateMax); ++v) {
    std::string label = v == int(kLocalRateMin) ? "≤ −1" : v == int(kLocalRateMax) ? "≥ 4" : fmt("%.0f", double(v));
    if (v == 0) label = "0 rigid";
    if (v == 1) label = "1 affine";
    bar.ticks.push_back({localRateToT(v), label});
  }
  addColorBar(f, bar);
}

void addSeriesPanel(Frame& f, const Rect& rect, std::span<const Sample> series, double strainEnd, float fs) {
  struct Row {
    const char* label;
    double Sample::*field;
    Rgba color;
  };
  const Row rows[] = {{"μ", &Sample::mu, kBlue}, {"Φ", &Sample::phi, kGreen}, {"z", &Sample::z, kRed}};
  double s0 = series.empty() ? 0 : series.front().strain, s1 = series.empty() ? 0 : series.back().strain;
  if (strainEnd > s1) s1 = strainEnd;
  if (!(s1 > s0)) s1 = s0 + 1;
  std::vector<StackRow> stack;
  for (const Row& r : rows) {
    StackRow row;
    row.yLabel = r.label;
    row.curve.color = r.color;
    row.curve.width = 1.6f;
    for (const Sample& s : series) {
      row.curve.x.push_back(s.strain);
      row.curve.y.push_back(s.*r.field);
    }
    stack.push_back(std::move(row));
  }
  std::vector<PlotArea> areas = addStackedPlots(f, rect, "Time series against strain", "strain γ", s0, s1, stack, fs);
  // Frame 0 of a run (the packing before shearing) has no samples yet: axes and a note, not a
  // blank panel or an error, so a movie of the series starts at the first snapshot.
  if (series.empty() && !areas.empty()) {
    const Rect& a = areas.front().area;
    f.text({a.x + a.w / 2, a.y + a.h / 2}, "no samples yet (γ = 0)", fs, {0.45f, 0.45f, 0.45f, 1}, 0.5f, 0.5f);
  }
}

namespace {
void arrow(Frame& f, P2 a, P2 b, const Rgba& c, float w, const std::string& label, float fs) {
  float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
  if (len < 1) return;
  float ux = dx / len, uy = dy / len, head = std::min(len * 0.5f, 3.5f * w + 6);
  P2 base{b.x - ux * head, b.y - uy * head};
  f.line(a, base, c, w);
  f.fillTriangle(b, {base.x - uy * head * 0.45f, base.y + ux * head * 0.45f},
                 {base.x + uy * head * 0.45f, base.y - ux * head * 0.45f}, c, true);
  if (!label.empty()) f.text({b.x + ux * 0.8f * fs, b.y + uy * 0.8f * fs}, label, 1.2f * fs, c, 0.5f, 0.5f);
}

// The slider panel's world → pixel map: the window horizontally, the profile ± room for the
// force arrows vertically, fitted into area with one scale.
struct SliderWorld {
  double xl = 0, yl = 0, scale = 1;  ///< world corner (bottom left) and pixels per world unit
  float ox = 0, oy = 0;              ///< its pixel position
  P2 map(double x, double y) const { return P2{float(ox + (x - xl) * scale), float(oy - (y - yl) * scale)}; }
};

SliderWorld sliderWorld(const Rect& area, const toy::SliderFrame& s) {
  double xl = s.windowLeft, xr = s.windowRight;
  if (!(xr > xl)) xl = s.slider.x - 1, xr = s.slider.x + 1;
  double yl = 1e300, yh = -1e300;
  for (auto& p : s.profile) yl = std::min(yl, p.y), yh = std::max(yh, p.y);
  if (!(yh >= yl)) yl = s.slider.y - 0.5, yh = s.slider.y + 0.5;
  auto extend = [&](const toy::ForceArrow& a) {
    if (!a.visible) return;
    yl = std::min(yl, a.origin.y + a.vector.y);
    yh = std::max(yh, a.origin.y + a.vector.y);
  };
  extend(s.weight), extend(s.drive), extend(s.reaction);
  double H = std::max(yh - yl, 1e-6);
  yl -= 0.35 * H;
  yh += 0.25 * H;
  SliderWorld w;
  w.xl = xl, w.yl = yl;
  w.scale = std::min(area.w / (xr - xl), area.h / (yh - yl));
  w.ox = float(area.x + 0.5 * (area.w - (xr - xl) * w.scale));
  w.oy = float(area.y + 0.5 * (area.h + (yh - yl) * w.scale));
  return w;
}

// Ground under the profile, the profile line and the slider's dashed trace.
void drawSliderGround(Frame& f, const toy::SliderFrame& s, const SliderWorld& world) {
  const float ground = world.map(world.xl, world.yl).y;
  const Rgba soil{0.87f, 0.80f, 0.66f, 1};
  for (size_t i = 0; i + 1 < s.profile.size(); ++i) {
    P2 a = world.map(s.profile[i].x, s.profile[i].y), b = world.map(s.profile[i + 1].x, s.profile[i + 1].y);
    f.fillTriangle(a, b, {b.x, ground}, soil);
    f.fillTriangle(a, {b.x, ground}, {a.x, ground}, soil);
  }
  Polyline prof;
  for (auto& p : s.profile) prof.points.push_back(world.map(p.x, p.y));
  prof.color = {0.35f, 0.25f, 0.12f, 1};
  prof.width = 2.5f;
  f.lines.push_back(prof);
  Polyline trace;
  for (auto& p : s.trace) trace.points.push_back(world.map(p.x, p.y));
  trace.color = kOrange;
  trace.width = 1.5f;
  trace.dash = 5;
  if (trace.points.size() > 1) f.lines.push_back(trace);
}

// The slider (a disc resting on its surface point), the piston and the force arrows.
void drawSliderBody(Frame& f, const Rect& area, const toy::SliderFrame& s, const SliderWorld& world, float fs) {
  P2 c = world.map(s.slider.x, s.slider.y);
  float rad = std::max(5.0f, 0.9f * fs);
  P2 centre{c.x, c.y - rad};
  const int seg = 32;
  for (int i = 0; i < seg; ++i) {
    double a0 = 2 * M_PI * i / seg, a1 = 2 * M_PI * (i + 1) / seg;
    f.fillTriangle(centre, {centre.x + rad * float(std::cos(a0)), centre.y + rad * float(std::sin(a0))},
                   {centre.x + rad * float(std::cos(a1)), centre.y + rad * float(std::sin(a1))},
                   {0.25f, 0.30f, 0.45f, 1}, true);
  }
  if (s.hasPiston) {
    P2 p = world.map(s.pistonX, s.slider.y);
    float w = 0.8f * fs;
    Rgba pc = s.pistonTouching ? Rgba{0.3f, 0.3f, 0.3f, 1} : Rgba{0.6f, 0.6f, 0.6f, 1};
    f.fillRect({p.x - w, centre.y - 1.6f * rad, w, 3.2f * rad}, pc, true);
    f.fillRect({area.x, centre.y - 0.3f * rad, std::max(0.0f, p.x - w - area.x), 0.6f * rad}, pc, true);
  }
  auto drawForce = [&](const toy::ForceArrow& a, const Rgba& col) {
    if (!a.visible) return;
    P2 o = world.map(a.origin.x, a.origin.y);
    o.y -= rad;  // forces act at the disc centre
    P2 tip{o.x + float(a.vector.x * world.scale), o.y - float(a.vector.y * world.scale)};
    arrow(f, o, tip, col, 2.5f, a.label, fs);
  };
  drawForce(s.weight, kBlue);
  drawForce(s.drive, kGreen);
  drawForce(s.reaction, kRed);
}

// The info lines above the scene (travel, contact, take-offs; forces and the expected μ).
void drawSliderInfo(Frame& f, const Rect& rect, const toy::SliderFrame& s, float fs) {
  // The clock is the travel in wavelengths (reduced units): seconds of a toy with M = W = 1
  // ("t = 25925.82 s" at slow piston speeds) say nothing in class.
  std::string l1 = fmt("travel = %.3f λ", s.wavelength > 0 ? s.travel / s.wavelength : s.travel) + "    contact: " +
                   toy::contactName(s.contact) + "    take-offs: " + std::to_string(s.takeoffs);
  std::string l2 = (s.hasPiston ? fmt("piston force / W = %.3f", s.muApplied) + fmt("    running μ_D = %.4f", s.muRunning)
                                : fmt("F / W = %.3f", s.muApplied)) +
                   fmt("    expected μ_S = %.4f", s.muStaticExpected) + fmt("    μ_D = %.4f", s.muDynamicExpected);
  const std::string t1 = "Bumpy slider (paper §III E 3, Fig. 12)    " + l1;
  // A narrow panel (the analogy view's right half) wraps the info at its "    " separators
  // (the frame description has no font: widths estimated at 0.55 em per character).
  const float avail = rect.w - 2 * fs;
  auto width = [](const std::string& u, float size) {
    size_t n = 0;
    for (unsigned char c : u) n += (c & 0xC0) != 0x80;
    return 0.55f * size * float(n);
  };
  const float size = width(t1, 1.1f * fs) <= avail && width(l2, 1.1f * fs) <= avail ? 1.1f * fs : fs;
  float y = rect.y + 1.6f * fs;
  for (const auto& [text, col] : {std::pair<std::string, Rgba>{t1, kInk}, std::pair<std::string, Rgba>{l2, kGrey}}) {
    std::string line;
    size_t pos = 0;
    while (pos <= text.size()) {
      size_t next = text.find("    ", pos);
      const std::string tok = text.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
      if (!line.empty() && width(line + "    " + tok, size) > avail) {
        f.text({rect.x + fs, y}, line, size, col, 0, 1);
        y += 1.4f * size;
        line.clear();
      }
      line += (line.empty() ? "" : "    ") + tok;
      if (next == std::string::npos) break;
      pos = next + 4;
    }
    f.text({rect.x + fs, y}, line, size, col, 0, 1);
    y += 1.4f * size;
  }
}

}  // namespace

void addSliderPanel(Frame& f, const Rect& rect, const toy::SliderFrame& s, float fs) {
  const float infoH = 4.0f * fs;
  const Rect area{rect.x + fs, rect.y + infoH, rect.w - 2 * fs, rect.h - infoH - fs};
  const SliderWorld w = sliderWorld(area, s);
  drawSliderGround(f, s, w);
  drawSliderBody(f, area, s, w, fs);
  drawSliderInfo(f, rect, s, fs);
}

void addAnalogyPanels(Frame& f, const Rect& rect, const FrameData& d, const ViewDef& def, float fs) {
  if (!d.snapshot) throw ViewError("the analogy view needs a snapshot (the run file has none)");
  if (!d.slider || !d.analogy || !d.analogy->history)
    throw ViewError("the analogy view needs its slider (no slider frame given)");
  const AnalogyData& a = *d.analogy;
  const StrainToTravel& m = a.mapping;
  const float titleH = 3.9f * fs;
  f.fillRect({rect.x, rect.y, rect.w, titleH}, {0.93f, 0.94f, 0.96f, 1});
  f.text({rect.x + rect.w / 2, rect.y + 1.5f * fs}, analogyTitleLine(d.info, a.muStatic, a.muDynamic, d.strain),
         1.3f * fs, kInk, 0.5f, 0.5f);
  f.text({rect.x + rect.w / 2, rect.y + 3.1f * fs},
         "stress ↔ push   σ₂₂ ↔ weight   strain ↔ travel   volume ↔ height   rearrangement ↔ fall   (" + a.slider + ")",
         0.95f * fs, kGrey, 0.5f, 0.5f);
  const float top = rect.y + titleH, H = rect.h - titleH, half = rect.w / 2, gap = 0.5f * fs;
  const float sceneH = 0.52f * H;
  const Rect left{rect.x, top, half - gap / 2, H}, right{rect.x + half + gap / 2, top, half - gap / 2, H};

  // The packing: force chains, then |σ12|/σ22 and Φ against γ with the stress drops.
  addForcePanel(f, {left.x, left.y, left.w, sceneH}, *d.snapshot, def, fs,
                "Packing: force chains, f > " + fmt("%g", def.forceThreshold));
  std::vector<double> mu, drops;
  for (const Sample& s : d.series) mu.push_back(shearStressRatio(s));
  for (const analysis::StressDrop& k : analogyStressDrops(mu, a.drops)) drops.push_back(d.series[k.begin].strain);
  double g0 = d.series.empty() ? 0 : d.series.front().strain, g1 = d.series.empty() ? 1 : d.series.back().strain;
  g1 = std::max({g1, d.strainEnd, d.strain});
  if (!(g1 > g0)) g1 = g0 + 1;
  StackRow rmu, rphi;
  rmu.yLabel = "|σ₁₂|/σ₂₂";
  rphi.yLabel = "Φ";
  rmu.curve.color = kBlue, rphi.curve.color = kGreen;
  rmu.curve.width = rphi.curve.width = 1.6f;
  for (const Sample& s : d.series) {
    rmu.curve.x.push_back(s.strain), rmu.curve.y.push_back(shearStressRatio(s));
    rphi.curve.x.push_back(s.strain), rphi.curve.y.push_back(s.phi);
  }
  rmu.markers = rphi.markers = drops;
  rmu.markerColor = rphi.markerColor = kStressDropColor;
  const Rect plotsL{left.x, left.y + sceneH, left.w, H - sceneH};
  addStackedPlots(f, plotsL, "Packing against strain   (red: " + std::to_string(drops.size()) + " stress drops)",
                  "strain γ", g0, g1, {rmu, rphi}, fs);

  // The slider: its scene, then F/W and height against travel (in λ) with its falls; the
  // packing's drops mapped to travel (dashed) beside them. Both x axes span the same strain
  // range, so a drop and a fall at the same strain sit at the same horizontal fraction.
  addSliderPanel(f, {right.x, right.y, right.w, sceneH}, *d.slider, fs);
  const SliderHistory& h = *a.history;
  const double L = m.wavelength;
  auto lam = [&](double g) { return (g - m.strain0) / m.strainPeriod; };  // x/λ, unclamped
  StackRow rf, rh;
  rf.yLabel = "F / W";
  rh.yLabel = "height x₂";
  rf.curve.color = kGreen, rh.curve.color = kOrange;
  rf.curve.width = rh.curve.width = 1.6f;
  for (size_t i = 0; i < h.travel.size(); ++i) {
    rf.curve.x.push_back(h.travel[i] / L), rf.curve.y.push_back(h.force[i]);
    rh.curve.x.push_back(h.travel[i] / L), rh.curve.y.push_back(h.height[i]);
  }
  for (double x : h.falls) rf.markers.push_back(x / L);
  rh.markers = rf.markers;
  rf.markerColor = rh.markerColor = kSliderFallColor;
  for (double g : drops) rf.markers2.push_back(lam(g));
  rh.markers2 = rf.markers2;
  rf.marker2Color = rh.marker2Color = kStressDropColor;
  const Rect plotsR{right.x, right.y + sceneH, right.w, H - sceneH};
  addStackedPlots(f, plotsR, "Slider against travel   (orange: " + std::to_string(h.falls.size()) + " falls)",
                  std::string("piston travel x/λ = (γ ") + (m.strain0 < 0 ? "+ " : "− ") + fmt("%.3f", std::abs(m.strain0)) + ") / " + fmt("%.3g", m.strainPeriod), lam(g0),
                  lam(g1), {rf, rh}, fs);
}

// --- Whole frames ---

Frame buildFrame(View view, const FrameData& d, const ViewDef& def, int width, int height) {
  Frame f;
  f.width = width;
  f.height = height;
  if (viewNeedsSnapshot(view) && view != View::Bands && !d.snapshot)
    throw ViewError(std::string("the ") + viewName(view) + " view needs a snapshot (the run file has none)");
  if (view == View::Bands && d.bands.empty())
    throw ViewError("the bands view needs snapshots of a sheared run (the run file has none)");
  float fs = fontFor(height, 14);
  Rect all{0, 0, float(width), float(height)};
  Rect inset{0.01f * width, 0.01f * height, 0.98f * width, 0.98f * height};
  switch (view) {
    case View::Packing:
      addPackingPanel(f, all, *d.snapshot, def, fs,
                      strainCaption((std::string("Packing, coloured by ") + colorByName(def.colorBy)).c_str(), d.strain));
      break;
    case View::Forces:
      addForcePanel(f, all, *d.snapshot, def, fs,
                    strainCaption(("Force chains, f > " + fmt("%g", def.forceThreshold)).c_str(), d.strain));
      break;
    case View::Profile:
      addProfilePanel(f, inset, d.snapshot->profile, fs, d.windows);
      break;
    case View::Bands:
      addBandsPanel(f, inset, d.bands, d.strainEnd, def, fs);
      break;
    case View::Series:
      addSeriesPanel(f, inset, d.series, d.strainEnd, fs);
      break;
    case View::Slider:
      if (!d.slider) throw ViewError("the slider view draws the toy model (no slider frame given)");
      addSliderPanel(f, all, *d.slider, fs);
      break;
    case View::Analogy:
      addAnalogyPanels(f, all, d, def, fontFor(height, 10.5f));
      break;
    case View::Dashboard: {
      float sfs = fontFor(height, 10.5f);
      float titleH = 2.4f * sfs;
      f.fillRect({0, 0, float(width), titleH}, {0.93f, 0.94f, 0.96f, 1});
      f.text({float(width) / 2, titleH / 2}, titleLine(d.info, d.strain), 1.35f * sfs, kInk, 0.5f, 0.5f);
      float W = float(width), H = float(height) - titleH, y0 = titleH;
      float topH = 0.54f * H, w3 = W / 3;
      addPackingPanel(f, {0, y0, w3, topH}, *d.snapshot, def, sfs,
                      std::string("Packing (") + colorByName(def.colorBy) + ")");
      addForcePanel(f, {w3, y0, w3, topH}, *d.snapshot, def, sfs, "Force chains, f > " + fmt("%g", def.forceThreshold));
      addProfilePanel(f, {2 * w3, y0, w3, topH}, d.snapshot->profile, sfs);
      if (!d.bands.empty())
        addBandsPanel(f, {0, y0 + topH, 0.55f * W, H - topH}, d.bands, d.strainEnd, def, sfs);
      addSeriesPanel(f, {0.55f * W, y0 + topH, 0.45f * W, H - topH}, d.series, d.strainEnd, sfs);
      break;
    }
  }
  return f;
}

}  // namespace bp::render
