// The report of a sweep (app/sweep_report.h): DIR/report.md — the tables in the layout of the
// paper's Tables III-IX next to its values (beadpack/reference/paper.h), the fits of Eqs. 12
// and 17, the size effects (Eqs. 11, 14, 20) — and DIR/report.json with the same results.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <set>
#include <sstream>

#include "beadpack/reference/paper.h"
#include "run_common.h"
#include "sweep_report.h"

namespace bp::app::sweep {

namespace ref = bp::reference;

int paperKappa(double kappa) {
  return std::abs(std::log(kappa / ref::kKappa1)) <= std::abs(std::log(kappa / ref::kKappa2)) ? 0 : 1;
}
std::string kappaName(int k) { return "κ" + std::to_string(k + 1) + " = " + fmtI(ref::kKappa[k]); }

std::string expText(double v) {
  const int e = int(std::floor(std::log10(v)));
  char b[48];
  std::snprintf(b, sizeof b, "%ge%d", v / std::pow(10.0, e), e);
  return b;
}

namespace {

bool sameI(double a, double b) { return std::abs(a / b - 1) < 0.01; }

/// The Table IV row at (I, N), or null (Table IV is at κ1 only: k = 0).
const ref::SteadyStateBySize* tableIVRow(double I, unsigned n, int k) {
  if (k == 0)
    for (const auto& t : ref::kTable4)
      if (sameI(t.inertia, I) && t.n == n) return &t;
  return nullptr;
}

/// The paper's μ* at I for κ: Table IV where (I, N) match at κ1, else Table III (exact, or
/// interpolated as a power law in μ* − μ0 between the bracketing entries); at I = 0 (the Q
/// point) μ0* of Table V.
struct Ref { double value = NAN, err = NAN; std::string source; };
Ref paperMu(double I, unsigned n, double kappa) {
  const int k = paperKappa(kappa);
  if (I == 0) return {ref::kTable5[k].p0, ref::kTable5[k].e0, "Table V μ0*"};  // the Q point
  if (const auto* t = tableIVRow(I, n, k)) return {t->mu, ref::kTable4MuErr, "Table IV"};
  auto mu = [&](const ref::MuAtInertia& t) { return k == 0 ? t.mu1 : t.mu2; };
  auto er = [&](const ref::MuAtInertia& t) { return k == 0 ? t.err1 : t.err2; };
  for (const auto& t : ref::kTable3)
    if (sameI(t.inertia, I)) return {mu(t), er(t), "Table III"};
  for (size_t i = 0; i + 1 < std::size(ref::kTable3); ++i) {
    const auto &a = ref::kTable3[i], &b = ref::kTable3[i + 1];
    if (I > a.inertia && I < b.inertia) {
      const double m0 = ref::kTable5[k].p0, s = std::log(I / a.inertia) / std::log(b.inertia / a.inertia);
      const double v = m0 + std::exp((1 - s) * std::log(mu(a) - m0) + s * std::log(mu(b) - m0));
      return {v, (1 - s) * er(a) + s * er(b), "Table III interp."};
    }
  }
  return {NAN, NAN, "—"};
}
/// The paper's Φ at I: Table IV at κ1 where (I, N) match, else Eq. 17 with Table VI (at I = 0,
/// the Q point: Φ0 of Table VI).
Ref paperPhi(double I, unsigned n, double kappa) {
  const int k = paperKappa(kappa);
  if (I == 0) return {ref::kTable6[k].p0, ref::kTable6[k].e0, "Table VI Φ0"};  // the Q point
  if (const auto* t = tableIVRow(I, n, k)) return {t->phi, ref::kPhiErr, "Table IV"};
  return {ref::eq17Phi(I, ref::kTable6[k]), ref::kPhiErr,
          I <= ref::kFitMaxInertia ? "Eq. 17" : "Eq. 17 (I > " + fmtI(ref::kFitMaxInertia) + ")"};
}

/// Weighted mean over seeds; error max(√(1/Σw), seed-to-seed SD/√n).
std::pair<double, double> combine(const std::vector<double>& v, const std::vector<double>& e) {
  if (v.size() == 1) return {v[0], e[0]};
  double sw = 0, swx = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const double w = 1.0 / std::max(e[i] * e[i], 1e-30);
    sw += w;
    swx += w * v[i];
  }
  const double m = swx / sw;
  double var = 0, mean = 0;
  for (double x : v) mean += x / v.size();
  for (double x : v) var += (x - mean) * (x - mean) / (v.size() - 1);
  return {m, std::max(std::sqrt(1.0 / sw), std::sqrt(var / v.size()))};
}

std::string f4(double v, int dec = 4) {
  if (!std::isfinite(v)) return "—";
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", dec, v);
  return b;
}
std::string pm(double v, double e, int dec = 4) { return f4(v, dec) + " ± " + f4(e, dec); }
std::string sigmas(double ours, double oe, double paper, double pe) {
  if (!std::isfinite(paper) || !std::isfinite(ours) || !std::isfinite(oe)) return "—";
  const double s = std::sqrt(oe * oe + (std::isfinite(pe) ? pe * pe : 0.0));
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f σ", s > 0 ? (ours - paper) / s : 0.0);
  return b;
}
std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", v);
  return b;
}

/// Which D points a fit of Eq. 12/17 uses: I ≤ 0.01 when that leaves ≥ 4 points (one degree
/// of freedom), else the 4 lowest, else all 3. `extra` points outside the list (the Q point,
/// 1) count towards those numbers.
std::vector<size_t> fitSelection(const std::vector<Row>& rows, std::string& why, size_t extra = 0) {
  std::vector<size_t> idx(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return rows[a].inertia < rows[b].inertia; });
  std::vector<size_t> low;
  const std::string lim = fmtI(ref::kFitMaxInertia);
  const std::string plus = extra ? " (+ the Q point)" : "";
  for (size_t i : idx)
    if (rows[i].inertia <= ref::kFitMaxInertia * (1 + 1e-9)) low.push_back(i);
  if (low.size() + extra >= 4) {
    why = "the " + std::to_string(low.size()) + " points with I ≤ " + lim + " (the paper's range)" + plus;
    return low;
  }
  if (idx.size() + extra < 3) {
    why = "not enough points (" + std::to_string(idx.size() + extra) + " < 3 for three parameters)";
    return {};
  }
  const size_t k = std::min<size_t>(4 - extra, idx.size());
  std::vector<size_t> sel(idx.begin(), idx.begin() + k);
  why = "the " + std::to_string(k) + " lowest I (" + fmtI(rows[sel.front()].inertia) + " … " +
        fmtI(rows[sel.back()].inertia) + ")" + plus + ": only " + std::to_string(low.size()) +
        " point(s) have I ≤ " + lim + ", fewer than the 4 a three-parameter fit needs for one degree of freedom; "
        "points above I = " + lim + " bias the fit (the paper notes Eq. 12 is not accurate there)";
  return sel;
}

