#include "cli.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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

namespace {
// A finite number for which ok(v) holds; else the message `refused(text)`.
template <class Ok, class Refused>
CLI::Validator finiteWhere(Ok ok, Refused refused, const std::string& desc) {
  return CLI::Validator(
      [ok, refused](std::string& s) -> std::string {
        double v; std::string why;
        if (!parseFinite(s, v, why)) return why;
        return ok(v) ? std::string() : refused(s);
      },
      desc);
}
}  // namespace

CLI::Validator finite() {
  return finiteWhere([](double) { return true; }, [](const std::string&) { return std::string(); }, "FINITE");
}

CLI::Validator positive() {
  return finiteWhere([](double v) { return v > 0; }, [](const std::string& s) { return "'" + s + "' must be > 0"; }, "> 0");
}

CLI::Validator nonNegative() {
  return finiteWhere([](double v) { return v >= 0; }, [](const std::string& s) { return "'" + s + "' must be >= 0"; }, ">= 0");
}

CLI::Validator inRange(double lo, double hi) {
  const std::string desc = "in [" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
  return finiteWhere([lo, hi](double v) { return v >= lo && v <= hi; },
                     [desc](const std::string& s) { return "'" + s + "' must be " + desc; }, desc);
}

namespace {
// A run-description quantity's range is its parameter's (beadpack/run_description.h).
QuantityRange ofParameter(const char* key) {
  const ParameterRange* r = parameterRange(key);
  return {r->lo, r->hi, r->lowOpen, r->what, r->highOpen};
}
}  // namespace

