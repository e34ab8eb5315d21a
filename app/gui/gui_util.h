// Small drawing helpers shared by the lessons (frame text, 3D panels, plots with error bars).
#pragma once

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <imgui.h>

#include "beadpack/render/font.h"
#include "beadpack/render/frame.h"
#include "beadpack/render/plot.h"
#include "beadpack/toymodel/profile.h"
#include "lesson.h"  // fmt

namespace bp::gui {

inline const render::Rgba kInk{0.12f, 0.12f, 0.12f, 1};
inline const render::Rgba kBlue{0.12f, 0.35f, 0.70f, 1};
inline const render::Rgba kRed{0.80f, 0.15f, 0.12f, 1};
inline const render::Rgba kGreen{0.10f, 0.55f, 0.25f, 1};
inline const render::Rgba kOrange{0.90f, 0.50f, 0.05f, 1};
inline const render::Rgba kGrey{0.45f, 0.45f, 0.45f, 1};
inline const render::Rgba kPanel{0.97f, 0.97f, 0.98f, 1};

/// "x − 0.072" / "x + 0.072": a difference with a signed constant, without "x − -0.072".
inline std::string minusSigned(const std::string& x, double c, const char* f = "%.3f") {
  return x + (c < 0 ? " + " : " − ") + fmt(f, std::abs(c));
}

/// A profile for people: "sine, H = 0.1 λ", three significant digits (describe() keeps six
/// for files and logs).
inline std::string profileLabel(const toy::Profile& p) {
  return fmt("%s, H = %.3g λ", p.kind().c_str(), p.stats().height / p.wavelength());
}

/// ImGui::SameLine() only if a widget with this label (a button; radio = true: a radio
/// button or checkbox) still fits on the line: widgets flow onto the next line in a narrow
/// panel (1024 px wide, large UI scale) instead of running past its edge.
inline void sameLineIfFits(const char* nextLabel, bool radio = false) {
  const ImGuiStyle& st = ImGui::GetStyle();
  float w = ImGui::CalcTextSize(nextLabel, nullptr, true).x + 2 * st.FramePadding.x;
  if (radio) w += ImGui::GetFrameHeight() + st.ItemInnerSpacing.x;
  const float right = ImGui::GetItemRectMax().x + st.ItemSpacing.x + w;
  if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}

/// Width [px] of a line of frame text at em size `size`, measured with the renderer's font
/// (DejaVu Sans, render/font.h); an estimate of 0.56 em per character without a font. UI thread.
inline float textWidth(const std::string& s, float size) {
  static const std::unique_ptr<render::FontAtlas> atlas = []() -> std::unique_ptr<render::FontAtlas> {
    try {
      return std::make_unique<render::FontAtlas>();
    } catch (const std::exception&) {
      return nullptr;
    }
  }();
  if (atlas) return atlas->advance(s, int(std::lround(size)));
  size_t cps = 0;
  for (unsigned char c : s) cps += (c & 0xC0) != 0x80;
  return 0.56f * size * float(cps);
}

/// The largest size ≤ `size` at which the text fits in `width` (not below 60 % of size).
inline float fitSize(const std::string& s, float size, float width) {
  const float w = textWidth(s, size);
  return w <= width ? size : std::max(0.6f * size, size * width / w);
}

/// The first of `candidates` (longest first) that fits in `width` as a plot title (addPlot
/// draws titles at 1.15 × the font size), else the last one.
inline std::string fitTitle(const std::vector<std::string>& candidates, float fontSize, float width) {
  for (const std::string& c : candidates)
    if (textWidth(c, 1.15f * fontSize) <= width) return c;
  return candidates.empty() ? std::string() : candidates.back();
}

/// The width a plot's title has: addPlot centres it over the plot area (right of the y
/// labels), so it may reach only as far on the left as on the right of that centre.
/// A plot filling the panel r at font size fs, with its title and axis labels.
inline render::PlotDef panelPlot(const render::Rect& r, float fs, std::string title = "", std::string xLabel = "",
                                 std::string yLabel = "") {
  render::PlotDef p;
  p.rect = r;
  p.fontSize = fs;
  p.title = std::move(title);
  p.x.label = std::move(xLabel);
  p.y.label = std::move(yLabel);
  return p;
}

inline float titleRoom(const render::PlotDef& p) {
  const render::PlotArea pa = render::layoutPlot(p);
  const float c = pa.area.x + pa.area.w / 2;
  return 2 * std::min(c - p.rect.x, p.rect.x + p.rect.w - c) - 0.5f * p.fontSize;
}

/// The first of `candidates` (longest first) that fits in `width` at em size `size`, else the
/// last one (draw it with fitSize to shrink it further).
inline std::string fitLine(const std::vector<std::string>& candidates, float size, float width) {
  for (const std::string& c : candidates)
    if (textWidth(c, size) <= width) return c;
  return candidates.empty() ? std::string() : candidates.back();
}

/// The legend at the top right of a plot, above the data: the y range is fitted to the
/// curves (and their error bars) with room on top for the legend's rows (render/scene/src/plot.cpp draws
/// them 1.35 em apart), so the legend never covers a curve.
inline void legendAboveData(render::PlotDef& p, float fs) {
  double lo = 1e300, hi = -1e300;
  size_t entries = 0;
  for (const render::Curve& c : p.curves) {
    entries += !c.label.empty();
    for (size_t i = 0; i < c.y.size(); ++i) {
      const double e = i < c.yErr.size() && std::isfinite(c.yErr[i]) ? std::abs(c.yErr[i]) : 0.0;
      if (std::isfinite(c.y[i])) lo = std::min(lo, c.y[i] - e), hi = std::max(hi, c.y[i] + e);
    }
  }
  p.legend = render::Legend::TopRight;
  if (!(hi >= lo)) return;
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 0.5 * std::max(1e-6, std::abs(hi) * 1e-3), hi += 0.5 * std::max(1e-6, std::abs(hi) * 1e-3);
  if (p.y.includeZero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  const float plotH = std::max(1.0f, p.rect.h - 5.3f * fs);
  const double room = std::min(0.6, (1.35 * double(entries) + 2.0) * fs / plotH);
  const double span = hi - lo;
  p.y.autoRange = false;
  p.y.min = lo - 0.04 * span;
  p.y.max = hi + 0.04 * span + (span * 1.08) * room / (1 - room);
}

/// A light panel background with a thin border, to separate the parts of a lesson.
/// fill = false for panels holding a 3D scene (fills are drawn over scenes).
inline void panelBackground(render::Frame& f, const render::Rect& r, bool fill = true) {
  if (fill) f.fillRect(r, kPanel);
  render::Polyline b;
  b.points = {{r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}, {r.x, r.y}};
  b.color = {0.8f, 0.8f, 0.83f, 1};
  b.width = 1;
  f.lines.push_back(b);
}

/// A centred message in a rectangle (a panel without data yet).
inline void placeholder(render::Frame& f, const render::Rect& r, const std::string& title, const std::string& msg,
                        float fs) {
  if (!title.empty()) f.text({r.x + 0.5f * fs, r.y + 1.35f * fs}, title, 1.15f * fs, kInk, 0, 1);
  f.text({r.x + r.w / 2, r.y + r.h / 2}, msg, fs, kGrey, 0.5f, 0.5f);
}

/// A vertical error bar (with caps) at data point x, mean ± err, in a plot area.
inline void errorBar(render::Frame& f, const render::PlotArea& pa, double x, double mean, double err,
                     const render::Rgba& c, float fs) {
  render::P2 lo = pa.map(x, mean - err), hi = pa.map(x, mean + err), m = pa.map(x, mean);
  float cap = 0.45f * fs;
  f.line(lo, hi, c, 2.2f);
  f.line({lo.x - cap, lo.y}, {lo.x + cap, lo.y}, c, 2.2f);
  f.line({hi.x - cap, hi.y}, {hi.x + cap, hi.y}, c, 2.2f);
  f.fillRect({m.x - 0.3f * fs, m.y - 0.3f * fs, 0.6f * fs, 0.6f * fs}, c, true);
}

}  // namespace bp::gui