// ---------------------------------------------------------------------------------------
// Reading the folder
// ---------------------------------------------------------------------------------------
/// One seed's analysis of a point and the strain its run was to reach.
struct SeedAnalysis {
  CachedAnalysis c;
  double strainTarget = 0;
};

/// One (N, I) row from the analyses of its seeds.
Row averageRow(unsigned n, double inertia, const std::vector<SeedAnalysis>& js) {
  Row r;
  r.n = n;
  r.inertia = inertia;
  r.seeds = int(js.size());
  auto comb = [&](const analysis::Estimate analysis::SteadyState::*e, double& v, double& err) {
    std::vector<double> a, b;
    for (auto& j : js) a.push_back((j.c.steady().*e).mean), b.push_back((j.c.steady().*e).error);
    std::tie(v, err) = combine(a, b);
  };
  auto combF = [&](const analysis::Estimate analysis::FabricEstimate::*e, double& v, double& err) {
    std::vector<double> a, b;
    for (auto& j : js) a.push_back((j.c.steady().fabric.*e).mean), b.push_back((j.c.steady().fabric.*e).error);
    std::tie(v, err) = combine(a, b);
  };
  comb(&analysis::SteadyState::mu, r.mu, r.muErr);
  comb(&analysis::SteadyState::phi, r.phi, r.phiErr);
  comb(&analysis::SteadyState::z, r.z, r.zErr);
  combF(&analysis::FabricEstimate::f12, r.f12, r.f12Err);
  combF(&analysis::FabricEstimate::f11MinusF22, r.f1122, r.f1122Err);
  combF(&analysis::FabricEstimate::f33MinusThird, r.f33, r.f33Err);
  r.pn.assign(13, 0.0);
  for (auto& j : js) {
    const analysis::SteadyState& st = j.c.steady();
    r.dmu += st.dmuOverMu / js.size();
    r.mu100 += st.muTopPercentile / js.size();
    r.dphi += st.dphiOverPhi / js.size();
    r.strain += j.strainTarget / js.size();
    r.steadyFrom = std::max(r.steadyFrom, st.window.fromStrain);
    r.steady = r.steady && st.window.detected;
    r.wall += j.c.wallSeconds;
    r.steps += j.c.steps;
    for (int k = 0; k < 13; ++k) r.pn[k] += st.pn[k] / js.size();
  }
  return r;
}

/// The Q row of one N from the analyses of its seeds' Q runs (`analyze` on a Q run adds the
/// minimiser's cost and the stress drops, analysis::QuasistaticAnalysis).
Row averageQRow(unsigned n, double dgamma, const std::vector<SeedAnalysis>& js) {
  Row r = averageRow(n, 0.0, js);
  r.q = true;
  r.dgamma = dgamma;
  for (auto& j : js) {
    const analysis::QuasistaticAnalysis& q = j.c.analysis.quasistatic.value();
    const analysis::StressDropSummary& d = q.drops;
    r.notConverged += double(q.wholeRun.notConverged);
    r.qSteps += double(q.wholeRun.elasticSteps) + double(q.wholeRun.plasticSteps);
    r.iterElastic += q.wholeRun.elasticMean / js.size();
    r.iterPlastic += q.wholeRun.plasticMean / js.size();
    r.drops += double(d.count);
    r.dropsPerStrain += d.perUnitStrain / js.size();
    if (d.dmu) r.dropDmu += d.dmu->mean / js.size();
  }
  return r;
}

/// The procedure-Q runs of the manifest (--quasistatic): finished ones into C.qrows (averaged
/// over seeds per N), the others into C.pending.
void collectQ(const Folder& F, Collected& C) {
  std::map<unsigned, std::vector<SeedAnalysis>> byN;
  std::map<unsigned, double> dgamma;
  for (const QPoint& q : manifestQPoints(C.manifest)) {
    const fs::path qp = F.quasistatic(q);
    if (!fs::exists(qp)) {
      C.pending.push_back(q.name() + ": not started");
      continue;
    }
    io::RunData run = readRunOrFail(qp.string());
    checkBelongsQ(run, qp, q, C.kappa, C.zeta);
    const double reached = run.checkpoint->strain;
    if (reached < q.strain - 1e-9) {
      char b[128];
      std::snprintf(b, sizeof b, ": at strain %.4f of %.4f (resume with beadpack sweep --quasistatic)", reached, q.strain);
      C.pending.push_back(q.name() + b);
      continue;
    }
    const CachedAnalysis a = qAnalysis(F, q, run);
    byN[q.n].push_back({a, q.strain});
    dgamma[q.n] = q.dgamma;
    C.qWallTotal += a.wallSeconds;
  }
  for (auto& [n, js] : byN) C.qrows.push_back(averageQRow(n, dgamma[n], js));
}

/// The packings' summaries and the procedure-S results of the folder.
void collectPackings(const Folder& F, const std::set<std::pair<unsigned, unsigned long long>>& packs, Collected& C) {
  for (auto [n, seed] : packs) {
    const fs::path pp = F.packing(n, seed);
    if (fs::exists(pp)) {
      io::RunData d = readRunOrFail(pp.string());
      auto j = nlohmann::json::parse(d.resultsJson, nullptr, false);
      if (!j.is_discarded()) C.packings[packName(n, seed)] = j;
    }
    const fs::path sp = F.statics(n, seed);
    if (fs::exists(sp)) {
      io::RunData d = readRunOrFail(sp.string());
      auto j = nlohmann::json::parse(d.resultsJson, nullptr, false);
      if (!j.is_discarded() && j.contains("mu_stat"))
        C.statics.push_back({n, seed, j["mu_stat"].get<double>(), j.value("complete", false)});
    }
  }
}

