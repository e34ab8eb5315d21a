// Shared helpers for the beadpack command line: error convention, validators,
// JSON output and the progress bar. Every subcommand registers itself in main.cpp.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "beadpack/run_description.h"

namespace bp::cli {

/// Bad input from the user (flag value, file, config). main() prints one line
/// "beadpack <cmd>: error: <what>" and exits with code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A run that could not reach its goal (e.g. its state became non-finite): main() prints one
/// line and exits with code 3 (exit_codes.h); the last good file is kept.
struct NotReachedError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Validators for numeric flags: reject nan/inf/overflow (1e400) with a named message.
CLI::Validator finite();
/// Finite and > 0.
CLI::Validator positive();
/// Finite and >= 0.
CLI::Validator nonNegative();
/// Finite and in [lo, hi].
CLI::Validator inRange(double lo, double hi);

/// The physically meaningful range of each kind of numeric option, in reduced units
/// (a = m = P = 1; the toy model's M = W = 1). One table (cli.cpp, docs/exit-codes.md), used
/// by every command, so that no flag value reaches a simulation that would overflow, hang or
/// produce NaN. Checked at parse time. A quantity that is a run-description parameter has
/// that parameter's range (bp::parameterRange, beadpack/run_description.h), so that the CLI,
/// presets, the GUI and a run file's reader check it alike.
enum class Quantity {
  Kappa,          ///< stiffness number κ: parameter kappa
  Zeta,           ///< viscous damping ζ (fraction of critical): parameter zeta
  Inertia,        ///< inertial number I = shear rate: parameter inertia
  Strain,         ///< a total shear strain: parameter target_strain
  StrainStep,     ///< a strain interval (dumps, snapshots, discards): parameter snapshot_every_strain
  Stress,         ///< an imposed stress in units of P (σ22, P): parameter pressure
  StressStep,     ///< a stress increment δτ [P]: parameter tau_step
  Fraction,       ///< a fraction of the beads (e.g. a crystallisation threshold): (0, 1)
  ImpactVelocity, ///< collide: relative normal velocity: [1e-6, 100]
  TimeStep,       ///< an explicit Δt: [1e-12, 1]
  CellMass,       ///< cell mass in units of N m: parameter cell_mass_factor
  Friction,       ///< a friction coefficient μ: [1e-4, 10]
  Length,         ///< toy model: H or λ: [1e-4, 1e4]
  SliderVelocity, ///< toy model: piston velocity V: [1e-4, 1e3]
  SliderDamping,  ///< toy model: dimensionless damping c: [1e-4, 1e3]
  ForceRatio,     ///< a force in units of <F_N>: [1e-3, 1e3]
  Seconds,        ///< a wall-clock interval: [0.1, 1e7]
};
/// The validator of a Quantity: finite, within its range, the message names the range.
CLI::Validator physical(Quantity q);
/// [lo, hi] of a Quantity (lo excluded when lowOpen).
struct QuantityRange { double lo, hi; bool lowOpen; const char* what; bool highOpen = false; };
QuantityRange rangeOf(Quantity q);
/// A whole number in [lo, hi] written as plain digits: refuses "-1" (which would wrap to
/// 2^64 - 1 in an unsigned option), "2.5", "1e3", "0x10".
CLI::Validator count(unsigned long long lo, unsigned long long hi);

/// The validator of a flag bound to the run-description parameter `key` (schema key, e.g.
/// "kappa"): its range (bp::parameterRange); a whole-number parameter takes plain digits
/// only (count).
CLI::Validator parameter(const char* key);

/// A non-empty string (a list flag given as '' is a mistake, not "no list").
CLI::Validator nonEmpty();

/// The options every command declares the same way:
/// --threads N, the OpenMP threads of a command that runs the engine (1..256, default shown);
CLI::Option* addThreads(CLI::App* sub, int& threads, const std::string& help = "OpenMP threads");
/// --json, print the command's results as JSON on stdout (`help` says which).
CLI::Option* addJson(CLI::App* sub, bool& json, const std::string& help = "print results as JSON on stdout");

// ---- The run description's option groups (beadpack/run_description.h, docs/cli.md) ----
// Every flag of the run description is declared here once: its name, its range (the Quantity
// table above), its help text and, shown in --help, the value the bound field holds when the
// group is added — the struct's default, or a command-level default the command set on
// purpose just before (prepare's κ1; docs/cli.md, "Defaults"). A command picks the flags it
// takes with a mask; the Option* it gets back tell whether a flag was given.

/// The material (§II A): --kappa, --zeta, --damping, --clamp-tensile.
enum MaterialFlag : unsigned { kKappa = 1, kZeta = 2, kDamping = 4, kClampTensile = 8, kMaterial = kKappa | kZeta | kDamping };
struct MaterialOptions { CLI::Option *kappa = nullptr, *zeta = nullptr, *damping = nullptr, *clampTensile = nullptr; };
/// `whose` ends each help text ("of the LAMMPS run"; "" for the run's own material).
MaterialOptions addMaterial(CLI::App* sub, RunDescription::Material& m, unsigned flags = kMaterial,
                            const std::string& whose = "");

/// The sample and its cell: --n, --seed, --phi0 (procedure O's gas), --delta, --cell-mass,
/// --skin (the numerics).
enum CellFlag : unsigned { kN = 1, kSeed = 2, kPhi0 = 4, kDelta = 8, kCellMass = 16, kSkin = 32,
                           kGas = kN | kSeed | kPhi0, kNumerics = kDelta | kCellMass | kSkin };
struct CellOptions { CLI::Option *n = nullptr, *seed = nullptr, *phi0 = nullptr, *delta = nullptr,
                     *cellMass = nullptr, *skin = nullptr; };
/// `inherited`: the numerics default to the packing's (help says so, no default shown; the
/// command copies a value only when its flag was given).
CellOptions addCell(CLI::App* sub, RunDescription::Cell& c, unsigned flags, bool inherited = false);

/// The control of a procedure: --inertia, --strain, --sigma22, --dtau, --dgamma, --force-tol,
/// --stress-tol, --move-threshold, and the step budget under its procedure's name
/// (--max-steps for O, --max-steps-per-increment for S, --max-iterations for Q; its default
/// bp::defaultStepBudget when the field is 0).
enum ControlFlag : unsigned { kInertia = 1, kStrain = 2, kSigma22 = 4, kTauStep = 8, kStrainStep = 16,
                              kTolerances = 32, kMoveThreshold = 64, kStepBudget = 128 };
struct ControlOptions { CLI::Option *inertia = nullptr, *strain = nullptr, *sigma22 = nullptr, *tauStep = nullptr,
                        *strainStep = nullptr, *forceTol = nullptr, *stressTol = nullptr, *moveThreshold = nullptr,
                        *stepBudget = nullptr; };
/// `procedure` names the budget's flag ("O", "S" or "Q").
ControlOptions addControl(CLI::App* sub, RunDescription::Control& c, unsigned flags, const std::string& procedure = "");

/// The output cadence: --sample-every, --snapshot-every-strain, --checkpoint-every.
enum OutputFlag : unsigned { kSampleEvery = 1, kSnapshotEvery = 2, kCheckpointEvery = 4 };
struct OutputOptions { CLI::Option *sampleEvery = nullptr, *snapshotEvery = nullptr, *checkpointEvery = nullptr; };
OutputOptions addOutput(CLI::App* sub, RunDescription::Output& o, unsigned flags);

/// Where a procedure starts: the positional packing (from `beadpack prepare`) or --resume
/// FILE, a run of the same procedure continued in place (`resumeHow` says up to where).
void addStart(CLI::App* sub, std::string& packing, std::string& resume, const std::string& resumeHow);

/// The bumpy slider of the toy model (toymodel/, Fig. 12), in its units M = W = 1: --height,
/// --wavelength, --velocity, --damping, --friction. `prefix` starts each help text ("--slider: "
/// where the command does more than the slider); the defaults shown are the fields' values.
struct SliderParameters {
  double height = 0.1;      ///< peak-to-trough height H of sine and sawtooth profiles
  double wavelength = 1.0;  ///< wavelength λ
  double velocity = 3e-4;   ///< piston velocity V
  double damping = 0.1;     ///< dimensionless viscous damping c
  double friction = 0.0;    ///< Coulomb friction μ0 at the surface
};
struct SliderFlags {
  CLI::Option *height = nullptr, *wavelength = nullptr;
};
SliderFlags addSlider(CLI::App* sub, SliderParameters& p, const std::string& prefix = "");

/// Refuses a run whose estimated step count is not finite or above `limit` (default 1e11:
/// about a year at 3000 steps/s), before it starts: InputError naming the estimate.
void requireStepEstimate(double steps, const std::string& what, double limit = 1e11);

/// The command line as typed ("beadpack sweep --inertia 0.1 ..."), for the records a command
/// writes (a sweep's plan, a report's header); read from /proc/self/cmdline.
std::string commandLine();

/// Print a JSON document on stdout (2-space indent, newline).
void printJson(const nlohmann::json& j);

/// True when stderr is a terminal (progress bars only then).
bool stderrIsTty();

/// A progress bar with ETA on stderr, drawn only on a TTY and at most 10 times a second.
class Progress {
 public:
  /// total: the amount of work (any unit); label: what is being done.
  Progress(std::string label, double total);
  ~Progress();
  /// Report the amount done so far (same unit as total); extra text is appended.
  void update(double done, const std::string& extra = "");
  /// Clear the line.
  void finish();

