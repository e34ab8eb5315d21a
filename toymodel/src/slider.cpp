// The bumpy slider: equations of motion, contact events and energy bookkeeping.
//
// On the surface the slider has one degree of freedom x = x1, with x2 = h(x), velocity u = ẋ,
// tangent t = (1, h′)/√q, normal n = (−h′, 1)/√q, q = 1 + h′². Lagrange's equation with the
// generalised forces of the drive F_h (horizontal), gravity, viscosity −γ v_t and Coulomb
// friction −μ0 N sgn(u) t gives
//   M q ü = −M h′h″u² + F_h − W h′ − γ q u − μ0 N √q sgn(u),
// and the normal reaction, from M a·n = N + (F_h, −W)·n with a·n = h″u²/√q,
//   N = (M h″ u² + W + F_h h′)/√q.
// N < 0 is a take-off (the slider flies ballistically). Landing keeps the tangential velocity
// and removes the normal one (inelastic). The piston is a unilateral constraint x ≥ x_p(t):
// in contact u = V, ü = 0, so its force is
//   P = [M h′h″V² + W h′ + γ q V + μ0 (M h″V² + W)] / (1 − μ0 h′),
// and it lets go when P < 0; catching up with a slower slider is a plastic impact (impulse
// J = M q (V − u), work J V). The energy equation dE/dt = F_h u − γ q u² − μ0 N √q |u| is
// integrated in the same Runge–Kutta quadrature as the motion, so the balance closes to the
// solver tolerance; impulsive losses are the exact jumps of E.
#include "beadpack/toymodel/slider.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace bp::toy {

namespace {
enum : unsigned { kTakeoff = 1, kRelease = 2, kCatch = 4, kReverse = 8, kLand = 16, kSlip = 32 };
enum { X = 0, YPOS = 1, VX = 2, VY = 3, WORK = 4, VISC = 5, FRIC = 6, IVX = 7, IVY = 8, IV2 = 9 };
constexpr double kCatchSlack = 1e-12;  // [λ] piston catch hysteresis, avoids chattering at release
}  // namespace

const char* contactName(ContactState c) {
  switch (c) {
    case ContactState::Flight: return "flight";
    case ContactState::Slide: return "slide";
    case ContactState::Stick: return "stick";
    case ContactState::Corner: return "corner";
  }
  return "?";
}

SliderDef defaultSliderDef() { return SliderDef{}; }

Slider::Slider(std::shared_ptr<const Profile> profile, const SliderDef& def, double x0)
    : profile_(std::move(profile)), def_(def) {
  if (!profile_) throw std::invalid_argument("slider: no profile");
  auto bad = [](double v) { return !std::isfinite(v); };
  if (bad(def_.mass) || def_.mass <= 0) throw std::invalid_argument("slider: mass must be > 0");
  if (bad(def_.weight) || def_.weight <= 0) throw std::invalid_argument("slider: weight must be > 0");
  if (bad(def_.damping) || def_.damping < 0) throw std::invalid_argument("slider: damping must be >= 0");
  if (bad(def_.friction) || def_.friction < 0) throw std::invalid_argument("slider: friction must be >= 0");
  if (bad(def_.pistonVelocity) || def_.pistonVelocity < 0)
    throw std::invalid_argument("slider: piston velocity must be >= 0");
  if (bad(def_.tolerance) || def_.tolerance <= 0) throw std::invalid_argument("slider: tolerance must be > 0");
  if (bad(def_.maxStepTravel) || def_.maxStepTravel <= 0)
    throw std::invalid_argument("slider: maxStepTravel must be > 0");
  if (def_.friction * profile_->stats().maxSlope >= 1)
  {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "slider: friction μ0 = %g with max slope %g wedges the slider (φ0 + ψ ≥ 90°: "
                  "no force can push it up the steepest slope)",
                  def_.friction, profile_->stats().maxSlope);
    throw std::invalid_argument(buf);
  }
  lambda_ = profile_->wavelength();
  g_ = def_.weight / def_.mass;
  t0_ = std::sqrt(def_.mass * profile_->peakToTrough() / def_.weight);
  gamma_ = def_.damping * def_.mass / t0_;
  if (std::isnan(x0)) x0 = profile_->stats().lowestX;
  if (bad(x0)) throw std::invalid_argument("slider: start position is not finite");
  s_.position = {x0, profile_->h(x0)};
  startX_ = x0;
  s_.contact = ContactState::Slide;
  hTry_ = 0.01 * t0_;
  stopIfStuck();
  resolve();
  energy0_ = mechanicalEnergy();
  record(true);
}