Collected collect(const Folder& F, double discard) {
  Collected C;
  if (!fs::exists(F.manifest()))
    throw cli::InputError(F.dir.string() + " holds no sweep (no sweep.json): run 'beadpack sweep -o " +
                          F.dir.string() + "' first");
  C.manifest = readJsonFile(F.manifest());
  C.kappa = C.manifest["kappa"].get<double>();
  C.zeta = C.manifest["zeta"].get<double>();
  std::map<std::pair<unsigned, double>, std::vector<SeedAnalysis>> byPoint;
  std::set<std::pair<unsigned, unsigned long long>> packs;
  for (const Point& p : manifestPoints(C.manifest)) {
    packs.insert({p.n, p.seed});
    const fs::path rp = F.run(p);
    if (!fs::exists(rp)) {
      C.pending.push_back(p.name() + ": not started");
      continue;
    }
    io::RunData run = readRunOrFail(rp.string());
    checkBelongs(run, rp, p.n, p.seed, C.kappa, C.zeta, p.inertia);
    const double reached = run.checkpoint ? run.checkpoint->strain : 0.0;
    if (reached < p.strain - 1e-9) {
      char b[128];
      std::snprintf(b, sizeof b, ": at strain %.3f of %.3f (resume with beadpack sweep)", reached, p.strain);
      C.pending.push_back(p.name() + b);
      continue;
    }
    const CachedAnalysis a = pointAnalysis(F, p, run, discard);
    byPoint[{p.n, p.inertia}].push_back({a, p.strain});
    C.wallTotal += a.wallSeconds;
    C.stepsTotal += a.steps;
  }
  for (auto& [key, js] : byPoint) C.rows.push_back(averageRow(key.first, key.second, js));
  std::sort(C.rows.begin(), C.rows.end(), [](const Row& a, const Row& b) {
    return a.n != b.n ? a.n < b.n : a.inertia < b.inertia;
  });
  for (const QPoint& q : manifestQPoints(C.manifest)) packs.insert({q.n, q.seed});
  collectQ(F, C);
  collectPackings(F, packs, C);
  return C;
}

}  // namespace

const Row* qRowOf(const Collected& C, unsigned n) {
  for (const Row& r : C.qrows)
    if (r.n == n) return &r;
  return nullptr;
}

namespace {

/// The rows of the tables: per N, the Q row (I = 0) first, then the D rows by I.
std::vector<const Row*> tableRows(const Collected& C) {
  std::set<unsigned> sizes;
  for (const Row& r : C.rows) sizes.insert(r.n);
  for (const Row& r : C.qrows) sizes.insert(r.n);
  std::vector<const Row*> out;
  for (unsigned n : sizes) {
    if (const Row* q = qRowOf(C, n)) out.push_back(q);
    for (const Row& r : C.rows)
      if (r.n == n) out.push_back(&r);
  }
  return out;
}
/// I as the tables write it: "0 (Q)" for the Q row.
std::string iText(const Row& r) { return r.q ? "0 (Q)" : fmtI(r.inertia); }

std::vector<Row> rowsOfSize(const Collected& C, unsigned n) {
  std::vector<Row> rs;
  for (const Row& r : C.rows)
    if (r.n == n) rs.push_back(r);
  return rs;
}

/// y = y0 + c x^α on points that may include x = 0, where the law is y0: the Q point at I = 0
/// in Eq. 12 (μ0) and Eq. 17 (1/Φ0). fit::fitPowerLaw needs x > 0 (its gradient has ln x), so
/// this is fit::leastSquares with the x = 0 limit written out (x^α → 0, c x^α ln x → 0 for
/// α > 0) and fitPowerLaw's start: a scan of α with y0 and c linear.
fit::FitResult fitPowerLawWithZero(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& sigma) {
  auto xa = [](double xx, double a) { return xx > 0 ? std::pow(xx, a) : 0.0; };
  double best = INFINITY, y00 = y[0], c0 = 0, al0 = 0.4;
  for (double al = 0.02; al <= 3.0; al += 0.02) {
    double sw = 0, sg = 0, sy = 0, sgg = 0, sgy = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double w = 1 / (sigma[i] * sigma[i]), g = xa(x[i], al);
      sw += w, sg += w * g, sy += w * y[i], sgg += w * g * g, sgy += w * g * y[i];
    }
    const double det = sw * sgg - sg * sg;
    if (!(std::abs(det) > 0)) continue;
    const double c = (sw * sgy - sg * sy) / det, a = (sy - c * sg) / sw;
    double chi2 = 0;
    for (size_t i = 0; i < x.size(); ++i) chi2 += std::pow((y[i] - a - c * xa(x[i], al)) / sigma[i], 2);
    if (chi2 < best) best = chi2, y00 = a, c0 = c, al0 = al;
  }
  fit::Model m;
  m.value = [xa](double xx, const std::vector<double>& p) { return p[0] + p[1] * xa(xx, p[2]); };
  m.gradient = [xa](double xx, const std::vector<double>& p) {
    const double g = xa(xx, p[2]);
    return std::vector<double>{1.0, g, xx > 0 ? p[1] * g * std::log(xx) : 0.0};
  };
  return fit::leastSquares(m, x, y, sigma, {y00, c0, al0});
}

/// Eq. 12 and Eq. 17 of size n with the Q row as a point at I = 0 (the report's choice; see
/// docs/validation.md, "Sweep"): the same D points as the fit without Q (fitSelection, the Q
/// point counted), weights 1/σ² with the Q run's blocking errors.
void fitWithQ(const std::vector<Row>& rs, const Row& q, FitOut& fo) {
  auto sel = fitSelection(rs, fo.qWhy, 1);
  if (sel.empty()) return;
  std::vector<double> x{0.0}, mu{q.mu}, me{std::max(q.muErr, 1e-6)}, u{1 / q.phi},
      ue{std::max(q.phiErr, 1e-7) / (q.phi * q.phi)};
  for (size_t i : sel) {
    x.push_back(rs[i].inertia);
    mu.push_back(rs[i].mu);
    me.push_back(std::max(rs[i].muErr, 1e-6));
    u.push_back(1 / rs[i].phi);
    ue.push_back(std::max(rs[i].phiErr, 1e-7) / (rs[i].phi * rs[i].phi));
  }
  try {
    fo.muQ = fitPowerLawWithZero(x, mu, me);
    fo.phiQ.inverse = fitPowerLawWithZero(x, u, ue);
    const double u0 = fo.phiQ.inverse.params[0];
    fo.phiQ.y0 = 1 / u0;
    fo.phiQ.y0Err = fo.phiQ.inverse.errors[0] / (u0 * u0);
    fo.phiQ.y0ScaledErr = fo.phiQ.inverse.scaledErrors[0] / (u0 * u0);
    fo.qOk = true;
    fo.qLo = *std::min_element(x.begin() + 1, x.end());
    fo.qHi = *std::max_element(x.begin() + 1, x.end());
  } catch (const std::exception& e) {
    fo.qWhy += std::string(" — fit failed: ") + e.what();
  }
}

