#include "report_figures.h"

#ifdef BEADPACK_WITH_RENDER
#include <algorithm>
#include <cmath>
#include <exception>

#include "beadpack/render/frame.h"
#include "beadpack/render/image_io.h"
#include "beadpack/render/offscreen.h"
#include "beadpack/render/plot.h"
#endif

namespace bp::app {

#ifdef BEADPACK_WITH_RENDER
namespace {
render::Rgba paletteColor(int k) {
  static const render::Rgba p[] = {{0.12f, 0.12f, 0.12f, 1}, {0.12f, 0.35f, 0.75f, 1}, {0.80f, 0.15f, 0.15f, 1},
                                   {0.10f, 0.55f, 0.25f, 1}, {0.70f, 0.10f, 0.65f, 1}, {0.55f, 0.55f, 0.55f, 1}};
  return p[((k % 6) + 6) % 6];
}
render::Legend legendOf(const std::string& s) {
  if (s == "top-right") return render::Legend::TopRight;
  if (s == "bottom-left") return render::Legend::BottomLeft;
  if (s == "bottom-right") return render::Legend::BottomRight;
  if (s == "none") return render::Legend::None;
  return render::Legend::TopLeft;
}
}  // namespace

bool renderFigures(const std::vector<Figure>& figures, std::string& why) {
  try {
    render::OffscreenRenderer renderer;
    for (const Figure& fig : figures) {
      render::Frame frame;
      frame.width = 900;
      frame.height = 600;
      render::PlotDef p;
      p.rect = {0, 0, float(frame.width), float(frame.height)};
      p.title = fig.title;
      p.x.label = fig.xLabel;
      p.y.label = fig.yLabel;
      p.x.log = fig.xLog;
      p.y.log = fig.yLog;
      p.y.includeZero = fig.includeZeroY;
      p.fontSize = 16;
      p.legend = legendOf(fig.legend);
      for (const FigureSeries& s : fig.series) {
        render::Curve c;
        c.x = s.x;
        c.y = s.y;
        c.yErr = s.yErr;
        c.color = paletteColor(s.color);
        c.line = s.line;
        c.markers = s.markers;
        c.dash = s.dash;
        c.width = s.markers && !s.line ? 2.5f : 2.0f;
        c.label = s.label;
        p.curves.push_back(std::move(c));
      }
      // The y range follows the data points (markers and error bars), not the fitted curves.
      double lo = 1e300, hi = -1e300;
      for (const FigureSeries& s : fig.series) {
        if (!s.markers) continue;
        for (size_t i = 0; i < s.y.size(); ++i) {
          const double e = i < s.yErr.size() && std::isfinite(s.yErr[i]) ? s.yErr[i] : 0.0;
          for (double v : {s.y[i] - e, s.y[i] + e, s.y[i]})
            if (std::isfinite(v) && (!fig.yLog || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
        }
      }
      if (fig.includeZeroY) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
      if (lo < hi) {
        p.y.autoRange = false;
        if (fig.yLog) {
          const double pad = std::pow(hi / lo, 0.08);
          p.y.min = lo / pad;
          p.y.max = hi * pad;
        } else {
          const double pad = 0.08 * (hi - lo);
          p.y.min = lo - pad;
          p.y.max = hi + pad;
        }
      }
      render::addPlot(frame, p);
      render::writePng(fig.file, renderer.render(frame));
    }
    return true;
  } catch (const std::exception& e) {
    why = e.what();
    return false;
  }
}
#else
bool renderFigures(const std::vector<Figure>&, std::string& why) {
  why = "this beadpack was built without the render layer (no OSMesa)";
  return false;
}
#endif

}  // namespace bp::app
