#include "beadpack/render/colormap.h"

#include <cmath>

namespace bp::render {

namespace {
// matplotlib's viridis sampled at 19 equally spaced points (sRGB, 0..1).
constexpr float kViridis[][3] = {
    {0.26667f, 0.00392f, 0.32941f}, {0.28235f, 0.08627f, 0.40784f}, {0.28235f, 0.15686f, 0.47059f},
    {0.26667f, 0.22353f, 0.51373f}, {0.24314f, 0.29020f, 0.53725f}, {0.21569f, 0.35294f, 0.54902f},
    {0.19216f, 0.40784f, 0.55686f}, {0.16863f, 0.45882f, 0.55686f}, {0.14902f, 0.50980f, 0.55686f},
    {0.12941f, 0.56863f, 0.54902f}, {0.12157f, 0.61961f, 0.53725f}, {0.14510f, 0.67059f, 0.50980f},
    {0.20784f, 0.71765f, 0.47451f}, {0.30588f, 0.76471f, 0.41961f}, {0.42353f, 0.80392f, 0.35294f},
    {0.55686f, 0.83922f, 0.27059f}, {0.70980f, 0.87059f, 0.16863f}, {0.85490f, 0.89020f, 0.09804f},
    {0.99216f, 0.90588f, 0.14510f}};
// Moreland's smooth cool-warm map, 9 points of his published table (0..255 sRGB).
constexpr float kCoolWarm[][3] = {{59, 76, 192},   {98, 130, 234},  {141, 176, 254},
                                  {184, 208, 249}, {221, 221, 221}, {245, 196, 173},
                                  {244, 154, 123}, {222, 96, 77},   {180, 4, 38}};

// The band map's signed scale, one stop per unit of local rate / γ̇ from −1 to 4 (so the map
// is linear in the rate): backward flow purple, rigid (0) blue, affine (1) white, then
// orange to dark red for the rates of a band.
constexpr float kLocalRate[][3] = {{0.42f, 0.05f, 0.47f}, {0.13f, 0.32f, 0.74f}, {0.96f, 0.96f, 0.96f},
                                   {0.98f, 0.70f, 0.48f}, {0.87f, 0.30f, 0.20f}, {0.58f, 0.02f, 0.10f}};

template <size_t N>
Rgba interpolate(const float (&table)[N][3], double t, float scale) {
  double x = t * double(N - 1);
  size_t i = size_t(std::floor(x));
  if (i >= N - 1) i = N - 2;
  float f = float(x - double(i));
  Rgba c;
  c.r = (table[i][0] * (1 - f) + table[i + 1][0] * f) * scale;
  c.g = (table[i][1] * (1 - f) + table[i + 1][1] * f) * scale;
  c.b = (table[i][2] * (1 - f) + table[i + 1][2] * f) * scale;
  return c;
}
}  // namespace

Rgba mapColor(ColorMap map, double t) {
  if (!std::isfinite(t)) return {0.5f, 0.5f, 0.5f, 1};
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  switch (map) {
    case ColorMap::Viridis:
      return interpolate(kViridis, t, 1.0f);
    case ColorMap::CoolWarm:
      return interpolate(kCoolWarm, t, 1.0f / 255.0f);
    case ColorMap::LocalRate:
      return interpolate(kLocalRate, t, 1.0f);
  }
  return {0.5f, 0.5f, 0.5f, 1};
}

double localRateToT(double rate) {
  if (!std::isfinite(rate)) return rate;
  const double t = (rate - kLocalRateMin) / (kLocalRateMax - kLocalRateMin);
  return t < 0 ? 0 : (t > 1 ? 1 : t);
}

Rgba localRateColor(double rate) { return mapColor(ColorMap::LocalRate, localRateToT(rate)); }

const char* colorMapName(ColorMap map) {
  switch (map) {
    case ColorMap::Viridis:
      return "viridis";
    case ColorMap::CoolWarm:
      return "coolwarm";
    case ColorMap::LocalRate:
      return "localrate";
  }
  return "?";
}

}  // namespace bp::render