 private:
  std::string label_;
  double total_;
  bool tty_;
  bool active_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

/// Format seconds as "1h02m", "3m05s" or "12.3s".
std::string formatDuration(double seconds);

/// Snapshot indices selected by --frames: "all", "last", "k" or "a:b:step" (Python slice, b
/// exclusive, parts optional) among `count`; InputError (one line) when outside or malformed,
/// or when count is 0.
std::vector<size_t> parseFrames(const std::string& spec, size_t count);

/// The signature of a subcommand's body, run after a successful parse.
using CommandBody = std::function<int()>;

/// Declares subcommand `name` over a fresh Options: `declare(sub, options)` gives its one-line
/// description and adds its flags, bound to the fields (a flag whose presence matters keeps
/// its CLI::Option*). Once the parse succeeds the body becomes `run(options)`, or
/// `run(options, *sub)` when run also asks the parser (which flags were given).
template <class Options, class Run>
void addCommand(CLI::App& app, CommandBody& body, const std::string& name,
                void (*declare)(CLI::App*, Options&), Run run) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(name);
  declare(sub, *o);
  sub->callback([o, sub, run, &body] {
    if constexpr (std::is_invocable_v<Run, const Options&, const CLI::App&>)
      body = [o, sub, run] { return run(*o, *sub); };
    else
      body = [o, run] { return run(*o); };
  });
}

}  // namespace bp::cli

// Each subcommand adds itself to the app (cmd_*.cpp, with cli::addCommand); main() lists them in
// the order --help shows and runs the body the parse chose.
namespace bp::app {
using AddCommand = void(CLI::App& app, bp::cli::CommandBody& body);
AddCommand addCollide, addSweep, addReport, addLammps /* export-lammps, import-lammps */, addExport, addInfo,
    addPrepare, addShear, addAnalyze, addProfile, addStatic, addCompare, addBench, addSlider, addRender, addDemo,
    addQuasistatic;
}  // namespace bp::app