QuantityRange rangeOf(Quantity q) {
  switch (q) {
    case Quantity::Kappa: return ofParameter("kappa");
    case Quantity::Zeta: return ofParameter("zeta");
    case Quantity::Inertia: return ofParameter("inertia");
    case Quantity::Strain: return ofParameter("target_strain");
    case Quantity::StrainStep: return ofParameter("snapshot_every_strain");
    case Quantity::Stress: return ofParameter("pressure");
    case Quantity::StressStep: return ofParameter("tau_step");
    case Quantity::CellMass: return ofParameter("cell_mass_factor");
    case Quantity::Fraction: return {0, 1, true, "bead fraction", true};
    case Quantity::ImpactVelocity: return {1e-6, 100, false, "impact velocity"};
    case Quantity::TimeStep: return {1e-12, 1, false, "time step"};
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
  return sub->add_option("--threads", threads, help)->check(parameter("threads"))->capture_default_str();
}

CLI::Option* addJson(CLI::App* sub, bool& json, const std::string& help) {
  return sub->add_flag("--json", json, help);
}

namespace {
// Finite and inside r; the message names the quantity and its interval.
CLI::Validator rangeValidator(const QuantityRange& r) {
  const ParameterRange pr{"", "", r.what, r.lo, r.hi, r.lowOpen, r.highOpen};
  const std::string desc = rangeText(pr);
  return finiteWhere(
      [pr](double v) { return bp::inRange(pr, v); },
      [r, desc](const std::string& s) { return "'" + s + "' is outside the meaningful range of a " + r.what + ", " + desc; },
      desc);
}
}  // namespace

CLI::Validator physical(Quantity q) { return rangeValidator(rangeOf(q)); }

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

CLI::Validator parameter(const char* key) {
  const ParameterRange* r = parameterRange(key);
  if (!r) throw std::logic_error(std::string("cli::parameter: no range for '") + key + "'");
  if (r->whole) return count((unsigned long long)r->lo, (unsigned long long)r->hi);
  return rangeValidator(ofParameter(key));
}

CLI::Validator nonEmpty() {
  return CLI::Validator([](std::string& s) { return s.empty() ? std::string("an empty value") : std::string(); }, "");
}

namespace {
// Shows the bound value as the default unless the flag defaults to another file's value.
CLI::Option* shown(CLI::Option* o, bool show = true) { return show ? o->capture_default_str() : o; }
std::string tail(const std::string& whose) { return whose.empty() ? "" : " " + whose; }
// A flag bound to the run-description parameter `key`: its range (parameter()), its default
// shown in --help unless `show` is false.
template <class T>
CLI::Option* flag(CLI::App* sub, const std::string& name, T& field, const char* key, const std::string& help,
                  bool show = true) {
  return shown(sub->add_option(name, field, help)->check(parameter(key)), show);
}
// A flag of a Quantity (physical()), its default shown in --help.
CLI::Option* flag(CLI::App* sub, const std::string& name, double& field, Quantity q, const std::string& help) {
  return shown(sub->add_option(name, field, help)->check(physical(q)));
}
}  // namespace

MaterialOptions addMaterial(CLI::App* sub, RunDescription::Material& m, unsigned flags, const std::string& whose) {
  MaterialOptions r;
  if (flags & kKappa)
    r.kappa = flag(sub, "--kappa", m.kappa, "kappa",
                   "stiffness number κ = (Ẽ/P)^(2/3)" + tail(whose) + " (39000: glass at 10 kPa; 8400: 100 kPa)");
  if (flags & kZeta)
    r.zeta = flag(sub, "--zeta", m.zeta, "zeta", "viscous damping ζ, fraction of critical" + tail(whose) + " (0.98: e_N ≈ 3e-3)");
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
  if (flags & kN) r.n = flag(sub, "--n", c.n, "n", "number of beads (>= 2)");
  if (flags & kSeed) r.seed = flag(sub, "--seed", c.seed, "seed", "random seed of the initial gas");
  if (flags & kPhi0) r.phi0 = flag(sub, "--phi0", c.phi0, "phi0", "packing fraction of the initial gas");
  if (flags & kDelta)
    r.delta = flag(sub, "--delta", c.timeStepFactor, "time_step_factor", "time-step factor δ of Eq. 4" + own, !inherited);
  if (flags & kCellMass)
    r.cellMass = flag(sub, "--cell-mass", c.cellMassFactor, "cell_mass_factor", "cell mass M in units of N m" + own, !inherited);
  if (flags & kSkin) r.skin = flag(sub, "--skin", c.skin, "skin", "Verlet skin [a]" + own, !inherited);
  return r;
}

ControlOptions addControl(CLI::App* sub, RunDescription::Control& c, unsigned flags, const std::string& procedure) {
  ControlOptions r;
  // Required flags (I, the strain, Δγ) have no default to show: 0 means "not given".
  if (flags & kInertia)
    r.inertia = flag(sub, "--inertia", c.inertia, "inertia", "inertial number I = shear rate in reduced units (> 0)", false);
  if (flags & kStrain)
    r.strain = flag(sub, "--strain", c.targetStrain, "target_strain", "total shear strain to reach (> 0)", false);
  if (flags & kSigma22) r.sigma22 = flag(sub, "--sigma22", c.pressure, "pressure", "imposed sigma22 [P]");
  if (flags & kTauStep) r.tauStep = flag(sub, "--dtau", c.tauStep, "tau_step", "shear stress increment δτ [P], in (0, 1)");
  if (flags & kStrainStep)  // its range is procedure Q's (app/quasistatic.h), checked with a named message
    r.strainStep = sub->add_option("--dgamma", c.strainStep, "strain step (0 < dgamma <= 0.01)")->check(finite());
  if (flags & kTolerances) {
    r.forceTol = flag(sub, "--force-tol", c.forceTolerance, "force_tolerance",
                      "equilibrium: every bead's net force below this [P a^2]");
    r.stressTol = flag(sub, "--stress-tol", c.stressTolerance, "stress_tolerance",
                       "equilibrium: |sigma22 - P| below this times P");
  }
  if (flags & kMoveThreshold)
    r.moveThreshold = flag(sub, "--move-threshold", c.moveThreshold, "move_threshold",
                           "non-affine displacement that counts a bead as moved [a]");
  if (flags & kStepBudget) {
    if (c.stepBudget == 0) c.stepBudget = defaultStepBudget(procedure);
    // One stored budget, one flag per procedure.
    struct BudgetFlag { const char *procedure, *name, *help; };
    static constexpr BudgetFlag kBudgetFlags[] = {
        {"O", "--max-steps", "step budget; not equilibrated by then → exit code 3"},
        {"S", "--max-steps-per-increment",
         "step budget per increment (the paper's 5e7); a failing increment may flow and re-jam within it"},
        {"Q", "--max-iterations", "FIRE iterations per step before it counts as not converged"}};
    const BudgetFlag* f = nullptr;
    for (const BudgetFlag& b : kBudgetFlags)
      if (procedure == b.procedure) f = &b;
    if (!f) throw std::logic_error("addControl: no step budget flag for procedure '" + procedure + "'");
    r.stepBudget = flag(sub, f->name, c.stepBudget, "max_steps_per_increment", f->help);
  }
  return r;
}

OutputOptions addOutput(CLI::App* sub, RunDescription::Output& o, unsigned flags) {
  OutputOptions r;
  if (flags & kSampleEvery)
    r.sampleEvery = flag(sub, "--sample-every", o.sampleEvery, "sample_every", "steps between time-series rows (0: every strain 0.002)");
  if (flags & kSnapshotEvery)
    r.snapshotEvery = flag(sub, "--snapshot-every-strain", o.snapshotEveryStrain, "snapshot_every_strain",
                           "strain between snapshots (0: start and end only)");
  if (flags & kCheckpointEvery)
    r.checkpointEvery = flag(sub, "--checkpoint-every", o.checkpointSeconds, Quantity::Seconds, "seconds between checkpoints");
  return r;
}

void addStart(CLI::App* sub, std::string& packing, std::string& resume, const std::string& resumeHow) {
  sub->add_option("packing", packing, "packing file from 'beadpack prepare'");
  sub->add_option("--resume", resume, "continue this run file in place (" + resumeHow + ")");
}

SliderFlags addSlider(CLI::App* sub, SliderParameters& p, const std::string& prefix) {
  SliderFlags r;
  r.height = flag(sub, "--height", p.height, Quantity::Length, prefix + "peak-to-trough height H (sine, sawtooth)");
  r.wavelength = flag(sub, "--wavelength", p.wavelength, Quantity::Length, prefix + "wavelength λ");
  flag(sub, "--velocity", p.velocity, Quantity::SliderVelocity, prefix + "piston velocity V (I_toy = (V/λ)√(MH/W))");
  flag(sub, "--damping", p.damping, Quantity::SliderDamping,
       prefix + "dimensionless viscous damping c: tangential force −c (M/t0) v_t, t0 = √(MH/W)");
  flag(sub, "--friction", p.friction, Quantity::Zeta, prefix + "Coulomb friction μ0 = tan φ0 at the surface");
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

std::string commandLine() {
  std::ifstream f("/proc/self/cmdline", std::ios::binary);
  std::string s, a;
  bool first = true;
  while (std::getline(f, a, '\0')) {
    s += first ? std::string("beadpack") : " " + a;
    first = false;
  }
  return s;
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
