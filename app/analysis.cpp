#include "analysis.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "beadpack/analysis/localization.h"
#include "beadpack/measure.h"
#include "beadpack/quasistatic.h"
#include "beadpack/statistics.h"
#include "quasistatic.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct Averaged {
  double mean = 0, error = 0;
};
Averaged averaged(const std::vector<double>& x) {
  auto b = stats::blocking(x);
  return {b.mean, b.error};
}

// Force distribution, gap network, bond order and sub-network fabrics, averaged over the
// given snapshots.
nlohmann::json microstructure(const std::vector<const Snapshot*>& snaps, const ContactLaw& law, int bins,
                              double fmax) {
  nlohmann::json j;
  std::vector<double> forces;
  SymTensor strong, weak;
  std::vector<double> gaps;
  for (int k = 0; k <= 30; ++k) gaps.push_back(0.01 * k);
  std::vector<double> zh(gaps.size(), 0.0), f12h(gaps.size(), 0.0);
  double fcc = 0, hcp = 0, q4 = 0, q6 = 0;
  bool crystal = false;
  for (const Snapshot* s : snaps) {
    auto contacts = snapshotContacts(*s, law);
    auto f = normalisedForces(contacts);
    forces.insert(forces.end(), f.begin(), f.end());
    strong += fabricTensor(contacts, 1.0, 1e300);
    weak += fabricTensor(contacts, 0.0, 1.0);
    GapNetwork g = gapNetwork(*s, gaps);
    for (size_t k = 0; k < gaps.size(); ++k) { zh[k] += g.z[k]; f12h[k] += g.F12[k]; }
    BondOrder b = bondOrder(*s);
    fcc += b.fccFraction;
    hcp += b.hcpFraction;
    q4 += stats::mean(b.q4);
    q6 += stats::mean(b.q6);
    crystal = crystal || b.crystallised;
  }
  const double ns = double(snaps.size());
  strong = strong * (1.0 / ns);
  weak = weak * (1.0 / ns);
  std::vector<double> hist(bins, 0.0), centres(bins);
  const double w = fmax / bins;
  size_t above = 0;
  for (double f : forces) {
    // In double first: f / w can exceed INT_MAX (--force-max 1e-8) or be negative (a
    // tensile end-of-contact force), neither a valid index.
    const double q = f / w;
    if (q >= 0 && q < double(bins)) hist[size_t(q)] += 1.0; else ++above;
  }
  for (int k = 0; k < bins; ++k) {
    centres[k] = (k + 0.5) * w;
    hist[k] = forces.empty() ? 0.0 : hist[k] / (forces.size() * w);  // probability density
  }
  double m2 = 0, m3 = 0;
  for (double f : forces) { m2 += f * f; m3 += f * f * f; }
  if (!forces.empty()) { m2 /= forces.size(); m3 /= forces.size(); }
  j["force_distribution"] = {{"bin_centres", centres}, {"density", hist}, {"fraction_above_range", forces.empty() ? 0.0 : double(above) / forces.size()},
                             {"moments", {{"f2", m2}, {"f3", m3}}}, {"contacts", forces.size()}};
  j["fabric_strong"] = {{"F12", strong.xy}, {"F11_F22", strong.xx - strong.yy}, {"F33", strong.zz - 1.0 / 3.0}};
  j["fabric_weak"] = {{"F12", weak.xy}, {"F11_F22", weak.xx - weak.yy}, {"F33", weak.zz - 1.0 / 3.0}};
  for (size_t k = 0; k < gaps.size(); ++k) { zh[k] /= ns; f12h[k] /= ns; }
  j["gap_network"] = {{"h", gaps}, {"z", zh}, {"F12", f12h}};
  j["bond_order"] = {{"Q4_mean", q4 / ns}, {"Q6_mean", q6 / ns}, {"fcc_fraction", fcc / ns},
                     {"hcp_fraction", hcp / ns}, {"crystallised", crystal}};
  j["snapshots_used"] = snaps.size();
  return j;
}

