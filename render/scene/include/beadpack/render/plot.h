// 2D plots appended to a Frame: axes with "nice" ticks, tick labels, axis labels, a title,
// curves (solid or dashed, optional markers), a legend and colour bars. No GL.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "beadpack/render/colormap.h"
#include "beadpack/render/frame.h"

namespace bp::render {

/// One axis of a plot.
struct Axis {
  std::string label;      ///< e.g. "strain γ"
  double min = 0, max = 1;  ///< range (used when autoRange is false, or as the fallback)
  bool autoRange = true;  ///< fit the range to the curves (with 5 % padding, then nice ticks)
  bool includeZero = false;  ///< keep 0 inside an automatic range
  bool log = false;       ///< logarithmic (base 10) axis: min/max and data must be > 0;
                          ///< ticks at decades (and 2, 5 × 10^k when few decades are shown)
};

/// A data series.
struct Curve {
  std::vector<double> x, y;  ///< same length; non-finite points break the line
  Rgba color{0.1f, 0.1f, 0.1f, 1};
  float width = 2;           ///< [px]
  float dash = 0;            ///< dash length [px], 0 = solid
  bool markers = false;      ///< square markers at the points
  bool line = true;          ///< draw the connecting line
  std::string label;         ///< legend entry ("" = none)
  std::vector<double> yErr;  ///< vertical error bars ±yErr[i] (empty = none; ≤ 0 or non-finite: none there)
};

/// Legend placement inside the plot area.
enum class Legend { None, TopLeft, TopRight, BottomLeft, BottomRight };

/// A plot filling `rect` (margins for labels are taken inside it).
struct PlotDef {
  Rect rect;                 ///< panel [px]
  std::string title;         ///< above the plot area ("" = none)
  Axis x, y;
  std::vector<Curve> curves;
  Legend legend = Legend::TopLeft;
  float fontSize = 14;       ///< tick labels [px]; titles and labels scale from it
  bool grid = true;          ///< light grid lines at the ticks
  bool xTickLabels = true;   ///< false for stacked plots sharing the x axis
  float rightMargin = 0;     ///< extra room on the right [px] (a colour bar)
};

/// The plot area and its data → pixel mapping, returned so callers can draw more into it.
struct PlotArea {
  Rect area;                     ///< inside the axes [px]
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  ///< data range (log10 of it on a log axis)
  bool xLog = false, yLog = false;        ///< log axes: map() takes data values and applies log10
  P2 map(double x, double y) const {
    if (xLog) x = x > 0 ? std::log10(x) : -1e30;
    if (yLog) y = y > 0 ? std::log10(y) : -1e30;
    return {float(area.x + (x - x0) / (x1 - x0) * area.w), float(area.y + area.h - (y - y0) / (y1 - y0) * area.h)};
  }
};

/// Ticks at 1, 2, 5 × 10^k inside [lo, hi], about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target = 5);
/// A tick label with as many decimals as the tick spacing needs ("0.25", "1e+04" for big).
std::string formatTick(double v, double step);

/// Plot area of a PlotDef before drawing (margins only; ranges resolved by addPlot).
PlotArea layoutPlot(const PlotDef& def);

/// Draws the plot into the frame and returns its area and ranges.
PlotArea addPlot(Frame& frame, const PlotDef& def);

/// Vertical marker lines at the data x values inside the plot area (values outside are
/// skipped); returns how many were drawn.
int addVerticalMarkers(Frame& frame, const PlotArea& pa, const std::vector<double>& xs, const Rgba& color,
                       float width = 1.5f, float dash = 0);

/// One row of a stack of plots sharing the x axis (addStackedPlots).
struct StackRow {
  std::string yLabel;     ///< y axis label
  Curve curve;            ///< the data
  std::vector<double> markers;  ///< x of vertical markers (empty: none)
  Rgba markerColor{0.8f, 0.1f, 0.1f, 0.85f};
  float markerDash = 0;   ///< [px], 0 = solid
  std::vector<double> markers2;  ///< a second set of markers (e.g. events of another system)
  Rgba marker2Color{0.5f, 0.5f, 0.5f, 0.8f};
  float marker2Dash = 5;
};
/// Plots stacked vertically in rect under a title, sharing x in [x0, x1] (tick labels and
/// xLabel under the last row only). Returns the plot areas, top first.
std::vector<PlotArea> addStackedPlots(Frame& frame, const Rect& rect, const std::string& title, const std::string& xLabel,
                                      double x0, double x1, const std::vector<StackRow>& rows, float fontSize);

/// A vertical colour bar in `rect`: t from 0 (bottom) to 1 (top); ticks at t with labels.
struct ColorBar {
  Rect rect;
  ColorMap map = ColorMap::Viridis;
  std::vector<std::pair<double, std::string>> ticks;  ///< (t in [0,1], label)
  std::string label;   ///< written vertically to the right of the tick labels
  float fontSize = 14;
};
void addColorBar(Frame& frame, const ColorBar& bar);

/// Colour bar ticks for a linear map of [lo, hi] to t in [0, 1].
std::vector<std::pair<double, std::string>> linearTicks(double lo, double hi, int target = 5);

}  // namespace bp::render