/// The fits of every N (Eq. 12 to μ*, Eq. 17 to Φ, the F12 power law) on fitSelection's points,
/// and with the Q point where there is one.
FitsByN fitAll(const Collected& C) {
  std::set<unsigned> sizes;
  for (const Row& r : C.rows) sizes.insert(r.n);
  for (const Row& r : C.qrows) sizes.insert(r.n);
  FitsByN fits;
  for (unsigned n : sizes) {
    const std::vector<Row> rs = rowsOfSize(C, n);
    FitOut fo;
    auto sel = fitSelection(rs, fo.why);
    if (!sel.empty()) {
      std::vector<double> x, mu, me, ph, pe, f, fe;
      for (size_t i : sel) {
        x.push_back(rs[i].inertia);
        mu.push_back(rs[i].mu);
        me.push_back(std::max(rs[i].muErr, 1e-6));
        ph.push_back(rs[i].phi);
        pe.push_back(std::max(rs[i].phiErr, 1e-7));
        f.push_back(std::abs(rs[i].f12));
        fe.push_back(std::max(rs[i].f12Err, 1e-7));
      }
      try {
        fo.mu = fit::fitPowerLaw(x, mu, me);
        fo.phi = fit::fitInversePowerLaw(x, ph, pe);
        fo.f12 = fit::fitPowerLaw(x, f, fe);
        fo.ok = true;
        fo.lo = x.front();
        fo.hi = x.back();
      } catch (const std::exception& e) {
        fo.why += std::string(" — fit failed: ") + e.what();
      }
    }
    if (const Row* q = qRowOf(C, n)) fitWithQ(rs, *q, fo);
    fits[n] = fo;
  }
  return fits;
}

// ---------------------------------------------------------------------------------------
// The sections of report.md
// ---------------------------------------------------------------------------------------
std::string nowText() {
  std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return b;
}

void writeHeader(std::ostream& md, const Folder& F, const Collected& C, const std::string& command, int k) {
  md << "# beadpack sweep report\n\n";
  md << "Folder `" << F.dir.string() << "`, written " << nowText() << " by beadpack " << kVersion << ".\n";
  if (!command.empty()) md << "Command: `" << command << "`.\n";
  md << "\nκ = " << fmtI(C.kappa) << ", ζ = " << fmtI(C.zeta) << ", σ22 = P, procedure D from procedure-O packings. "
     << "Paper values are for " << kappaName(k) << " (the paper's stiffness level nearest to ours).\n";
  if (C.rows.empty()) md << "\n**No finished points yet.**\n";
  if (!C.pending.empty()) {
    md << "\nNot finished (left out below):\n\n";
    for (auto& s : C.pending) md << "- " << s << "\n";
  }
  if (C.wallTotal > 0)
    md << "\nCompute: " << sci(C.stepsTotal) << " steps of procedure D in " << cli::formatDuration(C.wallTotal)
       << " of wall time (packings not included).\n";
  if (C.qWallTotal > 0)
    md << "Procedure Q: " << cli::formatDuration(C.qWallTotal) << " of wall time (last session of each Q run).\n";
}

void writePackings(std::ostream& md, const Collected& C) {
  if (C.packings.empty()) return;
  md << "\n## Packings (procedure O)\n\n| packing | Φ_iso | z | z* | rattlers | equilibrated | steps |\n|---|---|---|---|---|---|---|\n";
  for (auto& [name, j] : C.packings)
    md << "| " << name << " | " << f4(j.value("phi", NAN), 5) << " | " << f4(j.value("z", NAN), 3) << " | "
       << f4(j.value("z_backbone", NAN), 3) << " | " << f4(j.value("rattlers", NAN), 4) << " | "
       << (j.value("equilibrated", false) ? "yes" : "NO") << " | " << j.value("steps", 0) << " |\n";
  md << "\nPaper: Φ_iso = " << f4(ref::kIsoPhiInf) << " − " << f4(ref::kIsoPhiK, 2) << "/√N, z* ≈ "
     << f4(ref::kIsoBackboneZLo, 1) << "–" << f4(ref::kIsoBackboneZHi, 1) << ".\n";
}

/// The steady states in Table IV's layout, next to paperMu / paperPhi.
void writeSteadyStates(std::ostream& md, const Collected& C, double discard) {
  md << "\n## Steady states (Table IV layout)\n\n"
     << "Averages over the steady part (detected by `analyze`, but never before strain " << f4(discard, 2) << "), error bars by blocking. Δμ/μ*, ΔΦ/Φ: standard deviations "
        "of the time series over their means; μ*,100: mean of the top percentile. 'paper': ";
  md << "Table IV where (I, N) match at κ1; else Table III (N = 4000; interpolated between its entries as a power law "
        "in μ* − μ0 when I falls between them); Φ from Eq. 17 with Table VI otherwise. Differences in units of the "
        "combined error bar (Table IV's μ* errors taken as " << expText(ref::kTable4MuErr)
     << ", the paper's Φ errors as " << expText(ref::kPhiErr) << ").\n\n";
  md << "| N | I | seeds | strain (steady from) | μ* | paper μ* | Δ | Δμ/μ* | μ*,100 | Φ | paper Φ | Δ | ΔΦ/Φ | wall |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row* row : tableRows(C)) {
    const Row& r = *row;
    Ref rm = paperMu(r.inertia, r.n, C.kappa), rp = paperPhi(r.inertia, r.n, C.kappa);
    md << "| " << r.n << " | " << iText(r) << " | " << r.seeds << " | " << f4(r.strain, r.q ? 3 : 1) << " ("
       << f4(r.steadyFrom, r.q ? 3 : 2) << (r.q ? ", fixed window" : r.steady ? "" : ", no trend-free window") << ") | " << pm(r.mu, r.muErr) << " | "
       << f4(rm.value) << " (" << rm.source << ") | " << sigmas(r.mu, r.muErr, rm.value, rm.err) << " | "
       << f4(r.dmu, 3) << " | " << f4(r.mu100) << " | " << pm(r.phi, r.phiErr, 5) << " | " << f4(rp.value)
       << " (" << rp.source << ") | " << sigmas(r.phi, r.phiErr, rp.value, rp.err) << " | " << f4(r.dphi, 4) << " | "
       << cli::formatDuration(r.wall) << " |\n";
  }
}