// Procedure Q: the minimiser's cost (elastic and plastic steps apart) and the stress drops
// (plastic events) of the series from row `start` on, with the distribution of their sizes.
nlohmann::json quasistaticAnalysis(const io::RunData& run, size_t start, double threshold) {
  const auto col = [&](const char* name) {
    auto it = run.columns.find(name);
    return it != run.columns.end() ? it->second : std::vector<double>(run.series.size(), 0.0);
  };
  std::vector<double> strain, mu;
  for (const Sample& s : run.series) {
    strain.push_back(s.strain);
    mu.push_back(s.mu);
  }
  const auto iters = col("iterations"), conv = col("converged"), energy = col("energy"), moved = col("moved_beads");
  const auto drops = detectStressDrops(strain, mu, energy, moved, threshold);
  nlohmann::json q;
  // Iterations per step: plastic steps are the rows inside a drop.
  std::vector<char> plastic(mu.size(), 0);
  for (const StressDrop& d : drops)
    for (size_t k = d.begin + 1; k <= d.end; ++k) plastic[k] = 1;
  // Iterations per step over the window (rows from `start` on, like the drops) and over the
  // whole run (transient included).
  auto iterationStats = [&](size_t from, const std::string& suffix) {
    double itE = 0, itP = 0;
    size_t nE = 0, nP = 0, bad = 0;
    for (size_t k = std::max<size_t>(1, from); k < mu.size(); ++k) {
      (plastic[k] ? itP : itE) += iters[k];
      (plastic[k] ? nP : nE) += 1;
      bad += conv[k] == 0 ? 1 : 0;
    }
    q["iterations_elastic_mean" + suffix] = nE ? itE / double(nE) : 0.0;
    q["iterations_plastic_mean" + suffix] = nP ? itP / double(nP) : 0.0;
    q["elastic_steps" + suffix] = nE;
    q["plastic_steps" + suffix] = nP;
    q["not_converged" + suffix] = bad;
  };
  iterationStats(start, "");
  iterationStats(0, "_whole_run");
  q["strain_step"] = run.params.strainStep;
  std::vector<double> dmu, de, mv;
  for (const StressDrop& d : drops)
    if (d.begin >= start) {
      dmu.push_back(d.dmu);
      de.push_back(d.energyReleased / double(run.params.n));
      mv.push_back(double(d.moved));
    }
  const double span = strain.empty() ? 0.0 : strain.back() - strain[std::min(start, strain.size() - 1)];
  nlohmann::json sd;
  sd["threshold_dmu"] = threshold;
  sd["count"] = dmu.size();
  sd["count_whole_run"] = drops.size();
  sd["per_unit_strain"] = span > 0 ? double(dmu.size()) / span : 0.0;
  auto describe = [](std::vector<double> x) {
    nlohmann::json j;
    if (x.empty()) return j;
    std::sort(x.begin(), x.end());
    j["mean"] = stats::mean(x);
    j["median"] = x[x.size() / 2];
    j["max"] = x.back();
    j["total"] = std::accumulate(x.begin(), x.end(), 0.0);
    return j;
  };
  sd["dmu"] = describe(dmu);
  sd["energy_released_per_bead"] = describe(de);
  sd["moved_beads"] = describe(mv);
  // Size distribution: counts in logarithmic bins of Δμ, 4 per decade from 1e-5.
  std::vector<double> edges;
  for (int k = 0; k <= 24; ++k) edges.push_back(1e-5 * std::pow(10.0, k / 4.0));
  std::vector<int> counts(edges.size() - 1, 0);
  for (double x : dmu)
    for (size_t k = 0; k + 1 < edges.size(); ++k)
      if (x >= edges[k] && x < edges[k + 1]) ++counts[k];
  sd["dmu_histogram"] = {{"edges", edges}, {"counts", counts}};
  q["stress_drops"] = sd;
  return q;
}

