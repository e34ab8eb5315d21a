#include "beadpack/fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace bp::fit {

namespace {

// Weighted residuals r_i = (y_i − f(x_i; p)) / σ_i for Eigen's LM.
struct Residuals : Eigen::DenseFunctor<double> {
  const Model& model;
  const std::vector<double>& x;
  const std::vector<double>& y;
  const std::vector<double>& w;  // 1/σ
  Residuals(const Model& m, const std::vector<double>& x_, const std::vector<double>& y_,
            const std::vector<double>& w_, int nParams)
      : Eigen::DenseFunctor<double>(nParams, int(x_.size())), model(m), x(x_), y(y_), w(w_) {}
  static std::vector<double> vec(const InputType& p) { return std::vector<double>(p.data(), p.data() + p.size()); }
  int operator()(const InputType& p, ValueType& r) const {
    const auto pv = vec(p);
    for (size_t i = 0; i < x.size(); ++i) {
      const double f = model.value(x[i], pv);
      r[Eigen::Index(i)] = std::isfinite(f) ? (y[i] - f) * w[i] : 1e150;
    }
    return 0;
  }
  int df(const InputType& p, JacobianType& J) const {
    const auto pv = vec(p);
    for (size_t i = 0; i < x.size(); ++i) {
      const auto g = model.gradient(x[i], pv);
      for (size_t k = 0; k < g.size(); ++k) J(Eigen::Index(i), Eigen::Index(k)) = std::isfinite(g[k]) ? -g[k] * w[i] : 0.0;
    }
    return 0;
  }
};

const char* statusText(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall: return "converged (relative reduction of chi2 below tolerance)";
    case RelativeErrorTooSmall: return "converged (relative step below tolerance)";
    case RelativeErrorAndReductionTooSmall: return "converged (step and chi2 reduction below tolerance)";
    case CosinusTooSmall: return "converged (residuals orthogonal to the Jacobian)";
    case TooManyFunctionEvaluation: return "stopped: too many function evaluations";
    case FtolTooSmall: return "stopped: ftol too small";
    case XtolTooSmall: return "stopped: xtol too small";
    case GtolTooSmall: return "stopped: gtol too small";
    case ImproperInputParameters: return "improper input parameters";
    default: return "not started";
  }
}

void checkInput(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma,
                size_t nParams) {
  if (x.size() != y.size() || (!sigma.empty() && sigma.size() != x.size()))
    throw std::invalid_argument("fit: x, y and sigma must have the same length");
  if (x.size() < nParams)
    throw std::invalid_argument("fit: " + std::to_string(x.size()) + " points for " + std::to_string(nParams) +
                                " parameters");
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) throw std::invalid_argument("fit: non-finite data point");
    if (!sigma.empty() && !(sigma[i] > 0 && std::isfinite(sigma[i])))
      throw std::invalid_argument("fit: error bars must be finite and > 0");
  }
}

// Closed-form weighted linear fit of y = a + b g(x) (for the α scan and start values).
bool linearFit(const std::vector<double>& g, const std::vector<double>& y, const std::vector<double>& w, double& a,
               double& b, double& chi2) {
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (size_t i = 0; i < g.size(); ++i) {
    const double ww = w[i] * w[i];
    S += ww; Sx += ww * g[i]; Sy += ww * y[i]; Sxx += ww * g[i] * g[i]; Sxy += ww * g[i] * y[i];
  }
  const double D = S * Sxx - Sx * Sx;
  if (!(std::abs(D) > 1e-300)) return false;
  a = (Sxx * Sy - Sx * Sxy) / D;
  b = (S * Sxy - Sx * Sy) / D;
  chi2 = 0;
  for (size_t i = 0; i < g.size(); ++i) chi2 += std::pow((y[i] - a - b * g[i]) * w[i], 2);
  return true;
}

std::vector<double> weights(const std::vector<double>& sigma, size_t n) {
  std::vector<double> w(n, 1.0);
  for (size_t i = 0; i < sigma.size(); ++i) w[i] = 1.0 / sigma[i];
  return w;
}

}  // namespace

double powerLawValue(double x, const std::vector<double>& p) { return p[0] + p[1] * std::pow(x, p[2]); }

