// The run analysis behind `beadpack analyze` (analysis/run_analysis.h, app/analysis.h) on
// synthetic runs with known series: the steady window and its rules, blocking averages, the
// μ convention, the force distribution, procedure Q's window and stress drops, procedure S's
// μ_stat, the errors, and the JSON formatter's mapping of the typed result.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis.h"
#include "beadpack/analysis/run_analysis.h"
#include "beadpack/statistics.h"
#include "cli.h"
#include "snapshot_fixture.h"

using namespace bp;

namespace {

// A sheared run's sample at `strain`: σ22 = P (1 + noise), σ12 = −μ σ22, Sample::mu =
// −σ12/σ22 as the engine measures it (measure.h), σ11 = 1.05 P, σ33 = 0.95 P.
Sample shearedSample(double strain, double mu, double sigma22, double phi, double z, double pressure) {
  Sample s;
  s.strain = strain;
  s.stress.yy = sigma22;
  s.stress.xy = -mu * sigma22;
  s.stress.xx = 1.05 * pressure;
  s.stress.zz = 0.95 * pressure;
  s.mu = -s.stress.xy / s.stress.yy;
  s.phi = phi;
  s.z = z;
  s.zBackbone = z;
  s.fluctEnergy = 1e-4 * (1 + 0.1 * std::sin(strain * 37));
  s.shearRate = 0.07;  // ≠ the run's I = 0.05: procedure D scales δe_c by I
  s.fabric = {0.34, 0.33, 0.33, -0.02, 0, 0};
  s.pn[4] = 0.3, s.pn[5] = 0.5, s.pn[6] = 0.2;
  return s;
}

// A procedure-D run of `rows` samples every `dgamma` of strain: μ = 0.1 + transient·e^(−γ/0.1)
// + Gaussian noise (σ = 0.005), Φ and z with the same transient shape, σ22 = P (1 ± 0.02).
io::RunData shearedRun(size_t rows, double dgamma, double transient, uint64_t seed, const std::string& procedure = "D") {
  io::RunData run;
  run.params.control.procedure = procedure;
  run.params.cell.n = 100;
  run.params.control.pressure = 2.0;
  run.params.control.inertia = procedure == "D" ? 0.05 : 0.0;
  run.params.control.strainStep = procedure == "Q" ? dgamma : 0.0;
  Rng rng(seed);
  for (size_t k = 0; k < rows; ++k) {
    const double g = k * dgamma, e = std::exp(-g / 0.1);
    const double mu = 0.1 + transient * e + 0.005 * rng.normal();
    const double s22 = run.params.control.pressure * (1 + 0.02 * rng.normal());
    run.series.push_back(shearedSample(g, mu, s22, 0.58 - 0.05 * transient * e + 1e-4 * rng.normal(),
                                       4.2 - transient * e + 0.01 * rng.normal(), run.params.control.pressure));
  }
  return run;
}

std::vector<double> tailOf(const io::RunData& run, size_t start, double (*f)(const Sample&)) {
  std::vector<double> x;
  for (size_t k = start; k < run.series.size(); ++k) x.push_back(f(run.series[k]));
  return x;
}

}  // namespace