// Procedure S: the state at every equilibrated τ (Φ(τ) of Fig. 11, connectivity of §IV A:
// p1 = p2 = p3 = 0 in equilibrium) and, from the driver's increment log, μ_stat.
void staticAnalysis(const io::RunData& run, nlohmann::json& j) {
  nlohmann::json inc = nlohmann::json::array();
  bool p123 = true;
  double phiMin = run.increments[0].phi, phiMax = phiMin;
  for (size_t k = 0; k < run.increments.size(); ++k) {
    const Sample& s = run.increments[k];
    const double tau = k < run.incrementTau.size() ? run.incrementTau[k] : NAN;
    inc.push_back({{"tau", tau}, {"phi", s.phi}, {"z", s.z}, {"z_backbone", s.zBackbone}, {"strain", s.strain},
                   {"p_0", s.pn[0]}, {"p_1", s.pn[1]}, {"p_2", s.pn[2]}, {"p_3", s.pn[3]}});
    p123 = p123 && s.pn[1] == 0 && s.pn[2] == 0 && s.pn[3] == 0;
    phiMin = std::min(phiMin, s.phi);
    phiMax = std::max(phiMax, s.phi);
  }
  j["increments"] = inc;
  j["p123_zero_at_every_increment"] = p123;
  j["phi_increment_range"] = {phiMin, phiMax};
  if (!run.staticProgress) return;  // files from before the driver have no log
  const auto& log = run.staticProgress->state.log;
  const double P = run.staticProgress->def.pressure;
  const StaticSummary ss = summarizeStatic(log, P, run.staticProgress->def.stopAtCrystal);
  j["mu_stat"] = ss.muStat;
  j["stopped_at_crystal"] = ss.stoppedAtCrystal;
  j["mu_first_flow"] = ss.muFirstFlow;
  j["crystallised"] = ss.crystallised;
  j["mu_stat_crystal"] = ss.muStatCrystal > 0 ? nlohmann::json(ss.muStatCrystal) : nlohmann::json();
  size_t rejams = 0;
  double phiMinR = phiMax, phiMaxR = phiMin;  // Φ over the random-packing increments only
  for (size_t k = 0; k < log.size() && k < run.increments.size(); ++k) {
    if (log[k].flowed && log[k].equilibrated) ++rejams;
    if (log[k].tau <= ss.muStat * P + 1e-12 && !log[k].crystallised) {
      phiMinR = std::min(phiMinR, run.increments[k].phi);
      phiMaxR = std::max(phiMaxR, run.increments[k].phi);
    }
    inc[k]["steps"] = log[k].steps;
    inc[k]["increment_strain"] = log[k].strainEnd - log[k].strainStart;
    inc[k]["flowed"] = log[k].flowed;
    inc[k]["hcp_fraction"] = log[k].hcpFraction;
    inc[k]["fcc_fraction"] = log[k].fccFraction;
    inc[k]["crystallised"] = log[k].crystallised;
  }
  j["increments"] = inc;
  j["rejammed_increments"] = rejams;
  j["phi_random_increment_range"] = {phiMinR, phiMaxR};
  j["run_finished"] = run.staticProgress->state.finished;
}

// Shear localization (docs/bands.md) over the steady part from row `start`: the stored
// series, or — files written before it — the snapshots (blocking over snapshots then).
void localizationAnalysis(const io::RunData& run, size_t start, nlohmann::json& j) {
  const auto& S = run.series;
  std::vector<double> loc;
  for (size_t k = start; k < S.size(); ++k)
    if (std::isfinite(S[k].localization)) loc.push_back(S[k].localization);
  std::string from = "series";
  if (loc.size() < 16) {
    loc.clear();
    for (const Snapshot& sn : run.snapshots)
      if (sn.strain >= S[start].strain && !sn.velocities.empty() && sn.cell.offsetRate != 0) {
        const double l = analysis::localizationIndex(sn);
        if (std::isfinite(l)) loc.push_back(l);
      }
    from = "snapshots";
  }
  if (loc.empty()) return;
  Averaged al = averaged(loc);
  j["localization"] = al.mean;
  j["localization_err"] = al.error;
  j["localization_from"] = from;
  j["localization_samples"] = loc.size();
}

// The time series of a sheared run (procedure D, Q or imported) as columns.
struct SeriesColumns {
  std::vector<double> strain, mu, phi, z, dec, s12, s11, s33, f12, f1122, f33;
};
SeriesColumns seriesColumns(const io::RunData& run) {
  SeriesColumns c;
  for (const Sample& s : run.series) {
    c.strain.push_back(s.strain);
    c.mu.push_back(s.mu);
    c.phi.push_back(s.phi);
    c.z.push_back(s.z);
    const double gd = run.params.inertia > 0 ? run.params.inertia : s.shearRate;
    c.dec.push_back(gd != 0 ? s.fluctEnergy / (gd * gd) : 0.0);
    c.s12.push_back(-s.stress.xy);
    c.s11.push_back(s.stress.xx / run.params.pressure);
    c.s33.push_back(s.stress.zz / run.params.pressure);
    c.f12.push_back(s.fabric.xy);
    c.f1122.push_back(s.fabric.xx - s.fabric.yy);
    c.f33.push_back(s.fabric.zz - 1.0 / 3.0);
  }
  return c;
}

