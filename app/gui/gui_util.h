// Small drawing helpers shared by the lessons (frame text, 3D panels, plots with error bars).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "beadpack/render/frame.h"
#include "beadpack/render/plot.h"
#include "beadpack/toymodel/profile.h"

namespace bp::gui {

inline const render::Rgba kInk{0.12f, 0.12f, 0.12f, 1};
inline const render::Rgba kBlue{0.12f, 0.35f, 0.70f, 1};
inline const render::Rgba kRed{0.80f, 0.15f, 0.12f, 1};
inline const render::Rgba kGreen{0.10f, 0.55f, 0.25f, 1};
inline const render::Rgba kOrange{0.90f, 0.50f, 0.05f, 1};
inline const render::Rgba kGrey{0.45f, 0.45f, 0.45f, 1};
inline const render::Rgba kPanel{0.97f, 0.97f, 0.98f, 1};

/// printf into a std::string.
template <class... A>
std::string fmt(const char* f, A... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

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
