// The shear lesson's simulation, shared by the lessons that shear a packing ("shear",
// "analogy"): procedure O (a gas compressed isotropically to a random close packing), then
// procedure D (constant inertial number I) or S (stepwise imposed shear stress). Only the
// lesson's worker thread touches a ShearRun.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "beadpack/measure.h"
#include "beadpack/procedures.h"
#include "beadpack/render/views.h"
#include "beadpack/run_description.h"
#include "beadpack/system.h"
#include "presets.h"

namespace bp::gui {

// The GUI's own limits on top of the parameters' ranges (bp::parameterRange), docs/gui.md:
inline constexpr unsigned kMaxBeads = 4000;  ///< a packing stays interactive
inline constexpr unsigned kMinBeads = 50;
inline constexpr unsigned long long kMinSBudget = 1000, kMaxSBudget = reference::kStaticStepBudget;  ///< S: steps per increment, up to the paper's (§II B 3)

/// The run description of the shear lessons (N = 400 at I = 0.02 to strain 2, the classroom
/// preset's; S with δτ = 0.02 P and 4e5 steps per increment); κ, ζ, the seed and Φ0 are the
/// description's defaults.
RunDescription lessonRun();

/// What the user chooses: the run description of the packing and its shear (material, cell,
/// control: procedure "D" or "S", I, δτ, the S budget, the target strain; threads), the one
/// parameter set of the CLI and the run file, and the lesson's own playback settings.
struct ShearSettings {
  RunDescription run = lessonRun();
  int stepsPerTick = 100;  ///< speed: time steps per worker tick [-]
  bool skipO = false;      ///< start shearing the gas without waiting for equilibrium (demos)

  bool procedureS() const { return run.control.procedure == "S"; }
  void setProcedure(char p) { run.control.procedure = std::string(1, p); }
};

/// The packing and shear parts of a preset (throws SettingError, naming the preset): the
/// fields it sets, within the GUI's limits.
void applyShearPreset(ShearSettings& s, const app::Preset& p);
/// One `key=value` of the packing/shear keys below; false if the key is not one of them
/// (throws SettingError for a bad value: the parameter's range, then the GUI's limits).
bool setShearSetting(ShearSettings& s, const std::string& key, const std::string& value);
/// The settings as key=value pairs setShearSetting takes back.
std::vector<std::pair<std::string, std::string>> shearSettingList(const ShearSettings& s);
/// The keys setShearSetting knows, comma separated.
inline constexpr const char* kShearKeys = "n, kappa, zeta, inertia, seed, phi0, procedure, strain, dtau, s_budget, speed, threads, skip_o";

/// The worker's simulation.
struct ShearRun {
  ShearSettings s;
  std::unique_ptr<System> sys;
  char phase = 'O';                      ///< 'O', 'D' or 'S'
  std::vector<Sample> oSeries, series;   ///< O every 200 steps; D/S samples
  std::vector<render::BandColumn> bands; ///< band map columns (D), every 0.02 of strain
  uint64_t sampleEvery = 100;
  double nextBand = 0;
  double tau = 0, tauMax = 0;            ///< S: current and largest equilibrated τ [P]
  std::unique_ptr<AssembleDriver> assemble; ///< O: the same driver as `beadpack prepare` (null after O)
  std::unique_ptr<ShearDriver> shear;    ///< D: the same driver as `beadpack shear`
  std::unique_ptr<StaticDriver> statics; ///< S: the same driver as `beadpack static`
  bool oEquilibrated = false;            ///< O ended in equilibrium (false: budget spent, or skipped)
  /// S: the equilibrated increments so far (the driver's StaticIncrement at each
  /// IncrementDone, τ ascending, τ = 0 first): Φ, z and γ against τ/P (Fig. 11).
  std::vector<StaticIncrement> increments;
  double failedTau = -1;                 ///< S: the τ that did not equilibrate [P] (-1: none yet)
  std::string failure;                   ///< S: why it did not (the driver's record)
  /// Wall-clock times for the status line (teachers plan with them, docs/teachers.md):
  /// when O started, how long O took, when S started and how long S ran to its end.
  std::chrono::steady_clock::time_point oStart{}, sStart{};
  double oSeconds = 0, sSeconds = 0;
  uint64_t incrementStart = 0;
  bool finished = false;                 ///< the target strain was reached
  bool skipO = false;                    ///< shear now, without waiting for O's equilibrium
  std::chrono::steady_clock::time_point lastPublish{}, rateClock{};
  uint64_t rateSteps = 0;
  double stepsPerSecond = 0;

  /// The packing procedure O ended with (kept when shearing starts): the start of every
  /// shear of the friction lesson's ladder of I, and its Φ_iso and z.
  std::shared_ptr<const SystemState> packed;
  double phiIso = 0, zIso = 0;

  /// A fresh gas under isotropic pressure with these settings.
  void reset(const ShearSettings& settings);
  /// Procedure D again from `packed` at inertial number I (series, bands, strain restart);
  /// requires that O has ended (packed set).
  void reshear(double inertia);
  /// Up to s.stepsPerTick time steps (O → D/S as equilibrium is reached).
  void tick();
  /// True at most every 33 ms (or always with force): time to publish to the UI.
  bool publishDue(bool force);
  /// A one-line status ("Procedure D: shearing at I = ..., γ = ...").
  std::string status() const;

 private:
  void startShear();
  void sampleShear(const Sample& smp);
};

}  // namespace bp::gui
