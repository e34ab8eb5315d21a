#include "beadpack/cell.h"

#include <cmath>

namespace bp {

// Lees-Edwards nearest image: first choose the image row along 2 (k2), which fixes the
// offset k2·Δ along 1; then the nearest image along 1 and 3 is plain periodic rounding.
Image PeriodicCell::minimumImage(Vec3& dr) const {
  Image im;
  im.k[1] = -int(std::lround(dr[1] / L[1]));
  dr[1] += im.k[1] * L[1];
  dr[0] += im.k[1] * offset;
  im.k[0] = -int(std::lround(dr[0] / L[0]));
  dr[0] += im.k[0] * L[0];
  im.k[2] = -int(std::lround(dr[2] / L[2]));
  dr[2] += im.k[2] * L[2];
  return im;
}

Image PeriodicCell::wrap(Vec3& r) const {
  Image im;
  im.k[1] = -int(std::floor(r[1] / L[1]));
  r[1] += im.k[1] * L[1];
  r[0] += im.k[1] * offset;
  im.k[0] = -int(std::floor(r[0] / L[0]));
  r[0] += im.k[0] * L[0];
  im.k[2] = -int(std::floor(r[2] / L[2]));
  r[2] += im.k[2] * L[2];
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
