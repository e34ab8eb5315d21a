#include "beadpack/render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace bp::render {

namespace {
const char* const kFontCandidates[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/DejaVuSans.ttf",
    "/usr/local/share/fonts/DejaVuSans.ttf",
    "/opt/homebrew/share/fonts/DejaVuSans.ttf",
};
}  // namespace

std::string findFontFile() {
  if (const char* env = std::getenv("BEADPACK_FONT"); env && *env) {
    if (std::filesystem::exists(env)) return env;
    throw FontError(std::string("BEADPACK_FONT=") + env + " does not exist");
  }
  for (const char* p : kFontCandidates)
    if (std::filesystem::exists(p)) return p;
  throw FontError(
      "no font found (tried /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf and others): install fonts-dejavu-core "
      "or set BEADPACK_FONT to a .ttf file");
}

struct FontAtlas::Faces {
  FT_Library lib = nullptr;
  std::vector<FT_Face> faces;
  ~Faces() {
    for (FT_Face f : faces) FT_Done_Face(f);
    if (lib) FT_Done_FreeType(lib);
  }
};

FontAtlas::FontAtlas(const std::string& path) : faces_(std::make_unique<Faces>()), pixels_(size_t(kSize) * kSize, 0) {
  std::string main = path.empty() ? findFontFile() : path;
  if (FT_Init_FreeType(&faces_->lib)) throw FontError("FreeType initialisation failed");
  FT_Face face = nullptr;
  if (FT_New_Face(faces_->lib, main.c_str(), 0, &face)) throw FontError("cannot load font " + main);
  faces_->faces.push_back(face);
  std::filesystem::path fallback = std::filesystem::path(main).parent_path() / "DejaVuMathTeXGyre.ttf";
  if (std::filesystem::exists(fallback) && !FT_New_Face(faces_->lib, fallback.c_str(), 0, &face))
    faces_->faces.push_back(face);
}

FontAtlas::~FontAtlas() = default;

const Glyph& FontAtlas::glyph(uint32_t cp, int px) {
  auto key = std::make_pair(cp, px);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  FT_Face face = faces_->faces.front();
  FT_UInt index = 0;
  for (FT_Face f : faces_->faces)
    if ((index = FT_Get_Char_Index(f, cp)) != 0) {
      face = f;
      break;
    }
  FT_Set_Pixel_Sizes(face, 0, FT_UInt(px));
  Glyph g;
  if (!FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT)) {
    FT_GlyphSlot s = face->glyph;
    g.w = int(s->bitmap.width);
    g.h = int(s->bitmap.rows);
    g.bearingX = s->bitmap_left;
    g.bearingY = s->bitmap_top;
    g.advance = float(s->advance.x) / 64.0f;
    if (g.w > 0 && g.h > 0) {
      if (penX_ + g.w + 1 > kSize) penX_ = 1, penY_ += rowH_ + 1, rowH_ = 0;
      if (penY_ + g.h + 1 > kSize) {  // full: start over (rare; callers re-query glyphs per frame)
        std::fill(pixels_.begin(), pixels_.end(), 0);
        cache_.clear();
        penX_ = penY_ = 1;
        rowH_ = 0;
        ++generation_;
      }
      g.x = penX_;
      g.y = penY_;
      for (int r = 0; r < g.h; ++r)
        std::memcpy(&pixels_[size_t(g.y + r) * kSize + size_t(g.x)], s->bitmap.buffer + r * s->bitmap.pitch, size_t(g.w));
      penX_ += g.w + 1;
      rowH_ = std::max(rowH_, g.h);
      dirty_ = true;
    }
  }
  return cache_.emplace(key, g).first->second;
}

float FontAtlas::capHeight(int px) {
  const Glyph& g = glyph('H', px);
  return float(g.bearingY);
}

float FontAtlas::advance(const std::string& s, int px) {
  float w = 0;
  for (uint32_t cp : decodeUtf8(s)) w += glyph(cp, px).advance;
  return w;
}

std::vector<uint32_t> decodeUtf8(const std::string& s) {
  std::vector<uint32_t> out;
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + size_t(len) > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    uint32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    bool ok = true;
    for (int k = 1; k < len; ++k) {
      unsigned char d = static_cast<unsigned char>(s[i + size_t(k)]);
      if ((d & 0xC0) != 0x80) ok = false;
      cp = (cp << 6) | (d & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? size_t(len) : 1;
  }
  return out;
}

}  // namespace bp::render
