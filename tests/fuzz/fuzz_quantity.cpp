// libFuzzer target: the command line's numeric parsers (app/cli.h): the range table of every
// Quantity (cli::physical), every run parameter's flag (cli::parameter), whole-number counts
// (cli::count) and --frames specs
// (cli::parseFrames). Invariants of an accepted value: it reads as a finite number inside the
// documented range; a count is plain digits within [lo, hi]; frames are valid indices.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bp;
  if (size == 0) return 0;
  const size_t frames = data[0];  // the number of snapshots for parseFrames
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  for (int q = 0; q <= int(cli::Quantity::Seconds); ++q) {
    std::string v = text;
    const std::string err = cli::physical(cli::Quantity(q))(v);
    if (!err.empty()) continue;
    const cli::QuantityRange r = cli::rangeOf(cli::Quantity(q));
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(text.c_str(), &end);
    if (!std::isfinite(x) || x < r.lo || x > r.hi || (r.lowOpen && x == r.lo))
      bp::fuzz::broken("Quantity " + std::to_string(q) + " accepted '" + text + "' outside its range");
  }
  // Every run-description parameter's flag (cli::parameter): an accepted text is a value
  // the engine's own check (bp::checkParameter) accepts too.
  size_t np = 0;
  const ParameterRange* params = parameterRanges(&np);
  for (size_t i = 0; i < np; ++i) {
    std::string v = text;
    if (!cli::parameter(params[i].key)(v).empty()) continue;
    const double x = std::strtod(text.c_str(), nullptr);
    if (!checkParameter(params[i].key, x).empty())
      bp::fuzz::broken(std::string("--") + params[i].key + " accepted '" + text + "': " + checkParameter(params[i].key, x));
  }
  {
    std::string v = text;
    if (cli::count(1, 1000)(v).empty()) {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        bp::fuzz::broken("count accepted '" + text + "'");
      const unsigned long long n = std::strtoull(text.c_str(), nullptr, 10);
      if (n < 1 || n > 1000) bp::fuzz::broken("count accepted '" + text + "' outside [1, 1000]");
    }
  }
  try {
    for (size_t i : cli::parseFrames(text, frames))
      if (i >= frames) bp::fuzz::broken("parseFrames gave index " + std::to_string(i) + " of " + std::to_string(frames));
  } catch (const cli::InputError&) {
  }
  return 0;
}