TEST(RunAnalysis, AveragesAreBlockingOverTheSteadyPartFromStrain) {
  const io::RunData run = shearedRun(256, 0.01, 0.3, 1);
  app::AnalysisOptions o;
  o.fromStrain = 0.8;
  const analysis::RunAnalysis a = app::analyzeRun(run, "synthetic.h5", o);
  ASSERT_TRUE(a.steady);
  const analysis::SteadyWindow& w = a.steady->window;
  EXPECT_EQ(w.rule, analysis::SteadyRule::FromStrain);
  // The window starts at the first row at or after fromStrain.
  ASSERT_GT(w.start, 0u);
  EXPECT_LT(run.series[w.start - 1].strain, 0.8);
  EXPECT_GE(run.series[w.start].strain, 0.8);
  EXPECT_EQ(w.fromStrain, run.series[w.start].strain);
  EXPECT_EQ(w.samples, run.series.size() - w.start);
  EXPECT_EQ(w.strainFirst, 0.0);
  EXPECT_EQ(w.strainLast, run.series.back().strain);

  const auto mu = stats::blocking(tailOf(run, w.start, [](const Sample& s) { return s.mu; }));
  EXPECT_EQ(a.steady->mu.mean, mu.mean);
  EXPECT_EQ(a.steady->mu.error, mu.error);
  const auto phi = stats::blocking(tailOf(run, w.start, [](const Sample& s) { return s.phi; }));
  EXPECT_EQ(a.steady->phi.mean, phi.mean);
  EXPECT_EQ(a.steady->phi.error, phi.error);
  // σ11 and σ33 are reported over P (= 2 here).
  EXPECT_NEAR(a.steady->sigma11.mean, 1.05, 1e-12);
  EXPECT_NEAR(a.steady->sigma33.mean, 0.95, 1e-12);
  // δe_c over I² (procedure D scales by the run's I = 0.05, not the sample's γ̇ = 0.07).
  const auto dec = stats::blocking(tailOf(run, w.start, [](const Sample& s) { return s.fluctEnergy / (0.05 * 0.05); }));
  EXPECT_NEAR(a.steady->fluctEnergy.mean, dec.mean, 1e-12 * std::abs(dec.mean));
  EXPECT_NEAR(a.steady->pn[5], 0.5, 1e-12);
  EXPECT_NEAR(a.steady->fabric.f11MinusF22.mean, 0.01, 1e-12);
  EXPECT_NEAR(a.steady->fabric.f33MinusThird.mean, 0.33 - 1.0 / 3.0, 1e-12);
  EXPECT_FALSE(a.microstructure);  // no snapshots
  EXPECT_FALSE(a.quasistatic);

  // The formatter reports these fields under analyze's keys.
  const nlohmann::json j = app::toJson(a, "synthetic.h5");
  EXPECT_EQ(j["mu"].get<double>(), mu.mean);
  EXPECT_EQ(j["mu_err"].get<double>(), mu.error);
  EXPECT_EQ(j["steady_rule"], "from_strain");
  EXPECT_EQ(j["samples_used"].get<size_t>(), w.samples);
  EXPECT_EQ(j["fabric"]["F11_F22"].get<double>(), a.steady->fabric.f11MinusF22.mean);
  EXPECT_EQ(j["file"], "synthetic.h5");
}

TEST(RunAnalysis, DetectedSteadyPartSkipsTheTransient) {
  // μ starts at 0.4 and relaxes to 0.1 over γ ~ 0.1: the detector must start after it.
  const io::RunData run = shearedRun(400, 0.005, 0.3, 2);
  const analysis::RunAnalysis a = app::analyzeRun(run, "transient.h5");
  ASSERT_TRUE(a.steady);
  EXPECT_EQ(a.steady->window.rule, analysis::SteadyRule::Detected);
  EXPECT_TRUE(a.steady->window.detected);
  // At γ = 0.2 the transient is still 0.3 e^-2 = 0.04, eight noise σ: not steady.
  EXPECT_GT(a.steady->window.fromStrain, 0.2);
  EXPECT_NEAR(a.steady->mu.mean, 0.1, 4 * a.steady->mu.error + 1e-3);
  EXPECT_EQ(app::toJson(a, "transient.h5")["steady_rule"], "detected");
}

// A live series (the GUI's shear lesson, `beadpack demo`) gets analyze's steady part and
// averages, not an estimate of its own: same window, same μ, Φ, z as the run file's analysis.
TEST(RunAnalysis, LiveSeriesHasAnalyzesSteadyState) {
  const io::RunData run = shearedRun(400, 0.005, 0.3, 3);
  const analysis::RunAnalysis a = app::analyzeRun(run, "live.h5");
  const analysis::SteadyState live =
      analysis::liveSteadyState(run.series, run.params.control.inertia, run.params.control.pressure);
  ASSERT_TRUE(a.steady);
  EXPECT_GT(live.window.fromStrain, 0.2);  // the transient is skipped
  EXPECT_EQ(live.window.start, a.steady->window.start);
  EXPECT_EQ(live.mu.mean, a.steady->mu.mean);
  EXPECT_EQ(live.mu.error, a.steady->mu.error);
  EXPECT_EQ(live.phi.mean, a.steady->phi.mean);
  EXPECT_EQ(live.z.mean, a.steady->z.mean);
  EXPECT_EQ(live.fluctEnergy.mean, a.steady->fluctEnergy.mean);
  EXPECT_THROW(analysis::liveSteadyState(std::span<const Sample>(run.series.data(), 10), 0.05), analysis::AnalysisError);
}

