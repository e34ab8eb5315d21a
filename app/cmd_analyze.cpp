// beadpack analyze: steady-state averages with blocking error bars (procedure D), or the
// state of a packing; and the microstructure of the stored configurations.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "analysis.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct AnalyzeOptions {
  std::string input;
  double fromStrain = -1;
  int forceBins = 20;
  double forceMax = 5.0;
  double dropThreshold = 1e-4;
  bool json = false;
  bool noMicrostructure = false;
};

/// The flags of `beadpack analyze`, bound to the fields above.
void declareFlags(CLI::App* sub, AnalyzeOptions& o) {
  sub->description("Steady-state averages with blocking error bars, microstructure");
  sub->add_option("file", o.input, "run or packing file")->required();
  sub->add_option("--from-strain", o.fromStrain, "start of the steady part (default: detected)")->check(cli::physical(cli::Quantity::StrainStep));
  sub->add_option("--force-bins", o.forceBins, "bins of the force distribution")->check(CLI::Range(2, 10000))->capture_default_str();
  sub->add_option("--force-max", o.forceMax, "upper end of the force histogram, in units of <F_N>")
      ->check(cli::physical(cli::Quantity::ForceRatio))->capture_default_str();
  sub->add_option("--drop-threshold", o.dropThreshold, "procedure Q: a fall of mu larger than this is a stress drop")
      ->check(cli::physical(cli::Quantity::Friction))->capture_default_str();
  sub->add_flag("--no-microstructure", o.noMicrostructure,
                "skip the per-snapshot analyses (forces, fabric, bond order): fast on runs with many snapshots");
  cli::addJson(sub, o.json);
}

int runAnalyze(const AnalyzeOptions& o) {
  io::RunData run = readRunOrFail(o.input);
  AnalysisOptions ao;
  ao.fromStrain = o.fromStrain;
  ao.forceBins = o.forceBins;
  ao.forceMax = o.forceMax;
  ao.dropThreshold = o.dropThreshold;
  ao.microstructure = !o.noMicrostructure;
  const analysis::RunAnalysis a = analyzeRun(run, o.input, ao);
  if (o.json) {
    cli::printJson(toJson(a, o.input));
    return 0;
  }
  std::printf("%s: procedure %s, N = %u\n", o.input.c_str(), run.params.control.procedure.c_str(), run.params.cell.n);
  const std::array<double, 13>* pn = nullptr;
  if (a.steady) {
    const analysis::SteadyState& s = *a.steady;
    std::printf("  steady state from strain %.3f%s (%zu samples)\n", s.window.fromStrain,
                s.window.detected ? "" : " (no trend-free window found: run longer)", s.window.samples);
    std::printf("  mu*              %.4f ± %.4f   (dmu/mu %.3f, top-percentile mean %.4f)\n", s.mu.mean, s.mu.error,
                s.dmuOverMu, s.muTopPercentile);
    std::printf("  Phi              %.5f ± %.5f\n", s.phi.mean, s.phi.error);
    std::printf("  z                %.4f ± %.4f\n", s.z.mean, s.z.error);
    std::printf("  de_c/(m a² g²)   %.4g ± %.2g\n", s.fluctEnergy.mean, s.fluctEnergy.error);
    std::printf("  sigma11/P        %.4f ± %.4f,  sigma33/P %.4f ± %.4f\n", s.sigma11.mean, s.sigma11.error,
                s.sigma33.mean, s.sigma33.error);
    std::printf("  fabric F12 %.4f, F11-F22 %.4f, F33-1/3 %.4f\n", s.fabric.f12.mean, s.fabric.f11MinusF22.mean,
                s.fabric.f33MinusThird.mean);
    pn = &s.pn;
  } else {
    const Sample& s = *a.state;
    std::printf("  Phi %.5f   z %.4f   z* %.4f   rattlers %.4f\n", s.phi, s.z, s.zBackbone, s.pn[0]);
    pn = &s.pn;
  }
  if (a.quasistatic) {
    const analysis::IterationStats& q = a.quasistatic->window;
    const analysis::StressDropSummary& sd = a.quasistatic->drops;
    std::printf("  FIRE iterations  %.0f per elastic step, %.0f per plastic step; %zu not converged\n", q.elasticMean,
                q.plasticMean, q.notConverged);
    std::printf("  stress drops     %zu in the steady part (%.1f per unit strain, dmu > %g)", sd.count, sd.perUnitStrain,
                sd.thresholdDmu);
    if (sd.count > 0)
      std::printf(": dmu mean %.2e, max %.2e; energy released %.2e per bead; %.1f beads moved", sd.dmu->mean,
                  sd.dmu->max, sd.energyReleasedPerBead->mean, sd.movedBeads->mean);
    std::printf("\n");
  }
  std::printf("  p_n:");
  for (int n = 0; n < 13; ++n) std::printf(" %.3f", (*pn)[n]);
  std::printf("\n");
  if (a.microstructure) {
    const analysis::Microstructure& m = *a.microstructure;
    std::printf("  bond order: Q6 %.3f, fcc-like %.1f %%, hcp-like %.1f %%%s\n", m.bondOrder.q6Mean,
                100 * m.bondOrder.fccFraction, 100 * m.bondOrder.hcpFraction,
                m.bondOrder.crystallised ? "  CRYSTALLISED" : "");
    std::printf("  force distribution over %zu contacts; <f^2> = %.3f\n", m.forces.contacts, m.forces.f2);
  }
  return 0;
}
}  // namespace

void addAnalyze(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<AnalyzeOptions>(app, body, "analyze", declareFlags, runAnalyze);
}

}  // namespace bp::app
