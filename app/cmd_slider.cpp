// beadpack slider: the bumpy slider toy model (paper §III E 3, Fig. 12) —
// a frictionless slider on a bumpy surface has friction (μ_S, μ_D) but no dilatancy.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "beadpack/toymodel/experiments.h"
#include "analysis.h"
#include "cli.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct SliderOptions {
  std::string profile;
  cli::SliderParameters toy;
  std::string mode = "both";
  int periods = 10;
  bool json = false;
  std::string sweep;
  const CLI::Option* heightFlag = nullptr;      ///< --height (given: refused where H is derived)
  const CLI::Option* wavelengthFlag = nullptr;  ///< --wavelength
  // The equivalent slider of a packing (paper Fig. 12b): from a D run (μ*) and an S run (μ_stat),
  // or given directly.
  std::string fromRun, staticFile;
  double muStatic = 0, muDynamic = 0;
};

/// The flags of `beadpack slider`, bound to the fields above.
void declareFlags(CLI::App* sub, SliderOptions& o) {
  sub->description("Bumpy slider toy model (Fig. 12): static μ_S, dynamic μ_D, friction without dilatancy");
  sub->add_option("--profile", o.profile,
                  "sine | sawtooth | fourier:a1,b1,a2,b2,... (lengths) | table:FILE.csv (x,h over one period)")
      ;
  sub->add_option("--from-run", o.fromRun, "equivalent slider: μ_D = μ* of this procedure-D run");
  sub->add_option("--static", o.staticFile, "equivalent slider: μ_S = μ_stat of this procedure-S run");
  sub->add_option("--mu-static", o.muStatic, "equivalent slider: μ_S given directly")->check(cli::physical(cli::Quantity::Friction));
  sub->add_option("--mu-dynamic", o.muDynamic, "equivalent slider: μ_D given directly")->check(cli::physical(cli::Quantity::Friction));
  const cli::SliderFlags given = cli::addSlider(sub, o.toy);
  o.heightFlag = given.height;
  o.wavelengthFlag = given.wavelength;
  sub->add_option("--mode", o.mode, "force (μ_S), piston (μ_D) or both")
      ->check(CLI::IsMember({"force", "piston", "both"}))->capture_default_str();
  sub->add_option("--periods", o.periods, "periods averaged over (after 2 transient ones), >= 1")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  sub->add_option("--sweep-velocity", o.sweep,
                  "v1,v2,...: μ_D and δe_c/(MV²) against I_toy (the slider's Fig. 3 / Fig. 6)")
      ->check(cli::nonEmpty());
  cli::addJson(sub, o.json);
}

// μ* of a procedure-D run: the steady part's mean of -σ12/σ22, `beadpack analyze`'s.
double dynamicFrictionOf(const std::string& path, double& err) {
  io::RunData run = readRunOrFail(path);
  if (run.params.control.procedure != "D" && run.params.control.procedure != "imported")
    throw cli::InputError("'" + path + "' is not a shear run (procedure D)");
  AnalysisOptions ao;
  ao.microstructure = false;
  const analysis::RunAnalysis a = analyzeRun(run, path, ao);
  if (!a.steady || !a.steady->window.detected)
    throw cli::InputError("'" + path + "' has no steady part (shear it longer: beadpack shear --resume)");
  err = a.steady->mu.error;
  return a.steady->mu.mean;
}