TEST(RunAnalysis, MuIsTheAverageOfMinusSigma12OverSigma22) {
  // σ22 fluctuates by 2 %: the mean of the per-sample ratio −σ12/σ22 differs from the ratio of
  // the means, and it is the former the analysis reports (positive for the imposed sense, σ12 < 0).
  const io::RunData run = shearedRun(256, 0.01, 0.0, 3);
  app::AnalysisOptions o;
  o.fromStrain = 0.5;
  const analysis::RunAnalysis a = app::analyzeRun(run, "mu.h5", o);
  const size_t start = a.steady->window.start;
  const auto ratio = tailOf(run, start, [](const Sample& s) { return -s.stress.xy / s.stress.yy; });
  EXPECT_EQ(a.steady->mu.mean, stats::blocking(ratio).mean);
  EXPECT_GT(a.steady->mu.mean, 0.0);
  const double s12 = stats::mean(tailOf(run, start, [](const Sample& s) { return s.stress.xy; }));
  const double s22 = stats::mean(tailOf(run, start, [](const Sample& s) { return s.stress.yy; }));
  EXPECT_NE(a.steady->mu.mean, -s12 / s22);
  EXPECT_NEAR(a.steady->mu.mean, -s12 / s22, 1e-3);
  EXPECT_NEAR(a.steady->dmuOverMu, stats::standardDeviation(ratio) / stats::mean(ratio), 1e-12);
}

TEST(RunAnalysis, ForceDensityIntegratesToOneMinusFractionAboveRange) {
  const ContactLaw law(MaterialDef{});
  const Snapshot snap = fixture::shakenFcc(3, 0.985, 7, 0.0, 0.0);
  const size_t expected = normalisedForces(snapshotContacts(snap, law)).size();
  ASSERT_GT(expected, 100u);
  for (double fmax : {1.2, 5.0, 1e3}) {
    const Snapshot* s = &snap;
    const analysis::Microstructure m = analysis::microstructure(std::span<const Snapshot* const>(&s, 1), law, 12, fmax);
    const analysis::ForceDistribution& d = m.forces;
    ASSERT_EQ(d.density.size(), 12u);
    const double w = fmax / 12;
    double integral = 0;
    for (size_t k = 0; k < d.density.size(); ++k) {
      EXPECT_NEAR(d.binCentres[k], (k + 0.5) * w, 1e-12 * fmax);
      EXPECT_GE(d.density[k], 0.0);
      integral += d.density[k] * w;
    }
    EXPECT_NEAR(integral, 1.0 - d.fractionAboveRange, 1e-12) << "fmax " << fmax;
    EXPECT_EQ(d.contacts, expected);
    EXPECT_GE(d.f2, 1.0 - 1e-12);  // <f²> ≥ <f>² = 1
    EXPECT_EQ(m.snapshotsUsed, 1u);
    if (fmax == 1.2) {
      EXPECT_GT(d.fractionAboveRange, 0.0);
    }
    if (fmax == 1e3) {
      EXPECT_EQ(d.fractionAboveRange, 0.0);
    }
  }
}

TEST(RunAnalysis, PackingReportsItsLastStateAndItsMicrostructure) {
  io::RunData run;
  run.params.control.procedure = "O";
  run.params.cell.n = 108;
  Sample first, last;
  first.phi = 0.5, last.phi = 0.63, last.mu = 0.01;
  run.series = {first, last};
  run.snapshots = {fixture::shakenFcc(3, 0.985, 8, 0.0, 0.0)};
  const analysis::RunAnalysis a = app::analyzeRun(run, "pack.h5");
  EXPECT_FALSE(a.steady);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->phi, 0.63);
  ASSERT_TRUE(a.microstructure);
  EXPECT_EQ(a.microstructure->snapshotsUsed, 1u);
  const nlohmann::json j = app::toJson(a, "pack.h5");
  EXPECT_EQ(j["phi"].get<double>(), 0.63);
  EXPECT_FALSE(j.contains("mu_err"));
  EXPECT_EQ(j["microstructure"]["force_distribution"]["contacts"].get<size_t>(), a.microstructure->forces.contacts);
}

