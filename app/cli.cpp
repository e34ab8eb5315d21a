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

namespace {
// Shows the bound value as the default unless the flag defaults to another file's value.
CLI::Option* shown(CLI::Option* o, bool show = true) { return show ? o->capture_default_str() : o; }
std::string tail(const std::string& whose) { return whose.empty() ? "" : " " + whose; }
}  // namespace

MaterialOptions addMaterial(CLI::App* sub, RunDescription::Material& m, unsigned flags, const std::string& whose) {
  MaterialOptions r;
  if (flags & kKappa)
    r.kappa = shown(sub->add_option("--kappa", m.kappa, "stiffness number κ = (Ẽ/P)^(2/3)" + tail(whose) +
                                                             " (39000: glass at 10 kPa; 8400: 100 kPa)")
                        ->check(physical(Quantity::Kappa)));
  if (flags & kZeta)
    r.zeta = shown(sub->add_option("--zeta", m.zeta, "viscous damping ζ, fraction of critical" + tail(whose) +
                                                         " (0.98: e_N ≈ 3e-3)")
                       ->check(physical(Quantity::Zeta)));
  if (flags & kDamping)
    r.damping = shown(sub->add_option("--damping", m.damping,
                                      "stiffness in Eq. 3" + tail(whose) + ": secant (the paper's quoted e_N) or tangent (as printed)")
                          ->check(CLI::IsMember({"secant", "tangent"})));
  if (flags & kClampTensile)
    r.clampTensile = sub->add_flag("--clamp-tensile", m.clampTensile, "clamp tensile end-of-contact forces to zero");
  return r;
}

CellOptions addCell(CLI::App* sub, RunDescription::Cell& c, unsigned flags, bool inherited) {
  CellOptions r;
  const std::string own = inherited ? " (default: the packing's)" : "";
  if (flags & kN) r.n = shown(sub->add_option("--n", c.n, "number of beads (>= 2)")->check(CLI::Range(2u, 10000000u)));
  if (flags & kSeed)
    r.seed = shown(sub->add_option("--seed", c.seed, "random seed of the initial gas")->check(count(0, 9007199254740992ull)));
  if (flags & kPhi0)
    r.phi0 = shown(sub->add_option("--phi0", c.phi0, "packing fraction of the initial gas (0 < phi0 <= 0.4)")
                       ->check(inRange(1e-3, 0.4)));
  if (flags & kDelta)
    r.delta = shown(sub->add_option("--delta", c.timeStepFactor, "time-step factor δ of Eq. 4" + own)->check(inRange(1e-4, 0.2)),
                    !inherited);
  if (flags & kCellMass)
    r.cellMass = shown(sub->add_option("--cell-mass", c.cellMassFactor, "cell mass M in units of N m" + own)
                           ->check(physical(Quantity::CellMass)), !inherited);
  if (flags & kSkin)
    r.skin = shown(sub->add_option("--skin", c.skin, "Verlet skin [a]" + own)->check(inRange(0.01, 1.0)), !inherited);
  return r;
}

ControlOptions addControl(CLI::App* sub, RunDescription::Control& c, unsigned flags, const std::string& procedure) {
  ControlOptions r;
  // Required flags (I, the strain, Δγ) have no default to show: 0 means "not given".
  if (flags & kInertia)
    r.inertia = sub->add_option("--inertia", c.inertia, "inertial number I = shear rate in reduced units (> 0)")
                    ->check(physical(Quantity::Inertia));
  if (flags & kStrain)
    r.strain = sub->add_option("--strain", c.targetStrain, "total shear strain to reach (> 0)")->check(physical(Quantity::Strain));
  if (flags & kSigma22)
    r.sigma22 = shown(sub->add_option("--sigma22", c.pressure, "imposed sigma22 [P]")->check(physical(Quantity::Stress)));
  if (flags & kTauStep)
    r.tauStep = shown(sub->add_option("--dtau", c.tauStep, "shear stress increment δτ [P], in (0, 1)")
                          ->check(physical(Quantity::StressStep)));
  if (flags & kStrainStep)  // its range is procedure Q's (app/quasistatic.h), checked with a named message
    r.strainStep = sub->add_option("--dgamma", c.strainStep, "strain step (0 < dgamma <= 0.01)")->check(finite());
  if (flags & kTolerances) {
    r.forceTol = shown(sub->add_option("--force-tol", c.forceTolerance, "equilibrium: every bead's net force below this [P a^2]")
                           ->check(positive()));
    r.stressTol = shown(sub->add_option("--stress-tol", c.stressTolerance, "equilibrium: |sigma22 - P| below this times P")
                            ->check(positive()));
  }
  if (flags & kMoveThreshold)
    r.moveThreshold = shown(sub->add_option("--move-threshold", c.moveThreshold,
                                            "non-affine displacement that counts a bead as moved [a]")
                                ->check(inRange(1e-8, 10)));
  if (flags & kStepBudget) {
    if (c.stepBudget == 0) c.stepBudget = defaultStepBudget(procedure);
    if (procedure == "O")
      r.stepBudget = sub->add_option("--max-steps", c.stepBudget, "step budget; not equilibrated by then → exit code 3")
                         ->check(CLI::Range(uint64_t(1), uint64_t(1) << 60));
    else if (procedure == "S")
      r.stepBudget = sub->add_option("--max-steps-per-increment", c.stepBudget,
                                     "step budget per increment (the paper's 5e7); a failing increment may flow and re-jam within it")
                         ->check(count(1, 1ull << 50));
    else if (procedure == "Q")
      r.stepBudget = sub->add_option("--max-iterations", c.stepBudget, "FIRE iterations per step before it counts as not converged")
                         ->check(CLI::Range(uint64_t(1), uint64_t(1) << 40));
    else
      throw std::logic_error("addControl: no step budget flag for procedure '" + procedure + "'");
    r.stepBudget->capture_default_str();
  }
  return r;
}

OutputOptions addOutput(CLI::App* sub, RunDescription::Output& o, unsigned flags) {
  OutputOptions r;
  if (flags & kSampleEvery)
    r.sampleEvery = shown(sub->add_option("--sample-every", o.sampleEvery, "steps between time-series rows (0: every strain 0.002)")
                              ->check(count(0, 1000000000000ull)));
  if (flags & kSnapshotEvery)
    r.snapshotEvery = shown(sub->add_option("--snapshot-every-strain", o.snapshotEveryStrain,
                                            "strain between snapshots (0: start and end only)")
                                ->check(physical(Quantity::StrainStep)));
  if (flags & kCheckpointEvery)
    r.checkpointEvery = shown(sub->add_option("--checkpoint-every", o.checkpointSeconds, "seconds between checkpoints")
                                  ->check(physical(Quantity::Seconds)));
  return r;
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
