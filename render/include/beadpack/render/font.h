// Glyphs rasterised with FreeType into one 8-bit atlas (no GL; the renderer uploads it).
// The font is DejaVu Sans (Debian fonts-dejavu-core), located at run time.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace bp::render {

/// No usable font file. what() names the paths tried and the package to install.
struct FontError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The font file: $BEADPACK_FONT if set, else the first of the usual DejaVu Sans locations.
/// Throws FontError if none exists.
std::string findFontFile();

/// A glyph in the atlas, metrics in pixels (y up from the baseline).
struct Glyph {
  int x = 0, y = 0, w = 0, h = 0;  ///< atlas rectangle
  int bearingX = 0, bearingY = 0;  ///< left and top of the bitmap relative to the pen on the baseline
  float advance = 0;               ///< pen advance
};

class FontAtlas {
 public:
  /// path "" → findFontFile(). A math fallback face (DejaVu Math TeX Gyre), if present,
  /// supplies glyphs missing from the main face.
  explicit FontAtlas(const std::string& path = "");
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  /// The glyph of a code point at an em size in pixels (rasterised on first use).
  const Glyph& glyph(uint32_t codepoint, int pixelSize);
  /// Height of capital letters at a pixel size.
  float capHeight(int pixelSize);
  /// Width of a UTF-8 string at a pixel size.
  float advance(const std::string& utf8, int pixelSize);

  int size() const { return kSize; }                   ///< atlas edge [px]
  const std::vector<uint8_t>& pixels() const { return pixels_; }  ///< kSize × kSize coverage
  bool dirty() const { return dirty_; }                ///< changed since markClean()
  void markClean() { dirty_ = false; }
  /// Increments when the atlas had to be cleared (cached glyph rectangles are invalid).
  int generation() const { return generation_; }

 private:
  static constexpr int kSize = 1024;
  struct Faces;
  std::unique_ptr<Faces> faces_;
  std::vector<uint8_t> pixels_;
  std::map<std::pair<uint32_t, int>, Glyph> cache_;
  int penX_ = 1, penY_ = 1, rowH_ = 0;
  bool dirty_ = true;
  int generation_ = 0;
};

/// Decodes UTF-8 into code points (invalid bytes become U+FFFD).
std::vector<uint32_t> decodeUtf8(const std::string& s);

}  // namespace bp::render