double Slider::normalForce(double x, double u, double fh) const {
  double p = profile_->slope(x), k = profile_->curvature(x);
  return (def_.mass * k * u * u + def_.weight + fh * p) / std::sqrt(1 + p * p);
}

double Slider::pistonForce(double x) const {
  const double p = profile_->slope(x), k = profile_->curvature(x), V = def_.pistonVelocity;
  const double M = def_.mass, W = def_.weight, mu = def_.friction;
  double a = M * p * k * V * V + W * p + gamma_ * (1 + p * p) * V;
  return (a + mu * (M * k * V * V + W)) / (1 - mu * p);
}

Slider::Y Slider::pack() const {
  return {s_.position.x, s_.position.y, s_.velocity.x, s_.velocity.y, s_.driveWork,
          s_.viscousLoss, s_.frictionLoss, s_.integralV1, s_.integralV2, s_.integralSpeed2};
}

void Slider::unpack(const Y& y) {
  s_.position = {y[X], y[YPOS]};
  s_.velocity = {y[VX], y[VY]};
  s_.driveWork = y[WORK];
  s_.viscousLoss = y[VISC];
  s_.frictionLoss = y[FRIC];
  s_.integralV1 = y[IVX];
  s_.integralV2 = y[IVY];
  s_.integralSpeed2 = y[IV2];
  if (drive_ == Drive::Piston) s_.pistonX = pistonAt(s_.time);
}

Slider::Y Slider::rhs(double, const Y& y) const {
  Y d{};
  const double M = def_.mass, W = def_.weight, mu = def_.friction;
  const double fh = drive_ == Drive::Force ? s_.force : 0.0;
  switch (s_.contact) {
    case ContactState::Stick:
    case ContactState::Corner:
      return d;  // at rest; a piston catch is found from x_p(t) by the event search
    case ContactState::Flight: {
      double ax = s_.pushed ? 0.0 : fh / M;  // the piston holds v1 = V (it exerts no force in flight)
      d[X] = y[VX];
      d[YPOS] = y[VY];
      d[VX] = ax;
      d[VY] = -g_;
      d[WORK] = s_.pushed ? 0.0 : fh * y[VX];
      d[IVX] = y[VX];
      d[IVY] = y[VY];
      d[IV2] = y[VX] * y[VX] + y[VY] * y[VY];
      return d;
    }
    case ContactState::Slide: break;
  }
  const double x = y[X];
  const double p = profile_->slope(x), k = profile_->curvature(x), q = 1 + p * p, sq = std::sqrt(q);
  if (s_.pushed) {
    const double V = def_.pistonVelocity, P = pistonForce(x);
    const double N = (M * k * V * V + W + P * p) / sq;
    d[X] = V;
    d[YPOS] = p * V;
    d[VX] = 0;
    d[VY] = k * V * V;
    d[WORK] = P * V;
    d[VISC] = gamma_ * q * V * V;
    d[FRIC] = mu * N * sq * V;
    d[IVX] = V;
    d[IVY] = p * V;
    d[IV2] = q * V * V;
    return d;
  }
  const double u = y[VX];
  const double N = (M * k * u * u + W + fh * p) / sq;
  const double fr = mu > 0 ? mu * N * sq * slideDir_ : 0.0;  // generalised Coulomb force magnitude
  const double udot = (-M * p * k * u * u + fh - W * p - gamma_ * q * u - fr) / (M * q);
  d[X] = u;
  d[YPOS] = p * u;
  d[VX] = udot;
  d[VY] = k * u * u + p * udot;
  d[WORK] = fh * u;
  d[VISC] = gamma_ * q * u * u;
  d[FRIC] = fr * u;
  d[IVX] = u;
  d[IVY] = p * u;
  d[IV2] = q * u * u;
  return d;
}

