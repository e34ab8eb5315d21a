// The analysis of a whole run (run_analysis.h): steady part, blocking averages,
// microstructure, procedure S's increments, procedure Q's stress drops.
#include "beadpack/analysis/run_analysis.h"

#include <cmath>
#include <cstdio>
#include <numeric>

#include "beadpack/analysis/localization.h"
#include "beadpack/statistics.h"

namespace bp::analysis {

namespace {

Estimate averaged(const std::vector<double>& x) {
  auto b = stats::blocking(x);
  return {b.mean, b.error};
}

FabricAnisotropy anisotropy(const SymTensor& f) { return {f.xy, f.xx - f.yy, f.zz - 1.0 / 3.0}; }

// The normalised forces as a probability density over `bins` bins of [0, fmax), the
// fraction outside, and the moments <f²>, <f³>.
ForceDistribution forceDistribution(const std::vector<double>& forces, int bins, double fmax) {
  ForceDistribution d;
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
  d.binCentres = std::move(centres);
  d.density = std::move(hist);
  d.fractionAboveRange = forces.empty() ? 0.0 : double(above) / forces.size();
  d.f2 = m2;
  d.f3 = m3;
  d.contacts = forces.size();
  return d;
}

}  // namespace

Microstructure microstructure(std::span<const Snapshot* const> snaps, const ContactLaw& law, int bins, double fmax) {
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
  Microstructure m;
  m.forces = forceDistribution(forces, bins, fmax);
  m.strong = anisotropy(strong);
  m.weak = anisotropy(weak);
  for (size_t k = 0; k < gaps.size(); ++k) { zh[k] /= ns; f12h[k] /= ns; }
  m.gaps = {gaps, zh, f12h};
  m.bondOrder = {q4 / ns, q6 / ns, fcc / ns, hcp / ns, crystal};
  m.snapshotsUsed = snaps.size();
  return m;
}

namespace {

// A stored column, or zeros (one per series row) when the run has none.
std::vector<double> columnOrZeros(std::span<const double> c, size_t rows) {
  return c.empty() ? std::vector<double>(rows, 0.0) : std::vector<double>(c.begin(), c.end());
}

// Iterations per step from row `from` on (row 0, the start, has no step): elastic steps and
// plastic ones (rows inside a drop) apart, and the steps that did not converge.
IterationStats iterationStats(const std::vector<char>& plastic, const std::vector<double>& iters,
                              const std::vector<double>& conv, size_t from) {
  double itE = 0, itP = 0;
  size_t nE = 0, nP = 0, bad = 0;
  for (size_t k = std::max<size_t>(1, from); k < plastic.size(); ++k) {
    (plastic[k] ? itP : itE) += iters[k];
    (plastic[k] ? nP : nE) += 1;
    bad += conv[k] == 0 ? 1 : 0;
  }
  return {nE ? itE / double(nE) : 0.0, nP ? itP / double(nP) : 0.0, nE, nP, bad};
}

std::optional<SizeStats> describe(std::vector<double> x) {
  if (x.empty()) return std::nullopt;
  std::sort(x.begin(), x.end());
  return SizeStats{stats::mean(x), x[x.size() / 2], x.back(), std::accumulate(x.begin(), x.end(), 0.0)};
}

// Procedure Q: the minimiser's cost (elastic and plastic steps apart) and the stress drops
// (plastic events) of the series from row `start` on, with the distribution of their sizes.
QuasistaticAnalysis quasistaticAnalysis(const RunInput& run, size_t start, double threshold) {
  std::vector<double> strain, mu;
  for (const Sample& s : run.series) {
    strain.push_back(s.strain);
    mu.push_back(s.mu);
  }
  const size_t rows = run.series.size();
  const auto iters = columnOrZeros(run.iterations, rows), conv = columnOrZeros(run.converged, rows);
  const auto drops = quasistaticStressDrops(run, threshold);
  std::vector<char> plastic(mu.size(), 0);
  for (const StressDrop& d : drops)
    for (size_t k = d.begin + 1; k <= d.end; ++k) plastic[k] = 1;
  QuasistaticAnalysis q;
  q.window = iterationStats(plastic, iters, conv, start);
  q.wholeRun = iterationStats(plastic, iters, conv, 0);
  q.strainStep = run.strainStep;
  std::vector<double> dmu, de, mv;
  for (const StressDrop& d : drops)
    if (d.begin >= start) {
      dmu.push_back(d.dmu);
      de.push_back(d.energyReleased / double(run.n));
      mv.push_back(double(d.moved));
    }
  const double span = strain.empty() ? 0.0 : strain.back() - strain[std::min(start, strain.size() - 1)];
  StressDropSummary& sd = q.drops;
  sd.thresholdDmu = threshold;
  sd.count = dmu.size();
  sd.countWholeRun = drops.size();
  sd.perUnitStrain = span > 0 ? double(dmu.size()) / span : 0.0;
  sd.dmu = describe(dmu);
  sd.energyReleasedPerBead = describe(de);
  sd.movedBeads = describe(mv);
  // Size distribution: counts in logarithmic bins of Δμ, 4 per decade from 1e-5.
  for (int k = 0; k <= 24; ++k) sd.histogramEdges.push_back(1e-5 * std::pow(10.0, k / 4.0));
  const auto& edges = sd.histogramEdges;
  sd.histogramCounts.assign(edges.size() - 1, 0);
  for (double x : dmu)
    for (size_t k = 0; k + 1 < edges.size(); ++k)
      if (x >= edges[k] && x < edges[k + 1]) ++sd.histogramCounts[k];
  return q;
}

// Procedure S's driver log: μ_stat (summarizeStatic), re-jammed increments, Φ over the random
// packing's increments; fills the increments' log part.
StaticDriverResult staticDriverResult(const RunInput& run, double phiMin, double phiMax,
                                      std::vector<StaticIncrementState>& inc) {
  const auto& log = run.staticState->log;
  const double P = run.staticDef->pressure;
  const StaticSummary ss = summarizeStatic(log, P, run.staticDef->stopAtCrystal);
  StaticDriverResult r;
  r.muStat = ss.muStat;
  r.stoppedAtCrystal = ss.stoppedAtCrystal;
  r.muFirstFlow = ss.muFirstFlow;
  r.crystallised = ss.crystallised;
  if (ss.muStatCrystal > 0) r.muStatCrystal = ss.muStatCrystal;
  size_t rejams = 0;
  double phiMinR = phiMax, phiMaxR = phiMin;  // Φ over the random-packing increments only
  for (size_t k = 0; k < log.size() && k < run.increments.size(); ++k) {
    if (log[k].flowed && log[k].equilibrated) ++rejams;
    if (log[k].tau <= ss.muStat * P + 1e-12 && !log[k].crystallised) {
      phiMinR = std::min(phiMinR, run.increments[k].phi);
      phiMaxR = std::max(phiMaxR, run.increments[k].phi);
    }
    inc[k].log = StaticIncrementState::Log{log[k].steps,         log[k].strainEnd - log[k].strainStart,
                                           log[k].flowed,        log[k].hcpFraction,
                                           log[k].fccFraction,   log[k].crystallised};
  }
  r.rejammedIncrements = rejams;
  r.phiRandomMin = phiMinR;
  r.phiRandomMax = phiMaxR;
  r.runFinished = run.staticState->finished;
  return r;
}

// Procedure S: the state at every equilibrated τ (Φ(τ) of Fig. 11, connectivity of §IV A:
// p1 = p2 = p3 = 0 in equilibrium) and, from the driver's increment log, μ_stat.
StaticAnalysis staticAnalysis(const RunInput& run) {
  StaticAnalysis a;
  a.phiMin = a.phiMax = run.increments[0].phi;
  for (size_t k = 0; k < run.increments.size(); ++k) {
    const Sample& s = run.increments[k];
    StaticIncrementState i;
    i.tau = k < run.incrementTau.size() ? run.incrementTau[k] : NAN;
    i.phi = s.phi, i.z = s.z, i.zBackbone = s.zBackbone, i.strain = s.strain;
    i.p = {s.pn[0], s.pn[1], s.pn[2], s.pn[3]};
    a.increments.push_back(i);
    a.p123ZeroAtEveryIncrement = a.p123ZeroAtEveryIncrement && s.pn[1] == 0 && s.pn[2] == 0 && s.pn[3] == 0;
    a.phiMin = std::min(a.phiMin, s.phi);
    a.phiMax = std::max(a.phiMax, s.phi);
  }
  if (run.staticDef && run.staticState) a.driver = staticDriverResult(run, a.phiMin, a.phiMax, a.increments);
  return a;
}

// Shear localization (docs/bands.md) over the steady part from row `start`: the stored
// series, or — files written before it — the snapshots (blocking over snapshots then).
std::optional<LocalizationEstimate> localizationEstimate(const RunInput& run, size_t start) {
  const auto& S = run.series;
  std::vector<double> loc;
  for (size_t k = start; k < S.size(); ++k)
    if (std::isfinite(S[k].localization)) loc.push_back(S[k].localization);
  bool fromSnapshots = false;
  if (loc.size() < 16) {
    loc.clear();
    for (const Snapshot& sn : run.snapshots)
      if (sn.strain >= S[start].strain && !sn.velocities.empty() && sn.cell.offsetRate != 0) {
        const double l = localizationIndex(sn);
        if (std::isfinite(l)) loc.push_back(l);
      }
    fromSnapshots = true;
  }
  if (loc.empty()) return std::nullopt;
  return LocalizationEstimate{averaged(loc), fromSnapshots, loc.size()};
}

// The time series of a sheared run (procedure D, Q or imported) as columns.
struct SeriesColumns {
  std::vector<double> strain, mu, phi, z, dec, s12, s11, s33, f12, f1122, f33;
};
SeriesColumns seriesColumns(const RunInput& run) {
  SeriesColumns c;
  for (const Sample& s : run.series) {
    c.strain.push_back(s.strain);
    c.mu.push_back(s.mu);
    c.phi.push_back(s.phi);
    c.z.push_back(s.z);
    const double gd = run.inertia > 0 ? run.inertia : s.shearRate;
    c.dec.push_back(gd != 0 ? s.fluctEnergy / (gd * gd) : 0.0);
    c.s12.push_back(-s.stress.xy);
    c.s11.push_back(s.stress.xx / run.pressure);
    c.s33.push_back(s.stress.zz / run.pressure);
    c.f12.push_back(s.fabric.xy);
    c.f1122.push_back(s.fabric.xx - s.fabric.yy);
    c.f33.push_back(s.fabric.zz - 1.0 / 3.0);
  }
  return c;
}

// The steady part: from o.fromStrain; for procedure Q its fixed window (qWindowStart, at
// least the last kMinSteadySamples rows); otherwise detected on σ12, Φ, z and δe_c.
SteadyWindow steadyWindow(const RunInput& run, const SeriesColumns& c, const RunAnalysisOptions& o) {
  const size_t rows = run.series.size();
  SteadyWindow w;
  if (o.fromStrain >= 0) {
    w.rule = SteadyRule::FromStrain;
    while (w.start < rows && c.strain[w.start] < o.fromStrain) ++w.start;
    if (rows - w.start < kMinSteadySamples) {
      char from[32];
      std::snprintf(from, sizeof from, "%g", o.fromStrain);
      throw AnalysisError("'" + run.label + "' has fewer than " + std::to_string(kMinSteadySamples) +
                          " time-series rows from the given start of the steady part (strain " + from + ") on");
    }
  } else if (run.procedure == "Q") {
    w.rule = SteadyRule::QWindow;
    const double from = qWindowStart(c.strain.back());
    while (w.start < rows && c.strain[w.start] < from) ++w.start;
    w.start = std::min(w.start, rows - kMinSteadySamples);
    w.detected = false;
  } else {
    w.rule = SteadyRule::Detected;
    w.start = stats::steadyStart({c.s12, c.phi, c.z, c.dec}, 2.5, w.detected);
  }
  w.fromStrain = c.strain[w.start];
  w.samples = rows - w.start;
  w.strainFirst = c.strain.front();
  w.strainLast = c.strain.back();
  return w;
}

// A sheared run (procedure D, Q or imported): the steady part, its averages with blocking
// errors, connectivity, fabric and localization.
SteadyState steadyState(const RunInput& run, const RunAnalysisOptions& o) {
  const auto& S = run.series;
  if (S.size() < kMinSteadySamples)
    throw AnalysisError("'" + run.label + "' has only " + std::to_string(S.size()) +
                        " time-series rows: too few to analyse (shear longer)");
  const SeriesColumns c = seriesColumns(run);
  SteadyState st;
  st.window = steadyWindow(run, c, o);
  const size_t start = st.window.start;
  auto tail = [&](const std::vector<double>& x) { return std::vector<double>(x.begin() + start, x.end()); };
  st.mu = averaged(tail(c.mu));
  st.phi = averaged(tail(c.phi));
  st.z = averaged(tail(c.z));
  st.fluctEnergy = averaged(tail(c.dec));
  st.sigma11 = averaged(tail(c.s11));
  st.sigma33 = averaged(tail(c.s33));
  auto mt = tail(c.mu);
  st.dmuOverMu = stats::standardDeviation(mt) / st.mu.mean;
  st.muTopPercentile = stats::topFractionMean(mt, 0.01);
  auto pt = tail(c.phi);
  st.dphiOverPhi = stats::standardDeviation(pt) / stats::mean(pt);
  for (size_t k = start; k < S.size(); ++k)
    for (int n = 0; n < 13; ++n) st.pn[n] += S[k].pn[n] / double(S.size() - start);
  st.fabric = {averaged(tail(c.f12)), averaged(tail(c.f1122)), averaged(tail(c.f33))};
  st.localization = localizationEstimate(run, start);
  st.inertia = run.inertia;
  return st;
}

}  // namespace

std::vector<StressDrop> quasistaticStressDrops(const RunInput& run, double threshold) {
  std::vector<double> strain, mu;
  for (const Sample& s : run.series) strain.push_back(s.strain), mu.push_back(s.mu);
  return detectStressDrops({.mu = mu, .strain = strain, .energy = run.energy, .moved = run.movedBeads},
                           fixedStepRule(threshold));
}

SteadyState liveSteadyState(std::span<const Sample> series, double inertia, double pressure) {
  RunInput in;
  in.label = "the live run";
  in.procedure = "D";
  in.inertia = inertia;
  in.pressure = pressure;
  in.series = series;
  return steadyState(in, RunAnalysisOptions{});
}

RunAnalysis analyzeRun(const RunInput& run, const RunAnalysisOptions& o) {
  ContactLaw law(run.material);
  RunAnalysis a;
  a.procedure = run.procedure;
  a.n = run.n;
  if (run.procedure == "S" && !run.increments.empty()) a.statics = staticAnalysis(run);
  if (run.procedure == "D" || run.procedure == "Q" || run.procedure == "imported") {
    a.steady = steadyState(run, o);
    const double from = a.steady->window.fromStrain;
    std::vector<const Snapshot*> snaps;
    for (const Snapshot& s : run.snapshots)
      if (s.strain >= from) snaps.push_back(&s);
    if (!snaps.empty() && o.microstructure) a.microstructure = microstructure(snaps, law, o.forceBins, o.forceMax);
    if (run.procedure == "Q") a.quasistatic = quasistaticAnalysis(run, a.steady->window.start, o.dropThreshold);
  } else {
    // A packing (procedure O) or a static run: the last state.
    // The state is the last increment's or series row's sample; snapshots alone carry none.
    if (run.series.empty() && run.increments.empty()) throw AnalysisError("'" + run.label + "' holds no state to analyse");
    a.state = !run.increments.empty() ? run.increments.back() : run.series.back();
    if (!run.snapshots.empty() && o.microstructure) {
      const Snapshot* last = &run.snapshots.back();
      a.microstructure = microstructure(std::span<const Snapshot* const>(&last, 1), law, o.forceBins, o.forceMax);
    }
  }
  return a;
}

}  // namespace bp::analysis
