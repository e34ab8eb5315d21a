// Statistics of time series (paper §III B): averages with Flyvbjerg-Petersen blocking error
// bars, fluctuations, top-percentile means, the end of a transient, and the
// Kolmogorov-Smirnov comparison of two samples.
#pragma once

#include <cstddef>
#include <vector>

namespace bp::stats {

double mean(const std::vector<double>& x);
/// Sample standard deviation (n - 1).
double standardDeviation(const std::vector<double>& x);
/// Mean of the largest `fraction` of the values (paper's μ^{*,100}: fraction = 0.01).
double topFractionMean(const std::vector<double>& x, double fraction = 0.01);

/// Flyvbjerg & Petersen (1989) blocking: the statistical error of the mean of a correlated
/// series. At each level the series is halved by averaging neighbour pairs; the estimate
/// σ²_m = c0/(n'-1) grows until blocks are independent and then stays on a plateau.
struct BlockingResult {
  double mean = 0;
  double error = 0;            ///< error bar of the mean (plateau value)
  int level = 0;               ///< blocking level chosen (block length 2^level)
  bool converged = false;      ///< a plateau was found (else: largest estimate, a lower bound)
  std::vector<double> levels;  ///< error estimate at each level
};
BlockingResult blocking(const std::vector<double>& x);

/// The end of the initial transient: the first candidate start (fractions 0, 0.05, …, 0.6
/// of the series) after which every given series has no trend — the means of the two halves
/// of the remaining window agree within `nsigma` √2 blocking errors of the later half. Returns the index.
/// `found` is false if no candidate passes (the last candidate is then returned).
size_t steadyStart(const std::vector<std::vector<double>>& series, double nsigma, bool& found);

/// Two-sample Kolmogorov-Smirnov test: statistic D and asymptotic p-value.
struct KsResult {
  double statistic = 0;
  double pValue = 1;
};
KsResult kolmogorovSmirnov(std::vector<double> a, std::vector<double> b);

}  // namespace bp::stats
