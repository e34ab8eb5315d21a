// beadpack analyze: steady-state averages with blocking error bars (procedure D), or the
// state of a packing; and the microstructure of the stored configurations.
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

int runAnalyze(const AnalyzeOptions& o) {
  io::RunData run = readRunOrFail(o.input);
  AnalysisOptions ao;
  ao.fromStrain = o.fromStrain;
  ao.forceBins = o.forceBins;
  ao.forceMax = o.forceMax;
  ao.dropThreshold = o.dropThreshold;
  ao.microstructure = !o.noMicrostructure;
  nlohmann::json j = analyzeRun(run, o.input, ao);
  if (o.json) {
    cli::printJson(j);
    return 0;
  }
  std::printf("%s: procedure %s, N = %u\n", o.input.c_str(), run.params.procedure.c_str(), run.params.n);
  if (j.contains("mu_err")) {
    std::printf("  steady state from strain %.3f%s (%zu samples)\n", j["steady_from_strain"].get<double>(),
                j["steady_detected"].get<bool>() ? "" : " (no trend-free window found: run longer)",
                j["samples_used"].get<size_t>());
    std::printf("  mu*              %.4f ± %.4f   (dmu/mu %.3f, top-percentile mean %.4f)\n", j["mu"].get<double>(),
                j["mu_err"].get<double>(), j["dmu_over_mu"].get<double>(), j["mu_top_percentile"].get<double>());
    std::printf("  Phi              %.5f ± %.5f\n", j["phi"].get<double>(), j["phi_err"].get<double>());
    std::printf("  z                %.4f ± %.4f\n", j["z"].get<double>(), j["z_err"].get<double>());
    std::printf("  de_c/(m a² g²)   %.4g ± %.2g\n", j["fluct_energy"].get<double>(), j["fluct_energy_err"].get<double>());
    std::printf("  sigma11/P        %.4f ± %.4f,  sigma33/P %.4f ± %.4f\n", j["sigma11"].get<double>(),
                j["sigma11_err"].get<double>(), j["sigma33"].get<double>(), j["sigma33_err"].get<double>());
    std::printf("  fabric F12 %.4f, F11-F22 %.4f, F33-1/3 %.4f\n", j["fabric"]["F12"].get<double>(),
                j["fabric"]["F11_F22"].get<double>(), j["fabric"]["F33"].get<double>());
  } else {
    std::printf("  Phi %.5f   z %.4f   z* %.4f   rattlers %.4f\n", j["phi"].get<double>(), j["z"].get<double>(),
                j["z_backbone"].get<double>(), j["rattlers"].get<double>());
  }
  if (j.contains("stress_drops")) {
    const auto& q = j["quasistatic"];
    const auto& sd = j["stress_drops"];
    std::printf("  FIRE iterations  %.0f per elastic step, %.0f per plastic step; %zu not converged\n",
                q["iterations_elastic_mean"].get<double>(), q["iterations_plastic_mean"].get<double>(),
                q["not_converged"].get<size_t>());
    std::printf("  stress drops     %zu in the steady part (%.1f per unit strain, dmu > %g)", sd["count"].get<size_t>(),
                sd["per_unit_strain"].get<double>(), sd["threshold_dmu"].get<double>());
    if (sd["count"].get<size_t>() > 0)
      std::printf(": dmu mean %.2e, max %.2e; energy released %.2e per bead; %.1f beads moved",
                  sd["dmu"]["mean"].get<double>(), sd["dmu"]["max"].get<double>(),
                  sd["energy_released_per_bead"]["mean"].get<double>(), sd["moved_beads"]["mean"].get<double>());
    std::printf("\n");
  }
  const auto& pn = j["p_n"];
  std::printf("  p_n:");
  for (int n = 0; n < 13; ++n) std::printf(" %.3f", pn[n].get<double>());
  std::printf("\n");
  if (j.contains("microstructure")) {
    const auto& m = j["microstructure"];
    std::printf("  bond order: Q6 %.3f, fcc-like %.1f %%, hcp-like %.1f %%%s\n", m["bond_order"]["Q6_mean"].get<double>(),
                100 * m["bond_order"]["fcc_fraction"].get<double>(), 100 * m["bond_order"]["hcp_fraction"].get<double>(),
                m["bond_order"]["crystallised"].get<bool>() ? "  CRYSTALLISED" : "");
    std::printf("  force distribution over %zu contacts; <f^2> = %.3f\n", m["force_distribution"]["contacts"].get<size_t>(),
                m["force_distribution"]["moments"]["f2"].get<double>());
  }
  return 0;
}
}  // namespace

void addAnalyze(CLI::App& app, cli::CommandBody& body) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* sub = app.add_subcommand("analyze", "Steady-state averages with blocking error bars, microstructure");
  sub->add_option("file", o->input, "run or packing file")->required();
  sub->add_option("--from-strain", o->fromStrain, "start of the steady part (default: detected)")->check(cli::physical(cli::Quantity::StrainStep));
  sub->add_option("--force-bins", o->forceBins, "bins of the force distribution")->check(CLI::Range(2, 10000))->capture_default_str();
  sub->add_option("--force-max", o->forceMax, "upper end of the force histogram, in units of <F_N>")
      ->check(cli::physical(cli::Quantity::ForceRatio))->capture_default_str();
  sub->add_option("--drop-threshold", o->dropThreshold, "procedure Q: a fall of mu larger than this is a stress drop")
      ->check(cli::physical(cli::Quantity::Friction))->capture_default_str();
  sub->add_flag("--no-microstructure", o->noMicrostructure,
                "skip the per-snapshot analyses (forces, fabric, bond order): fast on runs with many snapshots");
  cli::addJson(sub, o->json);
  sub->callback([o, &body] { body = [o] { return runAnalyze(*o); }; });
}

}  // namespace bp::app
