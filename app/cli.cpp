#include "cli.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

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

}  // namespace bp::cli
