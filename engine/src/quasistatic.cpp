#include "beadpack/quasistatic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bp {

double elasticEnergy(const System& sys) {
  // u(h) = ∫0^h F_e = (2/5) (Ẽ/3) √a h^{5/2} = (2/5) F_e h.
  double u = 0;
  for (const Contact& c : sys.contacts()) u += 0.4 * c.elasticForce * (1.0 - c.distance);
  return u;
}

double cellForce(const System& sys, double sigma22) {
  const PeriodicCell c = sys.cell();
  return c.volume() / c.L[1] * (sys.observables().stress.yy - sigma22);
}

StaticConfiguration staticConfiguration(System& sys) {
  StaticConfiguration q;
  q.cell = sys.cell();
  q.cell.Ldot = {0, 0, 0};
  q.cell.offsetRate = 0;
  q.positions = sys.positions();
  applyStatic(sys, q);
  return q;
}

void applyStatic(System& sys, StaticConfiguration& q) {
  const uint64_t before = sys.rebuilds();
  sys.setStaticConfiguration(q.cell, q.positions);
  if (sys.rebuilds() != before) {
    // The rebuild wrapped the beads (and reduced Δ modulo L1): continue in its images.
    q.positions = sys.positions();
    q.cell.offset = sys.cell().offset;
  }
}

void affineShear(StaticConfiguration& q, double dgamma) {
  const double L2 = q.cell.L[1];
  for (Vec3& r : q.positions) r[0] += dgamma * (r[1] - 0.5 * L2);
  q.cell.offset += dgamma * L2;
}

namespace {
// Moves the beads by h v (non-affine) and L2 by h V, scaled positions s2 = x2/L2 carried along.
void fireMove(StaticConfiguration& q, const std::vector<Vec3>& v, double V, double h, std::vector<Vec3>* disp) {
  const double L2 = q.cell.L[1], L2new = L2 + h * V;
  const double scale = L2new / L2;
  for (size_t i = 0; i < q.positions.size(); ++i) {
    Vec3& r = q.positions[i];
    r[0] += h * v[i][0];
    r[1] = (r[1] + h * v[i][1]) * scale;
    r[2] += h * v[i][2];
    if (disp) (*disp)[i] = (*disp)[i] + h * v[i];
  }
  q.cell.L[1] = L2new;
}
}  // namespace

// FIRE 2.0 (Guénolé et al. 2020, Algorithm 2, semi-implicit Euler) on the 3N bead coordinates
// and L2, with unit bead mass and cell mass M; the mixing uses mass-weighted norms
// (|v|² = Σ v_i² + M V², |F|² = Σ F_i² + F_c²/M).
MinimizeResult minimizeEnthalpy(System& sys, StaticConfiguration& q, double sigma22, const EquilibriumCriteria& crit,
                                const FireDef& fire, uint64_t maxIterations, std::vector<Vec3>* displacement) {
  if (!(sigma22 > 0) || !(crit.force > 0) || !(crit.stress > 0))
    throw std::invalid_argument("sigma22 and the tolerances must be > 0");
  const size_t n = q.positions.size();
  if (displacement && displacement->size() != n) displacement->assign(n, Vec3{0, 0, 0});
  const double tc = std::sqrt(1.0 / sys.contactLaw().tangentStiffnessAtForce(sigma22));
  const double dtMax = fire.dtMax * tc, dtMin = fire.dtMin * tc;
  const double L2start = q.cell.L[1];
  const double M = fire.cellMass * double(n) / (L2start * L2start);

  MinimizeResult r;
  std::vector<Vec3> v(n, Vec3{0, 0, 0});
  double V = 0;
  applyStatic(sys, q);
  std::vector<Vec3> F = sys.forces();
  double Fc = cellForce(sys, sigma22);
  auto converged = [&] {
    r.maxForce = sys.observables().maxNetForce;
    r.stressError = std::abs(sys.observables().stress.yy - sigma22) / sigma22;
    return r.maxForce < crit.force && r.stressError < crit.stress;
  };
  if (converged()) {
    r.converged = true;
    return r;
  }
  double dt = fire.dtInitial * tc, alpha = fire.alphaStart;
  int nPos = 0, nNeg = 0;
  for (uint64_t it = 1; it <= maxIterations; ++it) {
    double P = Fc * V;
    for (size_t i = 0; i < n; ++i) P += dot(F[i], v[i]);
    if (P > 0) {
      ++nPos;
      nNeg = 0;
      if (nPos > fire.nDelay) {
        dt = std::min(dt * fire.fInc, dtMax);
        alpha *= fire.fAlpha;
      }
    } else {
      nPos = 0;
      if (++nNeg > fire.nNegativeMax) {
        r.failure = "more than " + std::to_string(fire.nNegativeMax) + " consecutive uphill iterations";
        break;
      }
      if (it > uint64_t(fire.nDelay)) {  // FIRE 2.0: no decrease during the initial delay
        dt = std::max(dt * fire.fDec, dtMin);
        alpha = fire.alphaStart;
      }
      fireMove(q, v, V, -0.5 * dt, displacement);  // half-step back-off
      std::fill(v.begin(), v.end(), Vec3{0, 0, 0});
      V = 0;
    }
    // Semi-implicit Euler: velocities first, then the FIRE mixing, then positions.
    double v2 = 0, f2 = Fc * Fc / M;
    for (size_t i = 0; i < n; ++i) {
      v[i] = v[i] + dt * F[i];
      v2 += dot(v[i], v[i]);
      f2 += dot(F[i], F[i]);
    }
    V += dt * Fc / M;
    v2 += M * V * V;
    if (f2 > 0) {
      const double s = alpha * std::sqrt(v2 / f2);
      for (size_t i = 0; i < n; ++i) v[i] = (1.0 - alpha) * v[i] + s * F[i];
      V = (1.0 - alpha) * V + s * Fc / M;
    }
    fireMove(q, v, V, dt, displacement);
    if (!(q.cell.L[1] > 0.5 * L2start && q.cell.L[1] < 2.0 * L2start)) {
      r.iterations = it;
      r.failure = "L2 left [L2/2, 2 L2] (diverging)";
      return r;
    }
    applyStatic(sys, q);
    sys.forces(F);
    Fc = cellForce(sys, sigma22);
    r.iterations = it;
    if (!std::isfinite(sys.observables().maxNetForce)) {
      r.failure = "non-finite forces";
      return r;
    }
    if (converged()) {
      r.converged = true;
      return r;
    }
  }
  if (r.failure.empty()) r.failure = "iteration budget of " + std::to_string(maxIterations) + " spent";
  converged();
  return r;
}

