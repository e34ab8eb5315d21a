#include "beadpack/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bp::stats {

double mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  return std::accumulate(x.begin(), x.end(), 0.0) / double(x.size());
}

double standardDeviation(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / double(x.size() - 1));
}

double topFractionMean(const std::vector<double>& x, double fraction) {
  if (x.empty()) return 0.0;
  std::vector<double> y = x;
  const size_t k = std::max<size_t>(1, size_t(std::ceil(fraction * double(y.size()))));
  std::nth_element(y.begin(), y.begin() + (y.size() - k), y.end());
  return std::accumulate(y.end() - k, y.end(), 0.0) / double(k);
}

// σ²_m estimate at a level: c0/(n-1) with c0 the biased variance of the block means; its
// own standard error is σ²_m √(2/(n-1)). Plateau: the first level whose estimate agrees
// with those of the next two levels within their errors; the error bar is the largest of
// the three (conservative).
BlockingResult blocking(const std::vector<double>& x) {
  BlockingResult r;
  r.mean = mean(x);
  if (x.size() < 4) return r;
  std::vector<double> y = x;
  std::vector<double> est, err;
  while (y.size() >= 4) {
    const double n = double(y.size());
    const double m = mean(y);
    double c0 = 0;
    for (double v : y) c0 += (v - m) * (v - m);
    c0 /= n;
    const double s2 = c0 / (n - 1);
    est.push_back(std::sqrt(s2));
    err.push_back(std::sqrt(s2) / std::sqrt(2 * (n - 1)));
    std::vector<double> z(y.size() / 2);
    for (size_t i = 0; i < z.size(); ++i) z[i] = 0.5 * (y[2 * i] + y[2 * i + 1]);
    y.swap(z);
  }
  r.levels = est;
  for (size_t k = 0; k + 2 < est.size(); ++k) {
    const bool flat1 = std::abs(est[k + 1] - est[k]) <= err[k + 1];
    const bool flat2 = std::abs(est[k + 2] - est[k]) <= err[k + 2];
    if (flat1 && flat2 && est.size() - k >= 4) {
      r.level = int(k);
      r.error = std::max({est[k], est[k + 1], est[k + 2]});
      r.converged = true;
      return r;
    }
  }
  // No plateau: the largest estimate among levels with at least 8 blocks (a lower bound).
  size_t best = 0;
  for (size_t k = 0; k < est.size(); ++k)
    if ((x.size() >> k) >= 8 && est[k] > est[best]) best = k;
  r.level = int(best);
  r.error = est[best];
  return r;
}

size_t steadyStart(const std::vector<std::vector<double>>& series, double nsigma, bool& found) {
  found = false;
  if (series.empty() || series[0].size() < 16) return 0;
  const size_t n = series[0].size();
  size_t last = 0;
  for (int c = 0; c <= 12; ++c) {
    const size_t s = size_t(double(n) * 0.05 * c);
    last = s;
    const size_t len = n - s;
    if (len < 16) break;
    bool ok = true;
    for (const auto& x : series) {
      std::vector<double> a(x.begin() + s, x.begin() + s + len / 2);
      std::vector<double> b(x.begin() + s + len / 2, x.begin() + s + 2 * (len / 2));
      // A trend inflates the blocking error of the window that holds it, so both halves
      // are judged with the error of the later (presumed steady) half.
      const BlockingResult bb = blocking(b);
      const double tol = nsigma * std::sqrt(2.0) * bb.error;
      if (!(std::abs(mean(a) - bb.mean) <= tol)) { ok = false; break; }
    }
    if (ok) { found = true; return s; }
  }
  return last;
}

// p-value from the asymptotic Kolmogorov distribution Q(λ) = 2 Σ (-1)^{k-1} e^{-2k²λ²},
// with λ = (√n_e + 0.12 + 0.11/√n_e) D (Stephens' correction), n_e = n m/(n + m).
KsResult kolmogorovSmirnov(std::vector<double> a, std::vector<double> b) {
  KsResult r;
  if (a.empty() || b.empty()) return r;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  size_t i = 0, j = 0;
  double d = 0;
  while (i < a.size() && j < b.size()) {
    const double v = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= v) ++i;
    while (j < b.size() && b[j] <= v) ++j;
    d = std::max(d, std::abs(double(i) / a.size() - double(j) / b.size()));
  }
  r.statistic = d;
  const double ne = double(a.size()) * b.size() / (a.size() + b.size());
  const double lambda = (std::sqrt(ne) + 0.12 + 0.11 / std::sqrt(ne)) * d;
  double q = 0;
  for (int k = 1; k <= 100; ++k) {
    const double term = 2 * ((k % 2) ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
    q += term;
    if (std::abs(term) < 1e-12) break;
  }
  r.pValue = std::clamp(q, 0.0, 1.0);
  if (lambda < 1e-3) r.pValue = 1.0;
  return r;
}

}  // namespace bp::stats
