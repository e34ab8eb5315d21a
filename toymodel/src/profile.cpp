// Profiles for the slider toy model: analytic sine and sawtooth, Fourier series, and a periodic
// cubic spline through a table. Statistics (H, max slope, total rise) are what the analytic
// friction coefficients are made of (paper §III E 3): μ_S = max h′, μ_D = total rise / λ.
#include "beadpack/toymodel/profile.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace bp::toy {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

void requirePositive(double v, const char* what) {
  if (!std::isfinite(v) || v <= 0)
    throw std::invalid_argument(std::string(what) + " must be finite and > 0 (got " + fmt(v) + ")");
}

// A smooth profile whose h, h′ and h″ all come from one member derivative(s, d), d = 0, 1, 2
// (the Fourier series and the spline locate their term or interval once for all three).
// CRTP, so the calls stay direct.
template <class Derived>
class ByOrderProfile : public Profile {
 protected:
  using Profile::Profile;
  double hLocal(double s) const final { return self().derivative(s, 0); }
  double dhLocal(double s) const final { return self().derivative(s, 1); }
  double d2hLocal(double s) const final { return self().derivative(s, 2); }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

class SineProfile final : public Profile {
 public:
  SineProfile(double H, double lambda) : Profile(lambda, false), amp_(H / 2), k_(kTwoPi / lambda) {
    stats_.height = H;
    stats_.maxSlope = amp_ * k_;  // = πH/λ, at the inflection points
    stats_.minSlope = -amp_ * k_;
    stats_.totalRise = H;
    stats_.lowestX = 0.75 * lambda;
    stats_.humps = 1;
  }
  std::string describe() const override {
    return "sine H=" + fmt(2 * amp_) + " λ=" + fmt(lambda_);
  }
  std::string kind() const override { return "sine"; }

 protected:
  double hLocal(double s) const override { return amp_ * std::sin(k_ * s); }
  double dhLocal(double s) const override { return amp_ * k_ * std::cos(k_ * s); }
  double d2hLocal(double s) const override { return -amp_ * k_ * k_ * std::sin(k_ * s); }

 private:
  double amp_, k_;
};

class SawtoothProfile final : public Profile {
 public:
  SawtoothProfile(double H, double lambda) : Profile(lambda, true), H_(H) {
    stats_.height = H;
    stats_.maxSlope = H / lambda;
    stats_.minSlope = H / lambda;  // the drop itself is vertical
    stats_.totalRise = H;
    stats_.lowestX = 0.0;  // the bottom corner, right of the drop
    stats_.humps = 1;
  }
  std::string describe() const override {
    return "sawtooth H=" + fmt(H_) + " λ=" + fmt(lambda_);
  }
  std::string kind() const override { return "sawtooth"; }

 protected:
  // Linear in s, so a local coordinate a few ulps outside [0, λ) extends the same ramp.
  double hLocal(double s) const override { return H_ * (s / lambda_) - H_ / 2; }
  double dhLocal(double) const override { return H_ / lambda_; }
  double d2hLocal(double) const override { return 0.0; }

 private:
  double H_;
};

class FourierProfile final : public ByOrderProfile<FourierProfile> {
 public:
  FourierProfile(std::vector<double> c, double lambda)
      : ByOrderProfile(lambda, false), c_(std::move(c)), k_(kTwoPi / lambda) {
    computeStatsNumerically(std::max<int>(4096, 512 * int(c_.size())));
  }
  std::string describe() const override {
    std::ostringstream os;
    os.precision(6);
    os << "fourier:";
    for (size_t i = 0; i < c_.size(); ++i) os << (i ? "," : "") << c_[i];
    os << " λ=" << lambda_ << " (H=" << stats_.height << ")";
    return os.str();
  }
  std::string kind() const override { return "fourier"; }