TEST(RunAnalysis, ProcedureQIsAveragedOverItsFixedWindow) {
  // 51 rows to γ = 0.05: the window starts at min(0.2, 0.4 γ) = 0.02 (qWindowStart).
  const io::RunData run = shearedRun(51, 1e-3, 0.0, 4, "Q");
  const analysis::RunAnalysis a = app::analyzeRun(run, "q.h5");
  ASSERT_TRUE(a.steady);
  const analysis::SteadyWindow& w = a.steady->window;
  EXPECT_EQ(w.rule, analysis::SteadyRule::QWindow);
  EXPECT_FALSE(w.detected);
  const double from = analysis::qWindowStart(run.series.back().strain);
  EXPECT_NEAR(from, 0.02, 1e-8);
  EXPECT_LT(run.series[w.start - 1].strain, from);
  EXPECT_GE(run.series[w.start].strain, from);
  EXPECT_EQ(app::toJson(a, "q.h5")["steady_rule"], "q_window");
  ASSERT_TRUE(a.quasistatic);  // procedure Q: stress drops and iterations (zero columns here)
  EXPECT_EQ(a.quasistatic->strainStep, 1e-3);

  // A short Q run keeps at least the last 16 rows: 20 rows to γ = 0.019 average rows 4 to 19.
  const analysis::RunAnalysis s = app::analyzeRun(shearedRun(20, 1e-3, 0.0, 5, "Q"), "short.h5");
  EXPECT_EQ(s.steady->window.start, 4u);
  EXPECT_EQ(s.steady->window.samples, analysis::kMinSteadySamples);

  // --from-strain overrides the window.
  app::AnalysisOptions o;
  o.fromStrain = 0.01;
  const analysis::RunAnalysis f = app::analyzeRun(run, "q.h5", o);
  EXPECT_EQ(f.steady->window.rule, analysis::SteadyRule::FromStrain);
  EXPECT_TRUE(f.steady->window.detected);
  EXPECT_LT(f.steady->window.start, w.start);
}

TEST(RunAnalysis, ProcedureQStressDropsAndIterations) {
  // μ rises by 1e-3 a step and falls by 0.02 in one step at rows 10, 20, ..., 90 (9 drops).
  io::RunData run = shearedRun(100, 1e-3, 0.0, 6, "Q");
  std::vector<double> iterations, converged, energy, moved;
  double mu = 0.1;
  for (size_t k = 0; k < run.series.size(); ++k) {
    const bool drop = k > 0 && k % 10 == 0;
    mu += drop ? -0.02 : 1e-3;
    run.series[k].mu = mu;
    iterations.push_back(drop ? 100 : 10);
    converged.push_back(k == 55 ? 0 : 1);
    energy.push_back(drop ? 0.0 : 0.5);
    moved.push_back(drop ? 30 : 0);
  }
  run.columns = {{"iterations", iterations}, {"converged", converged}, {"energy", energy}, {"moved_beads", moved}};
  const analysis::RunAnalysis a = app::analyzeRun(run, "drops.h5");
  ASSERT_TRUE(a.quasistatic);
  const analysis::QuasistaticAnalysis& q = *a.quasistatic;
  const size_t start = a.steady->window.start;  // qWindowStart(0.099) ≈ 0.0396: row 40
  EXPECT_EQ(start, 40u);
  EXPECT_EQ(q.drops.countWholeRun, 9u);
  EXPECT_EQ(q.drops.count, 5u);  // rows 50 … 90 (a drop at row 40 begins at row 39)
  EXPECT_NEAR(q.drops.perUnitStrain, 5 / (run.series.back().strain - run.series[start].strain), 1e-9);
  ASSERT_TRUE(q.drops.dmu);
  EXPECT_NEAR(q.drops.dmu->mean, 0.02, 1e-12);
  EXPECT_NEAR(q.drops.dmu->total, 0.1, 1e-12);
  EXPECT_NEAR(q.drops.energyReleasedPerBead->mean, 0.5 / 100, 1e-15);
  EXPECT_EQ(q.drops.movedBeads->max, 30.0);
  int inHistogram = 0;
  for (int c : q.drops.histogramCounts) inHistogram += c;
  EXPECT_EQ(inHistogram, 5);
  EXPECT_EQ(q.wholeRun.plasticSteps, 9u);
  EXPECT_EQ(q.wholeRun.elasticSteps, 99u - 9u);
  EXPECT_EQ(q.wholeRun.plasticMean, 100.0);
  EXPECT_EQ(q.wholeRun.elasticMean, 10.0);
  EXPECT_EQ(q.wholeRun.notConverged, 1u);
  EXPECT_EQ(q.window.plasticSteps, 6u);  // rows 40, 50, …, 90 of rows 40 … 99
  EXPECT_EQ(q.window.elasticSteps, 60u - 6u);
  // No drop above the threshold: the size statistics are null in the JSON document.
  app::AnalysisOptions o;
  o.dropThreshold = 0.05;
  const analysis::RunAnalysis none = app::analyzeRun(run, "drops.h5", o);
  EXPECT_EQ(none.quasistatic->drops.countWholeRun, 0u);
  EXPECT_FALSE(none.quasistatic->drops.dmu);
  EXPECT_TRUE(app::toJson(none, "drops.h5")["stress_drops"]["dmu"].is_null());
}