/// Eq. 12's fit of one N against Table V, and φ0* = atan μ0.
void writeEq12Fit(std::ostream& md, const fit::FitResult& m, int k) {
  const auto& t5 = ref::kTable5[k];
  md << "| Eq. 12: μ* = μ0 + c I^α | ours | paper (Table V, " << kappaName(k) << ") | Δ |\n|---|---|---|---|\n";
  md << "| μ0 | " << pm(m.params[0], m.scaledErrors[0]) << " | " << pm(t5.p0, t5.e0, 3) << " | "
     << sigmas(m.params[0], m.scaledErrors[0], t5.p0, t5.e0) << " |\n";
  md << "| α | " << pm(m.params[2], m.scaledErrors[2], 3) << " | " << pm(t5.a, t5.ea, 2) << " | "
     << sigmas(m.params[2], m.scaledErrors[2], t5.a, t5.ea) << " |\n";
  md << "| c | " << pm(m.params[1], m.scaledErrors[1], 3) << " | " << pm(t5.c, t5.ec, 2) << " | "
     << sigmas(m.params[1], m.scaledErrors[1], t5.c, t5.ec) << " |\n";
  md << "| χ²/dof | " << f4(m.chi2, 2) << " / " << m.dof << " | | |\n";
  bool wild = !m.converged || m.params[2] <= 0 || m.params[2] > 3;
  for (double e : m.scaledErrors) wild = wild || !std::isfinite(e);
  if (wild) md << "\n**This fit is not constrained by the data** (" << m.message << "; α outside (0, 3] or an undetermined "
                  "parameter): the points do not resolve three parameters — do not use μ0 from it.\n";
  const double phi0 = std::atan(m.params[0]) * 180 / M_PI;
  md << "\nφ0* = atan μ0 = " << f4(phi0, 2) << "° (paper " << f4(ref::kFrictionAngle0, 2) << "° ± "
     << f4(ref::kFrictionAngle0Err, 2) << "°).\n\n";
}

/// Eq. 17's fit of one N against Table VI.
void writeEq17Fit(std::ostream& md, const fit::InversePowerLawFit& p, int k) {
  const auto& t6 = ref::kTable6[k];
  md << "| Eq. 17: 1/Φ = 1/Φ0 + e I^ν | ours | paper (Table VI, " << kappaName(k) << ") | Δ |\n|---|---|---|---|\n";
  md << "| Φ0 | " << pm(p.y0, p.y0ScaledErr, 4) << " | " << pm(t6.p0, t6.e0, 4) << " | "
     << sigmas(p.y0, p.y0ScaledErr, t6.p0, t6.e0) << " |\n";
  md << "| ν | " << pm(p.inverse.params[2], p.inverse.scaledErrors[2], 3) << " | " << pm(t6.a, t6.ea, 2) << " | "
     << sigmas(p.inverse.params[2], p.inverse.scaledErrors[2], t6.a, t6.ea) << " |\n";
  md << "| e | " << pm(p.inverse.params[1], p.inverse.scaledErrors[1], 4) << " | " << pm(t6.c, t6.ec, 4) << " | "
     << sigmas(p.inverse.params[1], p.inverse.scaledErrors[1], t6.c, t6.ec) << " |\n";
  md << "| χ²/dof | " << f4(p.inverse.chi2, 2) << " / " << p.inverse.dof << " | | |\n";
}

/// How μ0 and Φ0 move with the fit range (an honest view of the extrapolation).
void writeRangeSensitivity(std::ostream& md, const std::vector<Row>& rs) {
  std::vector<size_t> idx(rs.size());
  for (size_t i = 0; i < rs.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return rs[a].inertia < rs[b].inertia; });
  if (idx.size() < 3) return;
  md << "\nSensitivity to the fit range:\n\n| points (lowest I first) | μ0 | α | c | χ²/dof | Φ0 | ν |\n|---|---|---|---|---|---|---|\n";
  for (size_t m = 3; m <= idx.size(); ++m) {
    std::vector<double> x, y, e, ph, pe;
    for (size_t q = 0; q < m; ++q) {
      const Row& r = rs[idx[q]];
      x.push_back(r.inertia), y.push_back(r.mu), e.push_back(std::max(r.muErr, 1e-6));
      ph.push_back(r.phi), pe.push_back(std::max(r.phiErr, 1e-7));
    }
    try {
      auto a = fit::fitPowerLaw(x, y, e);
      auto b = fit::fitInversePowerLaw(x, ph, pe);
      md << "| " << m << ": I ≤ " << fmtI(x.back()) << " | " << pm(a.params[0], a.scaledErrors[0]) << " | "
         << pm(a.params[2], a.scaledErrors[2], 2) << " | " << pm(a.params[1], a.scaledErrors[1], 2) << " | "
         << f4(a.chi2, 1) << " / " << a.dof << " | " << pm(b.y0, b.y0ScaledErr) << " | "
         << pm(b.inverse.params[2], b.inverse.scaledErrors[2], 2) << " |\n";
    } catch (const std::exception& ex) {
      md << "| " << m << " | fit failed: " << ex.what() << " | | | | | |\n";
    }
  }
}