 private:
  friend ByOrderProfile<FourierProfile>;
  // d-th derivative of Σ a_k cos(kκs) + b_k sin(kκs).
  double derivative(double s, int d) const {
    double r = 0;
    for (size_t i = 0; i + 1 < c_.size(); i += 2) {
      double kk = double(i / 2 + 1) * k_;
      double a = c_[i], b = c_[i + 1], cs = std::cos(kk * s), sn = std::sin(kk * s);
      if (d == 0) r += a * cs + b * sn;
      else if (d == 1) r += kk * (-a * sn + b * cs);
      else r += -kk * kk * (a * cs + b * sn);
    }
    return r;
  }
  std::vector<double> c_;
  double k_;
};

// Periodic cubic spline (C²): second derivatives m_i from the cyclic tridiagonal system
//   d_{i-1} m_{i-1} + 2(d_{i-1}+d_i) m_i + d_i m_{i+1} = 6[(y_{i+1}-y_i)/d_i - (y_i-y_{i-1})/d_{i-1}],
// solved by the Thomas algorithm with a Sherman–Morrison correction for the corner terms.
class TableProfile final : public ByOrderProfile<TableProfile> {
 public:
  TableProfile(std::vector<double> x, std::vector<double> y)
      : ByOrderProfile(x.back() - x.front(), false), x_(std::move(x)), y_(std::move(y)) {
    const size_t n = x_.size() - 1;  // intervals = unknowns
    std::vector<double> d(n), a(n), b(n), c(n), r(n);
    for (size_t i = 0; i < n; ++i) d[i] = x_[i + 1] - x_[i];
    for (size_t i = 0; i < n; ++i) {
      size_t im = (i + n - 1) % n;
      a[i] = d[im];
      b[i] = 2 * (d[im] + d[i]);
      c[i] = d[i];
      // y_{i-1} for i = 0 is y_{n-1}, since y_n = y_0 closes the period.
      r[i] = 6 * ((y_[i + 1] - y_[i]) / d[i] - (y_[i] - y_[im]) / d[im]);
    }
    m_ = solveCyclic(a, b, c, r);
    m_.push_back(m_[0]);
    computeStatsNumerically(std::max<int>(4096, 16 * int(n)));
  }
  std::string describe() const override {
    return "table (" + std::to_string(x_.size()) + " rows) λ=" + fmt(lambda_) +
           " (H=" + fmt(stats_.height) + ")";
  }
  std::string kind() const override { return "table"; }

 private:
  friend ByOrderProfile<TableProfile>;
  static std::vector<double> solveCyclic(std::vector<double> a, std::vector<double> b,
                                         std::vector<double> c, std::vector<double> r) {
    const size_t n = b.size();
    // A = T + u vᵀ with u = (γ, 0.., c_{n-1}), v = (1, 0.., a_0/γ).
    double alpha = a[0], beta = c[n - 1], gamma = -b[0];
    b[0] -= gamma;
    b[n - 1] -= alpha * beta / gamma;
    auto thomas = [&](std::vector<double> rhs) {
      std::vector<double> cp(n), out(n);
      double den = b[0];
      cp[0] = c[0] / den;
      rhs[0] /= den;
      for (size_t i = 1; i < n; ++i) {
        den = b[i] - a[i] * cp[i - 1];
        cp[i] = c[i] / den;
        rhs[i] = (rhs[i] - a[i] * rhs[i - 1]) / den;
      }
      out[n - 1] = rhs[n - 1];
      for (size_t i = n - 1; i-- > 0;) out[i] = rhs[i] - cp[i] * out[i + 1];
      return out;
    };
    std::vector<double> u(n, 0.0);
    u[0] = gamma;
    u[n - 1] = beta;
    std::vector<double> y = thomas(r), z = thomas(u);
    double fact = (y[0] + alpha * y[n - 1] / gamma) / (1 + z[0] + alpha * z[n - 1] / gamma);
    for (size_t i = 0; i < n; ++i) y[i] -= fact * z[i];
    return y;
  }
  double derivative(double s, int deriv) const {
    // The table keeps its own abscissae: wrap s into [x_0, x_0 + λ).
    double xs = s - lambda_ * std::floor((s - x_.front()) / lambda_);
    auto it = std::upper_bound(x_.begin(), x_.end(), xs);
    size_t i = size_t(std::clamp<std::ptrdiff_t>(it - x_.begin() - 1, 0, std::ptrdiff_t(x_.size()) - 2));
    double d = x_[i + 1] - x_[i];
    double A = (x_[i + 1] - xs) / d, B = (xs - x_[i]) / d;
    double m0 = m_[i], m1 = m_[i + 1];
    if (deriv == 0)
      return A * y_[i] + B * y_[i + 1] + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * d * d / 6;
    if (deriv == 1)
      return (y_[i + 1] - y_[i]) / d - (3 * A * A - 1) / 6 * d * m0 + (3 * B * B - 1) / 6 * d * m1;
    return A * m0 + B * m1;
  }
  std::vector<double> x_, y_, m_;
};

}  // namespace

