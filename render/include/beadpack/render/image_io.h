// PNG encoding (libpng, deterministic: fixed compression, no time chunk) and decoding.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "beadpack/render/frame.h"

namespace bp::render {

/// An output that cannot be written or an input that cannot be read. One line.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// PNG bytes of an image (8-bit RGB).
std::vector<uint8_t> encodePng(const Image& img);
/// Writes the PNG atomically (path + ".tmp", then rename). Throws OutputError.
void writePng(const std::string& path, const Image& img);
/// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws OutputError.
Image readPng(const std::string& path);

/// Largest per-channel difference and the fraction of pixels differing by more than `tol`.
struct ImageDiff {
  int maxDiff = 0;
  double fractionOver = 0;
  bool sameSize = false;
};
ImageDiff compareImages(const Image& a, const Image& b, int tol);

}  // namespace bp::render
