#include "shear_sim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "beadpack/procedures.h"
#include "gui_util.h"
#include "lesson.h"

namespace bp::gui {

void applyShearPreset(ShearSettings& s, const app::Preset& p) {
  const RunDescription& r = p.run;
  if (p.sets("n")) {
    if (r.cell.n > kMaxBeads || r.cell.n < kMinBeads)
      throw SettingError("preset '" + p.name + "': n = " + std::to_string(r.cell.n) +
                         " is beyond the GUI's range 50..4000 (use the beadpack CLI for larger packings)");
    s.n = r.cell.n;
  }
  if (p.sets("kappa")) s.kappa = r.material.kappa;
  if (p.sets("zeta")) s.zeta = r.material.zeta;
  if (p.sets("seed")) s.seed = r.cell.seed;
  if (p.sets("phi0")) s.phi0 = r.cell.phi0;
  if (p.sets("inertia")) s.inertia = r.control.inertia;
  if (p.sets("target_strain")) s.strain = r.control.targetStrain;
  if (p.sets("tau_step")) s.dtau = r.control.tauStep;
  if (p.sets("max_steps_per_increment")) {
    if (r.control.stepBudget < kMinSBudget || r.control.stepBudget > kMaxSBudget)
      throw SettingError("preset '" + p.name + "': max_steps_per_increment = " + std::to_string(r.control.stepBudget) +
                         " is beyond the GUI's range 1000..50000000");
    s.sBudget = r.control.stepBudget;
  }
}

bool setShearSetting(ShearSettings& s, const std::string& k, const std::string& v) {
  if (k == "n") s.n = unsigned(parseInteger(k, v, kMinBeads, kMaxBeads));
  else if (k == "kappa") s.kappa = parseNumber(k, v, 100, 1e7);
  else if (k == "zeta") s.zeta = parseNumber(k, v, 0, 10);
  else if (k == "inertia") s.inertia = parseNumber(k, v, 1e-4, 1);
  else if (k == "seed") s.seed = (unsigned long long)parseInteger(k, v, 0, (1LL << 62));
  else if (k == "phi0") s.phi0 = parseNumber(k, v, 0.05, 0.5);
  else if (k == "procedure") s.procedureS = parseChoice(k, v, {"D", "S"}) == "S";
  else if (k == "strain") s.strain = parseNumber(k, v, 0.01, 100);
  else if (k == "dtau") s.dtau = parseNumber(k, v, 1e-4, 0.5);
  else if (k == "s_budget") s.sBudget = (unsigned long long)parseInteger(k, v, (long long)kMinSBudget, (long long)kMaxSBudget);
  else if (k == "speed") s.stepsPerTick = int(parseInteger(k, v, 1, 20000));
  else if (k == "threads") s.threads = int(parseInteger(k, v, 1, 64));
  else if (k == "skip_o") s.skipO = parseBool(k, v);
  else return false;
  return true;
}

std::vector<std::pair<std::string, std::string>> shearSettingList(const ShearSettings& s) {
  return {{"n", std::to_string(s.n)},
          {"kappa", settingNumber(s.kappa)},
          {"zeta", settingNumber(s.zeta)},
          {"inertia", settingNumber(s.inertia)},
          {"seed", std::to_string(s.seed)},
          {"phi0", settingNumber(s.phi0)},
          {"procedure", s.procedureS ? "S" : "D"},
          {"strain", settingNumber(s.strain)},
          {"dtau", settingNumber(s.dtau)},
          {"s_budget", std::to_string(s.sBudget)},
          {"speed", std::to_string(s.stepsPerTick)},
          {"threads", std::to_string(s.threads)},
          {"skip_o", settingBool(s.skipO)}};
}

RunDescription describe(const ShearSettings& s) {
  RunDescription d;
  d.cell.n = s.n;
  d.cell.seed = s.seed;
  d.cell.phi0 = s.phi0;
  d.material.kappa = s.kappa;
  d.material.zeta = s.zeta;
  d.threads = s.threads;
  d.control.procedure = s.procedureS ? "S" : "D";
  d.control.inertia = s.inertia;
  d.control.tauStep = s.dtau;
  d.control.stepBudget = s.procedureS ? s.sBudget : 0;
  return d;
}

void ShearRun::reset(const ShearSettings& settings) {
  *this = ShearRun{};
  s = settings;
  skipO = settings.skipO;
  const RunDescription d = describe(s);
  // The description's step budget is that of the lesson's D or S; O gets prepare's own.
  AssembleDef a = assembleDef(d);
  a.maxSteps = defaultStepBudget("O");
  sys = std::make_unique<System>(makeGasSystem(systemDef(d), a));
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
  sys = std::make_unique<System>(systemDef(describe(s)), *packed);
  s.inertia = inertia;
  s.procedureS = false;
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
  phase = s.procedureS ? 'S' : 'D';
  if (phase == 'D') {
    ShearDef sd;
    sd.inertia = s.inertia;
    sd.sigma22 = 1.0;
    sd.targetStrain = s.strain;
    shear = std::make_unique<ShearDriver>(sy, sd);
    sampleEvery = shear->sampleEvery();
  } else {
    sStart = std::chrono::steady_clock::now();
    oSeconds = std::chrono::duration<double>(sStart - oStart).count();
    StaticDef d;
    d.tauStep = s.dtau;
    d.maxStepsPerIncrement = s.sBudget;
    statics = std::make_unique<StaticDriver>(sy, d);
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
    st = fmt("Procedure D: shearing at I = %g, γ = %.3f of %.2f", s.inertia, sy.shearStrain(), s.strain);
  else
    st = fmt("Procedure S: τ = %.3f P (largest equilibrated %.3f P), γ = %.3f; step %llu of this increment's "
             "budget %.2g (paper: 5e7)",
             tau, tauMax, sy.shearStrain(), (unsigned long long)statics->stepsInIncrement(), double(s.sBudget)) +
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