// One Dormand–Prince 5(4) step; *err is the scaled error norm (≤ 1: acceptable).
Slider::Y Slider::dopri(double t, const Y& y, double h, double* err) const {
  static constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45,
                          a42 = -56.0 / 15, a43 = 32.0 / 9, a51 = 19372.0 / 6561,
                          a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729,
                          a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                          a64 = 49.0 / 176, a65 = -5103.0 / 18656, b1 = 35.0 / 384,
                          b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84,
                          e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                          e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
  const size_t n = y.size();
  auto comb = [&](std::initializer_list<std::pair<double, const Y*>> terms) {
    Y r = y;
    for (auto& [c, kk] : terms)
      for (size_t i = 0; i < n; ++i) r[i] += h * c * (*kk)[i];
    return r;
  };
  Y k1 = rhs(t, y);
  Y k2 = rhs(t + h / 5, comb({{a21, &k1}}));
  Y k3 = rhs(t + 3 * h / 10, comb({{a31, &k1}, {a32, &k2}}));
  Y k4 = rhs(t + 4 * h / 5, comb({{a41, &k1}, {a42, &k2}, {a43, &k3}}));
  Y k5 = rhs(t + 8 * h / 9, comb({{a51, &k1}, {a52, &k2}, {a53, &k3}, {a54, &k4}}));
  Y k6 = rhs(t + h, comb({{a61, &k1}, {a62, &k2}, {a63, &k3}, {a64, &k4}, {a65, &k5}}));
  Y out = comb({{b1, &k1}, {b3, &k3}, {b4, &k4}, {b5, &k5}, {b6, &k6}});
  if (err) {
    Y k7 = rhs(t + h, out);
    const double H = profile_->peakToTrough(), vs = std::sqrt(g_ * H) + def_.pistonVelocity;
    const double es = def_.weight * H;
    const std::array<double, 10> scale{lambda_, H, vs, vs, es, es, es, lambda_, lambda_, lambda_ * vs};
    double e = 0;
    for (size_t i = 0; i < n; ++i) {
      double ei = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
      e = std::max(e, std::abs(ei) / (def_.tolerance * scale[i]));
    }
    *err = e;
  }
  return out;
}

unsigned Slider::events(double t, const Y& y) const {
  unsigned ev = 0;
  const bool piston = drive_ == Drive::Piston;
  const double fh = drive_ == Drive::Force ? s_.force : 0.0;
  const double x = y[X];
  const bool behind = piston && !s_.pushed && x - pistonAt(t) < -kCatchSlack * lambda_;
  switch (s_.contact) {
    case ContactState::Flight:
      if (y[YPOS] < profile_->h(x)) ev |= kLand;
      if (behind) ev |= kCatch;
      break;
    case ContactState::Slide:
      if (s_.pushed) {
        double P = pistonForce(x);
        if (normalForce(x, def_.pistonVelocity, P) < 0) ev |= kTakeoff;
        if (P < 0) ev |= kRelease;
      } else {
        if (normalForce(x, y[VX], fh) < 0) ev |= kTakeoff;
        if (behind) ev |= kCatch;
        if (def_.friction > 0 && y[VX] * slideDir_ < 0) ev |= kReverse;
      }
      break;
    case ContactState::Stick:
    case ContactState::Corner: {
      if (behind) ev |= kCatch;
      double p = profile_->slope(x), sq = std::sqrt(1 + p * p);
      double qt = (fh - def_.weight * p) / sq, n0 = (def_.weight + fh * p) / sq;
      double hold = def_.friction * n0;
      if (s_.contact == ContactState::Stick ? std::abs(qt) > hold : qt > hold) ev |= kSlip;
      break;
    }
  }
  return ev;
}

int Slider::dropCrossing(const Y& a, const Y& b) const {
  if (!profile_->hasDrop()) return 0;
  if (s_.contact != ContactState::Slide && s_.contact != ContactState::Flight) return 0;
  double ka = profile_->period(a[X]), kb = profile_->period(b[X]);
  if (kb > ka) return s_.contact == ContactState::Slide ? 1 : 0;
  if (kb < ka) return -1;
  return 0;
}

// At rest (u = 0): held at the foot of a drop, stuck by friction, or sliding off.
void Slider::stopIfStuck() {
  if (s_.contact != ContactState::Slide || s_.pushed || s_.velocity.x != 0) return;
  const double x = s_.position.x, fh = drive_ == Drive::Force ? s_.force : 0.0;
  const double p = profile_->slope(x), sq = std::sqrt(1 + p * p);
  const double qt = (fh - def_.weight * p) / sq, hold = def_.friction * (def_.weight + fh * p) / sq;
  const double s = x - lambda_ * profile_->period(x);
  if (profile_->hasDrop() && s < 1e-12 * lambda_ && qt <= hold) {
    s_.contact = ContactState::Corner;
  } else if (def_.friction > 0 && std::abs(qt) <= hold) {
    s_.contact = ContactState::Stick;
  } else {
    slideDir_ = qt >= 0 ? 1.0 : -1.0;
  }
}

