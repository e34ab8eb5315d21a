#include "beadpack/render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

double axisValue(const Axis& ax, double v) {
  if (!ax.log) return v;
  return v > 0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
}

void resolveRange(const Axis& ax, const std::vector<Curve>& curves, bool isX, double& lo, double& hi) {
  lo = axisValue(ax, ax.min);
  hi = axisValue(ax, ax.max);
  if (ax.log && !(std::isfinite(lo) && std::isfinite(hi))) lo = -1, hi = 0;
  if (ax.autoRange) {
    double a = 1e300, b = -1e300;
    auto take = [&](double v) {
      v = axisValue(ax, v);
      if (std::isfinite(v)) a = std::min(a, v), b = std::max(b, v);
    };
    for (const Curve& c : curves) {
      const auto& vs = isX ? c.x : c.y;
      for (size_t i = 0; i < vs.size(); ++i) {
        take(vs[i]);
        if (!isX && i < c.yErr.size() && c.yErr[i] > 0 && std::isfinite(c.yErr[i]))
          take(vs[i] - c.yErr[i]), take(vs[i] + c.yErr[i]);
      }
    }
    if (ax.log && a <= b) {
      // Whole or half decades around the data.
      double pad = 0.05 * std::max(b - a, 0.2);
      lo = a - pad;
      hi = b + pad;
    } else if (a <= b) {
      if (ax.includeZero) a = std::min(a, 0.0), b = std::max(b, 0.0);
      double pad = 0.05 * (b - a);
      if (pad <= 1e-12 * std::abs(a)) pad = std::max(1e-3, 0.05 * std::abs(a));  // constant data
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

// Ticks of an axis as (position in axis coordinates, label).
std::vector<std::pair<double, std::string>> axisTicks(const Axis& ax, double lo, double hi, int target);

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  // A span at the rounding level of the values (a constant series, e.g. Φ of an imported
  // fixed box) would need steps below one ulp: v += step never advances. No ticks then.
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) return ticks;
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

namespace {
std::vector<std::pair<double, std::string>> axisTicks(const Axis& ax, double lo, double hi, int target) {
  std::vector<std::pair<double, std::string>> out;
  if (!ax.log) {
    auto t = niceTicks(lo, hi, target);
    double step = t.size() > 1 ? t[1] - t[0] : 0;
    for (double v : t) out.push_back({v, formatTick(v, step)});
    return out;
  }
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
  const double decades = hi - lo;
  const int every = std::max(1, int(std::ceil(decades / std::max(1, target))));
  std::vector<double> mult{1.0};
  if (decades <= 2.5) mult = {1.0, 2.0, 5.0};
  if (decades < 0.7) mult = {1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0};
  for (int k = int(std::floor(lo)) - 1; k <= int(std::ceil(hi)); ++k) {
    if (mult.size() == 1 && k % every != 0) continue;
    for (double m : mult) {
      const double v = m * std::pow(10.0, k), t = std::log10(v);
      if (t < lo - 1e-9 || t > hi + 1e-9) continue;
      char buf[32];
      const double av = std::abs(v);
      if (av >= 1e5 || av < 1e-3) std::snprintf(buf, sizeof buf, "%.0e", v);
      else std::snprintf(buf, sizeof buf, "%.*f", std::max(0, int(std::ceil(-std::log10(v) - 1e-9)) + (m == 1.5 ? 1 : 0)), v);
      out.push_back({t, buf});
    }
  }
  if (out.size() < 2 && decades > 0) {  // very narrow: linear ticks in the data
    auto t = niceTicks(std::pow(10.0, lo), std::pow(10.0, hi), target);
    double step = t.size() > 1 ? t[1] - t[0] : 0;
    out.clear();
    for (double v : t) out.push_back({std::log10(v), formatTick(v, step)});
  }
  return out;
}
}  // namespace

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

namespace {
// One curve, clipped to the plot area A of pa: the line (broken at non-finite points), the
// error bars, the markers.
void drawCurve(Frame& f, const PlotDef& def, const PlotArea& pa, const Curve& c) {
  const Rect& A = pa.area;
  if (c.line) {
    Polyline pl;
    pl.color = c.color;
    pl.width = c.width;
    pl.dash = c.dash;
    pl.clip = A;
    for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      if (!std::isfinite(axisValue(def.x, c.x[i])) || !std::isfinite(axisValue(def.y, c.y[i]))) {
        if (pl.points.size() > 1) f.lines.push_back(pl);
        pl.points.clear();
        continue;
      }
      pl.points.push_back(pa.map(c.x[i], c.y[i]));
    }
    if (pl.points.size() > 1) f.lines.push_back(pl);
  }
  if (!c.yErr.empty()) {
    const float cap = std::max(3.0f, c.width * 2.0f);
    for (size_t i = 0; i < c.x.size() && i < c.y.size() && i < c.yErr.size(); ++i) {
      const double e = c.yErr[i];
      if (!(e > 0) || !std::isfinite(e) || !std::isfinite(axisValue(def.x, c.x[i]))) continue;
      double lo = c.y[i] - e, hi = c.y[i] + e;
      if (def.y.log && !(lo > 0)) lo = std::pow(10.0, pa.y0 - 1);
      P2 a = pa.map(c.x[i], lo), b = pa.map(c.x[i], hi);
      if (a.x < A.x || a.x > A.x + A.w) continue;
      a.y = std::clamp(a.y, A.y, A.y + A.h);
      b.y = std::clamp(b.y, A.y, A.y + A.h);
      const float w = std::max(1.0f, c.width * 0.6f);
      f.line(a, b, c.color, w, A);
      f.line({a.x - cap, a.y}, {a.x + cap, a.y}, c.color, w, A);
      f.line({b.x - cap, b.y}, {b.x + cap, b.y}, c.color, w, A);
    }
  }
  if (c.markers) {
    float m = std::max(2.5f, c.width * 1.6f);
    for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      if (!std::isfinite(axisValue(def.x, c.x[i])) || !std::isfinite(axisValue(def.y, c.y[i]))) continue;
      P2 p = pa.map(c.x[i], c.y[i]);
      if (p.x < A.x || p.x > A.x + A.w || p.y < A.y || p.y > A.y + A.h) continue;
      f.fillRect({p.x - m, p.y - m, 2 * m, 2 * m}, c.color, true);
    }
  }
}

// The frame of the plot area, the ticks and their labels, the axis labels and the title. lin
// maps tick positions in axis coordinates (log10 already taken on a log axis).
void drawAxes(Frame& f, const PlotDef& def, const PlotArea& pa, const PlotArea& lin,
              const std::vector<std::pair<double, std::string>>& xt, const std::vector<std::pair<double, std::string>>& yt) {
  const Rect& A = pa.area;
  const float fs = def.fontSize;
  P2 tl{A.x, A.y}, tr{A.x + A.w, A.y}, bl{A.x, A.y + A.h}, br{A.x + A.w, A.y + A.h};
  Polyline box;
  box.points = {tl, tr, br, bl, tl};
  box.color = kInk;
  box.width = 1.2f;
  f.lines.push_back(box);
  float tick = 0.35f * fs;
  for (auto& [v, label] : xt) {
    P2 p = lin.map(v, pa.y0);
    f.line(p, {p.x, p.y - tick}, kInk, 1.2f);
    if (def.xTickLabels) f.text({p.x, p.y + 0.45f * fs}, label, fs, kInk, 0.5f, 0);
  }
  for (auto& [v, label] : yt) {
    P2 p = lin.map(pa.x0, v);
    f.line(p, {p.x + tick, p.y}, kInk, 1.2f);
    f.text({p.x - 0.4f * fs, p.y}, label, fs, kInk, 1, 0.5f);
  }
  if (!def.x.label.empty() && def.xTickLabels)
    f.text({A.x + A.w / 2, A.y + A.h + 1.75f * fs}, def.x.label, 1.1f * fs, kInk, 0.5f, 0);
  if (!def.y.label.empty())
    f.text({def.rect.x + 1.3f * fs, A.y + A.h / 2}, def.y.label, 1.1f * fs, kInk, 0.5f, 0.5f, true);
  if (!def.title.empty()) {
    // Centred over the plot area; a title wider than the panel allows there gets a smaller
    // font (down to 0.6 of the panel's) instead of running into the neighbouring panel.
    const float cx = A.x + A.w / 2, room = 2 * std::min(cx - def.rect.x, def.rect.x + def.rect.w - cx);
    float tfs = 1.15f * fs;
    const float tw = textWidth(def.title, tfs);
    if (tw > room && room > 0) tfs = std::max(0.6f * fs, tfs * room / tw);
    f.text({cx, def.rect.y + 1.4f * fs}, def.title, tfs, kInk, 0.5f, 1);
  }
}

// The legend of the labelled curves in a corner of the plot area A (overlays, so it covers
// the curves).
void drawLegend(Frame& f, const PlotDef& def, const Rect& A) {
  const float fs = def.fontSize;
  std::vector<const Curve*> entries;
  for (const Curve& c : def.curves)
    if (!c.label.empty()) entries.push_back(&c);
  if (def.legend != Legend::None && !entries.empty()) {
    // A legend wider than the plot area (a narrow panel) gets a smaller font, down to half
    // the panel's, instead of running over the neighbouring panel.
    auto legendWidth = [&](float lfs) {
      float tw = 0;
      for (auto* c : entries) tw = std::max(tw, textWidth(c->label, lfs));
      return tw + 2.0f * lfs + 3 * 0.5f * lfs + 2 * 0.5f * lfs;  // text, sample, pads, margins
    };
    float lfs = fs;
    if (legendWidth(fs) > A.w) lfs = std::max(0.5f * fs, fs * A.w / legendWidth(fs));
    float row = 1.35f * lfs, sample = 2.0f * lfs, pad = 0.5f * lfs;
    float w = 0;
    for (auto* c : entries) w = std::max(w, textWidth(c->label, lfs));
    w += sample + 3 * pad;
    float h = row * float(entries.size()) + pad;
    bool right = def.legend == Legend::TopRight || def.legend == Legend::BottomRight;
    bool bottom = def.legend == Legend::BottomLeft || def.legend == Legend::BottomRight;
    float x = right ? A.x + A.w - w - pad : A.x + pad;
    float y = bottom ? A.y + A.h - h - pad : A.y + pad;
    f.fillRect({x, y, w, h}, {1, 1, 1, 0.9f}, true);
    for (size_t i = 0; i < entries.size(); ++i) {
      const Curve& c = *entries[i];
      float cy = y + pad + row * (float(i) + 0.5f) - 0.1f * lfs;
      if (c.line) {
        // Drawn as overlay bars: lines are drawn before overlays, so a Polyline here would
        // sit under the legend's (overlay) background.
        const float bar = std::max(1.5f, c.width), x0 = x + pad;
        if (c.dash > 0) {
          for (int k = 0; k < 3; ++k) f.fillRect({x0 + k * sample / 2.5f, cy - bar / 2, sample / 5, bar}, c.color, true);
        } else {
          f.fillRect({x0, cy - bar / 2, sample, bar}, c.color, true);
        }
      }
      if (c.markers) {
        float m = std::max(2.5f, c.width * 1.6f);
        f.fillRect({x + pad + sample / 2 - m, cy - m, 2 * m, 2 * m}, c.color, true);
      }
      f.text({x + 2 * pad + sample, cy}, c.label, lfs, kInk, 0, 0.5f);
    }
  }
}
}  // namespace