/// The fits of one N with the Q point at I = 0 (fitWithQ), and μ0, Φ0 with and without it.
void writeFitsWithQ(std::ostream& md, const Row& q, const FitOut& fo, int k) {
  md << "#### N = " << q.n << " with the Q point (I = 0)\n\n"
     << "The Q run's μ_Q = " << pm(q.mu, q.muErr) << " and Φ_Q = " << pm(q.phi, q.phiErr, 5)
     << " enter as a data point at I = 0, where Eq. 12 is μ0 and Eq. 17 is Φ0, with their blocking error bars "
        "(rather than μ0 and Φ0 fixed to the Q values): the fit weighs the measured limit against the D points, "
        "and χ² says whether the D trend extrapolates to it. Fitted on " << fo.qWhy << ".\n\n";
  if (!fo.qOk) return;
  writeEq12Fit(md, fo.muQ, k);
  writeEq17Fit(md, fo.phiQ, k);
  const auto &t5 = ref::kTable5[k], &t6 = ref::kTable6[k];
  md << "\n| | D points only | D + Q (I = 0) | Q alone | paper (" << kappaName(k) << ") |\n|---|---|---|---|---|\n";
  md << "| μ0 | " << (fo.ok ? pm(fo.mu.params[0], fo.mu.scaledErrors[0]) : "—") << " | "
     << pm(fo.muQ.params[0], fo.muQ.scaledErrors[0]) << " | " << pm(q.mu, q.muErr) << " | " << pm(t5.p0, t5.e0, 3)
     << " (Table V) |\n";
  md << "| Φ0 | " << (fo.ok ? pm(fo.phi.y0, fo.phi.y0ScaledErr) : "—") << " | " << pm(fo.phiQ.y0, fo.phiQ.y0ScaledErr)
     << " | " << pm(q.phi, q.phiErr) << " | " << pm(t6.p0, t6.e0) << " (Table VI, N = 4000) |\n\n";
}

void writeFits(std::ostream& md, const Collected& C, const FitsByN& fits, int k) {
  md << "\n## Fits of Eq. 12 and Eq. 17 (Tables V, VI)\n\n"
        "Weighted least squares (Eigen Levenberg-Marquardt, analytic Jacobian; weights 1/σ² from the blocking error "
        "bars). Errors: √diag((JᵀWJ)⁻¹) × max(1, √(χ²/dof)). With dof = 0 the curve passes through the points and the "
        "errors only propagate the error bars.\n\n";
  for (auto& [n, fo] : fits) {
    md << "### N = " << n << "\n\nFitted on " << fo.why << ".\n\n";
    if (fo.ok) {
      writeEq12Fit(md, fo.mu, k);
      writeEq17Fit(md, fo.phi, k);
      writeRangeSensitivity(md, rowsOfSize(C, n));
      md << "\n−F12 = F0 + c' I^α' on the same points: F0 = " << pm(fo.f12.params[0], fo.f12.scaledErrors[0])
         << ", α' = " << pm(fo.f12.params[2], fo.f12.scaledErrors[2], 2) << " (paper: F12 → −"
         << pm(-ref::kF12Limit[0], ref::kF12LimitErr) << " (κ1), −" << pm(-ref::kF12Limit[1], ref::kF12LimitErr)
         << " (κ2), exponent ≈ " << f4(ref::kF12Exponent, 2) << ").\n\n";
    }
    if (const Row* q = qRowOf(C, n)) writeFitsWithQ(md, *q, fo, k);
  }
}

/// The Q runs (--quasistatic): the minimiser's cost and the stress drops (analysis/stress_drops.h), next to
/// the paper's μ0* (Table V) and Φ0 (Table VI), the quasistatic limits they measure.
void writeQuasistatic(std::ostream& md, const Collected& C, int k) {
  if (C.qrows.empty()) return;
  const auto &t5 = ref::kTable5[k], &t6 = ref::kTable6[k];
  md << "\n## Procedure Q: athermal quasistatic shear, I = 0\n\n"
        "Each packing sheared by `beadpack quasistatic` (strain steps Δγ, each followed by a FIRE minimisation of "
        "the enthalpy at σ22 = P to procedure O's tolerances): the limit I → 0 of procedure D measured, not "
        "extrapolated. Averages from strain min(0.2, 0.4 γ) on (a fixed window), blocking errors. Paper: μ0* = "
     << pm(t5.p0, t5.e0, 3) << " (Table V), Φ0 = " << pm(t6.p0, t6.e0) << " (Table VI, N = 4000; Eq. 14 puts Φ "
        "lower at smaller N).\n\n"
        "| N | seeds | Δγ | strain (from) | μ_Q | Δ vs μ0* | Φ_Q | Δ vs Φ0 | z | steps not converged | FIRE iterations "
        "per step (elastic / plastic) | stress drops (per unit strain) | mean Δμ |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : C.qrows)
    md << "| " << r.n << " | " << r.seeds << " | " << fmtI(r.dgamma) << " | " << f4(r.strain, 3) << " ("
       << f4(r.steadyFrom, 3) << ") | " << pm(r.mu, r.muErr) << " | " << sigmas(r.mu, r.muErr, t5.p0, t5.e0) << " | "
       << pm(r.phi, r.phiErr, 5) << " | " << sigmas(r.phi, r.phiErr, t6.p0, t6.e0) << " | " << f4(r.z, 3) << " | "
       << f4(r.notConverged, 0) << " / " << f4(r.qSteps, 0) << " | " << f4(r.iterElastic, 0) << " / "
       << f4(r.iterPlastic, 0) << " | " << f4(r.drops, 0) << " (" << f4(r.dropsPerStrain, 0) << ") | "
       << f4(r.dropDmu, 4) << " |\n";
  md << "\nA stress drop is `analyze`'s: consecutive steps over each of which μ fell by more than 1e-4; with "
        "Δγ = 1e-3 the elastic rise of a step hides the small ones (docs/validation.md). In the figures the Q point "
        "sits at the left edge of the log I axis, marked \"Q, I = 0\".\n\n";
}

/// μ* by I next to Table III's entries for both stiffness levels.
void writeTable3(std::ostream& md, const Collected& C, int k) {
  md << "## μ* against Table III (N = 4000 in the paper)\n\n| I | N | μ* ours | κ1 paper | κ2 paper | Δ vs " << kappaName(k)
     << " |\n|---|---|---|---|---|---|\n";
  for (const Row* row : tableRows(C)) {
    const Row& r = *row;
    Ref a = paperMu(r.inertia, ref::kTable3N, ref::kKappa1), b = paperMu(r.inertia, ref::kTable3N, ref::kKappa2);
    const Ref& own = k == 0 ? a : b;
    md << "| " << iText(r) << " | " << r.n << " | " << pm(r.mu, r.muErr) << " | " << f4(a.value) << " ("
       << a.source << ") | " << f4(b.value) << " (" << b.source << ") | " << sigmas(r.mu, r.muErr, own.value, own.err)
       << " |\n";
  }
}