double Profile::period(double x) const { return std::floor(x / lambda_); }

void Profile::computeStatsNumerically(int samples) {
  const double L = lambda_;
  const double ds = L / samples;
  // Bisection for a sign change of f on [a, b].
  auto refine = [](auto f, double a, double b) {
    double fa = f(a);
    for (int it = 0; it < 100 && b - a > 1e-15 * (1 + std::abs(a)); ++it) {
      double m = 0.5 * (a + b), fm = f(m);
      if ((fm > 0) == (fa > 0)) { a = m; fa = fm; } else { b = m; }
    }
    return 0.5 * (a + b);
  };
  auto dh = [&](double s) { return dhLocal(s); };
  auto d2h = [&](double s) { return d2hLocal(s); };
  double hmin = hLocal(0), hmax = hmin, xmin = 0;
  double smax = dhLocal(0), smin = smax;
  std::vector<double> extremaH;  // values of h at its extrema, in order
  int maxima = 0;
  for (int i = 0; i < samples; ++i) {
    double a = i * ds, b = (i + 1) * ds;
    double ha = hLocal(a);
    if (ha < hmin) { hmin = ha; xmin = a; }
    hmax = std::max(hmax, ha);
    smax = std::max(smax, dhLocal(a));
    smin = std::min(smin, dhLocal(a));
    double da = dhLocal(a), db = dhLocal(b);
    if ((da > 0) != (db > 0)) {
      double e = refine(dh, a, b), he = hLocal(e);
      extremaH.push_back(he);
      if (da > 0) ++maxima;
      if (he < hmin) { hmin = he; xmin = e; }
      hmax = std::max(hmax, he);
    }
    double ca = d2hLocal(a), cb = d2hLocal(b);
    if ((ca > 0) != (cb > 0)) {
      double e = refine(d2h, a, b);
      smax = std::max(smax, dhLocal(e));
      smin = std::min(smin, dhLocal(e));
    }
  }
  double rise = 0;
  for (size_t i = 0; i < extremaH.size(); ++i) {
    double dd = extremaH[(i + 1) % extremaH.size()] - extremaH[i];
    if (dd > 0) rise += dd;
  }
  stats_.height = hmax - hmin;
  stats_.maxSlope = smax;
  stats_.minSlope = smin;
  stats_.totalRise = rise;
  stats_.lowestX = xmin;
  stats_.humps = maxima;
}

std::shared_ptr<const Profile> makeSineProfile(double height, double wavelength) {
  requirePositive(height, "height H");
  requirePositive(wavelength, "wavelength λ");
  return std::make_shared<SineProfile>(height, wavelength);
}

std::shared_ptr<const Profile> makeSawtoothProfile(double height, double wavelength) {
  requirePositive(height, "height H");
  requirePositive(wavelength, "wavelength λ");
  return std::make_shared<SawtoothProfile>(height, wavelength);
}


// Equivalent slider (Fig. 12b), drop at s = 0 ≡ λ: flat on [0, s0 - w], a parabolic fillet
// on [s0 - w, s0 + w] where the slope grows linearly from 0 to m (constant curvature m/2w, so
// an equilibrium at any F/W < m has the same restoring stiffness), then the ramp of slope m up
// to λ. The fillet rises by m w, so h(λ⁻) - h(0) = m (λ - s0) = H exactly.
class EquivalentProfile final : public Profile {
 public:
  EquivalentProfile(double muS, double muD, double lambda)
      : Profile(lambda, true), m_(muS), H_(muD * lambda), s0_(lambda * (1.0 - muD / muS)) {
    w_ = std::min({0.02 * lambda, 0.5 * s0_, 0.5 * (lambda - s0_)});
    stats_.height = H_;
    stats_.maxSlope = m_;
    stats_.minSlope = 0.0;
    stats_.totalRise = H_;
    stats_.lowestX = 0.5 * std::max(0.0, s0_ - w_);
    stats_.humps = 1;
  }
  std::string describe() const override {
    return "equivalent slope=" + fmt(m_) + " f=" + fmt(1.0 - s0_ / lambda_) + " H=" + fmt(H_) + " λ=" + fmt(lambda_);
  }
  std::string kind() const override { return "equivalent"; }