// A sheared run (procedure D, Q or imported): the steady part (from o.fromStrain, or
// detected), its averages with blocking errors, connectivity, fabric, localization and
// microstructure; for procedure Q also the minimiser's cost and the stress drops.
void steadyStateAnalysis(const io::RunData& run, const std::string& file, const AnalysisOptions& o,
                         const ContactLaw& law, nlohmann::json& j) {
  const auto& S = run.series;
  if (S.size() < 16) throw cli::InputError("'" + file + "' has only " + std::to_string(S.size()) +
                                           " time-series rows: too few to analyse (shear longer)");
  const SeriesColumns c = seriesColumns(run);
  size_t start = 0;
  bool found = true;
  const char* rule = o.fromStrain >= 0 ? "from_strain" : run.params.procedure == "Q" ? "q_window" : "detected";
  if (o.fromStrain >= 0) {
    while (start < S.size() && c.strain[start] < o.fromStrain) ++start;
    if (S.size() - start < 16) throw cli::InputError("fewer than 16 samples after --from-strain");
  } else if (run.params.procedure == "Q") {
    // Procedure Q: the fixed window of app/quasistatic.h (one μ_Q for analyze, quasistatic
    // --json, the sweep and render), at least the last 16 rows.
    const double from = qWindowStart(c.strain.back());
    while (start < S.size() && c.strain[start] < from) ++start;
    start = std::min(start, S.size() - 16);
    found = false;
  } else {
    start = stats::steadyStart({c.s12, c.phi, c.z, c.dec}, 2.5, found);
  }
  auto tail = [&](const std::vector<double>& x) { return std::vector<double>(x.begin() + start, x.end()); };
  auto put = [&](const char* key, const char* errKey, const std::vector<double>& x) {
    Averaged a = averaged(tail(x));
    j[key] = a.mean;
    if (errKey) j[errKey] = a.error;
    return a;
  };
  Averaged amu = put("mu", "mu_err", c.mu);
  put("phi", "phi_err", c.phi);
  put("z", "z_err", c.z);
  put("fluct_energy", "fluct_energy_err", c.dec);
  put("sigma11", "sigma11_err", c.s11);
  put("sigma33", "sigma33_err", c.s33);
  auto mt = tail(c.mu);
  j["dmu_over_mu"] = stats::standardDeviation(mt) / amu.mean;
  j["mu_top_percentile"] = stats::topFractionMean(mt, 0.01);
  auto pt = tail(c.phi);
  j["dphi_over_phi"] = stats::standardDeviation(pt) / stats::mean(pt);
  std::vector<double> pn(13, 0.0);
  for (size_t k = start; k < S.size(); ++k)
    for (int n = 0; n < 13; ++n) pn[n] += S[k].pn[n] / double(S.size() - start);
  j["p_n"] = pn;
  Averaged a12 = averaged(tail(c.f12)), a1122 = averaged(tail(c.f1122)), a33 = averaged(tail(c.f33));
  j["fabric"] = {{"F12", a12.mean}, {"F12_err", a12.error}, {"F11_F22", a1122.mean}, {"F11_F22_err", a1122.error},
                 {"F33", a33.mean}, {"F33_err", a33.error}};
  localizationAnalysis(run, start, j);
  j["steady_from_strain"] = c.strain[start];
  j["steady_detected"] = found;
  j["steady_rule"] = rule;  // --from-strain, procedure Q's fixed window, or detected
  j["samples_used"] = S.size() - start;
  j["strain_range"] = {c.strain.front(), c.strain.back()};
  j["inertia"] = run.params.inertia;
  std::vector<const Snapshot*> snaps;
  for (const Snapshot& s : run.snapshots)
    if (s.strain >= c.strain[start]) snaps.push_back(&s);
  if (!snaps.empty() && o.microstructure) j["microstructure"] = microstructure(snaps, law, o.forceBins, o.forceMax);
  if (run.params.procedure == "Q") {
    nlohmann::json q = quasistaticAnalysis(run, start, o.dropThreshold);
    j["stress_drops"] = q["stress_drops"];
    q.erase("stress_drops");
    j["quasistatic"] = q;
  }
}

}  // namespace

nlohmann::json analyzeRun(const io::RunData& run, const std::string& file, const AnalysisOptions& o) {
  SystemDef def = systemDefFrom(run.params);
  ContactLaw law(def.material);
  nlohmann::json j;
  j["file"] = file;
  j["procedure"] = run.params.procedure;
  j["n"] = run.params.n;
  if (run.params.procedure == "S" && !run.increments.empty()) staticAnalysis(run, j);
  if (run.params.procedure == "D" || run.params.procedure == "Q" || run.params.procedure == "imported") {
    steadyStateAnalysis(run, file, o, law, j);
  } else {
    // A packing (procedure O) or a static run: the last state.
    if (run.series.empty() && run.snapshots.empty())
      throw cli::InputError("'" + file + "' holds no state to analyse");
    const Sample& s = !run.increments.empty() ? run.increments.back() : run.series.back();
    j.update(stateSummary(s));
    if (!run.snapshots.empty() && o.microstructure) j["microstructure"] = microstructure({&run.snapshots.back()}, law, o.forceBins, o.forceMax);
  }
  return j;
}

}  // namespace bp::app
