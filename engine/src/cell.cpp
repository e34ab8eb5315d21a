#include "beadpack/cell.h"

#include <cmath>

namespace bp {

namespace {
// Shifts r by the Lees-Edwards image that k picks (std::lround: the nearest image of a
// separation; std::floor: a position into the cell): first the image row along 2 (k2), which
// fixes the offset k2·Δ along 1; then the periodic image along 1 and along 3.
template <class Index>
inline Image shiftToImage(const PeriodicCell& c, Vec3& r, Index k) {
  Image im;
  im.k[1] = -int(k(r[1] / c.L[1]));
  r[1] += im.k[1] * c.L[1];
  r[0] += im.k[1] * c.offset;
  im.k[0] = -int(k(r[0] / c.L[0]));
  r[0] += im.k[0] * c.L[0];
  im.k[2] = -int(k(r[2] / c.L[2]));
  r[2] += im.k[2] * c.L[2];
  return im;
}
}  // namespace

Image PeriodicCell::minimumImage(Vec3& dr) const {
  return shiftToImage(*this, dr, [](double x) { return std::lround(x); });
}

Image PeriodicCell::wrap(Vec3& r) const {
  const Image im = shiftToImage(*this, r, [](double x) { return std::floor(x); });
  // Rounding can leave r == L exactly; fold it to 0.
  for (int a = 0; a < 3; ++a)
    if (r[a] >= L[a]) r[a] -= L[a];
  return im;
}

void PeriodicCell::shiftTables(ImageTable& shift, ImageTable& velocity) const {
  for (uint8_t c = 0; c < kImageCodes; ++c) {
    Image im = Image::fromCode(c);
    shift[c] = shiftVector(im);
    velocity[c] = shiftVelocity(im);
  }
}

}  // namespace bp
