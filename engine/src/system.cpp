#include "beadpack/system.h"

#include "beadpack/simd.h"
#include "contact_kernel.h"

#include <omp.h>

#include "beadpack/reference/units.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace bp {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
using units::kDiameter;  // a, m: the reduced units (beadpack/reference/units.h)
using units::kMass;
}  // namespace

System::System(const SystemDef& def, const PeriodicCell& cell, const std::vector<Vec3>& positions,
               const std::vector<Vec3>& velocities)
    : def_(def), law_(def.material) {
  if (positions.size() < 2) throw std::invalid_argument("a system needs at least 2 beads");
  if (!velocities.empty() && velocities.size() != positions.size())
    throw std::invalid_argument("velocities and positions differ in length");
  n_ = uint32_t(positions.size());
  id_.resize(n_);
  std::iota(id_.begin(), id_.end(), 0u);
  for (int a = 0; a < 3; ++a) {
    s_[a].assign(n_, 0.0);
    s1_[a].assign(n_, 0.0);
    s2_[a].assign(n_, 0.0);
    s3_[a].assign(n_, 0.0);
  }
  for (int a = 0; a < 3; ++a) {
    edge_[a] = gear::Scalar{};
    edge_[a].x[0] = cell.L[a];
  }
  offset_ = gear::Scalar{};
  offset_.x[0] = cell.offset;
  init(cell);  // sets dt
  for (int a = 0; a < 3; ++a) {
    edge_[a].x[1] = cell.Ldot[a] * dt_;
  }
  offset_.x[1] = cell.offsetRate * dt_;
  // s = L⁻¹ r, ṡ = L⁻¹ (v - L̇ s).
  for (uint32_t i = 0; i < n_; ++i) {
    for (int a = 0; a < 3; ++a) {
      double s = positions[i][a] / cell.L[a];
      s_[a][i] = s;
      if (!velocities.empty()) s1_[a][i] = dt_ * (velocities[i][a] - cell.Ldot[a] * s) / cell.L[a];
    }
  }
  rebuild();
  evaluate();
}

System::System(const SystemDef& def, const SystemState& st) : def_(def), law_(def.material) {
  n_ = st.n;
  if (n_ < 2 || st.id.size() != n_) throw std::invalid_argument("invalid saved state");
  for (auto& g : st.gear)
    if (g.size() != n_) throw std::invalid_argument("invalid saved state (array sizes)");
  id_ = st.id;
  for (int a = 0; a < 3; ++a) {
    s_[a] = st.gear[a];
    s1_[a] = st.gear[3 + a];
    s2_[a] = st.gear[6 + a];
    s3_[a] = st.gear[9 + a];
  }
  edge_ = st.edges;
  offset_ = st.offset;
  time_ = st.time;
  strain_ = st.strain;
  steps_ = st.steps;
  control_ = st.control;
  PeriodicCell c;
  for (int a = 0; a < 3; ++a) c.L[a] = edge_[a].x[0];
  c.offset = offset_.x[0];
  init(c);
  // The saved Δt is authoritative (it matches the saved scaled derivatives).
  dt_ = st.dt;
  for (auto& g : st.listPositions)
    if (g.size() != n_) throw std::invalid_argument("invalid saved state (list positions)");
  sb_ = st.listPositions;
  Lbuild_ = st.listEdges;
  offsetBuild_ = st.listOffset;
  maxDisp2_ = st.listMaxDisp2;
  rebuilds_ = st.rebuilds;
  buildList();
  evaluate();
}

void System::init(const PeriodicCell& cell) {
  for (int a = 0; a < 3; ++a)
    if (!(cell.L[a] > 0) || !std::isfinite(cell.L[a])) throw std::invalid_argument("cell edges must be > 0");
  if (!(def_.timeStepFactor > 0) || !(def_.skin > 0) || !(def_.cellMassFactor > 0))
    throw std::invalid_argument("time-step factor, skin and cell-mass factor must be > 0");
  threads_ = std::max(1, def_.threads);
  simdPath_ = simd::resolve(def_.simd);
  contactFn_ = kernel::contactKernel(simdPath_);
  const kernel::GearKernels gk = kernel::gearKernels(simdPath_);
  predictFn_ = gk.predict;
  correctFn_ = gk.correct;
  cellMass_ = def_.cellMassFactor * n_ * kMass;
  sb_ = xs_ = s_;
  pos4_.assign(n_, Point4{});
  vel4_.assign(n_, Point4{});
  force_.assign(n_, Force4{});
  fbuf_.assign(threads_, std::vector<Force4>(n_, Force4{}));
  kinSums_.assign(threads_, {});
  conSums_.assign(threads_, {});
  corMax_.assign(threads_, {});
  if (dt_ == 0) {
    // First Δt (no derivatives to rescale yet); setControl() re-evaluates it.
    const double fref = def_.referenceForce > 0 ? def_.referenceForce : 1.0;
    dt_ = def_.fixedTimeStep > 0 ? def_.fixedTimeStep
                                 : def_.timeStepFactor * std::sqrt(kMass / law_.tangentStiffnessAtForce(fref));
  }
}

