#include "beadpack/render/image_io.h"
#include "beadpack/io/output_guard.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace bp::render {

namespace {
void onPngError(png_structp png, png_const_charp msg) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = msg;
  png_longjmp(png, 1);
}
void onPngWarning(png_structp, png_const_charp) {}
void appendBytes(png_structp png, png_bytep data, png_size_t len) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + len);
}
void noFlush(png_structp) {}
}  // namespace

std::vector<uint8_t> encodePng(const Image& img) {
  if (img.width <= 0 || img.height <= 0 || img.rgb.size() != size_t(img.width) * size_t(img.height) * 3)
    throw OutputError("cannot encode an empty or inconsistent image");
  std::vector<uint8_t> out;
  std::string err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, onPngError, onPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) throw OutputError("libpng: out of memory");
  std::vector<png_bytep> rows(size_t(img.height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw OutputError("PNG encoding failed: " + err);
  }
  png_set_write_fn(png, &out, appendBytes, noFlush);
  png_set_IHDR(png, info, png_uint_32(img.width), png_uint_32(img.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y)
    rows[size_t(y)] = const_cast<png_bytep>(&img.rgb[size_t(y) * size_t(img.width) * 3]);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void writePng(const std::string& path, const Image& img) {
  std::vector<uint8_t> bytes = encodePng(img);
  // The output guard (io/output_guard.h): no device or folder replaced, temp + rename,
  // nothing left behind on a failed write.
  try {
    io::writeAtomically(path, [&](const std::string& tmp) {
      FILE* f = std::fopen(tmp.c_str(), "wbx");
      if (!f) throw std::runtime_error(std::string("cannot create a temporary file: ") + std::strerror(errno));
      bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
      const int err = errno;
      ok = (std::fclose(f) == 0) && ok;
      if (!ok) throw std::runtime_error(std::strerror(err ? err : errno));
    });
  } catch (const io::OutputError& e) {
    throw OutputError(e.what());
  }
}

Image readPng(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw OutputError("cannot open " + path + ": " + std::strerror(errno));
  std::string err;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, onPngError, onPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    std::fclose(f);
    throw OutputError("libpng: out of memory");
  }
  Image img;
  std::vector<uint8_t> buf;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    throw OutputError("cannot read PNG " + path + ": " + err);
  }
  png_init_io(png, f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  int w = int(png_get_image_width(png, info)), h = int(png_get_image_height(png, info));
  int ch = int(png_get_channels(png, info));
  buf.resize(size_t(w) * size_t(h) * size_t(ch));
  rows.resize(size_t(h));
  for (int y = 0; y < h; ++y) rows[size_t(y)] = &buf[size_t(y) * size_t(w) * size_t(ch)];
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  img.width = w;
  img.height = h;
  img.rgb.resize(size_t(w) * size_t(h) * 3);
  for (size_t i = 0; i < size_t(w) * size_t(h); ++i)
    for (int c = 0; c < 3; ++c) img.rgb[i * 3 + size_t(c)] = buf[i * size_t(ch) + size_t(c)];
  return img;
}

ImageDiff compareImages(const Image& a, const Image& b, int tol) {
  ImageDiff d;
  d.sameSize = a.width == b.width && a.height == b.height && a.rgb.size() == b.rgb.size();
  if (!d.sameSize) {
    d.maxDiff = 255;
    d.fractionOver = 1;
    return d;
  }
  size_t over = 0, n = size_t(a.width) * size_t(a.height);
  for (size_t i = 0; i < n; ++i) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgb[i * 3 + size_t(c)]) - int(b.rgb[i * 3 + size_t(c)])));
    d.maxDiff = std::max(d.maxDiff, m);
    if (m > tol) ++over;
  }
  d.fractionOver = n ? double(over) / double(n) : 0;
  return d;
}

}  // namespace bp::render
