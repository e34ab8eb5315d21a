#include "analysis.h"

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

}  // namespace bp::app