// Δt = δ √(m / K_N(F_ref)) (Eq. 4), F_ref the typical largest contact force: by default
// the largest imposed stress times a² (contact forces in a packing at pressure P are of
// order P a²). Changing Δt rescales every Gear derivative.
void System::updateTimeStep() {
  if (def_.fixedTimeStep > 0) {
    setTimeStep(def_.fixedTimeStep);
    return;
  }
  double fref = def_.referenceForce;
  if (!(fref > 0)) {
    fref = 0;
    for (int a = 0; a < 3; ++a)
      if (control_.stressControlled[a]) fref = std::max(fref, std::abs(control_.targetStress[a]));
    if (control_.shear == ShearControl::Stress) fref = std::max(fref, std::abs(control_.shearStress));
    if (fref == 0) fref = 1.0;
    fref *= kDiameter * kDiameter;
  }
  setTimeStep(def_.timeStepFactor * std::sqrt(kMass / law_.tangentStiffnessAtForce(fref)));
}

void System::setTimeStep(double dt) {
  if (dt == dt_) return;
  const double r = dt / dt_, r2 = r * r, r3 = r2 * r;
  for (int a = 0; a < 3; ++a) {
    for (uint32_t i = 0; i < n_; ++i) {
      s1_[a][i] *= r;
      s2_[a][i] *= r2;
      s3_[a][i] *= r3;
    }
    edge_[a].rescale(r);
  }
  offset_.rescale(r);
  dt_ = dt;
}

void System::setControl(const ControlDef& control) {
  for (int a = 0; a < 3; ++a)
    if (control.stressControlled[a] && !std::isfinite(control.targetStress[a]))
      throw std::invalid_argument("target stress must be finite");
  if (!std::isfinite(control.shearRate) || !std::isfinite(control.shearStress))
    throw std::invalid_argument("shear rate and stress must be finite");
  control_ = control;
  // Edges that are not controlled keep their length: zero their rates.
  for (int a = 0; a < 3; ++a)
    if (!control_.stressControlled[a]) edge_[a].x[1] = edge_[a].x[2] = edge_[a].x[3] = 0;
  updateTimeStep();
  if (control_.shear == ShearControl::None) {
    offset_.x[1] = offset_.x[2] = offset_.x[3] = 0;
  } else if (control_.shear == ShearControl::Rate) {
    offset_.x[1] = control_.shearRate * edge_[1].x[0] * dt_;
    offset_.x[2] = offset_.x[3] = 0;
  }
}

PeriodicCell System::cell() const {
  PeriodicCell c;
  for (int a = 0; a < 3; ++a) {
    c.L[a] = edge_[a].x[0];
    c.Ldot[a] = edge_[a].x[1] / dt_;
  }
  c.offset = offset_.x[0];
  c.offsetRate = offset_.x[1] / dt_;
  return c;
}

double System::packingFraction() const {
  PeriodicCell c = cell();
  return units::packingFraction(n_, c.volume());
}

// Real positions and velocities from the scaled variables (Eq. A3): r = L s,
// v = L ṡ + L̇ s, written into the packed evaluation points. The fluctuating velocity ṽ used
// in the kinetic stress and energy removes the affine flow: ṽ = L ṡ - γ̇ (x2 - L2/2) e1, then
// the mean (the sums are completed in finishObservables). With Predict, the Gear predictor
// runs first on the same bead: one pass over the state per step instead of two.
template <bool Predict>
void System::kinematicsRange(const PeriodicCell& c, uint32_t b, uint32_t e, KinematicSums& acc) {
  if (predictFn_) {
    kernel::KinematicOut out;
    predictFn_(gearArgs(c, b, e), Predict, out);
    acc = KinematicSums{};
    std::copy_n(out.u, 3, acc.u);
    std::copy_n(out.uu, 6, acc.uu);
    return;
  }
  const double idt = 1.0 / dt_;
  const double gd = c.shearRate();
  const double L0 = c.L[0], L1 = c.L[1], L2 = c.L[2];
  const double D0 = c.Ldot[0], D1 = c.Ldot[1], D2 = c.Ldot[2];
  double* sx = s_[0].data(); double* sy = s_[1].data(); double* sz = s_[2].data();
  double* qx = s1_[0].data(); double* qy = s1_[1].data(); double* qz = s1_[2].data();
  double* ax = s2_[0].data(); double* ay = s2_[1].data(); double* az = s2_[2].data();
  const double* jx = s3_[0].data(); const double* jy = s3_[1].data(); const double* jz = s3_[2].data();
  Point4* pos = pos4_.data();
  Point4* vel = vel4_.data();
  KinematicSums a;
  for (uint32_t i = b; i < e; ++i) {
    if constexpr (Predict) {
      gear::predict(sx[i], qx[i], ax[i], jx[i]);
      gear::predict(sy[i], qy[i], ay[i], jy[i]);
      gear::predict(sz[i], qz[i], az[i], jz[i]);
    }
    const double X = L0 * sx[i], Y = L1 * sy[i], Z = L2 * sz[i];
    const double ux = L0 * qx[i] * idt, uy = L1 * qy[i] * idt, uz = L2 * qz[i] * idt;
    pos[i] = Point4{X, Y, Z, 0.0};
    vel[i] = Point4{ux + D0 * sx[i], uy + D1 * sy[i], uz + D2 * sz[i], 0.0};
    const double fx = ux - gd * (Y - 0.5 * L1);
    a.u[0] += fx; a.u[1] += uy; a.u[2] += uz;
    a.uu[0] += fx * fx; a.uu[1] += uy * uy; a.uu[2] += uz * uz;
    a.uu[3] += fx * uy; a.uu[4] += fx * uz; a.uu[5] += uy * uz;
  }
  acc = a;
}

