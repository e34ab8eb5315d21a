#include "shear_sim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "beadpack/procedures.h"
#include "lesson.h"

namespace bp::gui {

RunDescription lessonRun() {
  RunDescription d;
  d.cell.n = 400;
  d.control.procedure = "D";
  d.control.inertia = 0.02;
  d.control.targetStrain = 2.0;  // D and S pause there
  d.control.tauStep = 0.02;      // the paper's is 0.005
  d.control.stepBudget = 400000; // S, per increment; the paper's is 5e7 (shown on screen)
  return d;
}

namespace {
// The settings that are run-description parameters: the lesson's key, the parameter's schema
// key and the GUI's own narrower limits (none when lo = hi = 0).
struct ShearParameter {
  const char* key;
  const char* parameter;
  double lo = 0, hi = 0;
};
constexpr ShearParameter kShearParameters[] = {
    {"n", "n", kMinBeads, kMaxBeads}, {"kappa", "kappa"}, {"zeta", "zeta"}, {"inertia", "inertia"},
    {"seed", "seed"}, {"phi0", "phi0"}, {"strain", "target_strain"}, {"dtau", "tau_step"},
    {"s_budget", "max_steps_per_increment", double(kMinSBudget), double(kMaxSBudget)}, {"threads", "threads"}};

const ShearParameter* shearParameter(const std::string& key) {
  for (const ShearParameter& p : kShearParameters)
    if (key == p.key) return &p;
  return nullptr;
}

// The GUI's own limit on a parameter: "" inside, else why.
std::string beyondGuiLimit(const ShearParameter& p, double v) {
  if (p.lo == p.hi || (v >= p.lo && v <= p.hi)) return "";
  return std::string(p.key) + " = " + settingNumber(v) + " is beyond the GUI's range " + settingNumber(p.lo) + ".." +
         settingNumber(p.hi) + (std::string(p.key) == "n" ? " (use the beadpack CLI for larger packings)" : "");
}
}  // namespace

void applyShearPreset(ShearSettings& s, const app::Preset& p) {
  for (const ShearParameter& sp : kShearParameters) {
    if (!p.sets(sp.parameter)) continue;  // the preset reader has checked the parameter's range
    const double v = parameterValue(p.run, sp.parameter);
    if (std::string why = beyondGuiLimit(sp, v); !why.empty()) throw SettingError("preset '" + p.name + "': " + why);
    setParameterValue(s.run, sp.parameter, v);
  }
}

bool setShearSetting(ShearSettings& s, const std::string& k, const std::string& v) {
  if (const ShearParameter* sp = shearParameter(k)) {
    const double x = parseParameter(k, sp->parameter, v);
    if (std::string why = beyondGuiLimit(*sp, x); !why.empty()) throw SettingError(why);
    setParameterValue(s.run, sp->parameter, x);
  } else if (k == "procedure") s.setProcedure(parseChoice(k, v, {"D", "S"})[0]);
  else if (k == "speed") s.stepsPerTick = int(parseInteger(k, v, 1, 20000));
  else if (k == "skip_o") s.skipO = parseBool(k, v);
  else return false;
  return true;
}

std::vector<std::pair<std::string, std::string>> shearSettingList(const ShearSettings& s) {
  std::vector<std::pair<std::string, std::string>> l;
  for (const char* k : {"n", "kappa", "zeta", "inertia", "seed", "phi0", "procedure", "strain", "dtau", "s_budget", "speed",
                        "threads", "skip_o"}) {
    if (const ShearParameter* sp = shearParameter(k)) l.push_back({k, settingNumber(parameterValue(s.run, sp->parameter))});
    else if (std::string(k) == "procedure") l.push_back({k, s.procedureS() ? "S" : "D"});
    else if (std::string(k) == "speed") l.push_back({k, std::to_string(s.stepsPerTick)});
    else l.push_back({k, settingBool(s.skipO)});
  }
  return l;
}

void ShearRun::reset(const ShearSettings& settings) {
  *this = ShearRun{};
  s = settings;
  skipO = settings.skipO;
  // The description's step budget is that of the lesson's S; O gets prepare's own.
  AssembleDef a = assembleDef(s.run);
  a.maxSteps = defaultStepBudget("O");
  sys = std::make_unique<System>(makeGasSystem(systemDef(s.run), a));
  assemble = std::make_unique<AssembleDriver>(*sys, a);
  rateClock = oStart = std::chrono::steady_clock::now();
}

void ShearRun::tick() {
  if (!sys) return;
  System& sy = *sys;
  const uint64_t chunk = uint64_t(std::max(1, s.stepsPerTick));
  uint64_t done = 0;
  while (done < chunk && !finished) {
    if (phase == 'O') {
      // The driver of `beadpack prepare`: equilibrium tested every 200 steps; each test point
      // also gives a row of the O series.
      const uint64_t k = std::min<uint64_t>(chunk - done, 200 - assemble->steps() % 200);
      const uint64_t before = sy.stepCount();
      assemble->advance(k);
      done += std::max<uint64_t>(1, sy.stepCount() - before);
      const bool onGrid = assemble->steps() % 200 == 0 && assemble->steps() > 0;
      if (onGrid && sy.stepCount() != before) oSeries.push_back(measure(sy));
      if (assemble->done() || (skipO && onGrid)) startShear();
    } else if (phase == 'D') {
      // The driver of `beadpack shear`, with the lesson's samples (and band columns).
      const uint64_t before = sy.stepCount();
      DriverCallbacks cb;
      cb.sample = [this](const Sample& smp) { sampleShear(smp); };
      shear->advance(chunk - done, cb);
      done += std::max<uint64_t>(1, sy.stepCount() - before);
      if (shear->done()) finished = true;
    } else {  // S: the driver of `beadpack static`, sampled every 200 steps
      const uint64_t before = sy.stepCount();
      const uint64_t k = std::min<uint64_t>(chunk - done, 200 - sy.stepCount() % 200);
      const StaticDriver::Event ev = statics->advance(k);
      done += std::max<uint64_t>(1, sy.stepCount() - before);
      if (sy.stepCount() % 200 == 0 || ev != StaticDriver::Event::Running) sampleShear(measure(sy));
      tau = statics->tau();
      tauMax = statics->summary().tauMax;
      incrementStart = statics->state().incrementStartStep;
      // One point per equilibrated increment, as runProcedureS collects them; the failing
      // increment's τ ends the run (Fig. 11: each curve stops at τ_max).
      const auto& log = statics->state().log;
      if (ev != StaticDriver::Event::Running && !log.empty()) {
        if (log.back().equilibrated) increments.push_back(statics->lastIncrement());
        else failedTau = log.back().tau, failure = log.back().failure;
      }
      if (ev == StaticDriver::Event::Finished) {
        finished = true;
        sSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sStart).count();
      }
    }
  }
  rateSteps += done;
  auto now = std::chrono::steady_clock::now();
  double dt = std::chrono::duration<double>(now - rateClock).count();
  if (dt > 0.5) {
    stepsPerSecond = double(rateSteps) / dt;
    rateSteps = 0;
    rateClock = now;
  }
}

