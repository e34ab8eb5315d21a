// The figures of a sweep report (app/sweep_report.h): our points against I (or N) in the
// layout of the paper's Figs. 6, 7, 8, 10, 13 and 16, with its tables and fit laws
// (beadpack/reference/paper.h) and our fits beside them. Rendered by report_figures.h.
#include <cmath>
#include <functional>
#include <set>

#include "beadpack/reference/paper.h"
#include "sweep_report.h"

namespace bp::app::sweep {

namespace {

namespace ref = bp::reference;

/// f on 81 log-spaced points of [lo, hi], drawn as a line.
FigureSeries fitCurve(const std::function<double(double)>& f, double lo, double hi) {
  FigureSeries s;
  for (int i = 0; i <= 80; ++i) {
    const double x = lo * std::pow(hi / lo, i / 80.0);
    s.x.push_back(x);
    s.y.push_back(f(x));
  }
  s.line = true;
  s.markers = false;
  return s;
}

/// A law of the paper drawn as a grey dashed line.
FigureSeries paperCurve(const std::function<double(double)>& f, double lo, double hi, const std::string& label) {
  FigureSeries e = fitCurve(f, lo, hi);
  e.label = label;
  e.color = 5;
  e.dash = 8;
  return e;
}

/// One of our fits drawn as a red line (dash 0: solid).
FigureSeries ourCurve(const std::function<double(double)>& f, double lo, double hi, const std::string& label,
                      float dash = 0) {
  FigureSeries g = fitCurve(f, lo, hi);
  g.label = label;
  g.color = 2;
  g.dash = dash;
  return g;
}

/// A log-x report figure (the common set-up of Figs. 6-16).
Figure logFigure(const fs::path& file, const std::string& title, const std::string& xLabel,
                 const std::string& yLabel, const std::string& legend) {
  return {.file = file.string(), .title = title, .xLabel = xLabel, .yLabel = yLabel, .xLog = true, .legend = legend,
          .series = {}};
}

/// What every figure shares: the folder's points, the I range of the curves, the size whose
/// fits are drawn (the largest) and the paper's stiffness level.
struct FigureContext {
  const fs::path& dir;
  const Collected& C;
  std::set<unsigned> sizes;
  double xlo = 0, xhi = 0;
  double qx = 0;  // where the Q points (I = 0) are drawn: left of every other point and curve
  unsigned nFit = 0;
  const FitOut* fit = nullptr;
  int k = 0;
  FigureContext(const fs::path& d, const Collected& c) : dir(d), C(c) {}
};

/// One series per N of value(row) ± err(row) against I; colours from color0, cycling 1-4.
void perN(const FigureContext& X, const std::function<double(const Row&)>& value,
          const std::function<double(const Row&)>& err, int color0, std::vector<FigureSeries>& out) {
  int c = color0;
  for (unsigned n : X.sizes) {
    FigureSeries s;
    for (const Row& r : X.C.rows)
      if (r.n == n) s.x.push_back(r.inertia), s.y.push_back(value(r)), s.yErr.push_back(err(r));
    s.label = "beadpack N = " + std::to_string(n) + ", κ = " + fmtI(X.C.kappa);
    s.color = c++;
    if (c == 5) c = 1;
    out.push_back(s);
  }
}

/// The Q rows (--quasistatic): I = 0 has no place on a log axis, so each is a marked point at
/// the left edge of the figure (x = qx, left of every point and curve), labelled "Q, I = 0".
void qPoints(const FigureContext& X, const std::function<double(const Row&)>& value,
             const std::function<double(const Row&)>& err, std::vector<FigureSeries>& out) {
  for (const Row& r : X.C.qrows) {
    FigureSeries s;
    s.x = {X.qx};
    s.y = {value(r)};
    s.yErr = {err(r)};
    s.label = "Q, I = 0 (N = " + std::to_string(r.n) + ", at the left edge)";
    s.color = 3;
    out.push_back(s);
  }
}

/// Fig. 6: μ* against I, with Table III and Eq. 12 (Table V).
Figure fig6(const FigureContext& X) {
  Figure f = logFigure(X.dir / "fig6-mu-vs-I.png", "Fig. 6: macroscopic friction μ* vs inertial number I", "I", "μ*",
                       "top-left");
  perN(X, [](const Row& r) { return r.mu; }, [](const Row& r) { return r.muErr; }, 1, f.series);
  FigureSeries p;
  for (const auto& t : ref::kTable3) p.x.push_back(t.inertia), p.y.push_back(X.k == 0 ? t.mu1 : t.mu2);
  p.label = "paper Table III (N = " + std::to_string(ref::kTable3N) + ", " + kappaName(X.k) + ")";
  p.color = 5;
  f.series.push_back(p);
  const ref::PowerLawFit t5 = ref::kTable5[X.k];
  f.series.push_back(paperCurve([t5](double I) { return ref::eq12Mu(I, t5); }, X.xlo, X.xhi, "paper Eq. 12, Table V"));
  if (X.fit->ok) {
    auto prm = X.fit->mu.params;
    f.series.push_back(ourCurve([prm](double I) { return fit::powerLawValue(I, prm); }, X.xlo, X.xhi,
                                "our Eq. 12 fit (I ≤ " + fmtI(X.fit->hi) + ")"));
  }
  qPoints(X, [](const Row& r) { return r.mu; }, [](const Row& r) { return r.muErr; }, f.series);
  if (X.fit->qOk) {
    auto prm = X.fit->muQ.params;
    f.series.push_back(ourCurve([prm](double I) { return fit::powerLawValue(I, prm); }, X.xlo, X.xhi,
                                "our Eq. 12 fit with Q (I = 0 … " + fmtI(X.fit->qHi) + ")", 6));
  }
  return f;
}

/// Fig. 8: Φ against I, with Eq. 17 (Table VI) and Table IV's N = 1372 column.
Figure fig8(const FigureContext& X) {
  Figure f = logFigure(X.dir / "fig8-phi-vs-I.png", "Fig. 8: packing fraction Φ vs I", "I", "Φ", "bottom-left");
  perN(X, [](const Row& r) { return r.phi; }, [](const Row& r) { return r.phiErr; }, 1, f.series);
  const ref::PowerLawFit t6 = ref::kTable6[X.k];
  f.series.push_back(paperCurve([t6](double I) { return ref::eq17Phi(I, t6); }, X.xlo, X.xhi, "paper Eq. 17, Table VI"));
  FigureSeries p;
  for (const auto& t : ref::kTable4)
    if (t.n == ref::kTable8N) p.x.push_back(t.inertia), p.y.push_back(t.phi);
  p.label = "paper Table IV (N = " + std::to_string(ref::kTable8N) + ", κ1)";
  p.color = 5;
  f.series.push_back(p);
  if (X.fit->ok) {
    auto prm = X.fit->phi.inverse.params;
    f.series.push_back(ourCurve([prm](double I) { return 1.0 / fit::powerLawValue(I, prm); }, X.xlo, X.xhi,
                                "our Eq. 17 fit"));
  }
  qPoints(X, [](const Row& r) { return r.phi; }, [](const Row& r) { return r.phiErr; }, f.series);
  if (X.fit->qOk) {
    auto prm = X.fit->phiQ.inverse.params;
    f.series.push_back(ourCurve([prm](double I) { return 1.0 / fit::powerLawValue(I, prm); }, X.xlo, X.xhi,
                                "our Eq. 17 fit with Q", 6));
  }
  return f;
}

/// Fig. 13: z against I, with Table VIII's z = Σ n p_n.
Figure fig13(const FigureContext& X) {
  Figure f = logFigure(X.dir / "fig13-z-vs-I.png", "Fig. 13: coordination number z vs I", "I", "z", "bottom-left");
  perN(X, [](const Row& r) { return r.z; }, [](const Row& r) { return r.zErr; }, 1, f.series);
  FigureSeries p;
  for (const auto& t : ref::kTable8) {
    p.x.push_back(t.inertia);
    p.y.push_back(ref::coordination(t.p));
  }
  p.label = "paper Table VIII (N = " + std::to_string(ref::kTable8N) + ", κ1)";
  p.color = 5;
  p.line = true;
  p.dash = 6;
  f.series.push_back(p);
  qPoints(X, [](const Row& r) { return r.z; }, [](const Row& r) { return r.zErr; }, f.series);
  return f;
}

/// Fig. 16: the fabric's anisotropy against I for the largest N, with Table IX.
Figure fig16(const FigureContext& X) {
  Figure f = logFigure(X.dir / "fig16-fabric-vs-I.png",
                       "Fig. 16: fabric anisotropy vs I (N = " + std::to_string(X.nFit) + ")", "I", "fabric",
                       "bottom-left");
  f.includeZeroY = true;
  FigureSeries a, b, c;
  for (const Row& r : X.C.rows)
    if (r.n == X.nFit) {
      a.x.push_back(r.inertia), a.y.push_back(r.f12), a.yErr.push_back(r.f12Err);
      b.x.push_back(r.inertia), b.y.push_back(r.f1122), b.yErr.push_back(r.f1122Err);
      c.x.push_back(r.inertia), c.y.push_back(r.f33), c.yErr.push_back(r.f33Err);
    }
  a.label = "F12";
  a.color = 2;
  b.label = "F11 − F22";
  b.color = 1;
  c.label = "F33 − 1/3";
  c.color = 4;
  FigureSeries p;
  for (const auto& t : ref::kTable9) p.x.push_back(t.inertia), p.y.push_back(-(X.k == 0 ? t.f1 : t.f2));
  p.label = "paper −|F12| (Table IX, N = " + std::to_string(ref::kTable3N) + ")";
  p.color = 5;
  f.series = {a, b, c, p};
  if (X.fit->ok) {
    auto prm = X.fit->f12.params;
    f.series.push_back(ourCurve([prm](double I) { return -fit::powerLawValue(I, prm); }, X.xlo, X.xhi,
                                "our fit −(F0 + c I^α)", 6));
  }
  return f;
}

/// Fig. 7: Δμ/μ* against N at each I with several sizes, with Eq. 11.
Figure fig7(const FigureContext& X) {
  Figure f = logFigure(X.dir / "fig7-dmu-vs-N.png", "Fig. 7: Δμ/μ* vs N", "N", "Δμ/μ*", "top-right");
  f.yLog = true;
  std::map<double, std::vector<const Row*>> byI;
  for (const Row& r : X.C.rows) byI[r.inertia].push_back(&r);
  int c = 1;
  for (auto& [I, rs] : byI) {
    if (rs.size() < 2) continue;
    FigureSeries s;
    for (const Row* r : rs) s.x.push_back(r->n), s.y.push_back(r->dmu);
    s.label = "beadpack I = " + fmtI(I);
    s.color = c++;
    s.line = true;
    if (c == 5) c = 1;
    f.series.push_back(s);
  }
  f.series.push_back(paperCurve([](double N) { return ref::eq11RelativeFluctuation(N); }, 200, 1e4,
                                "paper Eq. 11: " + fmtI(ref::kEq11A) + " N^-1/2 (I = " + expText(ref::kEq11Inertia) + ")"));
  return f;
}

/// Fig. 10: μ_stat against N, with Table VII, Eq. 20 and our μ0.
Figure fig10(const FigureContext& X) {
  Figure f = logFigure(X.dir / "fig10-mustat-vs-N.png", "Fig. 10: static friction μ_stat vs N", "N", "μ_stat",
                       "top-right");
  FigureSeries s, p;
  for (auto& st : X.C.statics) s.x.push_back(st.n), s.y.push_back(st.mu);
  s.label = "beadpack procedure S";
  s.color = 1;
  for (auto& t : ref::kTable7) p.x.push_back(t.n), p.y.push_back(t.mu), p.yErr.push_back(t.sd);
  p.label = "paper Table VII";
  p.color = 5;
  f.series = {s, p, paperCurve([](double N) { return ref::eq20StaticFriction(N); }, 200, 1e4, "paper Eq. 20")};
  if (X.fit->ok)
    f.series.push_back(ourCurve([v = X.fit->mu.params[0]](double) { return v; }, 200, 1e4, "our μ0 (Eq. 12)", 4));
  return f;
}

}  // namespace

std::vector<Figure> reportFigures(const fs::path& dir, const Collected& C, const FitsByN& fits) {
  if (C.rows.empty()) return {};
  FigureContext X(dir, C);
  double Ilo = 1e300, Ihi = 0;
  for (const Row& r : C.rows) {
    X.sizes.insert(r.n);
    Ilo = std::min(Ilo, r.inertia), Ihi = std::max(Ihi, r.inertia);
  }
  X.xlo = std::min(Ilo, 1e-3) / 1.5;
  X.xhi = std::max(Ihi, 0.3) * 1.5;
  double left = X.xlo;
  for (const auto& t : ref::kTable3) left = std::min(left, t.inertia);
  for (const auto& t : ref::kTable4) left = std::min(left, t.inertia);
  for (const auto& t : ref::kTable8) left = std::min(left, t.inertia);
  X.qx = left / 1.6;
  X.nFit = *X.sizes.rbegin();
  X.fit = &fits.at(X.nFit);
  X.k = paperKappa(C.kappa);
  std::vector<Figure> figs{fig6(X), fig8(X), fig13(X), fig16(X)};
  if (X.sizes.size() >= 2) figs.push_back(fig7(X));
  if (!C.statics.empty()) figs.push_back(fig10(X));
  return figs;
}

}  // namespace bp::app::sweep