// Contact forces (Eqs. 1-3) over the thread's rows of the half Verlet list, with the
// stress sum of Eq. 5. For the pair (i, j) with j's image k: r_ij = x_j - x_i + S_k,
// relative velocity v_j - v_i + V_k (V_k: image velocity from L̇ and the Lees-Edwards rate),
// n = r_ij/r, h = a - r, ḣ = -(v_ij · n), F_N = (Ẽ/3) h^{3/2} + ζ√(2 m c Ẽ) h^{1/4} ḣ; j gets
// +F_N n. Stress: F_ij ⊗ r_ij = (F_N / r) r_ij ⊗ r_ij. No pow(): h^{3/2} = h√h,
// h^{1/4} = √√h. Part q of the rows accumulates into its own buffer fbuf_[q] (no atomics);
// the buffers are summed in part order by reduceRange: bit-identical for a given thread count.
void System::forceRows(const ImageTable& S, const ImageTable& V, int q, ContactSums& acc) {
  if (contactFn_) {
    forceRowsSimd(q, acc);
    return;
  }
  const double el = law_.elastic, vi = law_.viscous;
  const bool clamp = law_.clampTensile;
  const uint32_t* start = list_.start.data();
  const uint32_t* nbr = list_.neighbor.data();
  const uint8_t* img = list_.image.data();
  const Point4* pos = pos4_.data();
  const Point4* vel = vel4_.data();
  Force4* f = fbuf_[q].data();
  ContactSums a;
  const uint32_t rb = rowBegin_[q], re = rowBegin_[q + 1];
  // Each row in chunks: a branch-free first pass keeps the pairs in contact (r < a, about
  // half of the list) in small local arrays, the second pass does the arithmetic on them
  // only: no mispredicted branch per pair.
  constexpr uint32_t kChunk = 64;
  double cdx[kChunk], cdy[kChunk], cdz[kChunk], cr2[kChunk];
  uint32_t cj[kChunk];
  uint8_t ck[kChunk];
  for (uint32_t i = rb; i < re; ++i) {
    const Point4 pi = pos[i], vi_ = vel[i];
    double fxi = 0, fyi = 0, fzi = 0;
    for (uint32_t p0 = start[i]; p0 < start[i + 1]; p0 += kChunk) {
      const uint32_t p1 = std::min(start[i + 1], p0 + kChunk);
      uint32_t m = 0;
      for (uint32_t p = p0; p < p1; ++p) {
        const uint32_t j = nbr[p];
        const uint8_t k = img[p];
        const Vec3& sk = S[k];
        const double dx = pos[j].x - pi.x + sk[0], dy = pos[j].y - pi.y + sk[1], dz = pos[j].z - pi.z + sk[2];
        const double r2 = dx * dx + dy * dy + dz * dz;
        cdx[m] = dx; cdy[m] = dy; cdz[m] = dz; cr2[m] = r2; cj[m] = j; ck[m] = k;
        m += r2 < kDiameter * kDiameter ? 1u : 0u;
      }
      for (uint32_t c = 0; c < m; ++c) {
        const uint32_t j = cj[c];
        const Point4& vj = vel[j];
        const Vec3& vk = V[ck[c]];
        const double dx = cdx[c], dy = cdy[c], dz = cdz[c];
        const double r = std::sqrt(cr2[c]), ir = 1.0 / r;
        const double h = kDiameter - r;
        const double hdot = -((vj.x - vi_.x + vk[0]) * dx + (vj.y - vi_.y + vk[1]) * dy +
                              (vj.z - vi_.z + vk[2]) * dz) * ir;
        const double sh = std::sqrt(h);
        double F = el * h * sh + vi * std::sqrt(sh) * hdot;
        if (clamp) F = std::max(F, 0.0);
        const double fr = F * ir;
        const double gx = fr * dx, gy = fr * dy, gz = fr * dz;
        Force4& fj = f[j];
        fj.x += gx; fj.y += gy; fj.z += gz;
        fxi -= gx; fyi -= gy; fzi -= gz;
        a.s[0] += gx * dx; a.s[1] += gy * dy; a.s[2] += gz * dz;
        a.s[3] += gx * dy; a.s[4] += gx * dz; a.s[5] += gy * dz;
      }
      a.contacts += m;
    }
    f[i].x += fxi; f[i].y += fyi; f[i].z += fzi;
  }
  acc = a;
}

