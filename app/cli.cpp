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

QuantityRange rangeOf(Quantity q) {
  switch (q) {
    case Quantity::Kappa: return {1, 1e8, false, "stiffness number kappa"};
    case Quantity::Zeta: return {0, 10, false, "damping zeta"};
    case Quantity::Inertia: return {1e-6, 1, false, "inertial number I"};
    case Quantity::Strain: return {1e-6, 1e4, false, "strain"};
    case Quantity::StrainStep: return {0, 1e4, false, "strain interval"};
    case Quantity::Stress: return {1e-3, 1e3, false, "stress [P]"};
    case Quantity::StressStep: return {1e-6, 1, false, "stress increment [P]", true};
    case Quantity::Fraction: return {0, 1, true, "bead fraction", true};
    case Quantity::ImpactVelocity: return {1e-6, 100, false, "impact velocity"};
    case Quantity::TimeStep: return {1e-12, 1, false, "time step"};
    case Quantity::CellMass: return {1e-3, 1e3, false, "cell mass [N m]"};
    case Quantity::Friction: return {1e-4, 10, false, "friction coefficient"};
    case Quantity::Length: return {1e-4, 1e4, false, "length"};
    case Quantity::SliderVelocity: return {1e-4, 1e3, false, "velocity"};
    case Quantity::SliderDamping: return {1e-4, 1e3, false, "damping"};
    case Quantity::ForceRatio: return {1e-3, 1e3, false, "force [<F_N>]"};
    case Quantity::Seconds: return {0.1, 1e7, false, "seconds"};
  }
  return {0, 0, false, "?"};
}

CLI::Option* addThreads(CLI::App* sub, int& threads, const std::string& help) {
  return sub->add_option("--threads", threads, help)->check(CLI::Range(1, 256))->capture_default_str();
}

CLI::Option* addJson(CLI::App* sub, bool& json, const std::string& help) {
  return sub->add_flag("--json", json, help);
}

CLI::Validator physical(Quantity q) {
  const QuantityRange r = rangeOf(q);
  const std::string desc = std::string(r.lowOpen ? "(" : "[") + CLI::detail::to_string(r.lo) + ", " +
                           CLI::detail::to_string(r.hi) + (r.highOpen ? ")" : "]");
  return CLI::Validator(
      [r, desc](std::string& s) -> std::string {
        double v; std::string why;
        if (!parseFinite(s, v, why)) return why;
        const bool ok = (r.lowOpen ? v > r.lo : v >= r.lo) && (r.highOpen ? v < r.hi : v <= r.hi);
        return ok ? std::string() : "'" + s + "' is outside the meaningful range of a " + r.what + ", " + desc;
      },
      desc);
}

CLI::Validator count(unsigned long long lo, unsigned long long hi) {
  const std::string desc = "integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, desc](std::string& s) -> std::string {
        if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos)
          return "'" + s + "' is not a whole number >= 0 (plain digits)";
        errno = 0;
        const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
        if (errno == ERANGE || v < lo || v > hi) return "'" + s + "' must be an " + desc;
        return std::string();
      },
      desc);
}

CLI::Validator nonEmpty() {
  return CLI::Validator([](std::string& s) { return s.empty() ? std::string("an empty value") : std::string(); }, "");
}

void requireStepEstimate(double steps, const std::string& what, double limit) {
  if (!std::isfinite(steps) || steps > limit) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", steps);
    throw InputError(what + " would need about " + std::string(std::isfinite(steps) ? buf : "infinitely many") +
                     " time steps (more than " + CLI::detail::to_string(limit) + "): choose values in range");
  }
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
  // Found by tests/fuzz/fuzz_quantity: "last" of 0 snapshots was index 2^64 - 1.
  if (count == 0) throw InputError("--frames " + spec + ": the file has no snapshots");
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