TEST(RunAnalysis, ProcedureSIncrementsAndMuStat) {
  io::RunData run;
  run.params.control.procedure = "S";
  run.params.cell.n = 100;
  StaticDef def;
  def.pressure = 1.0;
  StaticDriverState st;
  for (int k = 0; k < 4; ++k) {
    Sample s;
    s.phi = 0.63 - 0.001 * k;
    s.pn[0] = 0.02;
    if (k == 2) s.pn[1] = 0.01;  // a bead with one contact: not an equilibrium state
    run.increments.push_back(s);
    run.incrementTau.push_back(0.04 * k);
    StaticIncrementRecord r;
    r.tau = 0.04 * k;
    r.steps = 1000 + k;
    r.strainStart = 0.01 * k, r.strainEnd = 0.01 * k + 0.002;
    r.equilibrated = k < 3;
    r.flowed = k == 3;
    st.log.push_back(r);
  }
  run.series = {run.increments.back()};
  run.staticProgress = io::RunData::StaticProgress{def, st};
  const analysis::RunAnalysis a = app::analyzeRun(run, "s.h5");
  ASSERT_TRUE(a.statics);
  EXPECT_FALSE(a.statics->p123ZeroAtEveryIncrement);
  EXPECT_EQ(a.statics->phiMin, run.increments[3].phi);
  EXPECT_EQ(a.statics->phiMax, 0.63);
  ASSERT_TRUE(a.statics->driver);
  const StaticSummary ss = summarizeStatic(st.log, def.pressure, def.stopAtCrystal);
  EXPECT_EQ(a.statics->driver->muStat, ss.muStat);
  EXPECT_EQ(a.statics->driver->muFirstFlow, ss.muFirstFlow);
  ASSERT_EQ(a.statics->increments.size(), 4u);
  ASSERT_TRUE(a.statics->increments[1].log);
  EXPECT_EQ(a.statics->increments[1].log->steps, 1001u);
  EXPECT_NEAR(a.statics->increments[1].log->strain, 0.002, 1e-15);
  EXPECT_EQ(a.statics->increments[2].tau, run.incrementTau[2]);
  ASSERT_TRUE(a.state);  // and the last state, as for a packing
  EXPECT_EQ(a.state->phi, run.increments.back().phi);
  EXPECT_FALSE(a.steady);
}

TEST(RunAnalysis, TooFewSamplesOrNoStateThrow) {
  EXPECT_THROW(app::analyzeRun(shearedRun(15, 0.01, 0.0, 9), "short.h5"), cli::InputError);
  EXPECT_THROW(analysis::analyzeRun(app::analysisInput(shearedRun(15, 0.01, 0.0, 9), "short.h5")),
               analysis::AnalysisError);
  EXPECT_NO_THROW(app::analyzeRun(shearedRun(16, 0.01, 0.0, 9, "Q"), "sixteen.h5"));
  try {
    app::analyzeRun(shearedRun(15, 0.01, 0.0, 9), "short.h5");
  } catch (const cli::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'short.h5' has only 15 time-series rows"), std::string::npos) << e.what();
  }
  app::AnalysisOptions o;
  o.fromStrain = 0.9;  // 100 rows to γ = 0.99: 9 left
  EXPECT_THROW(app::analyzeRun(shearedRun(100, 0.01, 0.0, 9), "late.h5", o), cli::InputError);
  try {  // named by the parameter's value, not by a command-line flag
    app::analyzeRun(shearedRun(100, 0.01, 0.0, 9), "late.h5", o);
  } catch (const cli::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'late.h5' has fewer than 16 time-series rows from the given start of the "
                                         "steady part (strain 0.9) on"),
              std::string::npos)
        << e.what();
  }
  io::RunData empty;
  empty.params.control.procedure = "O";
  EXPECT_THROW(app::analyzeRun(empty, "empty.h5"), cli::InputError);
  // Snapshots but no sample of the state (no series row, no increment): an error, not a read
  // past the end of the series.
  io::RunData snapshotsOnly;
  snapshotsOnly.params.control.procedure = "O";
  snapshotsOnly.params.cell.n = 108;
  snapshotsOnly.snapshots = {fixture::shakenFcc(3, 0.985, 8, 0.0, 0.0)};
  EXPECT_THROW(app::analyzeRun(snapshotsOnly, "snapshots.h5"), cli::InputError);
}