// μ_stat of a procedure-S run that completed (reached τ_max).
// JSON number, or null for a value that was not measured or is infinite.
nlohmann::json num(double v, bool measured = true) {
  return measured && std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::vector<double> parseVelocities(const std::string& list) {
  std::vector<double> v;
  std::stringstream ss(list);
  std::string f;
  while (std::getline(ss, f, ',')) {
    char* end = nullptr;
    errno = 0;
    double x = std::strtod(f.c_str(), &end);
    if (f.empty() || end == f.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(x) || x <= 0)
      throw cli::InputError("--sweep-velocity: '" + f + "' is not a finite velocity > 0");
    const cli::QuantityRange r = cli::rangeOf(cli::Quantity::SliderVelocity);
    if (x < r.lo || x > r.hi)
      throw cli::InputError("--sweep-velocity: '" + f + "' is outside the meaningful range of a velocity, [" +
                            CLI::detail::to_string(r.lo) + ", " + CLI::detail::to_string(r.hi) + "]");
    v.push_back(x);
  }
  if (v.empty() || list.back() == ',')
    throw cli::InputError("--sweep-velocity: expected a list v1,v2,... of velocities > 0");
  return v;
}

// The equivalent slider of a packing (Fig. 12b) from μ_D (a D run's μ*, or given) and μ_S
// (an S run's μ_stat, or given): sets o.profile to "equivalent:μ_S,μ_D" and returns the
// JSON block that describes it.
nlohmann::json equivalentSlider(SliderOptions& o) {
  if (!o.profile.empty()) throw cli::InputError("--profile cannot be combined with --from-run / --mu-static / --mu-dynamic");
  if (o.heightFlag->count()) throw cli::InputError("--height is not allowed for the equivalent slider: H = μ_D λ");
  double muD = o.muDynamic, muS = o.muStatic, muDErr = 0;
  if (!o.fromRun.empty()) {
    if (o.muDynamic > 0) throw cli::InputError("give --from-run or --mu-dynamic, not both");
    muD = dynamicFrictionOf(o.fromRun, muDErr);
  }
  if (!o.staticFile.empty()) {
    if (o.muStatic > 0) throw cli::InputError("give --static or --mu-static, not both");
    muS = staticFrictionOf(o.staticFile);
  }
  if (!(muD > 0)) throw cli::InputError("the equivalent slider needs μ_D (--from-run RUN.h5 or --mu-dynamic)");
  if (!(muS > 0)) throw cli::InputError("the equivalent slider needs μ_S (--static STATIC.h5 or --mu-static)");
  if (muD > muS)
    throw cli::InputError("μ_D = " + std::to_string(muD) + " exceeds μ_S = " + std::to_string(muS) +
                          ": no equivalent slider (a packing has μ_stat ≥ μ*)");
  char spec[96];
  std::snprintf(spec, sizeof spec, "equivalent:%.17g,%.17g", muS, muD);
  o.profile = spec;
  return {{"mu_static_packing", muS}, {"mu_dynamic_packing", muD}, {"mu_dynamic_packing_err", muDErr},
          {"slope", muS}, {"rising_fraction", muD / muS}, {"drop_height", muD * o.toy.wavelength},
          {"wavelength", o.toy.wavelength},
          {"note", "as N grows mu_stat -> mu* (paper Table VII, Eq. 20): f -> 1 and the profile tends to the sawtooth"}};
}

// The profile of --profile with --height / --wavelength (each refused where the profile
// fixes it).
std::shared_ptr<const toy::Profile> sliderProfile(const SliderOptions& o) {
  try {
    toy::ProfileDef pd = toy::parseProfileSpec(o.profile);
    if ((pd.kind == "fourier" || pd.kind == "table") && o.heightFlag->count())
      throw cli::InputError("--height is not allowed with a " + pd.kind +
                            " profile: H follows from the " +
                            (pd.kind == "fourier" ? "coefficients" : "table"));
    if (pd.kind == "table" && o.wavelengthFlag->count())
      throw cli::InputError("--wavelength is not allowed with a table profile: λ is its x range");
    pd.height = o.toy.height;
    pd.wavelength = o.toy.wavelength;
    return toy::makeProfile(pd);
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
}

// A slider experiment being run: the profile, its settings and the expected values.
struct SliderRun {
  const SliderOptions& o;
  std::shared_ptr<const toy::Profile> profile;
  toy::SliderDef def;
  bool doForce = true, doPiston = true;
  double muSExp = 0, muDExp = 0;
  toy::StaticFrictionResult st;
  SliderRun(const SliderOptions& opts, std::shared_ptr<const toy::Profile> p) : o(opts), profile(std::move(p)) {}

  toy::DynamicResult piston(double V, const std::string& label) const {
    toy::SliderDef d = def;
    d.pistonVelocity = V;
    cli::Progress bar(label, 1.0);
    toy::DynamicResult r = toy::measureDynamicFriction(profile, d, {2, o.periods}, [&](double f) { bar.update(f); });
    bar.finish();
    return r;
  }
};

// --sweep-velocity: μ_D, δe_c/(MV²) and the take-offs against I_toy, as JSON or a table.
int runVelocitySweep(const SliderRun& R, const std::vector<double>& sweep, nlohmann::json& j) {
  const SliderOptions& o = R.o;
  std::vector<toy::DynamicResult> rs;
  for (size_t i = 0; i < sweep.size(); ++i)
    rs.push_back(R.piston(sweep[i], "slider sweep " + std::to_string(i + 1) + "/" + std::to_string(sweep.size())));
  if (o.json) {
    nlohmann::json arr = nlohmann::json::array();
    for (size_t i = 0; i < rs.size(); ++i)
      arr.push_back({{"velocity", sweep[i]},
                     {"inertia", rs[i].inertia},
                     {"mu_dynamic", rs[i].muDynamic},
                     {"fluct_energy", rs[i].fluctEnergy},
                     {"mean_vertical_velocity", rs[i].meanVerticalVelocity},
                     {"takeoffs", rs[i].takeoffs}});
    j["sweep"] = arr;
    // One value per velocity: the single-run keys are in "sweep".
    for (const char* k : {"mu_dynamic", "mean_vertical_velocity", "fluct_energy", "inertia"})
      j[k] = nullptr;
    j["takeoffs"] = nullptr;
    cli::printJson(j);
    return 0;
  }
  std::printf("Bumpy slider, %s; damping c = %g, μ0 = %g, %d periods per velocity\n",
              R.profile->describe().c_str(), o.toy.damping, o.toy.friction, o.periods);
  if (R.doForce) std::printf("μ_S = %.6f  (expected %.6f)\n", R.st.muStatic, R.muSExp);
  std::printf("μ_D → %.6f in the slow, damped limit (total rise / λ)\n", R.muDExp);
  std::printf("%12s %12s %12s %14s %10s\n", "V", "I_toy", "μ_D", "δe_c/(MV²)", "take-offs");
  for (size_t i = 0; i < rs.size(); ++i)
    std::printf("%12.4g %12.4g %12.6f %14.6g %10ld\n", sweep[i], rs[i].inertia, rs[i].muDynamic,
                rs[i].fluctEnergy, rs[i].takeoffs);
  return 0;
}

// The text report of one force ramp and/or piston run (and of the equivalent slider).
void printSliderRun(const SliderRun& R, const toy::DynamicResult& dy, const nlohmann::json& equivalent) {
  const SliderOptions& o = R.o;
  const toy::Profile& profile = *R.profile;
  std::printf("Bumpy slider (M = W = 1), %s; damping c = %g, μ0 = %g\n",
              profile.describe().c_str(), o.toy.damping, o.toy.friction);
  const char* sExpr = o.toy.friction > 0 ? "tan(φ0 + ψ_max)" : "max h′";
  if (R.doForce)
    std::printf("  static  (force ramp):  μ_S = %.6f   expected %s = %.6f\n", R.st.muStatic, sExpr, R.muSExp);
  if (R.doPiston) {
    std::printf("  dynamic (piston V = %g, I_toy = %.3g, %d periods):  μ_D = %.6f   expected "
                "rise/λ = %.6f%s\n",
                o.toy.velocity, dy.inertia, o.periods, dy.muDynamic, R.muDExp,
                profile.stats().humps == 1 ? " (= H/λ)" : "");
    std::printf("  mean vertical velocity  %.3g  (%.2g V; while pushed uphill %.3g: friction, no dilatancy)\n",
                dy.meanVerticalVelocity, dy.meanVerticalVelocity / o.toy.velocity, dy.meanRiseVelocity);
    std::printf("  δe_c/(M V²)             %.6g\n", dy.fluctEnergy);
    std::printf("  I_toy = (V/λ)√(MH/W)    %.6g\n", dy.inertia);
    std::printf("  take-offs               %ld\n", dy.takeoffs);
    std::printf("  energy balance error    %.2g\n", dy.energyBalanceError);
  } else {
    std::printf("  take-offs during the ramp  %ld\n", R.st.takeoffs);
  }
  if (equivalent.is_null()) return;
  const double muS = equivalent["mu_static_packing"], muD = equivalent["mu_dynamic_packing"];
  std::printf("Equivalent slider of the packing (Fig. 12b): slope s = μ_S = %.4f over a fraction f = μ_D/μ_S = %.3f\n"
              "  of the wavelength, then a drop H = μ_D λ = %.4f. Measured back: μ_S %.4f (%+.1f %%), μ_D %.4f (%+.1f %%).\n",
              muS, muD / muS, muD * o.toy.wavelength, R.st.muStatic, 100 * (R.st.muStatic / muS - 1), dy.muDynamic,
              100 * (dy.muDynamic / muD - 1));
  std::printf("  As N grows, μ_stat → μ* (paper Table VII): f → 1 and the profile tends to the sawtooth.\n");
}

int runSlider(const SliderOptions& opt) {
  using namespace bp::toy;
  SliderOptions o = opt;
  nlohmann::json equivalent;
  const bool fromPacking = !o.fromRun.empty() || o.muStatic > 0 || o.muDynamic > 0;
  if (fromPacking) equivalent = equivalentSlider(o);
  else if (o.profile.empty()) throw cli::InputError("give --profile, or --from-run/--mu-dynamic with --static/--mu-static");
  SliderRun R(o, sliderProfile(o));
  R.doForce = o.mode != "piston";
  R.doPiston = o.mode != "force";
  R.def.damping = o.toy.damping;
  R.def.friction = o.toy.friction;
  R.def.pistonVelocity = o.toy.velocity;
  try {
    Slider probe(R.profile, R.def);  // validates μ0 against the steepest slope
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
  const std::vector<double> sweep = o.sweep.empty() ? std::vector<double>{} : parseVelocities(o.sweep);
  const double H = R.profile->peakToTrough(), L = R.profile->wavelength();
  // Refuse piston runs whose length in internal steps is absurd (λ/V over the time scale
  // √(MH/W), stiffened by the damping) before starting: --wavelength 1e4 --velocity 1e-4 ...
  if (R.doPiston) {
    const double t0 = std::sqrt(H);
    for (double V : sweep.empty() ? std::vector<double>{o.toy.velocity} : sweep)
      cli::requireStepEstimate(10.0 * (o.periods + 2) * L / (V * t0) * std::max(1.0, o.toy.damping) + 50.0 * (o.periods + 2),
                               "the piston run at V = " + CLI::detail::to_string(V), 1e9);
  }
  if (R.doForce) R.st = measureStaticFriction(R.profile, R.def);
  R.muSExp = expectedStaticFriction(*R.profile, o.toy.friction);
  R.muDExp = expectedDynamicFriction(*R.profile);

  nlohmann::json j;
  j["profile"] = R.profile->describe();
  j["height"] = H;
  j["wavelength"] = L;
  j["damping"] = o.toy.damping;
  j["friction"] = o.toy.friction;
  j["mu_static"] = num(R.st.muStatic, R.doForce);
  j["mu_static_expected"] = num(R.muSExp);
  j["mu_dynamic_expected"] = num(R.muDExp);
  if (!sweep.empty()) return runVelocitySweep(R, sweep, j);

  DynamicResult dy;
  if (R.doPiston) dy = R.piston(o.toy.velocity, "slider piston");
  j["mu_dynamic"] = num(dy.muDynamic, R.doPiston);
  j["mean_vertical_velocity"] = num(dy.meanVerticalVelocity, R.doPiston);
  j["fluct_energy"] = num(dy.fluctEnergy, R.doPiston);
  j["inertia"] = num(inertiaNumber(*R.profile, R.def));
  j["takeoffs"] = R.doPiston ? dy.takeoffs : R.st.takeoffs;
  j["velocity"] = o.toy.velocity;
  j["periods"] = o.periods;
  j["energy_balance_error"] = num(dy.energyBalanceError, R.doPiston);
  if (fromPacking) {
    equivalent["round_trip_static"] = num(R.doForce ? R.st.muStatic / equivalent["mu_static_packing"].get<double>() : NAN, R.doForce);
    equivalent["round_trip_dynamic"] = num(R.doPiston ? dy.muDynamic / equivalent["mu_dynamic_packing"].get<double>() : NAN, R.doPiston);
    j["equivalent"] = equivalent;
  }
  if (o.json) {
    cli::printJson(j);
    return 0;
  }
  printSliderRun(R, dy, equivalent);
  return 0;
}
}  // namespace

void addSlider(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<SliderOptions>(app, body, "slider", declareFlags, runSlider);
}

}  // namespace bp::app
