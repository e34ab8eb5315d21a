// libFuzzer target: the slider's profile parsers (toymodel/profile.h): a --profile spec
// (parseProfileSpec; first byte 0) or a table file (readProfileTable, "table:FILE"; first
// byte 1), then makeProfile. Invariant of an accepted profile: finite heights and slopes
// over one period, and a positive wavelength.
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "beadpack/toymodel/profile.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bp;
  if (size == 0) return 0;
  static const std::string path = fuzz::scratchFile(".csv");
  std::string spec(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] & 1) {
    fuzz::writeScratch(path, data + 1, size - 1);
    spec = "table:" + path;
  } else if (spec.rfind("table:", 0) == 0) {
    return 0;  // no reading of arbitrary paths
  }
  std::shared_ptr<const toy::Profile> p;
  try {
    p = toy::makeProfile(toy::parseProfileSpec(spec));
  } catch (const std::invalid_argument&) {
    return 0;
  } catch (const std::runtime_error&) {
    return 0;
  }
  const double lambda = p->wavelength();
  if (!(lambda > 0) || !std::isfinite(lambda)) fuzz::broken("profile with wavelength " + std::to_string(lambda));
  for (int k = 0; k <= 16; ++k) {
    const double x = lambda * k / 16;
    if (!std::isfinite(p->h(x)) || !std::isfinite(p->slope(x))) fuzz::broken("non-finite height or slope");
  }
  return 0;
}
