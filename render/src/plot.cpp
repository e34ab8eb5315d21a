#include "beadpack/render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bp::render {

namespace {
const Rgba kInk{0.12f, 0.12f, 0.12f, 1};
const Rgba kGrid{0.88f, 0.88f, 0.88f, 1};

// Approximate advance of DejaVu Sans (mean glyph width ≈ 0.55 em), for legend boxes.
float textWidth(const std::string& s, float size) {
  int glyphs = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++glyphs;  // count UTF-8 lead bytes
  return 0.58f * size * float(glyphs);
}

void resolveRange(const Axis& ax, const std::vector<Curve>& curves, bool isX, double& lo, double& hi) {
  lo = ax.min;
  hi = ax.max;
  if (ax.autoRange) {
    double a = 1e300, b = -1e300;
    for (const Curve& c : curves)
      for (double v : isX ? c.x : c.y)
        if (std::isfinite(v)) a = std::min(a, v), b = std::max(b, v);
    if (a <= b) {
      if (ax.includeZero) a = std::min(a, 0.0), b = std::max(b, 0.0);
      double pad = 0.05 * (b - a);
      if (pad == 0) pad = std::max(1e-3, 0.05 * std::abs(a));
      lo = a - pad;
      hi = b + pad;
      // Snap the ends outward to tick spacing when the snap costs little room.
      auto t = niceTicks(lo, hi, 5);
      if (t.size() >= 2) {
        double step = t[1] - t[0];
        double slo = std::floor(lo / step + 1e-9) * step, shi = std::ceil(hi / step - 1e-9) * step;
        if (slo > lo - 0.6 * step) lo = slo;
        if (shi < hi + 0.6 * step) hi = shi;
      }
    }
  }
  if (!(hi > lo)) {
    double m = std::isfinite(lo) ? lo : 0;
    lo = m - 0.5;
    hi = m + 0.5;
  }
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  double raw = (hi - lo) / std::max(1, target);
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double mult[] = {0.5, 1.0, 2.0, 2.5, 5.0, 10.0};
  int pick = 5;
  for (int i = 0; i < 6; ++i)
    if (mult[i] * mag >= raw) {
      pick = i;
      break;
    }
  // At least two ticks inside the range: take finer steps if needed.
  for (int i = pick; i >= 0; --i) {
    double step = mult[i] * mag;
    ticks.clear();
    double first = std::ceil(lo / step - 1e-9) * step;
    for (double v = first; v <= hi + 1e-9 * step; v += step) ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    if (ticks.size() >= 2) break;
  }
  return ticks;
}

std::string formatTick(double v, double step) {
  char buf[32];
  double a = std::max(std::abs(v), std::abs(step));
  if (a >= 1e5 || (a < 1e-3 && v != 0)) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else {
    int dec = step > 0 ? std::max(0, int(std::ceil(-std::log10(step) - 1e-9))) : 0;
    // 2.5 × 10^k steps need one more decimal.
    if (step > 0 && std::abs(std::round(step / std::pow(10.0, -dec)) * std::pow(10.0, -dec) - step) > 1e-9 * step) ++dec;
    std::snprintf(buf, sizeof buf, "%.*f", std::min(dec, 6), v);
  }
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    bool zero = s.find_first_not_of("-0.") == std::string::npos;
    if (zero) s.erase(0, 1);
  }
  return s;
}

PlotArea layoutPlot(const PlotDef& def) {
  float fs = def.fontSize;
  float left = def.y.label.empty() ? 3.6f * fs : 5.0f * fs;
  float bottom = def.xTickLabels ? (def.x.label.empty() ? 1.8f * fs : 3.3f * fs) : 0.6f * fs;
  float top = def.title.empty() ? 0.8f * fs : 2.0f * fs;
  float right = 0.9f * fs + def.rightMargin;
  PlotArea pa;
  pa.area = {def.rect.x + left, def.rect.y + top, std::max(1.0f, def.rect.w - left - right),
             std::max(1.0f, def.rect.h - top - bottom)};
  return pa;
}