ControlDef quasistaticControl(double sigma22) {
  ControlDef c;
  c.stressControlled = {false, true, false};
  c.targetStress = {sigma22, sigma22, sigma22};
  c.shear = ShearControl::None;
  return c;
}

QuasistaticDriver::QuasistaticDriver(System& sys, const QuasistaticDef& d, double startStrain, uint64_t startIndex)
    : sys_(sys), def_(d), strain_(startStrain), startStrain_(startStrain), index_(startIndex) {
  if (!(d.strainStep > 0) || !std::isfinite(d.strainStep)) throw std::invalid_argument("strain step must be > 0");
  if (!(d.sigma22 > 0) || !(d.criteria.force > 0) || !(d.criteria.stress > 0))
    throw std::invalid_argument("sigma22 and the tolerances must be > 0");
  sys_.setControl(quasistaticControl(d.sigma22));
  q_ = staticConfiguration(sys_);
  disp_.assign(sys_.size(), Vec3{0, 0, 0});
}

QuasistaticStep QuasistaticDriver::finishStep(const MinimizeResult& m) {
  QuasistaticStep s;
  s.index = index_;
  s.strain = strain_;
  s.min = m;
  for (const Vec3& d : disp_) {
    const double a = norm(d);
    s.maxDisplacement = std::max(s.maxDisplacement, a);
    if (a > def_.moveThreshold) ++s.moved;
  }
  s.energy = elasticEnergy(sys_);
  s.enthalpy = s.energy + def_.sigma22 * sys_.cell().volume();
  s.sample = measure(sys_);
  s.sample.step = index_;
  s.sample.time = strain_;
  s.sample.strain = strain_;
  return s;
}

QuasistaticStep QuasistaticDriver::relax() {
  std::fill(disp_.begin(), disp_.end(), Vec3{0, 0, 0});
  MinimizeResult m = minimizeEnthalpy(sys_, q_, def_.sigma22, def_.criteria, def_.fire, def_.maxIterations, &disp_);
  return finishStep(m);
}

bool QuasistaticDriver::done() const { return strain_ >= def_.targetStrain - 0.5 * def_.strainStep; }

double QuasistaticDriver::progress() const {
  const double total = def_.targetStrain - startStrain_;
  if (!(total > 0)) return 1.0;
  return std::clamp((strain_ - startStrain_) / total, 0.0, 1.0);
}

uint64_t QuasistaticDriver::advance(uint64_t maxSteps, const std::function<bool(const QuasistaticStep&)>& onStep) {
  uint64_t k = 0;
  while (k < maxSteps && !done()) {
    affineShear(q_, def_.strainStep);
    strain_ += def_.strainStep;
    ++index_;
    ++k;
    std::fill(disp_.begin(), disp_.end(), Vec3{0, 0, 0});
    MinimizeResult m = minimizeEnthalpy(sys_, q_, def_.sigma22, def_.criteria, def_.fire, def_.maxIterations, &disp_);
    QuasistaticStep s = finishStep(m);
    if (onStep && !onStep(s)) break;
  }
  return k;
}

SystemState QuasistaticDriver::state() const {
  SystemState st = sys_.state();
  st.strain = strain_;
  st.steps = index_;
  st.time = strain_;
  return st;
}

}  // namespace bp