/// The connectivity p_n next to Table VIII's rows.
void writeTable8(std::ostream& md, const Collected& C, int k) {
  md << "\n## Connectivity p_n in % (Table VIII layout; paper rows: κ1, N = 1372)\n\n| I | N | source | z |";
  for (int i = 0; i <= 10; ++i) md << " p" << i << " |";
  md << "\n|---|---|---|---|";
  for (int i = 0; i <= 10; ++i) md << "---|";
  md << "\n";
  for (const Row* row : tableRows(C)) {
    const Row& r = *row;
    md << "| " << iText(r) << " | " << r.n << " | ours | " << pm(r.z, r.zErr, 3) << " |";
    for (int i = 0; i <= 10; ++i) md << " " << f4(100 * r.pn[i], 1) << " |";
    md << "\n";
    for (const auto& t : ref::kTable8)
      if (sameI(t.inertia, r.inertia)) {
        md << "| " << fmtI(t.inertia) << " | " << ref::kTable8N << " | paper | " << f4(ref::coordination(t.p), 3) << " |";
        for (int i = 0; i <= 10; ++i) md << " " << f4(t.p[i], 1) << " |";
        md << "\n";
      }
  }
  md << "| static | 4000 | paper (S, " << kappaName(k) << ") | | ";
  for (int i = 0; i <= 10; ++i) md << f4(ref::kTable8Static[k][i], 1) << " | ";
  md << "\n\n(The paper's D rows are for κ1; it reports z decreasing with growing κ (§IV A), so a softer κ gives a larger z.)\n";
}

/// The fabric next to Table IX.
void writeFabric(std::ostream& md, const Collected& C, int k) {
  md << "\n## Fabric (Fig. 16, Table IX)\n\n| N | I | F12 | F11 − F22 | F33 − 1/3 | paper −F12 (Table IX, N = 4000) |\n|---|---|---|---|---|---|\n";
  for (const Row* row : tableRows(C)) {
    const Row& r = *row;
    std::string paper = "—";
    for (const auto& t : ref::kTable9)
      if (sameI(t.inertia, r.inertia)) paper = f4(k == 0 ? t.f1 : t.f2);
    md << "| " << r.n << " | " << iText(r) << " | " << pm(r.f12, r.f12Err) << " | " << pm(r.f1122, r.f1122Err)
       << " | " << pm(r.f33, r.f33Err) << " | " << paper << " |\n";
  }
}

/// X = X∞ + d N^{-1/2} at each I with several sizes (Eqs. 11, 14, 20).
void writeSizeEffects(std::ostream& md, const Collected& C) {
  std::map<double, std::vector<const Row*>> byI;
  for (const Row& r : C.rows) byI[r.inertia].push_back(&r);
  bool anySize = false;
  std::ostringstream sz;
  for (auto& [I, rs] : byI) {
    if (rs.size() < 2) continue;
    anySize = true;
    std::vector<double> n, mu, me, ph, pe, dm, dme;
    for (const Row* r : rs) {
      n.push_back(r->n);
      mu.push_back(r->mu);
      me.push_back(std::max(r->muErr, 1e-6));
      ph.push_back(r->phi);
      pe.push_back(std::max(r->phiErr, 1e-7));
      dm.push_back(r->dmu);
      dme.push_back(std::max(0.05 * r->dmu, 1e-6));  // ~5 % uncertainty on a standard deviation
    }
    auto a = fit::fitSizeEffect(n, mu, me), b = fit::fitSizeEffect(n, ph, pe), c = fit::fitSizeEffect(n, dm, dme);
    sz << "| " << fmtI(I) << " | " << rs.size() << " | μ*∞ = " << pm(a.params[0], a.scaledErrors[0]) << ", d = "
       << pm(a.params[1], a.scaledErrors[1], 3) << " | Φ∞ = " << pm(b.params[0], b.scaledErrors[0], 4) << ", k = "
       << pm(-b.params[1], b.scaledErrors[1], 3) << " | (Δμ/μ*)∞ = " << pm(c.params[0], c.scaledErrors[0], 3)
       << ", A = " << pm(c.params[1], c.scaledErrors[1], 2) << " |\n";
  }
  if (!anySize) return;
  md << "\n## Size effects: X = X∞ + d N^{-1/2} (Eqs. 11, 14, 20)\n\n| I | sizes | μ* | Φ (Φ∞ − k N^{-1/2}) | Δμ/μ* |\n|---|---|---|---|---|\n"
     << sz.str() << "\nPaper (I = " << expText(ref::kEq11Inertia) << ", κ1): Δμ/μ* = (" << pm(ref::kEq11A, ref::kEq11AErr, 1)
     << ") N^{-1/2} (Eq. 11); Φ = " << f4(ref::kEq14PhiInf) << " − " << f4(ref::kEq14K, 3) << " N^{-1/2} (Eqs. 14-15). "
        "The Δμ/μ* fit assumes 5 % errors on the standard deviations.\n";
}

/// μ_stat by N next to Table VII, and the fit of Eq. 20.
void writeStatics(std::ostream& md, const Collected& C) {
  if (C.statics.empty()) return;
  std::map<unsigned, std::vector<double>> st;
  for (auto& s : C.statics) st[s.n].push_back(s.mu);
  md << "\n## Static friction μ_stat (procedure S, Table VII)\n\n| N | samples | ⟨μ_stat⟩ | Δμ_stat | paper ⟨μ_stat⟩ | paper Δμ_stat |\n|---|---|---|---|---|---|\n";
  std::vector<double> n, m, e;
  for (auto& [N, v] : st) {
    double mean = 0, sd = 0;
    for (double x : v) mean += x / v.size();
    for (double x : v) sd += v.size() > 1 ? (x - mean) * (x - mean) / (v.size() - 1) : 0.0;
    sd = std::sqrt(sd);
    std::string pr = "—", ps = "—";
    for (auto& t : ref::kTable7)
      if (t.n == N) pr = f4(t.mu, 3), ps = f4(t.sd, 3);
    md << "| " << N << " | " << v.size() << " | " << f4(mean, 3) << " | " << (v.size() > 1 ? f4(sd, 3) : "—") << " | "
       << pr << " | " << ps << " |\n";
    n.push_back(N);
    m.push_back(mean);
    e.push_back(v.size() > 1 ? std::max(sd / std::sqrt(double(v.size())), 1e-3) : 0.007);
  }
  if (n.size() >= 2) {
    auto f = fit::fitSizeEffect(n, m, e);
    md << "\nEq. 20: μ_stat = μ∞ + d N^{-1/2}: μ∞ = " << pm(f.params[0], f.scaledErrors[0], 3) << ", d = "
       << pm(f.params[1], f.scaledErrors[1], 2) << " (paper " << pm(ref::kEq20MuInf, ref::kEq20MuInfErr, 3) << ", "
       << pm(ref::kEq20D, ref::kEq20DErr, 2) << ").\n";
  }
}