// The same sums through the dispatched kernel (contact_kernel.cpp; bit-identical results).
// The padded (x, y, z, 0) image tables it reads are filled once per evaluation (beadPasses).
void System::forceRowsSimd(int q, ContactSums& acc) {
  kernel::ContactArgs args;
  args.start = list_.start.data();
  args.nbr = list_.neighbor.data();
  args.img = list_.image.data();
  args.pos = &pos4_.data()->x;
  args.vel = &vel4_.data()->x;
  args.f = &fbuf_[q].data()->x;
  args.S = shift4_;
  args.V = velocity4_;
  args.rowBegin = rowBegin_[q];
  args.rowEnd = rowBegin_[q + 1];
  args.elastic = law_.elastic;
  args.viscous = law_.viscous;
  args.clamp = law_.clampTensile;
  kernel::ContactOut out;
  contactFn_(args, out);
  ContactSums a;
  for (int k = 0; k < 6; ++k) a.s[k] = out.s[k];
  a.contacts = out.contacts;
  acc = a;
}

// Net force of beads [b, e): the thread buffers summed in thread order (and zeroed for the
// next evaluation). With Correct, the Gear corrector m s̈ = L⁻¹ F (Eq. A4) follows on the same
// bead, with the largest net force and the largest displacement since the list build.
template <bool Correct>
void System::reduceRange(const PeriodicCell& c, uint32_t b, uint32_t e, CorrectorMax& acc) {
  if (correctFn_) {
    kernel::CorrectorOut out;
    correctFn_(gearArgs(c, b, e), Correct, out);
    acc = CorrectorMax{.force2 = out.force2, .disp2 = out.disp2};
    return;
  }
  const int T = int(fbuf_.size());
  const double halfDt2 = 0.5 * dt_ * dt_;
  const double iL[3] = {1.0 / (kMass * c.L[0]), 1.0 / (kMass * c.L[1]), 1.0 / (kMass * c.L[2])};
  CorrectorMax a;
  for (uint32_t i = b; i < e; ++i) {
    Force4 F = fbuf_[0][i];
    fbuf_[0][i] = Force4{0, 0, 0, 0};
    for (int u = 1; u < T; ++u) {
      Force4& src = fbuf_[u][i];
      F.x += src.x; F.y += src.y; F.z += src.z;
      src = Force4{0, 0, 0, 0};
    }
    force_[i] = F;
    a.force2 = std::max(a.force2, F.x * F.x + F.y * F.y + F.z * F.z);
    if constexpr (Correct) {
      const double fk[3] = {F.x, F.y, F.z};
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        gear::correct(s_[k][i], s1_[k][i], s2_[k][i], s3_[k][i], fk[k] * iL[k], halfDt2);
        const double d = (s_[k][i] - sb_[k][i]) * c.L[k];
        d2 += d * d;
      }
      a.disp2 = std::max(a.disp2, d2);
    }
  }
  acc = a;
}

// The arguments of the dispatched Gear passes (gear_kernel.cpp) for beads [b, e) of the cell c.
kernel::GearArgs System::gearArgs(const PeriodicCell& c, uint32_t b, uint32_t e) {
  kernel::GearArgs g;
  for (int a = 0; a < 3; ++a) {
    g.s[a] = s_[a].data();
    g.s1[a] = s1_[a].data();
    g.s2[a] = s2_[a].data();
    g.s3[a] = s3_[a].data();
    g.sb[a] = sb_[a].data();
    g.L[a] = c.L[a];
    g.Ldot[a] = c.Ldot[a];
    g.iL[a] = 1.0 / (kMass * c.L[a]);
  }
  g.pos = &pos4_.data()->x;
  g.vel = &vel4_.data()->x;
  g.fbuf = fbufPtr_.data();
  g.buffers = int(fbuf_.size());
  g.force = &force_.data()->x;
  g.idt = 1.0 / dt_;
  g.shearRate = c.shearRate();
  g.halfDt2 = 0.5 * dt_ * dt_;
  g.b = b;
  g.e = e;
  return g;
}