void Slider::snapToPiston() {
  s_.position.x = pistonAt(s_.time);
  s_.pistonX = s_.position.x;
}

void Slider::catchPiston() {
  const double E0 = mechanicalEnergy(), V = def_.pistonVelocity, M = def_.mass;
  snapToPiston();
  double J = 0;
  if (s_.contact == ContactState::Flight) {
    if (s_.velocity.x < V) {
      J = M * (V - s_.velocity.x);
      s_.velocity.x = V;
      s_.pushed = true;
    }
  } else {
    const double x = s_.position.x, p = profile_->slope(x), q = 1 + p * p;
    double u = s_.contact == ContactState::Slide ? s_.velocity.x : 0.0;
    s_.contact = ContactState::Slide;
    if (u < V) {
      J = M * q * (V - u);  // horizontal impulse = jump of the generalised momentum M q u
      u = V;
      s_.pushed = true;
    }
    s_.position.y = profile_->h(x);
    s_.velocity = {u, p * u};
    slideDir_ = 1;
  }
  s_.driveWork += J * V;
  s_.impactLoss += E0 + J * V - mechanicalEnergy();
  if (s_.pushed) ++s_.pistonCatches;
}

void Slider::resolve() {
  const double fh = drive_ == Drive::Force ? s_.force : 0.0;
  for (int it = 0; it < 64; ++it) {
    const unsigned ev = events(s_.time, pack());
    if (!ev) return;
    const double x = s_.position.x, p = profile_->slope(x), q = 1 + p * p, sq = std::sqrt(q);
    if (ev & kLand) {
      // Inelastic landing: keep the tangential velocity, drop the normal one.
      const double E0 = mechanicalEnergy();
      const double u = (s_.velocity.x + p * s_.velocity.y) / q;
      s_.position.y = profile_->h(x);
      s_.velocity = {u, p * u};
      s_.contact = ContactState::Slide;
      ++s_.landings;
      s_.impactLoss += E0 - mechanicalEnergy();
      if (s_.pushed) {
        s_.pushed = false;
        if (u < def_.pistonVelocity) catchPiston();  // the piston stops it sliding back
      }
      slideDir_ = s_.velocity.x > 0 ? 1.0 : -1.0;
      if (s_.velocity.x == 0) stopIfStuck();
    } else if (ev & kCatch) {
      catchPiston();
    } else if (ev & kTakeoff) {
      s_.contact = ContactState::Flight;
      ++s_.takeoffs;
    } else if (ev & kRelease) {
      s_.pushed = false;  // the slider runs ahead of the piston
      slideDir_ = 1;
    } else if (ev & kReverse) {
      const double qt = (fh - def_.weight * p) / sq, n0 = (def_.weight + fh * p) / sq;
      if (std::abs(qt) <= def_.friction * n0) {
        const double E0 = mechanicalEnergy();
        s_.velocity = {0, 0};
        s_.contact = ContactState::Stick;
        s_.frictionLoss += E0 - mechanicalEnergy();  // the last sliver of kinetic energy
      } else {
        slideDir_ = -slideDir_;
      }
    } else if (ev & kSlip) {
      const double qt = (fh - def_.weight * p) / sq;
      s_.contact = ContactState::Slide;
      s_.velocity = {0, 0};
      slideDir_ = qt >= 0 ? 1.0 : -1.0;
    }
  }
  throw std::logic_error("bp::toy::Slider: contact events did not settle at t = " +
                         std::to_string(s_.time));
}

void Slider::applyDrop(int direction) {
  const double x = s_.position.x;
  // The foot of the drop on the right of x: the smallest double with period() = period(x).
  auto foot = [&]() {
    double k = profile_->period(x), f = k * lambda_;
    while (profile_->period(f) < k) f = std::nextafter(f, INFINITY);
    return f;
  };
  if (s_.contact == ContactState::Slide && direction > 0) {
    // Off the top of the cliff: the velocity is the surface velocity there.
    s_.contact = ContactState::Flight;
    ++s_.takeoffs;
  } else if (s_.contact == ContactState::Slide && direction < 0) {
    // Back into the cliff face: plastic impact with the wall, rest in the corner.
    const double E0 = mechanicalEnergy();
    s_.position.x = foot();
    s_.position.y = profile_->h(s_.position.x);
    s_.velocity = {0, 0};
    s_.contact = ContactState::Corner;
    s_.impactLoss += E0 - mechanicalEnergy();
  } else if (s_.contact == ContactState::Flight && direction < 0) {
    const double top = profile_->h(std::nextafter(foot(), -INFINITY));
    if (s_.position.y < top) {
      const double E0 = mechanicalEnergy();
      s_.position.x = foot();
      s_.velocity.x = 0;
      s_.impactLoss += E0 - mechanicalEnergy();
    }
  }
  resolve();
}