void writeFiguresAndCaveats(std::ostream& md, const std::vector<Figure>& figs) {
  std::string why;
  md << "\n## Figures\n\n";
  if (figs.empty()) {
    md << "None yet (no finished points).\n";
  } else if (renderFigures(figs, why)) {
    for (auto& f : figs) md << "![" << f.title << "](" << fs::path(f.file).filename().string() << ")\n\n";
  } else {
    md << "Not rendered: " << why << ".\n";
  }
  md << "\n## Caveats\n\n"
        "- The paper's μ0 comes from I down to 1e-5 at N = 4000; a sweep whose lowest I is ~3e-3 constrains μ0 only "
        "through the extrapolation of Eq. 12, and μ0, c and α are strongly correlated there.\n"
        "- Table III/VI values are for N = 4000; Table IV shows N = 1372 and 4000 agree within the error bars for "
        "I ≥ 3.2e-3.\n";
}

/// The same results for programs: DIR/report.json, and stdout with --json.
nlohmann::json reportJson(const Folder& F, const Collected& C, const FitsByN& fits) {
  nlohmann::json out{{"folder", F.dir.string()}, {"kappa", C.kappa}, {"zeta", C.zeta}, {"pending", C.pending},
                     {"points", nlohmann::json::array()}, {"fits", nlohmann::json::object()},
                     {"steps", C.stepsTotal}, {"wall_seconds", C.wallTotal}};
  auto point = [](const Row& r) {
    return nlohmann::json{{"n", r.n}, {"inertia", r.inertia}, {"procedure", r.q ? "Q" : "D"}, {"seeds", r.seeds},
                          {"mu", r.mu}, {"mu_err", r.muErr}, {"phi", r.phi}, {"phi_err", r.phiErr}, {"z", r.z},
                          {"z_err", r.zErr}, {"F12", r.f12}, {"F12_err", r.f12Err}, {"dmu_over_mu", r.dmu},
                          {"strain", r.strain}, {"steady_from", r.steadyFrom}, {"steady", r.steady},
                          {"wall_seconds", r.wall}};
  };
  for (const Row* r : tableRows(C)) {
    nlohmann::json p = point(*r);
    if (r->q)
      p["quasistatic"] = {{"dgamma", r->dgamma}, {"not_converged", r->notConverged}, {"steps", r->qSteps},
                          {"iterations_elastic_mean", r->iterElastic}, {"iterations_plastic_mean", r->iterPlastic},
                          {"stress_drops", r->drops}, {"stress_drops_per_unit_strain", r->dropsPerStrain},
                          {"stress_drop_dmu_mean", r->dropDmu}};
    out["points"].push_back(p);
  }
  for (auto& [n, fo] : fits) {
    nlohmann::json f{{"ok", fo.ok}, {"range", fo.why}};
    // The fitted parameters of Eqs. 12 and 17, the same keys with and without the Q point.
    auto putFit = [](nlohmann::json& g, const auto& m, const auto& phi) {
      g["mu0"] = m.params[0]; g["mu0_err"] = m.scaledErrors[0];
      g["c"] = m.params[1]; g["c_err"] = m.scaledErrors[1];
      g["alpha"] = m.params[2]; g["alpha_err"] = m.scaledErrors[2];
      g["mu_chi2"] = m.chi2; g["mu_dof"] = m.dof;
      g["phi0"] = phi.y0; g["phi0_err"] = phi.y0ScaledErr;
      g["nu"] = phi.inverse.params[2]; g["nu_err"] = phi.inverse.scaledErrors[2];
      g["phi_chi2"] = phi.inverse.chi2; g["phi_dof"] = phi.inverse.dof;
    };
    if (fo.ok) {
      putFit(f, fo.mu, fo.phi);
      f["inertia_min"] = fo.lo; f["inertia_max"] = fo.hi;
    }
    if (fo.qOk || !fo.qWhy.empty()) {
      // With the Q point at I = 0 (fitWithQ): the same keys.
      nlohmann::json g{{"ok", fo.qOk}, {"range", fo.qWhy}, {"method", "Q point included at I = 0 with its error bar"}};
      if (fo.qOk) {
        putFit(g, fo.muQ, fo.phiQ);
        g["inertia_min"] = 0.0; g["inertia_min_d"] = fo.qLo; g["inertia_max"] = fo.qHi;
      }
      f["with_q"] = g;
    }
    out["fits"][std::to_string(n)] = f;
  }
  return out;
}

}  // namespace

nlohmann::json writeReport(const Folder& F, const std::string& command, double discard) {
  const Collected C = collect(F, discard);
  const int k = paperKappa(C.kappa);
  const FitsByN fits = fitAll(C);
  std::ostringstream md;
  writeHeader(md, F, C, command, k);
  writePackings(md, C);
  writeSteadyStates(md, C, discard);
  writeFits(md, C, fits, k);
  writeQuasistatic(md, C, k);
  writeTable3(md, C, k);
  writeTable8(md, C, k);
  writeFabric(md, C, k);
  writeSizeEffects(md, C);
  writeStatics(md, C);
  writeFiguresAndCaveats(md, reportFigures(F.dir, C, fits));
  writeTextAtomic(F.dir / "report.md", md.str());
  nlohmann::json out = reportJson(F, C, fits);
  writeTextAtomic(F.dir / "report.json", out.dump(1) + "\n");
  return out;
}

}  // namespace bp::app::sweep