 protected:
  double hLocal(double s) const override {
    if (w_ <= 0) return m_ * (s - s0_) - H_ / 2;  // f = 1: the sawtooth
    if (s <= s0_ - w_) return -H_ / 2;
    if (s >= s0_ + w_) return m_ * (s - s0_) - H_ / 2;
    const double u = s - s0_ + w_;
    return m_ * u * u / (4 * w_) - H_ / 2;
  }
  double dhLocal(double s) const override {
    if (w_ <= 0) return m_;
    if (s <= s0_ - w_) return 0.0;
    if (s >= s0_ + w_) return m_;
    return m_ * (s - s0_ + w_) / (2 * w_);
  }
  double d2hLocal(double s) const override {
    if (w_ <= 0 || s <= s0_ - w_ || s >= s0_ + w_) return 0.0;
    return m_ / (2 * w_);
  }

 private:
  double m_, H_, s0_, w_ = 0;
};

std::shared_ptr<const Profile> makeEquivalentProfile(double muStatic, double muDynamic, double wavelength) {
  requirePositive(wavelength, "wavelength λ");
  if (!(std::isfinite(muStatic) && std::isfinite(muDynamic) && muStatic > 0 && muDynamic > 0))
    throw std::invalid_argument("equivalent slider: μ_S and μ_D must be finite and > 0");
  if (muDynamic > muStatic)
    throw std::invalid_argument("equivalent slider: μ_D = " + fmt(muDynamic) + " exceeds μ_S = " + fmt(muStatic) +
                                " (a packing has μ_stat ≥ μ*)");
  return std::make_shared<EquivalentProfile>(muStatic, muDynamic, wavelength);
}

std::shared_ptr<const Profile> makeFourierProfile(const std::vector<double>& coefficients,
                                                  double wavelength) {
  requirePositive(wavelength, "wavelength λ");
  if (coefficients.empty() || coefficients.size() % 2 != 0)
    throw std::invalid_argument("fourier coefficients must come in pairs a1,b1,a2,b2,... (got " +
                                std::to_string(coefficients.size()) + " numbers)");
  bool any = false;
  for (double c : coefficients) {
    if (!std::isfinite(c)) throw std::invalid_argument("fourier coefficient is not finite");
    // Lengths within the toy model's meaningful range (docs/exit-codes.md): 1e308 would
    // stall the integrator ("time does not advance").
    if (std::abs(c) > 1e4) throw std::invalid_argument("fourier coefficient " + fmt(c) + " is out of range (|a|, |b| <= 1e4)");
    any = any || c != 0;
  }
  if (!any) throw std::invalid_argument("fourier coefficients are all zero: the profile is flat");
  auto p = std::make_shared<FourierProfile>(coefficients, wavelength);
  if (!(p->peakToTrough() > 1e-12 * wavelength))
    throw std::invalid_argument("fourier profile is flat (H = 0)");
  return p;
}

std::shared_ptr<const Profile> makeTableProfile(const std::vector<double>& x,
                                                const std::vector<double>& h) {
  if (x.size() != h.size()) throw std::invalid_argument("table: x and h differ in length");
  if (x.size() < 4)
    throw std::invalid_argument("table: need at least 4 rows over one period (got " +
                                std::to_string(x.size()) + ")");
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(h[i]))
      throw std::invalid_argument("table: row " + std::to_string(i + 1) + " is not finite");
    if (std::abs(x[i]) > 1e4 || std::abs(h[i]) > 1e4)
      throw std::invalid_argument("table: row " + std::to_string(i + 1) + " is out of range (|x|, |h| <= 1e4)");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw std::invalid_argument("table: x must increase strictly (row " + std::to_string(i + 1) +
                                  ")");
  }
  double scale = 0;
  for (double v : h) scale = std::max(scale, std::abs(v));
  if (std::abs(h.back() - h.front()) > 1e-9 * std::max(scale, 1e-300))
    throw std::invalid_argument(
        "table is not one period: the last row must repeat the first h one wavelength later (h = " +
        fmt(h.front()) + " first, " + fmt(h.back()) + " last)");
  auto p = std::make_shared<TableProfile>(x, h);
  if (!(p->wavelength() >= 1e-4)) throw std::invalid_argument("table: the wavelength is below 1e-4");
  if (!(p->peakToTrough() > 1e-12 * p->wavelength()))
    throw std::invalid_argument("table: the profile is flat (H = 0)");
  return p;
}

