// Weighted nonlinear least squares for the paper's fit laws (pure math, no I/O):
//   μ* = μ0 + c I^α            (Eq. 12)    → fitPowerLaw
//   1/Φ = 1/Φ0 + e I^ν         (Eq. 17)    → fitInversePowerLaw (Φ0 with propagated error)
//   X = X∞ + d N^{-1/2}        (Eqs. 11, 14, 20) → fitSizeEffect
// Minimisation by Eigen's (unsupported) Levenberg-Marquardt with analytic Jacobians.
// Parameter errors: the square roots of the diagonal of C = (JᵀWJ)⁻¹ (W = 1/σ², "absolute
// sigma": the data error bars are taken at face value); `scaledErrors` multiplies them by
// max(1, √(χ²/dof)) — the conservative choice when the scatter exceeds the error bars.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace bp::fit {

struct FitResult {
  std::vector<double> params;        ///< best-fit parameters
  std::vector<double> errors;        ///< √diag(C), C = (JᵀWJ)⁻¹ (infinite if not determined)
  std::vector<double> scaledErrors;  ///< errors × max(1, √(χ²/dof)) (= errors when dof = 0)
  std::vector<std::vector<double>> covariance;  ///< C
  double chi2 = 0;        ///< Σ ((y − f)/σ)²
  int dof = 0;            ///< points − parameters
  bool converged = false; ///< LM reported convergence (relative reduction or step below tolerance)
  int evaluations = 0;    ///< function evaluations
  std::string message;    ///< LM status in words
  double reducedChi2() const { return dof > 0 ? chi2 / dof : 0.0; }
};

/// A model y = f(x; p) with its gradient ∂f/∂p (same length as p).
struct Model {
  std::function<double(double x, const std::vector<double>& p)> value;
  std::function<std::vector<double>(double x, const std::vector<double>& p)> gradient;
};

/// Minimises Σ ((y_i − f(x_i; p))/σ_i)² from p0. sigma empty ⇒ all σ_i = 1. Throws
/// std::invalid_argument for mismatched lengths, fewer points than parameters, a
/// non-finite value or σ_i ≤ 0.
FitResult leastSquares(const Model& model, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& sigma, std::vector<double> p0);

/// y = y0 + c x^α (x > 0), params {y0, c, α}. The start is found by scanning α on a grid
/// (y0 and c are then linear) before LM polishes all three.
FitResult fitPowerLaw(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma);

/// 1/y = 1/y0 + e x^ν: fits u = 1/y (σ_u = σ_y / y²), params {1/y0, e, ν}.
struct InversePowerLawFit {
  FitResult inverse;          ///< the fit of 1/y
  double y0 = 0, y0Err = 0;   ///< y0 = 1/u0, error propagated (|σ_u0| / u0²), from `errors`
  double y0ScaledErr = 0;     ///< same from `scaledErrors`
};
InversePowerLawFit fitInversePowerLaw(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& sigma);

/// X = X∞ + d N^{-1/2}, params {X∞, d}.
FitResult fitSizeEffect(const std::vector<double>& n, const std::vector<double>& y, const std::vector<double>& sigma);

/// Evaluations of the fitted laws (for plotting).
double powerLawValue(double x, const std::vector<double>& p);  ///< p0 + p1 x^p2

}  // namespace bp::fit