void System::finishObservables(const PeriodicCell& c, const std::vector<KinematicSums>& kin,
                               const std::vector<ContactSums>& con) {
  KinematicSums k;
  for (auto& a : kin) {
    for (int q = 0; q < 3; ++q) k.u[q] += a.u[q];
    for (int q = 0; q < 6; ++q) k.uu[q] += a.uu[q];
  }
  const double in = 1.0 / n_;
  SymTensor kinetic;
  kinetic.xx = kMass * (k.uu[0] - k.u[0] * k.u[0] * in);
  kinetic.yy = kMass * (k.uu[1] - k.u[1] * k.u[1] * in);
  kinetic.zz = kMass * (k.uu[2] - k.u[2] * k.u[2] * in);
  kinetic.xy = kMass * (k.uu[3] - k.u[0] * k.u[1] * in);
  kinetic.xz = kMass * (k.uu[4] - k.u[0] * k.u[2] * in);
  kinetic.yz = kMass * (k.uu[5] - k.u[1] * k.u[2] * in);
  SymTensor cs;
  uint64_t contacts = 0;
  for (auto& a : con) {
    cs.xx += a.s[0]; cs.yy += a.s[1]; cs.zz += a.s[2];
    cs.xy += a.s[3]; cs.xz += a.s[4]; cs.yz += a.s[5];
    contacts += a.contacts;
  }
  const double iv = 1.0 / c.volume();
  obs_.contacts = contacts;
  obs_.contactStress = cs * iv;
  obs_.kineticStress = kinetic * iv;
  obs_.stress = obs_.contactStress;
  obs_.stress += obs_.kineticStress;
  obs_.kineticEnergy = 0.5 * kinetic.trace();
  double cke = 0;
  for (int a = 0; a < 3; ++a) cke += c.Ldot[a] * c.Ldot[a];
  if (control_.shear == ShearControl::Stress) cke += c.offsetRate * c.offsetRate;
  obs_.cellKineticEnergy = 0.5 * cellMass_ * cke;
}

// The cell after the Gear predictor (the same arithmetic as gear::predict), without changing
// the stored state.
PeriodicCell System::predictedCell() const {
  PeriodicCell c;
  for (int a = 0; a < 3; ++a) {
    gear::Scalar e = edge_[a];
    e.predict();
    c.L[a] = e.x[0];
    c.Ldot[a] = e.x[1] / dt_;
  }
  gear::Scalar o = offset_;
  o.predict();
  c.offset = o.x[0];
  c.offsetRate = o.x[1] / dt_;
  return c;
}

namespace {
// Bead range [b, e) of part q among P.
inline void beadRange(uint32_t n, int q, int P, uint32_t& b, uint32_t& e) {
  b = uint32_t(uint64_t(n) * q / P);
  e = uint32_t(uint64_t(n) * (q + 1) / P);
}
}  // namespace

// The bead passes of one evaluation in one parallel region: kinematics (with Integrate, the
// Gear predictor first) | barrier | forces | barrier | force reduction (with Integrate, the
// corrector). Work is split into threads_ parts; a team smaller than asked for takes several
// parts each, so that the sums (in part order) do not depend on the team size. marks, if
// given, receive the times at the two barriers (thread 0's view).
template <bool Integrate>
void System::beadPasses(const PeriodicCell& c, std::chrono::steady_clock::time_point* marks) {
  ImageTable S, V;
  c.shiftTables(S, V);
  fbufPtr_.resize(fbuf_.size());  // here, not once: a copied System has its own buffers
  for (size_t u = 0; u < fbuf_.size(); ++u) fbufPtr_[u] = &fbuf_[u].data()->x;
  if (contactFn_)
    for (int k = 0; k < kImageCodes; ++k)
      for (int a = 0; a < 4; ++a) {
        shift4_[k][a] = a < 3 ? S[k][a] : 0.0;
        velocity4_[k][a] = a < 3 ? V[k][a] : 0.0;
      }
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
    const int t = omp_get_thread_num(), T = omp_get_num_threads();
    for (int q = t; q < threads_; q += T) {
      uint32_t b, e;
      beadRange(n_, q, threads_, b, e);
      kinematicsRange<Integrate>(c, b, e, kinSums_[q]);
    }
#pragma omp barrier
    if (marks && t == 0) marks[0] = Clock::now();
    for (int q = t; q < threads_; q += T) forceRows(S, V, q, conSums_[q]);
#pragma omp barrier
    if (marks && t == 0) marks[1] = Clock::now();
    for (int q = t; q < threads_; q += T) {
      uint32_t b, e;
      beadRange(n_, q, threads_, b, e);
      reduceRange<Integrate>(c, b, e, corMax_[q]);
    }
  }
}

void System::evaluate() {
  const PeriodicCell c = cell();
  beadPasses<false>(c, nullptr);
  finishObservables(c, kinSums_, conSums_);
  double m2 = 0;
  for (auto& a : corMax_) m2 = std::max(m2, a.force2);
  obs_.maxNetForce = std::sqrt(m2);
}

