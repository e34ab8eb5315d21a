// A synthetic μ(γ) series for the stress-drop tests (tests/test_stress_drops.cpp and the
// analogy view's, tests/test_render_analogy.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace bp::fixture {

/// μ(γ): a slow rise (0.002 a sample) with small deterministic wiggles (which never make it
/// fall), and a sharp fall by `fall` after each of the given indices.
inline std::vector<double> sawSeries(size_t n, const std::vector<size_t>& dropAfter, double fall = 0.05) {
  std::vector<double> mu(n);
  double v = 0.15;
  for (size_t i = 0; i < n; ++i) {
    mu[i] = v + 0.001 * std::sin(1.7 * double(i));
    v += 0.002;
    if (std::find(dropAfter.begin(), dropAfter.end(), i) != dropAfter.end()) v -= fall;
  }
  return mu;
}

}  // namespace bp::fixture
