#include "analysis.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "cli.h"
#include "run_common.h"

namespace bp::app {

analysis::RunInput analysisInput(const io::RunData& run, const std::string& file) {
  analysis::RunInput in;
  in.label = file;
  in.procedure = run.params.control.procedure;
  in.n = run.params.cell.n;
  in.material = materialDef(run.params.material);
  in.pressure = run.params.control.pressure;
  in.inertia = run.params.control.inertia;
  in.strainStep = run.params.control.strainStep;
  in.series = run.series;
  in.snapshots = run.snapshots;
  in.increments = run.increments;
  in.incrementTau = run.incrementTau;
  if (run.staticProgress) {
    in.staticDef = &run.staticProgress->def;
    in.staticState = &run.staticProgress->state;
  }
  const auto column = [&](const char* name) {
    auto it = run.columns.find(name);
    return it != run.columns.end() ? std::span<const double>(it->second) : std::span<const double>();
  };
  in.iterations = column("iterations");
  in.converged = column("converged");
  in.energy = column("energy");
  in.movedBeads = column("moved_beads");
  return in;
}

analysis::RunAnalysis analyzeRun(const io::RunData& run, const std::string& file, const AnalysisOptions& o) {
  try {
    return analysis::analyzeRun(analysisInput(run, file), o);
  } catch (const analysis::AnalysisError& e) {
    throw cli::InputError(e.what());
  }
}

namespace {

nlohmann::json sizeStatsJson(const std::optional<analysis::SizeStats>& s) {
  if (!s) return nlohmann::json();
  return {{"mean", s->mean}, {"median", s->median}, {"max", s->max}, {"total", s->total}};
}

nlohmann::json anisotropyJson(const analysis::FabricAnisotropy& f) {
  return {{"F12", f.f12}, {"F11_F22", f.f11MinusF22}, {"F33", f.f33MinusThird}};
}

nlohmann::json microstructureJson(const analysis::Microstructure& m) {
  nlohmann::json j;
  const analysis::ForceDistribution& fd = m.forces;
  j["force_distribution"] = {{"bin_centres", fd.binCentres}, {"density", fd.density},
                             {"fraction_above_range", fd.fractionAboveRange},
                             {"moments", {{"f2", fd.f2}, {"f3", fd.f3}}}, {"contacts", fd.contacts}};
  j["fabric_strong"] = anisotropyJson(m.strong);
  j["fabric_weak"] = anisotropyJson(m.weak);
  j["gap_network"] = {{"h", m.gaps.h}, {"z", m.gaps.z}, {"F12", m.gaps.f12}};
  const analysis::BondOrderSummary& b = m.bondOrder;
  j["bond_order"] = {{"Q4_mean", b.q4Mean}, {"Q6_mean", b.q6Mean}, {"fcc_fraction", b.fccFraction},
                     {"hcp_fraction", b.hcpFraction}, {"crystallised", b.crystallised}};
  j["snapshots_used"] = m.snapshotsUsed;
  return j;
}

void quasistaticJson(const analysis::QuasistaticAnalysis& q, nlohmann::json& j) {
  nlohmann::json qs;
  const auto iterations = [&](const analysis::IterationStats& s, const std::string& suffix) {
    qs["iterations_elastic_mean" + suffix] = s.elasticMean;
    qs["iterations_plastic_mean" + suffix] = s.plasticMean;
    qs["elastic_steps" + suffix] = s.elasticSteps;
    qs["plastic_steps" + suffix] = s.plasticSteps;
    qs["not_converged" + suffix] = s.notConverged;
  };
  iterations(q.window, "");
  iterations(q.wholeRun, "_whole_run");
  qs["strain_step"] = q.strainStep;
  const analysis::StressDropSummary& d = q.drops;
  nlohmann::json sd;
  sd["threshold_dmu"] = d.thresholdDmu;
  sd["count"] = d.count;
  sd["count_whole_run"] = d.countWholeRun;
  sd["per_unit_strain"] = d.perUnitStrain;
  sd["dmu"] = sizeStatsJson(d.dmu);
  sd["energy_released_per_bead"] = sizeStatsJson(d.energyReleasedPerBead);
  sd["moved_beads"] = sizeStatsJson(d.movedBeads);
  sd["dmu_histogram"] = {{"edges", d.histogramEdges}, {"counts", d.histogramCounts}};
  j["stress_drops"] = sd;
  j["quasistatic"] = qs;
}

void staticJson(const analysis::StaticAnalysis& s, nlohmann::json& j) {
  nlohmann::json inc = nlohmann::json::array();
  for (const analysis::StaticIncrementState& i : s.increments) {
    nlohmann::json r = {{"tau", i.tau},   {"phi", i.phi},  {"z", i.z},     {"z_backbone", i.zBackbone}, {"strain", i.strain},
                        {"p_0", i.p[0]}, {"p_1", i.p[1]}, {"p_2", i.p[2]}, {"p_3", i.p[3]}};
    if (i.log) {
      r["steps"] = i.log->steps;
      r["increment_strain"] = i.log->strain;
      r["flowed"] = i.log->flowed;
      r["hcp_fraction"] = i.log->hcpFraction;
      r["fcc_fraction"] = i.log->fccFraction;
      r["crystallised"] = i.log->crystallised;
    }
    inc.push_back(r);
  }
  j["increments"] = inc;
  j["p123_zero_at_every_increment"] = s.p123ZeroAtEveryIncrement;
  j["phi_increment_range"] = {s.phiMin, s.phiMax};
  if (!s.driver) return;
  const analysis::StaticDriverResult& d = *s.driver;
  j["mu_stat"] = d.muStat;
  j["stopped_at_crystal"] = d.stoppedAtCrystal;
  j["mu_first_flow"] = d.muFirstFlow;
  j["crystallised"] = d.crystallised;
  j["mu_stat_crystal"] = d.muStatCrystal ? nlohmann::json(*d.muStatCrystal) : nlohmann::json();
  j["rejammed_increments"] = d.rejammedIncrements;
  j["phi_random_increment_range"] = {d.phiRandomMin, d.phiRandomMax};
  j["run_finished"] = d.runFinished;
}

const char* ruleName(analysis::SteadyRule r) {
  switch (r) {
    case analysis::SteadyRule::FromStrain: return "from_strain";
    case analysis::SteadyRule::QWindow: return "q_window";
    case analysis::SteadyRule::Detected: break;
  }
  return "detected";
}

void steadyJson(const analysis::SteadyState& s, nlohmann::json& j) {
  const auto put = [&](const char* key, const analysis::Estimate& e) {
    j[key] = e.mean;
    j[std::string(key) + "_err"] = e.error;
  };
  put("mu", s.mu);
  put("phi", s.phi);
  put("z", s.z);
  put("fluct_energy", s.fluctEnergy);
  put("sigma11", s.sigma11);
  put("sigma33", s.sigma33);
  j["dmu_over_mu"] = s.dmuOverMu;
  j["mu_top_percentile"] = s.muTopPercentile;
  j["dphi_over_phi"] = s.dphiOverPhi;
  j["p_n"] = s.pn;
  const analysis::FabricEstimate& f = s.fabric;
  j["fabric"] = {{"F12", f.f12.mean},
                 {"F12_err", f.f12.error},
                 {"F11_F22", f.f11MinusF22.mean},
                 {"F11_F22_err", f.f11MinusF22.error},
                 {"F33", f.f33MinusThird.mean},
                 {"F33_err", f.f33MinusThird.error}};
  if (s.localization) {
    j["localization"] = s.localization->index.mean;
    j["localization_err"] = s.localization->index.error;
    j["localization_from"] = s.localization->fromSnapshots ? "snapshots" : "series";
    j["localization_samples"] = s.localization->samples;
  }
  const analysis::SteadyWindow& w = s.window;
  j["steady_from_strain"] = w.fromStrain;
  j["steady_detected"] = w.detected;
  j["steady_rule"] = ruleName(w.rule);  // --from-strain, procedure Q's fixed window, or detected
  j["samples_used"] = w.samples;
  j["strain_range"] = {w.strainFirst, w.strainLast};
  j["inertia"] = s.inertia;
}

}  // namespace

nlohmann::json toJson(const analysis::RunAnalysis& a, const std::string& file) {
  nlohmann::json j;
  j["file"] = file;
  j["procedure"] = a.procedure;
  j["n"] = a.n;
  if (a.statics) staticJson(*a.statics, j);
  if (a.steady) steadyJson(*a.steady, j);
  if (a.state) j.update(stateSummary(*a.state));
  if (a.microstructure) j["microstructure"] = microstructureJson(*a.microstructure);
  if (a.quasistatic) quasistaticJson(*a.quasistatic, j);
  return j;
}

// ---- The inverse of toJson (analysisFromJson) ----
namespace {

// A number as toJson wrote it: a NaN (or infinity) is stored as JSON null.
double value(const nlohmann::json& v) { return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>(); }
double num(const nlohmann::json& j, const char* key) { return value(j.at(key)); }
std::vector<double> numbers(const nlohmann::json& a) {
  if (!a.is_array()) throw std::invalid_argument("a list of numbers expected");
  std::vector<double> out;
  for (const nlohmann::json& v : a) out.push_back(value(v));
  return out;
}
// The two numbers of a [first, last] pair.
std::pair<double, double> range(const nlohmann::json& j, const char* key) {
  const nlohmann::json& r = j.at(key);
  if (r.size() != 2) throw std::invalid_argument(std::string(key) + " is not a pair");
  return {value(r[0]), value(r[1])};
}

std::optional<analysis::SizeStats> sizeStatsFrom(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return analysis::SizeStats{num(j, "mean"), num(j, "median"), num(j, "max"), num(j, "total")};
}

analysis::FabricAnisotropy anisotropyFrom(const nlohmann::json& j) { return {num(j, "F12"), num(j, "F11_F22"), num(j, "F33")}; }

analysis::Microstructure microstructureFrom(const nlohmann::json& j) {
  analysis::Microstructure m;
  const nlohmann::json& fd = j.at("force_distribution");
  m.forces.binCentres = numbers(fd.at("bin_centres"));
  m.forces.density = numbers(fd.at("density"));
  m.forces.fractionAboveRange = num(fd, "fraction_above_range");
  m.forces.f2 = num(fd.at("moments"), "f2");
  m.forces.f3 = num(fd.at("moments"), "f3");
  m.forces.contacts = fd.at("contacts").get<size_t>();
  m.strong = anisotropyFrom(j.at("fabric_strong"));
  m.weak = anisotropyFrom(j.at("fabric_weak"));
  const nlohmann::json& g = j.at("gap_network");
  m.gaps = {numbers(g.at("h")), numbers(g.at("z")), numbers(g.at("F12"))};
  const nlohmann::json& b = j.at("bond_order");
  m.bondOrder = {num(b, "Q4_mean"), num(b, "Q6_mean"), num(b, "fcc_fraction"), num(b, "hcp_fraction"),
                 b.at("crystallised").get<bool>()};
  m.snapshotsUsed = j.at("snapshots_used").get<size_t>();
  return m;
}

analysis::QuasistaticAnalysis quasistaticFrom(const nlohmann::json& j) {
  analysis::QuasistaticAnalysis q;
  const nlohmann::json& qs = j.at("quasistatic");
  const auto iterations = [&](analysis::IterationStats& s, const std::string& suffix) {
    s.elasticMean = num(qs, ("iterations_elastic_mean" + suffix).c_str());
    s.plasticMean = num(qs, ("iterations_plastic_mean" + suffix).c_str());
    s.elasticSteps = qs.at("elastic_steps" + suffix).get<size_t>();
    s.plasticSteps = qs.at("plastic_steps" + suffix).get<size_t>();
    s.notConverged = qs.at("not_converged" + suffix).get<size_t>();
  };
  iterations(q.window, "");
  iterations(q.wholeRun, "_whole_run");
  q.strainStep = num(qs, "strain_step");
  const nlohmann::json& sd = j.at("stress_drops");
  analysis::StressDropSummary& d = q.drops;
  d.thresholdDmu = num(sd, "threshold_dmu");
  d.count = sd.at("count").get<size_t>();
  d.countWholeRun = sd.at("count_whole_run").get<size_t>();
  d.perUnitStrain = num(sd, "per_unit_strain");
  d.dmu = sizeStatsFrom(sd.at("dmu"));
  d.energyReleasedPerBead = sizeStatsFrom(sd.at("energy_released_per_bead"));
  d.movedBeads = sizeStatsFrom(sd.at("moved_beads"));
  d.histogramEdges = numbers(sd.at("dmu_histogram").at("edges"));
  d.histogramCounts = sd.at("dmu_histogram").at("counts").get<std::vector<int>>();
  return q;
}

analysis::StaticAnalysis staticFrom(const nlohmann::json& j) {
  analysis::StaticAnalysis s;
  for (const nlohmann::json& r : j.at("increments")) {
    analysis::StaticIncrementState i;
    i.tau = num(r, "tau");
    i.phi = num(r, "phi");
    i.z = num(r, "z");
    i.zBackbone = num(r, "z_backbone");
    i.strain = num(r, "strain");
    for (int k = 0; k < 4; ++k) i.p[k] = num(r, ("p_" + std::to_string(k)).c_str());
    if (r.contains("steps"))
      i.log = analysis::StaticIncrementState::Log{r.at("steps").get<uint64_t>(), num(r, "increment_strain"),
                                                  r.at("flowed").get<bool>(), num(r, "hcp_fraction"),
                                                  num(r, "fcc_fraction"), r.at("crystallised").get<bool>()};
    s.increments.push_back(i);
  }
  s.p123ZeroAtEveryIncrement = j.at("p123_zero_at_every_increment").get<bool>();
  std::tie(s.phiMin, s.phiMax) = range(j, "phi_increment_range");
  if (!j.contains("mu_stat")) return s;
  analysis::StaticDriverResult d;
  d.muStat = num(j, "mu_stat");
  d.stoppedAtCrystal = j.at("stopped_at_crystal").get<bool>();
  d.muFirstFlow = num(j, "mu_first_flow");
  d.crystallised = j.at("crystallised").get<bool>();
  if (!j.at("mu_stat_crystal").is_null()) d.muStatCrystal = value(j.at("mu_stat_crystal"));
  d.rejammedIncrements = j.at("rejammed_increments").get<size_t>();
  std::tie(d.phiRandomMin, d.phiRandomMax) = range(j, "phi_random_increment_range");
  d.runFinished = j.at("run_finished").get<bool>();
  s.driver = d;
  return s;
}

analysis::SteadyRule ruleFrom(const std::string& name) {
  if (name == "from_strain") return analysis::SteadyRule::FromStrain;
  if (name == "q_window") return analysis::SteadyRule::QWindow;
  if (name == "detected") return analysis::SteadyRule::Detected;
  throw std::invalid_argument("unknown steady_rule '" + name + "'");
}

analysis::SteadyState steadyFrom(const nlohmann::json& j) {
  analysis::SteadyState s;
  const auto get = [&](const char* key) { return analysis::Estimate{num(j, key), num(j, (std::string(key) + "_err").c_str())}; };
  s.mu = get("mu");
  s.phi = get("phi");
  s.z = get("z");
  s.fluctEnergy = get("fluct_energy");
  s.sigma11 = get("sigma11");
  s.sigma33 = get("sigma33");
  s.dmuOverMu = num(j, "dmu_over_mu");
  s.muTopPercentile = num(j, "mu_top_percentile");
  s.dphiOverPhi = num(j, "dphi_over_phi");
  const nlohmann::json& pn = j.at("p_n");
  if (pn.size() != s.pn.size()) throw std::invalid_argument("p_n has " + std::to_string(pn.size()) + " entries");
  for (size_t k = 0; k < s.pn.size(); ++k) s.pn[k] = value(pn[k]);
  const nlohmann::json& f = j.at("fabric");
  s.fabric = {{num(f, "F12"), num(f, "F12_err")}, {num(f, "F11_F22"), num(f, "F11_F22_err")}, {num(f, "F33"), num(f, "F33_err")}};
  if (j.contains("localization"))
    s.localization = analysis::LocalizationEstimate{{num(j, "localization"), num(j, "localization_err")},
                                                    j.at("localization_from").get<std::string>() == "snapshots",
                                                    j.at("localization_samples").get<size_t>()};
  analysis::SteadyWindow& w = s.window;
  w.fromStrain = num(j, "steady_from_strain");
  w.detected = j.at("steady_detected").get<bool>();
  w.rule = ruleFrom(j.at("steady_rule").get<std::string>());
  w.samples = j.at("samples_used").get<size_t>();
  std::tie(w.strainFirst, w.strainLast) = range(j, "strain_range");
  s.inertia = num(j, "inertia");
  return s;
}

}  // namespace

analysis::RunAnalysis analysisFromJson(const nlohmann::json& j, const std::string& what) {
  try {
    analysis::RunAnalysis a;
    a.procedure = j.at("procedure").get<std::string>();
    a.n = j.at("n").get<uint32_t>();
    if (j.contains("increments")) a.statics = staticFrom(j);
    if (j.contains("steady_rule")) a.steady = steadyFrom(j);
    if (j.contains("microstructure")) a.microstructure = microstructureFrom(j.at("microstructure"));
    if (j.contains("quasistatic")) a.quasistatic = quasistaticFrom(j);
    return a;
  } catch (const std::exception& e) {  // nlohmann::json::exception and the checks above
    throw cli::InputError(what + " is not a run analysis (beadpack analyze --json): " + e.what());
  }
}

}  // namespace bp::app