void System::setStaticConfiguration(const PeriodicCell& cell, const std::vector<Vec3>& positions) {
  if (positions.size() != n_) throw std::invalid_argument("setStaticConfiguration: wrong number of positions");
  for (int a = 0; a < 3; ++a) {
    if (!(cell.L[a] > 0) || !std::isfinite(cell.L[a])) throw std::invalid_argument("cell edges must be > 0");
    edge_[a] = gear::Scalar{};
    edge_[a].x[0] = cell.L[a];
  }
  // Δ and Δ + k L1 give the same images: keep the stored branch (no spurious list drift).
  const double off = offset_.x[0];
  offset_ = gear::Scalar{};
  offset_.x[0] = cell.offset - cell.L[0] * std::round((cell.offset - off) / cell.L[0]);
  double d2max = 0;
  for (uint32_t i = 0; i < n_; ++i) {
    const Vec3& r = positions[id_[i]];
    double d2 = 0;
    for (int a = 0; a < 3; ++a) {
      s_[a][i] = r[a] / cell.L[a];
      s1_[a][i] = s2_[a][i] = s3_[a][i] = 0;
      const double d = (s_[a][i] - sb_[a][i]) * cell.L[a];
      d2 += d * d;
    }
    d2max = std::max(d2max, d2);
  }
  maxDisp2_ = d2max;
  if (listNeedsRebuild()) rebuild();
  evaluate();
}

// One time step: the cell (a few scalars) predicted serially, the beads in one parallel region
// (beadPasses), then the cell corrected serially.
void System::step(uint64_t nsteps) {
  const double halfDt2 = 0.5 * dt_ * dt_;
  for (uint64_t it = 0; it < nsteps; ++it) {
    auto t0 = Clock::now();
    if (listNeedsRebuild()) rebuild();
    auto t1 = Clock::now();

    // --- predictor: cell ---
    const double L2prev = edge_[1].x[0], offsetPrev = offset_.x[0];
    const PeriodicCell c = predictedCell();
    for (int a = 0; a < 3; ++a) edge_[a].predict();
    offset_.predict();

    // --- beads: predictor + kinematics, forces at the predicted state, corrector ---
    Clock::time_point marks[2];
    beadPasses<true>(c, marks);
    const Clock::time_point t2 = marks[0], t3 = marks[1];
    finishObservables(c, kinSums_, conSums_);
    double maxF2 = 0, maxD2 = 0;
    for (auto& a : corMax_) { maxF2 = std::max(maxF2, a.force2); maxD2 = std::max(maxD2, a.disp2); }
    obs_.maxNetForce = std::sqrt(maxF2);
    maxDisp2_ = maxD2;

    // --- corrector: cell edges, M L̈_α = (Ω/L_α)(σ_αα - Σ_α) (Eq. A5) ---
    const double vol = c.volume();
    const double sdiag[3] = {obs_.stress.xx, obs_.stress.yy, obs_.stress.zz};
    for (int a = 0; a < 3; ++a) {
      if (!control_.stressControlled[a]) {
        // Fixed edge: undo the (trivial) prediction exactly.
        edge_[a].x[1] = edge_[a].x[2] = edge_[a].x[3] = 0;
        continue;
      }
      const double accel = vol / c.L[a] * (sdiag[a] - control_.targetStress[a]) / cellMass_;
      edge_[a].correct(accel, halfDt2);
    }
    // --- corrector: shear ---
    switch (control_.shear) {
      case ShearControl::None:
        offset_.x[1] = offset_.x[2] = offset_.x[3] = 0;
        break;
      case ShearControl::Rate: {
        // Δ̇ = γ̇ L2 exactly; Δ advanced with the trapezoidal mean of L2 over the step.
        const double L2new = edge_[1].x[0];
        const double gd = control_.shearRate;
        offset_.x[0] = offsetPrev + gd * 0.5 * (L2prev + L2new) * dt_;
        offset_.x[1] = gd * L2new * dt_;
        offset_.x[2] = 0.5 * gd * edge_[1].x[1] * dt_;  // Δt²/2 · γ̇ L̇2
        offset_.x[3] = 0;
        break;
      }
      case ShearControl::Stress: {
        // M L1 γ̈ = (Ω/L2)(σ12 - Σ12) (Eq. A6) with Σ12 = -τ in our sign convention,
        // written for Δ = γ L2: Δ̈ = Ω (τ + σ12) / (M L1).
        const double accel = vol * (control_.shearStress + obs_.stress.xy) / (cellMass_ * c.L[0]);
        offset_.correct(accel, halfDt2);
        break;
      }
    }
    strain_ += offset_.x[1] / edge_[1].x[0];  // Δt · Δ̇ / L2
    time_ += dt_;
    ++steps_;
    auto t4 = Clock::now();
    phase_.neighbor += seconds(t0, t1);
    phase_.integrate += seconds(t1, t2) + seconds(t3, t4);
    phase_.forces += seconds(t2, t3);
  }
}

