// The report's figures in a renderer-agnostic form (so `beadpack sweep/report` build
// without the render layer) and their rendering to PNG through the offscreen renderer.
#pragma once

#include <string>
#include <vector>

namespace bp::app {

struct FigureSeries {
  std::vector<double> x, y, yErr;  ///< yErr empty: no error bars
  std::string label;               ///< legend entry
  int color = 0;                   ///< index into a fixed palette (0 ink, 1 blue, 2 red, 3 green, 4 magenta, 5 grey)
  bool line = false, markers = true;
  float dash = 0;                  ///< dash length [px] of the line (0: solid)
};

struct Figure {
  std::string file;                ///< PNG path
  std::string title, xLabel, yLabel;
  bool xLog = false, yLog = false;
  bool includeZeroY = false;
  std::string legend = "top-left"; ///< top-left | top-right | bottom-left | bottom-right
  std::vector<FigureSeries> series;
};

/// Renders each figure (900 × 600 px) to its PNG. Returns false, with the reason in `why`,
/// when this build has no renderer or no OpenGL context can be made (the report then has
/// tables only).
bool renderFigures(const std::vector<Figure>& figures, std::string& why);

}  // namespace bp::app
