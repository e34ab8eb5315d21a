// beadpack analyze: steady-state averages with blocking error bars (procedure D), or the
// state of a packing; and the microstructure of the stored configurations.
#include <cmath>
#include <cstdio>
#include <memory>

#include "beadpack/measure.h"
#include "beadpack/statistics.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct AnalyzeOptions {
  std::string input;
  double fromStrain = -1;
  int forceBins = 20;
  double forceMax = 5.0;
  bool json = false;
};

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
    const int k = int(f / w);
    if (k < bins) hist[k] += 1.0; else ++above;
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

int runAnalyze(const AnalyzeOptions& o) {
  io::RunData run = readRunOrFail(o.input);
  SystemDef def = systemDefFrom(run.params);
  ContactLaw law(def.material);
  nlohmann::json j;
  j["file"] = o.input;
  j["procedure"] = run.params.procedure;
  j["n"] = run.params.n;

  if (run.params.procedure == "D" || run.params.procedure == "imported") {
    const auto& S = run.series;
    if (S.size() < 16) throw cli::InputError("'" + o.input + "' has only " + std::to_string(S.size()) +
                                             " time-series rows: too few to analyse (shear longer)");
    std::vector<double> strain, mu, phi, z, dec, s12, s11, s33, f12, f1122, f33;
    for (const Sample& s : S) {
      strain.push_back(s.strain);
      mu.push_back(s.mu);
      phi.push_back(s.phi);
      z.push_back(s.z);
      const double gd = run.params.inertia > 0 ? run.params.inertia : s.shearRate;
      dec.push_back(gd != 0 ? s.fluctEnergy / (gd * gd) : 0.0);
      s12.push_back(-s.stress.xy);
      s11.push_back(s.stress.xx / run.params.pressure);
      s33.push_back(s.stress.zz / run.params.pressure);
      f12.push_back(s.fabric.xy);
      f1122.push_back(s.fabric.xx - s.fabric.yy);
      f33.push_back(s.fabric.zz - 1.0 / 3.0);
    }
    size_t start = 0;
    bool found = true;
    if (o.fromStrain >= 0) {
      while (start < S.size() && strain[start] < o.fromStrain) ++start;
      if (S.size() - start < 16) throw cli::InputError("fewer than 16 samples after --from-strain");
    } else {
      start = stats::steadyStart({s12, phi, z, dec}, 2.5, found);
    }
    auto tail = [&](const std::vector<double>& x) { return std::vector<double>(x.begin() + start, x.end()); };
    auto put = [&](const char* key, const char* errKey, const std::vector<double>& x) {
      Averaged a = averaged(tail(x));
      j[key] = a.mean;
      if (errKey) j[errKey] = a.error;
      return a;
    };
    Averaged amu = put("mu", "mu_err", mu);
    put("phi", "phi_err", phi);
    put("z", "z_err", z);
    put("fluct_energy", "fluct_energy_err", dec);
    put("sigma11", "sigma11_err", s11);
    put("sigma33", "sigma33_err", s33);
    auto mt = tail(mu);
    j["dmu_over_mu"] = stats::standardDeviation(mt) / amu.mean;
    j["mu_top_percentile"] = stats::topFractionMean(mt, 0.01);
    auto pt = tail(phi);
    j["dphi_over_phi"] = stats::standardDeviation(pt) / stats::mean(pt);
    std::vector<double> pn(13, 0.0);
    for (size_t k = start; k < S.size(); ++k)
      for (int n = 0; n < 13; ++n) pn[n] += S[k].pn[n] / double(S.size() - start);
    j["p_n"] = pn;
    Averaged a12 = averaged(tail(f12)), a1122 = averaged(tail(f1122)), a33 = averaged(tail(f33));
    j["fabric"] = {{"F12", a12.mean}, {"F12_err", a12.error}, {"F11_F22", a1122.mean}, {"F11_F22_err", a1122.error},
                   {"F33", a33.mean}, {"F33_err", a33.error}};
    j["steady_from_strain"] = strain[start];
    j["steady_detected"] = found;
    j["samples_used"] = S.size() - start;
    j["strain_range"] = {strain.front(), strain.back()};
    j["inertia"] = run.params.inertia;
    std::vector<const Snapshot*> snaps;
    for (const Snapshot& s : run.snapshots)
      if (s.strain >= strain[start]) snaps.push_back(&s);
    if (!snaps.empty()) j["microstructure"] = microstructure(snaps, law, o.forceBins, o.forceMax);
  } else {
    if (run.series.empty() && run.snapshots.empty())
      throw cli::InputError("'" + o.input + "' holds no state to analyse");
    const Sample& s = !run.increments.empty() ? run.increments.back() : run.series.back();
    j.update(stateSummary(s));
    if (!run.snapshots.empty()) j["microstructure"] = microstructure({&run.snapshots.back()}, law, o.forceBins, o.forceMax);
  }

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
  sub->add_option("--from-strain", o->fromStrain, "start of the steady part (default: detected)")->check(cli::nonNegative());
  sub->add_option("--force-bins", o->forceBins, "bins of the force distribution")->check(CLI::Range(2, 10000))->capture_default_str();
  sub->add_option("--force-max", o->forceMax, "upper end of the force histogram, in units of <F_N>")
      ->check(cli::positive())->capture_default_str();
  sub->add_flag("--json", o->json, "print results as JSON on stdout");
  sub->callback([o, &body] { body = [o] { return runAnalyze(*o); }; });
}

}  // namespace bp::app