// Verlet criterion. A pair's separation r = L (s_j - s_i + k) + k2 Δ e1 changes by at most
// |L(s_j - s_j^b)| + |L(s_i - s_i^b)| from bead motion, |L_α - L_α^b| (r_c + |Δ^b| δ_α1)/L_α^b
// from the edges and |Δ - Δ^b| from the Lees-Edwards offset. Rebuild before the sum can
// exceed the skin, so that no pair outside the list comes into contact.
bool System::listNeedsRebuild() const {
  const double rc = kDiameter + def_.skin;
  double drift = std::abs(offset_.x[0] - offsetBuild_);
  for (int a = 0; a < 3; ++a)
    drift += std::abs(edge_[a].x[0] - Lbuild_[a]) * (rc + (a == 0 ? std::abs(offsetBuild_) : 0.0)) /
             Lbuild_[a];
  // One step of motion margin: the displacement is from the last corrected state.
  return 2.0 * std::sqrt(maxDisp2_) * 1.05 + drift >= def_.skin;
}

void System::rebuild() {
  PeriodicCell c = cell();
  // Keep the offset in [-L1/2, L1/2): Δ and Δ - L1 give the same images.
  c = c.withCanonicalOffset();
  offset_.x[0] = c.offset;
  // Wrap beads into the primary cell in scaled coordinates (s ← s + scaledShift, ṡ follows).
  for (uint32_t i = 0; i < n_; ++i) {
    Vec3 r{s_[0][i] * c.L[0], s_[1][i] * c.L[1], s_[2][i] * c.L[2]};
    if (r[0] >= 0 && r[0] < c.L[0] && r[1] >= 0 && r[1] < c.L[1] && r[2] >= 0 && r[2] < c.L[2]) continue;
    Image im = c.wrap(r);
    Vec3 ds = c.scaledShift(im), dsr = c.scaledShiftRate(im);
    for (int a = 0; a < 3; ++a) {
      s_[a][i] += ds[a];
      s1_[a][i] += dt_ * dsr[a];
    }
  }
  if (def_.sortEvery > 0 && rebuilds_ % uint64_t(def_.sortEvery) == 0) sortBeads();
  for (int a = 0; a < 3; ++a) {
    sb_[a] = s_[a];
    Lbuild_[a] = c.L[a];
  }
  offsetBuild_ = c.offset;
  buildList();
  maxDisp2_ = 0;
  ++rebuilds_;
}

void System::buildList() {
  PeriodicCell c;
  c.L = Lbuild_;
  c.offset = offsetBuild_;
  for (int a = 0; a < 3; ++a)
    for (uint32_t i = 0; i < n_; ++i) xs_[a][i] = sb_[a][i] * c.L[a];
  list_.build(xs_[0].data(), xs_[1].data(), xs_[2].data(), n_, c, kDiameter + def_.skin);
  partitionRows();
}