namespace {
bool parseNumber(std::string s, double& out) {
  auto b = s.find_first_not_of(" \t\r");
  auto e = s.find_last_not_of(" \t\r");
  if (b == std::string::npos) return false;
  s = s.substr(b, e - b + 1);
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && errno != ERANGE && std::isfinite(out);
}
}  // namespace

void readProfileTable(const std::string& path, std::vector<double>& x, std::vector<double>& h) {
  // A regular file of at most 16 MiB (a one-period table has a few thousand rows): no
  // unbounded read of /dev/zero, no hang on a FIFO.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw std::invalid_argument("table: cannot read '" + path + "' (no such file)");
  if (!std::filesystem::is_regular_file(st)) throw std::invalid_argument("table: '" + path + "' is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > (size_t(16) << 20))
    throw std::invalid_argument("table: '" + path + "' is too large (at most 16 MiB for one period)");
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("table: cannot read '" + path + "'");
  x.clear();
  h.clear();
  std::string line;
  int lineNo = 0;
  bool sawData = false;
  while (std::getline(in, line)) {
    ++lineNo;
    auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    double vx, vh;
    bool ok = fields.size() == 2 && parseNumber(fields[0], vx) && parseNumber(fields[1], vh);
    if (!ok) {
      // A header line before the data (fields starting with a letter) is allowed.
      bool header = !sawData && fields.size() == 2 && std::isalpha((unsigned char)line[b]);
      if (header) { sawData = true; continue; }
      throw std::invalid_argument("table " + path + ":" + std::to_string(lineNo) +
                                  ": expected two finite numbers 'x,h', got '" + line + "'");
    }
    sawData = true;
    x.push_back(vx);
    h.push_back(vh);
  }
}

ProfileDef parseProfileSpec(const std::string& spec) {
  ProfileDef d;
  if (spec == "sine" || spec == "sawtooth") {
    d.kind = spec;
    return d;
  }
  if (spec.rfind("fourier:", 0) == 0) {
    d.kind = "fourier";
    std::string list = spec.substr(8);
    if (list.empty()) throw std::invalid_argument("fourier: empty coefficient list");
    std::stringstream ss(list);
    std::string f;
    int i = 0;
    while (std::getline(ss, f, ',')) {
      ++i;
      double v;
      if (!parseNumber(f, v))
        throw std::invalid_argument("fourier: coefficient " + std::to_string(i) + " ('" + f +
                                    "') is not a finite number");
      d.coefficients.push_back(v);
    }
    if (list.back() == ',') throw std::invalid_argument("fourier: trailing comma in the list");
    if (d.coefficients.size() % 2 != 0)
      throw std::invalid_argument("fourier: coefficients must come in pairs a1,b1,a2,b2,... (got " +
                                  std::to_string(d.coefficients.size()) + ")");
    return d;
  }
  if (spec.rfind("equivalent:", 0) == 0) {
    d.kind = "equivalent";
    std::stringstream ss(spec.substr(11));
    std::string a, b, extra;
    if (!std::getline(ss, a, ',') || !std::getline(ss, b, ',') || std::getline(ss, extra, ',') ||
        !parseNumber(a, d.muStatic) || !parseNumber(b, d.muDynamic))
      throw std::invalid_argument("equivalent: expected equivalent:MU_S,MU_D (two finite numbers)");
    return d;
  }
  if (spec.rfind("table:", 0) == 0) {
    d.kind = "table";
    std::string path = spec.substr(6);
    if (path.empty()) throw std::invalid_argument("table: missing file name (table:FILE.csv)");
    readProfileTable(path, d.tableX, d.tableH);
    return d;
  }
  throw std::invalid_argument("unknown profile '" + spec +
                              "' (use sine, sawtooth, fourier:a1,b1,... or table:FILE.csv)");
}

std::shared_ptr<const Profile> makeProfile(const ProfileDef& def) {
  if (def.kind == "sine") return makeSineProfile(def.height, def.wavelength);
  if (def.kind == "sawtooth") return makeSawtoothProfile(def.height, def.wavelength);
  if (def.kind == "fourier") return makeFourierProfile(def.coefficients, def.wavelength);
  if (def.kind == "table") return makeTableProfile(def.tableX, def.tableH);
  if (def.kind == "equivalent") return makeEquivalentProfile(def.muStatic, def.muDynamic, def.wavelength);
  throw std::invalid_argument("unknown profile kind '" + def.kind + "'");
}

}  // namespace bp::toy