// app::analysisFromJson is toJson's inverse (what the sweep reads its cached analyses with): a
// document read back and written again is the same document, for procedures D (with the
// microstructure of a snapshot), Q (with stress drops, and with none: null sizes) and S. A
// packing's state summary is not read back, so the S run's is left out here.
TEST(RunAnalysis, JsonDocumentReadsBackToTheSameDocument) {
  io::RunData d = shearedRun(200, 0.01, 0.05, 11);
  Snapshot snap = fixture::shakenFcc(3, 0.985, 8, 0.0, 0.0);
  snap.strain = 1.5;
  d.snapshots = {snap};
  io::RunData q = shearedRun(100, 1e-3, 0.0, 6, "Q");
  for (size_t k = 0; k < q.series.size(); ++k) q.series[k].mu = 0.1 + 1e-3 * double(k % 10) - (k % 10 == 0 ? 0.02 : 0.0);
  app::AnalysisOptions none;
  none.dropThreshold = 0.5;
  io::RunData s;
  s.params.control.procedure = "S";
  s.params.cell.n = 100;
  StaticDriverState st;
  for (int k = 0; k < 3; ++k) {
    Sample x;
    x.phi = 0.63 - 0.001 * k;
    s.increments.push_back(x);
    s.incrementTau.push_back(0.04 * k);
    StaticIncrementRecord r;
    r.tau = 0.04 * k, r.steps = 1000 + k, r.equilibrated = k < 2, r.flowed = k == 2;
    st.log.push_back(r);
  }
  s.series = {s.increments.back()};
  s.staticProgress = io::RunData::StaticProgress{StaticDef{}, st};
  const std::vector<analysis::RunAnalysis> cases = {app::analyzeRun(d, "d.h5"), app::analyzeRun(q, "q.h5"),
                                                     app::analyzeRun(q, "q.h5", none), app::analyzeRun(s, "s.h5")};
  ASSERT_TRUE(cases[0].microstructure);
  ASSERT_TRUE(cases[1].quasistatic && cases[1].quasistatic->drops.dmu);
  ASSERT_FALSE(cases[2].quasistatic->drops.dmu);
  ASSERT_TRUE(cases[3].statics && cases[3].statics->driver);
  for (analysis::RunAnalysis a : cases) {
    a.state.reset();
    const std::string text = app::toJson(a, "run.h5").dump(1);  // as the sweep caches it
    const analysis::RunAnalysis b = app::analysisFromJson(nlohmann::json::parse(text), "run.json");
    EXPECT_EQ(app::toJson(b, "run.h5").dump(1), text) << a.procedure;
    EXPECT_EQ(b.procedure, a.procedure);
    EXPECT_EQ(b.steady.has_value(), a.steady.has_value());
    if (a.steady) {
      EXPECT_EQ(b.steady->mu.mean, a.steady->mu.mean);
      EXPECT_EQ(b.steady->fabric.f11MinusF22.error, a.steady->fabric.f11MinusF22.error);
      EXPECT_EQ(b.steady->window.rule, a.steady->window.rule);
    }
  }
  // Not an analysis: one line naming the document.
  nlohmann::json broken = app::toJson(cases[0], "d.h5");
  broken.erase("mu_err");
  try {
    app::analysisFromJson(broken, "analysis/x.json");
    ADD_FAILURE() << "no error";
  } catch (const cli::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("analysis/x.json is not a run analysis"), std::string::npos) << e.what();
  }
  EXPECT_THROW(app::analysisFromJson(nlohmann::json::parse("{\"procedure\": \"D\"}"), "x.json"), cli::InputError);
}