PlotArea addPlot(Frame& f, const PlotDef& def) {
  PlotArea pa = layoutPlot(def);
  resolveRange(def.x, def.curves, true, pa.x0, pa.x1);
  resolveRange(def.y, def.curves, false, pa.y0, pa.y1);
  const Rect& A = pa.area;
  float fs = def.fontSize;

  f.fillRect(A, {1, 1, 1, 1});
  auto xt = niceTicks(pa.x0, pa.x1, std::max(2, int(A.w / (6 * fs))));
  auto yt = niceTicks(pa.y0, pa.y1, std::max(2, int(A.h / (3 * fs))));
  double xs = xt.size() > 1 ? xt[1] - xt[0] : 0, ys = yt.size() > 1 ? yt[1] - yt[0] : 0;
  if (def.grid) {
    for (double v : xt) f.line(pa.map(v, pa.y0), pa.map(v, pa.y1), kGrid, 1);
    for (double v : yt) f.line(pa.map(pa.x0, v), pa.map(pa.x1, v), kGrid, 1);
  }

  // Curves, clipped to the plot area.
  for (const Curve& c : def.curves) {
    if (c.line) {
      Polyline pl;
      pl.color = c.color;
      pl.width = c.width;
      pl.dash = c.dash;
      pl.clip = A;
      for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
        if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) {
          if (pl.points.size() > 1) f.lines.push_back(pl);
          pl.points.clear();
          continue;
        }
        pl.points.push_back(pa.map(c.x[i], c.y[i]));
      }
      if (pl.points.size() > 1) f.lines.push_back(pl);
    }
    if (c.markers) {
      float m = std::max(2.5f, c.width * 1.6f);
      for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
        if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) continue;
        P2 p = pa.map(c.x[i], c.y[i]);
        if (p.x < A.x || p.x > A.x + A.w || p.y < A.y || p.y > A.y + A.h) continue;
        f.fillRect({p.x - m, p.y - m, 2 * m, 2 * m}, c.color, true);
      }
    }
  }

  // Frame, ticks and labels.
  P2 tl{A.x, A.y}, tr{A.x + A.w, A.y}, bl{A.x, A.y + A.h}, br{A.x + A.w, A.y + A.h};
  Polyline box;
  box.points = {tl, tr, br, bl, tl};
  box.color = kInk;
  box.width = 1.2f;
  f.lines.push_back(box);
  float tick = 0.35f * fs;
  for (double v : xt) {
    P2 p = pa.map(v, pa.y0);
    f.line(p, {p.x, p.y - tick}, kInk, 1.2f);
    if (def.xTickLabels) f.text({p.x, p.y + 0.45f * fs}, formatTick(v, xs), fs, kInk, 0.5f, 0);
  }
  for (double v : yt) {
    P2 p = pa.map(pa.x0, v);
    f.line(p, {p.x + tick, p.y}, kInk, 1.2f);
    f.text({p.x - 0.4f * fs, p.y}, formatTick(v, ys), fs, kInk, 1, 0.5f);
  }
  if (!def.x.label.empty() && def.xTickLabels)
    f.text({A.x + A.w / 2, A.y + A.h + 1.75f * fs}, def.x.label, 1.1f * fs, kInk, 0.5f, 0);
  if (!def.y.label.empty())
    f.text({def.rect.x + 1.3f * fs, A.y + A.h / 2}, def.y.label, 1.1f * fs, kInk, 0.5f, 0.5f, true);
  if (!def.title.empty())
    f.text({A.x + A.w / 2, def.rect.y + 1.4f * fs}, def.title, 1.15f * fs, kInk, 0.5f, 1);

  // Legend.
  std::vector<const Curve*> entries;
  for (const Curve& c : def.curves)
    if (!c.label.empty()) entries.push_back(&c);
  if (def.legend != Legend::None && !entries.empty()) {
    float row = 1.35f * fs, sample = 2.0f * fs, pad = 0.5f * fs;
    float w = 0;
    for (auto* c : entries) w = std::max(w, textWidth(c->label, fs));
    w += sample + 3 * pad;
    float h = row * float(entries.size()) + pad;
    bool right = def.legend == Legend::TopRight || def.legend == Legend::BottomRight;
    bool bottom = def.legend == Legend::BottomLeft || def.legend == Legend::BottomRight;
    float x = right ? A.x + A.w - w - pad : A.x + pad;
    float y = bottom ? A.y + A.h - h - pad : A.y + pad;
    f.fillRect({x, y, w, h}, {1, 1, 1, 0.9f}, true);
    for (size_t i = 0; i < entries.size(); ++i) {
      const Curve& c = *entries[i];
      float cy = y + pad + row * (float(i) + 0.5f) - 0.1f * fs;
      if (c.line) {
        Polyline pl;
        pl.points = {{x + pad, cy}, {x + pad + sample, cy}};
        pl.color = c.color;
        pl.width = c.width;
        pl.dash = c.dash > 0 ? std::min(c.dash, sample / 3) : 0;
        f.lines.push_back(pl);
      }
      if (c.markers) {
        float m = std::max(2.5f, c.width * 1.6f);
        f.fillRect({x + pad + sample / 2 - m, cy - m, 2 * m, 2 * m}, c.color, true);
      }
      f.text({x + 2 * pad + sample, cy}, c.label, fs, kInk, 0, 0.5f);
    }
  }
  return pa;
}

void addColorBar(Frame& f, const ColorBar& bar) {
  const Rect& r = bar.rect;
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    double t0 = double(i) / steps, t1 = double(i + 1) / steps;
    float y0 = r.y + r.h * float(1 - t0), y1 = r.y + r.h * float(1 - t1);
    Rgba c0 = mapColor(bar.map, t0), c1 = mapColor(bar.map, t1);
    f.fills.push_back({{r.x, y0}, c0});
    f.fills.push_back({{r.x + r.w, y0}, c0});
    f.fills.push_back({{r.x + r.w, y1}, c1});
    f.fills.push_back({{r.x, y0}, c0});
    f.fills.push_back({{r.x + r.w, y1}, c1});
    f.fills.push_back({{r.x, y1}, c1});
  }
  Polyline box;
  box.points = {{r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}, {r.x, r.y}};
  box.color = kInk;
  f.lines.push_back(box);
  float fs = bar.fontSize, labelEnd = 0;
  for (auto& [t, label] : bar.ticks) {
    float y = r.y + r.h * float(1 - t);
    f.line({r.x + r.w, y}, {r.x + r.w + 0.3f * fs, y}, kInk, 1.2f);
    f.text({r.x + r.w + 0.45f * fs, y}, label, fs, kInk, 0, 0.5f);
    labelEnd = std::max(labelEnd, textWidth(label, fs));
  }
  if (!bar.label.empty())
    f.text({r.x + r.w + 0.6f * fs + labelEnd + 0.9f * fs, r.y + r.h / 2}, bar.label, 1.1f * fs, kInk, 0.5f, 0.5f,
           true);
}

std::vector<std::pair<double, std::string>> linearTicks(double lo, double hi, int target) {
  std::vector<std::pair<double, std::string>> out;
  auto t = niceTicks(lo, hi, target);
  double step = t.size() > 1 ? t[1] - t[0] : 0;
  for (double v : t) out.push_back({(v - lo) / (hi - lo), formatTick(v, step)});
  return out;
}

}  // namespace bp::render