PlotArea addPlot(Frame& f, const PlotDef& def) {
  PlotArea pa = layoutPlot(def);
  resolveRange(def.x, def.curves, true, pa.x0, pa.x1);
  resolveRange(def.y, def.curves, false, pa.y0, pa.y1);
  const Rect& A = pa.area;
  float fs = def.fontSize;

  f.fillRect(A, {1, 1, 1, 1});
  // Ticks in axis coordinates (log10 on a log axis); `lin` maps them without the log.
  PlotArea lin = pa;
  auto xt = axisTicks(def.x, pa.x0, pa.x1, std::max(2, int(A.w / (6 * fs))));
  auto yt = axisTicks(def.y, pa.y0, pa.y1, std::max(2, int(A.h / (3 * fs))));
  pa.xLog = def.x.log;
  pa.yLog = def.y.log;
  if (def.grid) {
    for (auto& [v, l] : xt) f.line(lin.map(v, pa.y0), lin.map(v, pa.y1), kGrid, 1);
    for (auto& [v, l] : yt) f.line(lin.map(pa.x0, v), lin.map(pa.x1, v), kGrid, 1);
  }

  for (const Curve& c : def.curves) drawCurve(f, def, pa, c);
  drawAxes(f, def, pa, lin, xt, yt);
  drawLegend(f, def, A);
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

namespace bp::render {

int addVerticalMarkers(Frame& f, const PlotArea& pa, const std::vector<double>& xs, const Rgba& color, float width,
                       float dash) {
  int drawn = 0;
  const double lo = std::min(pa.x0, pa.x1), hi = std::max(pa.x0, pa.x1);
  for (double x : xs) {
    const double ax = pa.xLog ? (x > 0 ? std::log10(x) : -1e30) : x;
    if (!std::isfinite(x) || ax < lo || ax > hi) continue;
    const float px = pa.map(x, 0).x;
    Polyline pl;
    pl.points = {{px, pa.area.y}, {px, pa.area.y + pa.area.h}};
    pl.color = color;
    pl.width = width;
    pl.dash = dash;
    pl.clip = pa.area;
    f.lines.push_back(std::move(pl));
    ++drawn;
  }
  return drawn;
}

std::vector<PlotArea> addStackedPlots(Frame& f, const Rect& rect, const std::string& title, const std::string& xLabel,
                                      double x0, double x1, const std::vector<StackRow>& rows, float fs) {
  std::vector<PlotArea> areas;
  if (rows.empty()) return areas;
  const float titleH = title.empty() ? 0.3f * fs : 2.0f * fs;
  if (!title.empty()) f.text({rect.x + rect.w / 2, rect.y + 1.4f * fs}, title, 1.15f * fs, kInk, 0.5f, 1);
  const float extra = 2.7f * fs;  // x tick labels and axis label under the last row
  const float h = (rect.h - titleH - extra) / float(rows.size());
  if (!(x1 > x0)) x1 = x0 + 1;
  for (size_t r = 0; r < rows.size(); ++r) {
    PlotDef def;
    const bool last = r + 1 == rows.size();
    def.rect = {rect.x, rect.y + titleH + float(r) * h, rect.w, h + (last ? extra : 0)};
    def.fontSize = fs;
    def.xTickLabels = last;
    def.x.label = xLabel;
    def.x.autoRange = false;
    def.x.min = x0, def.x.max = x1;
    def.y.label = rows[r].yLabel;
    def.legend = Legend::None;
    def.curves = {rows[r].curve};
    PlotArea pa = addPlot(f, def);
    addVerticalMarkers(f, pa, rows[r].markers2, rows[r].marker2Color, 1.2f, rows[r].marker2Dash);
    addVerticalMarkers(f, pa, rows[r].markers, rows[r].markerColor, 1.6f, rows[r].markerDash);
    areas.push_back(pa);
  }
  return areas;
}

}  // namespace bp::render
