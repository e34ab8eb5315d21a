// beadpack compare: Kolmogorov-Smirnov comparison of the normal-force distributions
// f = F_N/<F_N> of two runs (paper §IV B: static S states vs slow D flow).
#include <cstdio>
#include <memory>

#include "beadpack/measure.h"
#include "beadpack/statistics.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct CompareOptions {
  std::string a, b;
  double fromStrain = 0.5;
  bool withCrystal = false;
  bool json = false;
};

/// The flags of `beadpack compare`, bound to the fields above.
void declareFlags(CLI::App* sub, CompareOptions& o) {
  sub->description("Kolmogorov-Smirnov test of the force distributions of two runs");
  sub->add_option("a", o.a, "first run or packing file")->required();
  sub->add_option("b", o.b, "second run or packing file")->required();
  sub->add_option("--from-strain", o.fromStrain, "procedure D: use snapshots from this strain on")
      ->check(cli::physical(cli::Quantity::StrainStep))->capture_default_str();
  sub->add_flag("--with-crystal", o.withCrystal,
                "procedure S: also use the increments that ended crystallised (default: the random packing's only)");
  cli::addJson(sub, o.json);
}

// The configurations that represent a run's state: procedure D (and Q), snapshots at strain ≥
// fromStrain; S, one per equilibrated τ of the random packing (increments that ended
// crystallised, Appendix C, only with withCrystal); otherwise the last snapshot.
std::vector<double> forcesOf(const io::RunData& run, double fromStrain, bool withCrystal, size_t& used,
                             size_t& crystalSkipped) {
  ContactLaw law(materialDef(run.params.material));
  std::vector<double> f;
  used = crystalSkipped = 0;
  // S: snapshot k is the equilibrated configuration of increment k (beadpack static).
  const auto* log = run.params.control.procedure == "S" && run.staticProgress ? &run.staticProgress->state.log : nullptr;
  for (size_t k = 0; k < run.snapshots.size(); ++k) {
    const Snapshot& s = run.snapshots[k];
    const bool take = run.params.control.procedure == "D" || run.params.control.procedure == "Q" || run.params.control.procedure == "imported" ? s.strain >= fromStrain
                      : run.params.control.procedure == "S" ? true
                                                    : k + 1 == run.snapshots.size();
    if (!take) continue;
    if (log && k < log->size() && (*log)[k].crystallised && !withCrystal) {
      ++crystalSkipped;
      continue;
    }
    auto g = normalisedForces(snapshotContacts(s, law));
    f.insert(f.end(), g.begin(), g.end());
    ++used;
  }
  return f;
}

int runCompare(const CompareOptions& o) {
  io::RunData ra = readRunOrFail(o.a), rb = readRunOrFail(o.b);
  size_t ua = 0, ub = 0, ca = 0, cb = 0;
  auto fa = forcesOf(ra, o.fromStrain, o.withCrystal, ua, ca), fb = forcesOf(rb, o.fromStrain, o.withCrystal, ub, cb);
  auto none = [](const std::string& f, size_t skipped) {
    return cli::InputError("'" + f + "' has no configuration with contacts to compare" +
                           (skipped ? " (its " + std::to_string(skipped) + " crystallised increments need --with-crystal)" : ""));
  };
  if (fa.empty()) throw none(o.a, ca);
  if (fb.empty()) throw none(o.b, cb);
  stats::KsResult ks = stats::kolmogorovSmirnov(fa, fb);
  auto moments = [](const std::vector<double>& f) {
    double m2 = 0;
    for (double x : f) m2 += x * x;
    return m2 / f.size();
  };
  nlohmann::json j{{"statistic", ks.statistic}, {"p_value", ks.pValue},
                   {"a", {{"file", o.a}, {"procedure", ra.params.control.procedure}, {"contacts", fa.size()}, {"snapshots", ua}, {"crystal_skipped", ca}, {"f2", moments(fa)}}},
                   {"b", {{"file", o.b}, {"procedure", rb.params.control.procedure}, {"contacts", fb.size()}, {"snapshots", ub}, {"crystal_skipped", cb}, {"f2", moments(fb)}}}};
  if (o.json) {
    cli::printJson(j);
    return 0;
  }
  std::printf("Kolmogorov-Smirnov test of f = F_N/<F_N>:\n");
  std::printf("  %s (%s): %zu contacts from %zu configurations, <f^2> = %.4f\n", o.a.c_str(), ra.params.control.procedure.c_str(), fa.size(), ua, moments(fa));
  std::printf("  %s (%s): %zu contacts from %zu configurations, <f^2> = %.4f\n", o.b.c_str(), rb.params.control.procedure.c_str(), fb.size(), ub, moments(fb));
  if (ca + cb > 0) std::printf("  left out: %zu and %zu crystallised S increments (--with-crystal uses them)\n", ca, cb);
  std::printf("  D = %.4f, p = %.3g  (%s)\n", ks.statistic, ks.pValue,
              ks.pValue < 0.01 ? "the distributions differ" : "no significant difference");
  return 0;
}
}  // namespace

void addCompare(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<CompareOptions>(app, body, "compare", declareFlags, runCompare);
}

}  // namespace bp::app
