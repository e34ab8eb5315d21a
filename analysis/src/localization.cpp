#include "beadpack/analysis/localization.h"

#include "beadpack/measure.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bp::analysis {

Localization localization(const VelocityField& f) {
  Localization l;
  const int n = f.slices();
  l.slices = n;
  double s1 = 0, s2 = 0, back = 0, cx = 0, cy = 0;
  const double turn = f.L2 > 0 ? 2 * std::numbers::pi / f.L2 : 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = f.faceRate[k];
    if (!std::isfinite(r)) return {std::nan(""), std::nan(""), std::nan(""), n, false, 0, 0};
    const double p = r > 0 ? r : 0.0;
    back += r < 0 ? -r : 0.0;
    s1 += p;
    s2 += p * p;
    cx += p * p * std::cos(turn * f.faceX2[k]);
    cy += p * p * std::sin(turn * f.faceX2[k]);
  }
  if (!(s1 > 0) || n < 2) {  // no forward shear (or no cell): undefined
    l.index = l.participation = std::nan("");
    return l;
  }
  l.participation = s1 * s1 / s2;
  l.index = std::clamp((n - l.participation) / (n - 1), 0.0, 1.0);
  l.backflow = back / n;
  l.band = l.participation <= 0.5 * n;
  l.width = l.participation * f.width;
  double pos = std::atan2(cy, cx) / turn;
  if (pos < 0) pos += f.L2;
  l.position = pos;
  return l;
}

double localizationIndex(const Snapshot& snap, double width) {
  return localization(velocityFieldWidth(snap, width)).index;
}

double localizationIndex(const System& sys, double width) { return localizationIndex(takeSnapshot(sys), width); }

}  // namespace bp::analysis