void ShearRun::reshear(double inertia) {
  if (!packed) throw std::logic_error("ShearRun::reshear before procedure O ended");
  sys = std::make_unique<System>(systemDef(s.run), *packed);
  s.run.control.inertia = inertia;
  s.setProcedure('D');
  series.clear();
  bands.clear();
  finished = false;
  phase = 'O';  // startShear records nothing new of O: packed is kept
  startShear();
}

void ShearRun::startShear() {
  System& sy = *sys;
  if (phase == 'O' && !packed) {
    packed = std::make_shared<const SystemState>(sy.state());
    phiIso = sy.packingFraction();
    zIso = oSeries.empty() ? 0.0 : oSeries.back().z;
  }
  if (assemble) {  // leaving O (a reshear starts from `packed`, without a driver)
    oEquilibrated = assemble->equilibrated();
    assemble.reset();
  }
  phase = s.procedureS() ? 'S' : 'D';
  if (phase == 'D') {
    // Procedure D of the description (σ22 = P), with the driver's own sampling cadence.
    ShearDef sd = shearDef(s.run);
    sd.sampleEvery = 0;
    sd.snapshotEveryStrain = 0;
    shear = std::make_unique<ShearDriver>(sy, sd);
    sampleEvery = shear->sampleEvery();
  } else {
    sStart = std::chrono::steady_clock::now();
    oSeconds = std::chrono::duration<double>(sStart - oStart).count();
    statics = std::make_unique<StaticDriver>(sy, staticDef(s.run));
    tau = 0;
  }
  incrementStart = sy.stepCount();
  nextBand = sy.shearStrain();
  sampleShear(measure(sy));
}

void ShearRun::sampleShear(const Sample& smp) {
  System& sy = *sys;
  series.push_back(smp);
  const double g = sy.shearStrain();
  if (g >= nextBand && phase == 'D') {
    render::SnapshotView sv = render::analyseSnapshot(takeSnapshot(sy), sy.contactLaw(), 20, false);
    bands.push_back(render::bandColumn(sv));
    nextBand = g + 0.02;
  }
}

bool ShearRun::publishDue(bool force) {
  auto now = std::chrono::steady_clock::now();
  if (!force && now - lastPublish < std::chrono::milliseconds(33)) return false;
  lastPublish = now;
  return true;
}

std::string ShearRun::status() const {
  const System& sy = *sys;
  std::string st;
  if (phase == 'O')
    st = fmt("Procedure O: compressing the gas, Φ = %.3f, step %llu", sy.packingFraction(),
             (unsigned long long)sy.stepCount()) +
         (assemble && assemble->steps() > 0
              ? fmt(", largest net force %.1e P a² (equilibrium below %.0e)", assemble->status().maxForce,
                    assemble->def().criteria.force)
              : std::string());
  else if (phase == 'D')
    st = fmt("Procedure D: shearing at I = %g, γ = %.3f of %.2f", s.run.control.inertia, sy.shearStrain(),
             s.run.control.targetStrain);
  else
    st = fmt("Procedure S: τ = %.3f P (largest equilibrated %.3f P), γ = %.3f; step %llu of this increment's "
             "budget %.2g (paper: 5e7)",
             tau, tauMax, sy.shearStrain(), (unsigned long long)statics->stepsInIncrement(), double(s.run.control.stepBudget)) +
         fmt("; %zu increments in equilibrium", increments.size());
  if (phase != 'O' && !oEquilibrated && !skipO) st += " (O's step budget ran out before equilibrium)";
  if (phase == 'S' && !finished)
    st += fmt("; O took %.0f s, S running %.0f s", oSeconds,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - sStart).count());
  if (finished && phase == 'S')
    st += fmt("  — done: mu_stat = %.3f (τ = %.3f did not equilibrate within the budget); O took %.0f s, S %.0f s",
              statics->summary().muStat, tau, oSeconds, sSeconds);
  else if (finished) st += "  — done (raise 'stop at strain' and reset to go further)";
  return st;
}

}  // namespace bp::gui
