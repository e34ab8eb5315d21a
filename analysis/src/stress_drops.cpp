// The one definition of a stress drop (analysis/stress_drops.h).
#include "beadpack/analysis/stress_drops.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bp::analysis {

StressDropRule fixedStepRule(double threshold) { return {threshold, -std::numeric_limits<double>::infinity()}; }

StressDropRule noiseRule(std::span<const double> mu, double sigmas, double minRelative) {
  // Statistics of the finite increments and of |μ|.
  double sum = 0, sum2 = 0, absSum = 0;
  size_t n = 0, nv = 0;
  for (size_t i = 0; i < mu.size(); ++i) {
    if (std::isfinite(mu[i])) absSum += std::abs(mu[i]), ++nv;
    if (i + 1 < mu.size() && std::isfinite(mu[i]) && std::isfinite(mu[i + 1])) {
      const double d = mu[i + 1] - mu[i];
      sum += d, sum2 += d * d, ++n;
    }
  }
  if (n < 2) return {0, std::numeric_limits<double>::infinity()};
  const double mean = sum / double(n);
  const double sd = std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
  return {0, std::max(sigmas * sd, minRelative * absSum / double(nv))};
}

std::vector<StressDrop> detectStressDrops(const DropSeries& s, const StressDropRule& rule) {
  const size_t n = s.mu.size();
  for (std::span<const double> c : {s.strain, s.energy, s.moved})
    if (!c.empty() && c.size() != n) throw std::invalid_argument("detectStressDrops: series of different lengths");
  const auto plastic = [&](size_t k) {  // the step k−1 → k
    return std::isfinite(s.mu[k - 1]) && std::isfinite(s.mu[k]) && s.mu[k - 1] - s.mu[k] > rule.stepFall;
  };
  std::vector<StressDrop> out;
  size_t k = 1;
  while (k < n) {
    if (!plastic(k)) {
      ++k;
      continue;
    }
    StressDrop d;
    d.begin = k - 1;
    for (; k < n && plastic(k); ++k)
      if (!s.moved.empty()) d.moved = std::max(d.moved, uint32_t(std::max(0.0, s.moved[k])));
    d.end = k - 1;
    d.dmu = s.mu[d.begin] - s.mu[d.end];
    if (!(d.dmu > rule.minFall)) continue;
    if (!s.strain.empty()) d.strain = s.strain[d.begin];
    if (!s.energy.empty()) d.energyReleased = s.energy[d.begin] - s.energy[d.end];
    out.push_back(d);
  }
  return out;
}

std::vector<StressDrop> dropsWithin(std::span<const StressDrop> drops, size_t rows) {
  std::vector<StressDrop> out;
  for (const StressDrop& d : drops)
    if (d.begin < d.end && d.end < rows) out.push_back(d);
  return out;
}

}  // namespace bp::analysis
