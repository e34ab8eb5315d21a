#include "cli.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <regex>

namespace bp::cli {

namespace {
// Parses a double strictly: the whole string, finite, no overflow.
bool parseFinite(const std::string& s, double& out, std::string& why) {
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') { why = "'" + s + "' is not a number"; return false; }
  if (errno == ERANGE && std::abs(out) > 1.0) { why = "'" + s + "' is out of range for a double"; return false; }
  if (!std::isfinite(out)) { why = "'" + s + "' is not finite"; return false; }
  return true;
}
}  // namespace

CLI::Validator finite() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v; std::string why;
        return parseFinite(s, v, why) ? std::string() : why;
      },
      "FINITE");
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v; std::string why;
        if (!parseFinite(s, v, why)) return why;
        return v > 0 ? std::string() : "'" + s + "' must be > 0";
      },
      "> 0");
}

CLI::Validator nonNegative() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v; std::string why;
        if (!parseFinite(s, v, why)) return why;
        return v >= 0 ? std::string() : "'" + s + "' must be >= 0";
      },
      ">= 0");
}

CLI::Validator inRange(double lo, double hi) {
  std::string desc = "in [" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, desc](std::string& s) -> std::string {
        double v; std::string why;
        if (!parseFinite(s, v, why)) return why;
        return (v >= lo && v <= hi) ? std::string() : "'" + s + "' must be " + desc;
      },
      desc);
}

void printJson(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

bool stderrIsTty() { return isatty(STDERR_FILENO) == 1; }

std::string formatDuration(double seconds) {
  char buf[64];
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds >= 3600) {
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(seconds / 3600), int(std::fmod(seconds, 3600) / 60));
  } else if (seconds >= 60) {
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(seconds / 60), int(std::fmod(seconds, 60)));
  } else {
    std::snprintf(buf, sizeof buf, "%.1fs", seconds);
  }
  return buf;
}

Progress::Progress(std::string label, double total)
    : label_(std::move(label)), total_(total), tty_(stderrIsTty()),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double done, const std::string& extra) {
  if (!tty_) return;
  auto now = std::chrono::steady_clock::now();
  if (active_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  active_ = true;
  double frac = total_ > 0 ? std::min(1.0, std::max(0.0, done / total_)) : 0.0;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double eta = frac > 1e-9 ? elapsed * (1 - frac) / frac : -1;
  const int width = 30;
  int fill = int(frac * width);
  std::string bar(fill, '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  elapsed %s  ETA %s %s\x1b[K", label_.c_str(), bar.c_str(),
               100 * frac, formatDuration(elapsed).c_str(), formatDuration(eta).c_str(), extra.c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (tty_ && active_) {
    std::fprintf(stderr, "\r\x1b[K");
    std::fflush(stderr);
  }
  active_ = false;
}

// Indices selected by "all", "last", "k" or "a:b:step" (Python slice, b exclusive, parts optional).
std::vector<size_t> parseFrames(const std::string& spec, size_t count) {
  std::vector<size_t> out;
  if (spec == "all") {
    for (size_t k = 0; k < count; ++k) out.push_back(k);
    return out;
  }
  if (spec == "last") return {count - 1};
  static const std::regex single("^[0-9]{1,9}$"), slice("^([0-9]{0,9}):([0-9]{0,9})(?::([0-9]{1,9}))?$");
  std::smatch m;
  auto outside = [&] {
    return InputError("--frames " + spec + " is outside the file (" + std::to_string(count) +
                           " snapshots: 0.." + std::to_string(count - 1) + ")");
  };
  if (std::regex_match(spec, m, single)) {
    size_t k = std::stoul(spec);
    if (k >= count) throw outside();
    return {k};
  }
  if (!std::regex_match(spec, m, slice))
    throw InputError("--frames must be all, last, an index or a:b:step, got '" + spec + "'");
  size_t a = m[1].length() ? std::stoul(m[1]) : 0, b = m[2].length() ? std::stoul(m[2]) : count;
  size_t step = m[3].matched ? std::stoul(m[3]) : 1;
  if (step == 0) throw InputError("--frames step must be >= 1");
  if (a >= count || b > count || a >= b) throw outside();
  for (size_t k = a; k < b; k += step) out.push_back(k);
  return out;
}

}  // namespace bp::cli