FitResult leastSquares(const Model& model, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& sigma, std::vector<double> p0) {
  checkInput(x, y, sigma, p0.size());
  const auto w = weights(sigma, x.size());
  const int np = int(p0.size());
  Residuals f(model, x, y, w, np);
  Eigen::VectorXd p = Eigen::Map<Eigen::VectorXd>(p0.data(), np);
  Eigen::LevenbergMarquardt<Residuals> lm(f);
  lm.setMaxfev(2000 * (np + 1));
  lm.setXtol(1e-12);
  lm.setFtol(1e-12);
  const auto status = lm.minimize(p);

  FitResult r;
  r.params.assign(p.data(), p.data() + np);
  r.message = statusText(status);
  using namespace Eigen::LevenbergMarquardtSpace;
  r.converged = status == RelativeReductionTooSmall || status == RelativeErrorTooSmall ||
                status == RelativeErrorAndReductionTooSmall || status == CosinusTooSmall;
  r.evaluations = int(lm.nfev());
  Eigen::VectorXd res(x.size());
  f(p, res);
  r.chi2 = res.squaredNorm();
  r.dof = int(x.size()) - np;
  Eigen::MatrixXd J(x.size(), np);
  f.df(p, J);
  const Eigen::MatrixXd A = J.transpose() * J;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  const double inf = std::numeric_limits<double>::infinity();
  r.covariance.assign(np, std::vector<double>(np, inf));
  r.errors.assign(np, inf);
  if (lu.isInvertible()) {
    const Eigen::MatrixXd C = lu.inverse();
    for (int i = 0; i < np; ++i) {
      for (int k = 0; k < np; ++k) r.covariance[i][k] = C(i, k);
      r.errors[i] = C(i, i) >= 0 ? std::sqrt(C(i, i)) : inf;
    }
  }
  const double s = r.dof > 0 ? std::max(1.0, std::sqrt(r.chi2 / r.dof)) : 1.0;
  r.scaledErrors = r.errors;
  for (double& e : r.scaledErrors) e *= s;
  return r;
}

FitResult fitPowerLaw(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma) {
  checkInput(x, y, sigma, 3);
  for (double v : x)
    if (!(v > 0)) throw std::invalid_argument("fit: power law needs x > 0");
  const auto w = weights(sigma, x.size());
  // Scan α: for each, y0 and c follow from a linear fit; keep the best as the start.
  double best = std::numeric_limits<double>::infinity(), a0 = 0, c0 = 0, al0 = 0.4;
  std::vector<double> g(x.size());
  for (double al = 0.02; al <= 3.0; al += 0.02) {
    for (size_t i = 0; i < x.size(); ++i) g[i] = std::pow(x[i], al);
    double a, b, chi2;
    if (linearFit(g, y, w, a, b, chi2) && chi2 < best) best = chi2, a0 = a, c0 = b, al0 = al;
  }
  Model m;
  m.value = [](double xx, const std::vector<double>& p) { return p[0] + p[1] * std::pow(xx, p[2]); };
  m.gradient = [](double xx, const std::vector<double>& p) {
    const double xa = std::pow(xx, p[2]);
    return std::vector<double>{1.0, xa, p[1] * xa * std::log(xx)};
  };
  return leastSquares(m, x, y, sigma, {a0, c0, al0});
}

InversePowerLawFit fitInversePowerLaw(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& sigma) {
  checkInput(x, y, sigma, 3);
  std::vector<double> u(y.size()), su;
  for (size_t i = 0; i < y.size(); ++i) {
    if (y[i] == 0) throw std::invalid_argument("fit: 1/y needs y != 0");
    u[i] = 1.0 / y[i];
    if (!sigma.empty()) su.push_back(sigma[i] / (y[i] * y[i]));
  }
  InversePowerLawFit r;
  r.inverse = fitPowerLaw(x, u, su);
  const double u0 = r.inverse.params[0];
  r.y0 = 1.0 / u0;
  r.y0Err = r.inverse.errors[0] / (u0 * u0);
  r.y0ScaledErr = r.inverse.scaledErrors[0] / (u0 * u0);
  return r;
}

FitResult fitSizeEffect(const std::vector<double>& n, const std::vector<double>& y, const std::vector<double>& sigma) {
  checkInput(n, y, sigma, 2);
  std::vector<double> g(n.size());
  for (size_t i = 0; i < n.size(); ++i) {
    if (!(n[i] > 0)) throw std::invalid_argument("fit: sizes must be > 0");
    g[i] = 1.0 / std::sqrt(n[i]);
  }
  const auto w = weights(sigma, n.size());
  double a = 0, b = 0, chi2 = 0;
  linearFit(g, y, w, a, b, chi2);
  Model m;
  m.value = [](double N, const std::vector<double>& p) { return p[0] + p[1] / std::sqrt(N); };
  m.gradient = [](double N, const std::vector<double>&) { return std::vector<double>{1.0, 1.0 / std::sqrt(N)}; };
  return leastSquares(m, n, y, sigma, {a, b});
}

}  // namespace bp::fit