void Slider::record(bool force) {
  if (def_.traceLength <= 0) return;
  const Vec2 p = s_.position;
  if (!force && !trace_.empty()) {
    const Vec2 b = trace_.back();
    if (std::hypot(p.x - b.x, p.y - b.y) < lambda_ / 200) return;
  }
  trace_.push_back(p);
  while (trace_.size() > size_t(def_.traceLength)) trace_.pop_front();
}

void Slider::substep(double tEnd) {
  resolve();
  const double t = s_.time;
  const double V = drive_ == Drive::Piston ? def_.pistonVelocity : 0.0;
  double hmax;
  if (s_.contact == ContactState::Stick || s_.contact == ContactState::Corner) {
    hmax = V > 0 ? def_.maxStepTravel * lambda_ / V : tEnd - t;
  } else {
    const double speed = std::max({std::abs(s_.velocity.x), V, 1e-300});
    hmax = std::min(def_.maxStepTravel * lambda_ / speed, t0_ / std::max(1.0, def_.damping));
  }
  const double hReq = std::min({hTry_, hmax, tEnd - t});
  double h = hReq;
  const Y y0 = pack();
  auto fixup = [&](Y& y, double tt) {
    if (s_.pushed) {
      y[X] = pistonAt(tt);
      y[VX] = def_.pistonVelocity;
    }
    if (s_.contact == ContactState::Slide) {
      y[YPOS] = profile_->h(y[X]);
      y[VY] = profile_->slope(y[X]) * y[VX];
    }
  };
  double err = 0;
  Y y1;
  for (int tries = 0;; ++tries) {
    y1 = dopri(t, y0, h, &err);
    if (err <= 1 || tries > 60) break;
    h *= std::max(0.1, 0.9 * std::pow(err, -0.2));
  }
  {
    // Grow or shrink the next trial step; a step cut short by hmax or tEnd does not shrink it.
    const double next = h * std::min(5.0, 0.9 * std::pow(std::max(err, 1e-10), -0.2));
    hTry_ = (hReq < hTry_ && h == hReq) ? std::max(hTry_, next) : next;
  }
  const double tNext = (h >= tEnd - t) ? tEnd : t + h;
  fixup(y1, tNext);
  if (!events(tNext, y1) && !dropCrossing(y0, y1)) {
    s_.time = tNext;
    unpack(y1);
    record(false);
    return;
  }
  // Locate the first event inside the step by bisection on the step fraction.
  double lo = 0, hi = 1;
  Y ylo = y0, yhi = y1;
  for (int it = 0; it < 64; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    Y ym = dopri(t, y0, mid * h, nullptr);
    fixup(ym, t + mid * h);
    if (events(t + mid * h, ym) || dropCrossing(y0, ym)) { hi = mid; yhi = ym; }
    else { lo = mid; ylo = ym; }
  }
  const int cross = dropCrossing(ylo, yhi);
  if (cross != 0) {
    s_.time = t + lo * h;
    unpack(ylo);  // still on the near side of the drop
    applyDrop(cross);
  } else {
    s_.time = hi >= 1 ? tNext : t + hi * h;
    unpack(yhi);
    resolve();
  }
  record(true);
}

void Slider::advanceTo(double t) {
  long stuck = 0;
  while (s_.time < t) {
    const double before = s_.time;
    substep(t);
    stuck = s_.time > before ? 0 : stuck + 1;
    if (stuck > 1000) throw std::logic_error("bp::toy::Slider: time does not advance");
  }
}

void Slider::step(double dt) {
  if (!(dt >= 0) || !std::isfinite(dt)) throw std::invalid_argument("slider: step dt must be >= 0");
  advanceTo(s_.time + dt);
}

void Slider::setForce(double force) {
  if (!std::isfinite(force)) throw std::invalid_argument("slider: force is not finite");
  if (drive_ == Drive::Piston) throw std::logic_error("slider: setForce on a piston-driven slider");
  drive_ = Drive::Force;
  s_.force = force;
  resolve();
}

