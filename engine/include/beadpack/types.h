// Small value types shared by the engine: 3-vectors, symmetric tensors, image shifts.
// Reduced units throughout: bead diameter a = 1, bead mass m = 1, pressure P = 1.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace bp {

/// A 3-vector (components along axes 1, 2, 3 of the paper: flow, gradient, vorticity).
using Vec3 = std::array<double, 3>;

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }

/// A symmetric 3x3 tensor stored as (11, 22, 33, 12, 13, 23).
struct SymTensor {
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
  /// Component (i, j), 0-based.
  double operator()(int i, int j) const {
    if (i == j) return i == 0 ? xx : (i == 1 ? yy : zz);
    int s = i + j;  // 1: xy, 2: xz, 3: yz
    return s == 1 ? xy : (s == 2 ? xz : yz);
  }
  SymTensor& operator+=(const SymTensor& o) {
    xx += o.xx; yy += o.yy; zz += o.zz; xy += o.xy; xz += o.xz; yz += o.yz;
    return *this;
  }
  SymTensor operator*(double s) const { return {xx * s, yy * s, zz * s, xy * s, xz * s, yz * s}; }
  double trace() const { return xx + yy + zz; }
};

/// A periodic image: integer shifts (k1, k2, k3). Shift k2 crosses the Lees-Edwards boundary
/// (normal to axis 2). Neighbour pairs have k1 in {-2, ..., 2} (the offset k2·Δ can add half
/// an edge along 1 in a thin cell) and k2, k3 in {-1, 0, 1}.
struct Image {
  std::array<int, 3> k{0, 0, 0};
  /// Compact code 0..44 for |k1| <= 2, |k2|, |k3| <= 1 (22 is the primary cell).
  uint8_t code() const { return uint8_t((k[0] + 2) * 9 + (k[1] + 1) * 3 + (k[2] + 1)); }
  static Image fromCode(uint8_t c) { return Image{{c / 9 - 2, (c / 3) % 3 - 1, c % 3 - 1}}; }
};

/// Number of image codes (see Image::code()).
inline constexpr int kImageCodes = 45;
/// A value per image code (shifts, image velocities).
using ImageTable = std::array<Vec3, kImageCodes>;

}  // namespace bp