// Spatial sort: beads reordered by bin (rows of bins along 2, then 3, then 1) so that
// neighbours are close in memory. Only the storage order changes; ids keep identity.
void System::sortBeads() {
  PeriodicCell c = cell();
  const double w = kDiameter + def_.skin;
  int nb[3];
  for (int a = 0; a < 3; ++a) nb[a] = std::max(1, int(c.L[a] / w));
  std::vector<uint64_t> key(n_);
  for (uint32_t i = 0; i < n_; ++i) {
    int b[3];
    for (int a = 0; a < 3; ++a) b[a] = std::clamp(int(s_[a][i] * nb[a]), 0, nb[a] - 1);
    key[i] = ((uint64_t(b[1]) * nb[2] + b[2]) * nb[0] + b[0]) << 32 | id_[i];
  }
  std::vector<uint32_t> perm(n_);
  std::iota(perm.begin(), perm.end(), 0u);
  std::sort(perm.begin(), perm.end(), [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  std::vector<double> tmp(n_);
  auto apply = [&](std::vector<double>& arr) {
    for (uint32_t i = 0; i < n_; ++i) tmp[i] = arr[perm[i]];
    arr.swap(tmp);
  };
  for (int a = 0; a < 3; ++a) {
    apply(s_[a]); apply(s1_[a]); apply(s2_[a]); apply(s3_[a]);
  }
  std::vector<uint32_t> ids(n_);
  for (uint32_t i = 0; i < n_; ++i) ids[i] = id_[perm[i]];
  id_.swap(ids);
}

// Rows of the half list split so that each thread gets about the same number of pairs.
void System::partitionRows() {
  rowBegin_.assign(threads_ + 1, n_);
  rowBegin_[0] = 0;
  const uint64_t total = list_.pairCount();
  uint32_t i = 0;
  for (int t = 1; t < threads_; ++t) {
    const uint64_t target = total * t / threads_;
    while (i < n_ && list_.start[i] < target) ++i;
    rowBegin_[t] = i;
  }
  rowBegin_[threads_] = n_;
}

std::vector<Vec3> System::positions() const {
  PeriodicCell c = cell();
  std::vector<Vec3> out(n_);
  for (uint32_t i = 0; i < n_; ++i) {
    Vec3 r{s_[0][i] * c.L[0], s_[1][i] * c.L[1], s_[2][i] * c.L[2]};
    c.wrap(r);
    out[id_[i]] = r;
  }
  return out;
}

std::vector<Vec3> System::velocities() const {
  PeriodicCell c = cell();
  std::vector<Vec3> out(n_);
  for (uint32_t i = 0; i < n_; ++i) {
    Vec3 r{s_[0][i] * c.L[0], s_[1][i] * c.L[1], s_[2][i] * c.L[2]};
    Vec3 v;
    for (int a = 0; a < 3; ++a) v[a] = c.L[a] * s1_[a][i] / dt_ + c.Ldot[a] * s_[a][i];
    Image im = c.wrap(r);
    Vec3 dv = c.shiftVelocity(im);
    out[id_[i]] = v + dv;
  }
  return out;
}

std::vector<Vec3> System::forces() const {
  std::vector<Vec3> out;
  forces(out);
  return out;
}

void System::forces(std::vector<Vec3>& out) const {
  out.resize(n_);
  for (uint32_t i = 0; i < n_; ++i) out[id_[i]] = {force_[i].x, force_[i].y, force_[i].z};
}

std::vector<Contact> System::contacts() const {
  PeriodicCell c = cell();
  ImageTable S, V;
  c.shiftTables(S, V);
  std::vector<Contact> out;
  out.reserve(list_.pairCount() / 2);
  const double idt = 1.0 / dt_;
  auto pos = [&](uint32_t i) { return Vec3{s_[0][i] * c.L[0], s_[1][i] * c.L[1], s_[2][i] * c.L[2]}; };
  auto vel = [&](uint32_t i) {
    return Vec3{c.L[0] * s1_[0][i] * idt + c.Ldot[0] * s_[0][i], c.L[1] * s1_[1][i] * idt + c.Ldot[1] * s_[1][i],
                c.L[2] * s1_[2][i] * idt + c.Ldot[2] * s_[2][i]};
  };
  for (uint32_t i = 0; i < n_; ++i) {
    const Vec3 xi = pos(i), vi = vel(i);
    for (uint32_t p = list_.start[i]; p < list_.start[i + 1]; ++p) {
      const uint32_t j = list_.neighbor[p];
      const uint8_t k = list_.image[p];
      Vec3 dr = pos(j) - xi + S[k];
      const double r = norm(dr);
      if (r >= kDiameter) continue;
      Vec3 dv = vel(j) - vi + V[k];
      const double h = kDiameter - r;
      const double hdot = -dot(dv, dr) / r;
      Contact ct;
      ct.i = id_[i];
      ct.j = id_[j];
      ct.image = Image::fromCode(k);
      ct.branch = dr;
      ct.distance = r;
      ct.force = law_.normalForce(h, hdot);
      ct.elasticForce = law_.elasticForce(h);
      out.push_back(ct);
    }
  }
  return out;
}

size_t System::memoryBytes() const {
  size_t bytes = id_.capacity() * sizeof(uint32_t) + rowBegin_.capacity() * sizeof(uint32_t);
  for (int a = 0; a < 3; ++a)
    bytes += (s_[a].capacity() + s1_[a].capacity() + s2_[a].capacity() + s3_[a].capacity() + sb_[a].capacity() +
              xs_[a].capacity()) * sizeof(double);
  bytes += (pos4_.capacity() + vel4_.capacity() + force_.capacity()) * sizeof(Force4);
  for (auto& b : fbuf_) bytes += b.capacity() * sizeof(Force4);
  return bytes + list_.memoryBytes();
}

SystemState System::state() const {
  std::array<std::vector<double>, 12> gear;
  for (int a = 0; a < 3; ++a) {
    gear[a] = s_[a];
    gear[3 + a] = s1_[a];
    gear[6 + a] = s2_[a];
    gear[9 + a] = s3_[a];
  }
  return {.n = n_, .id = id_, .gear = std::move(gear), .edges = edge_, .offset = offset_, .time = time_, .dt = dt_,
          .strain = strain_, .steps = steps_, .control = control_, .listPositions = sb_, .listEdges = Lbuild_,
          .listOffset = offsetBuild_, .listMaxDisp2 = maxDisp2_, .rebuilds = rebuilds_};
}

uint64_t System::stateHash() const {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* p, size_t bytes) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (size_t k = 0; k < bytes; ++k) { h ^= c[k]; h *= 1099511628211ull; }
  };
  // Hash in id order so that the storage permutation does not matter.
  std::vector<uint32_t> row(n_);
  for (uint32_t i = 0; i < n_; ++i) row[id_[i]] = i;
  for (uint32_t id = 0; id < n_; ++id) {
    const uint32_t i = row[id];
    for (int a = 0; a < 3; ++a) {
      mix(&s_[a][i], 8); mix(&s1_[a][i], 8); mix(&s2_[a][i], 8); mix(&s3_[a][i], 8);
    }
  }
  for (auto& e : edge_) mix(e.x, sizeof e.x);
  mix(offset_.x, sizeof offset_.x);
  mix(&time_, 8);
  mix(&strain_, 8);
  return h;
}

}  // namespace bp