void Slider::startPiston() {
  if (!(def_.pistonVelocity > 0)) throw std::invalid_argument("slider: piston velocity must be > 0");
  drive_ = Drive::Piston;
  s_.force = 0;
  pistonOrigin_ = s_.position.x;
  pistonStart_ = s_.time;
  workAtPiston_ = s_.driveWork;
  s_.pistonX = pistonOrigin_;
  catchPiston();
  resolve();
  hTry_ = std::min(hTry_, 0.01 * t0_);
}

RelaxOutcome Slider::relax(double maxTravel, double maxTime) {
  const double x0 = s_.position.x, tEnd = s_.time + maxTime;
  const double vTol = 1e-10 * std::sqrt(g_ * profile_->peakToTrough()), fTol = 1e-10 * def_.weight;
  const double fh = drive_ == Drive::Force ? s_.force : 0.0;
  for (;;) {
    if (s_.contact == ContactState::Stick || s_.contact == ContactState::Corner) return RelaxOutcome::Equilibrium;
    if (s_.contact == ContactState::Slide && !s_.pushed) {
      const double p = profile_->slope(s_.position.x);
      const double sq = std::sqrt(1 + p * p);
      const double qt = (fh - def_.weight * p) / sq, hold = def_.friction * (def_.weight + fh * p) / sq;
      // At rest with the static balance (Coulomb cone included) met to within fTol.
      if (std::abs(s_.velocity.x) < vTol && std::abs(qt) - hold < fTol) return RelaxOutcome::Equilibrium;
    }
    if (std::abs(s_.position.x - x0) > maxTravel * lambda_) return RelaxOutcome::Runaway;
    if (s_.time >= tEnd) return RelaxOutcome::Timeout;
    advanceTo(std::min(s_.time + t0_, tEnd));
  }
}

SliderForces Slider::forces() const {
  SliderForces f;
  const double W = def_.weight;
  f.weight = {0, -W};
  const double x = s_.position.x, p = profile_->slope(x), q = 1 + p * p, sq = std::sqrt(q);
  double fh = 0;
  if (drive_ == Drive::Force) fh = s_.force;
  if (drive_ == Drive::Piston && s_.pushed && s_.contact == ContactState::Slide) {
    f.piston = pistonForce(x);
    fh = f.piston;
  }
  f.drive = {fh, 0};
  switch (s_.contact) {
    case ContactState::Flight: break;
    case ContactState::Stick:
    case ContactState::Corner:
      f.reaction = {-fh, W};  // statics: R balances the weight and the drive
      f.normal = (W + fh * p) / sq;
      break;
    case ContactState::Slide: {
      const double u = s_.pushed ? def_.pistonVelocity : s_.velocity.x;
      f.normal = normalForce(x, u, fh);
      const Vec2 n{-p / sq, 1 / sq}, tt{1 / sq, p / sq};
      const double fr = def_.friction > 0 ? -slideDir_ * def_.friction * f.normal : 0.0;
      f.reaction = {f.normal * n.x + fr * tt.x, f.normal * n.y + fr * tt.y};
      f.viscous = {-gamma_ * u, -gamma_ * p * u};
      break;
    }
  }
  return f;
}

double Slider::mechanicalEnergy() const {
  const Vec2 v = s_.velocity;
  return 0.5 * def_.mass * (v.x * v.x + v.y * v.y) + def_.weight * s_.position.y;
}

double Slider::energyBalanceError() const {
  const double lhs = s_.driveWork;
  const double rhs = mechanicalEnergy() - energy0_ + s_.viscousLoss + s_.frictionLoss + s_.impactLoss;
  return std::abs(lhs - rhs) / std::max(std::abs(lhs), def_.weight * profile_->peakToTrough());
}

double Slider::runningFriction() const {
  if (drive_ != Drive::Piston) return 0;
  const double travel = def_.pistonVelocity * (s_.time - pistonStart_);
  return travel > 0 ? (s_.driveWork - workAtPiston_) / (def_.weight * travel) : 0.0;
}

double Slider::travel() const {
  if (drive_ == Drive::Piston) return def_.pistonVelocity * (s_.time - pistonStart_);
  return s_.position.x - startX_;
}

double Slider::inertiaNumber() const { return def_.pistonVelocity / lambda_ * t0_; }

}  // namespace bp::toy
