// Colour maps from published tables: viridis (matplotlib, van der Walt & Smith, CC0) and
// the smooth cool-warm diverging map (Moreland 2009, "Diverging Color Maps for Scientific
// Visualization"). Piecewise-linear interpolation between the tabulated sRGB values.
#pragma once

#include "beadpack/render/frame.h"

namespace bp::render {

enum class ColorMap {
  Viridis,   ///< sequential, perceptually uniform
  CoolWarm,  ///< diverging: blue - grey - red, centre at t = 0.5
  LocalRate, ///< signed local shear rate / γ̇ on [−1, 4], linear: purple (−1) blue (0) white (1, affine) red (4)
};

/// The LocalRate map's range of local rate / γ̇ and its position t in [0, 1] (clamped).
inline constexpr double kLocalRateMin = -1, kLocalRateMax = 4;
double localRateToT(double rate);
/// Colour of a local rate / γ̇ (LocalRate map; NaN: mid grey).
Rgba localRateColor(double rate);

/// Colour at t in [0, 1] (clamped; NaN maps to mid grey).
Rgba mapColor(ColorMap map, double t);

/// Name of a map ("viridis", "coolwarm").
const char* colorMapName(ColorMap map);

}  // namespace bp::render
