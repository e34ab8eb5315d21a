// The Gear predictor and corrector passes of a step (Appendix A: the third-order Gear
// scheme on the scaled positions s = L⁻¹ r, Eqs. A3-A4), compiled for several x86 instruction
// sets with Google Highway and chosen at run time with the contact kernel (simd.h,
// docs/benchmarks.md "Vectorized contact kernel"). Each lane does exactly the IEEE operations,
// in the same order, of the scalar references System::kinematicsRange and System::reduceRange,
// so states stay bit-identical on every path:
//
//   predict  x0 += (x1 + x2) + x3, x1 += 2 x2 + 3 x3, x2 += 3 x3 (gear::predict); then
//            r = L s, v = L ṡ/Δt + L̇ s into the (x, y, z, 0) records the contact kernel reads,
//            and the sums of ṽ = v - L̇ s - γ̇ (x2 - L2/2) e1 for the kinetic stress (Eq. 5) —
//            these in bead order, one bead after the other, as the reference adds them;
//   correct  F = the parts' force buffers summed in part order (and zeroed), d = a Δt²/2 - x2,
//            x_k += c_k d (gear::correct), the largest |F|² and the largest displacement since
//            the list build (lane maxima: a maximum does not depend on the order).
//
// Whole vectors over the bead range, the last beads (fewer than a vector) through the same
// code on one-lane vectors.

// clang-format off
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_AVX3_DL)
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "gear_kernel.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
// clang-format on

#include "beadpack/gear.h"
#include "contact_kernel.h"

HWY_BEFORE_NAMESPACE();
namespace bp::kernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Beads [i, i + Lanes(d)) of the predict pass; the ṽ components go to fx, uy, uz.
template <class D, bool Predict>
HWY_INLINE void predictBlock(D d, const GearArgs& a, size_t i, double* fx, double* uy, double* uz) {
  using V = hn::Vec<D>;
  const V two = hn::Set(d, 2.0), three = hn::Set(d, 3.0), zero = hn::Zero(d);
  V r[3], u[3], v[3];
  for (int k = 0; k < 3; ++k) {
    V x0 = hn::LoadU(d, a.s[k] + i), x1 = hn::LoadU(d, a.s1[k] + i);
    if constexpr (Predict) {
      V x2 = hn::LoadU(d, a.s2[k] + i);
      const V x3 = hn::LoadU(d, a.s3[k] + i);
      x0 = hn::Add(x0, hn::Add(hn::Add(x1, x2), x3));
      x1 = hn::Add(x1, hn::Add(hn::Mul(two, x2), hn::Mul(three, x3)));
      x2 = hn::Add(x2, hn::Mul(three, x3));
      hn::StoreU(x0, d, a.s[k] + i);
      hn::StoreU(x1, d, a.s1[k] + i);
      hn::StoreU(x2, d, a.s2[k] + i);
    }
    const V L = hn::Set(d, a.L[k]);
    r[k] = hn::Mul(L, x0);
    u[k] = hn::Mul(hn::Mul(L, x1), hn::Set(d, a.idt));  // L ṡ
    v[k] = hn::Add(u[k], hn::Mul(hn::Set(d, a.Ldot[k]), x0));
  }
  hn::StoreU(hn::Sub(u[0], hn::Mul(hn::Set(d, a.shearRate), hn::Sub(r[1], hn::Set(d, 0.5 * a.L[1])))), d, fx);
  hn::StoreU(u[1], d, uy);
  hn::StoreU(u[2], d, uz);
  hn::StoreInterleaved4(r[0], r[1], r[2], zero, d, a.pos + 4 * i);
  hn::StoreInterleaved4(v[0], v[1], v[2], zero, d, a.vel + 4 * i);
}

template <bool Predict>
void predictRange(const GearArgs& a, KinematicOut& out) {
  const hn::ScalableTag<double> d;
  const hn::CappedTag<double, 1> d1;
  const size_t N = hn::Lanes(d);
  HWY_ALIGN double fx[HWY_MAX_BYTES / sizeof(double)], uy[HWY_MAX_BYTES / sizeof(double)], uz[HWY_MAX_BYTES / sizeof(double)];
  KinematicOut s;
  auto add = [&](size_t lanes) {
    for (size_t l = 0; l < lanes; ++l) {
      s.u[0] += fx[l]; s.u[1] += uy[l]; s.u[2] += uz[l];
      s.uu[0] += fx[l] * fx[l]; s.uu[1] += uy[l] * uy[l]; s.uu[2] += uz[l] * uz[l];
      s.uu[3] += fx[l] * uy[l]; s.uu[4] += fx[l] * uz[l]; s.uu[5] += uy[l] * uz[l];
    }
  };
  size_t i = a.b;
  for (; i + N <= a.e; i += N) {
    predictBlock<decltype(d), Predict>(d, a, i, fx, uy, uz);
    add(N);
  }
  for (; i < a.e; ++i) {
    predictBlock<decltype(d1), Predict>(d1, a, i, fx, uy, uz);
    add(1);
  }
  out = s;
}

void PredictPoints(const GearArgs& a, bool predict, KinematicOut& out) {
  if (predict) predictRange<true>(a, out); else predictRange<false>(a, out);
}

// Beads [i, i + Lanes(d)) of the correct pass; updates the running lane maxima.
template <class D, bool Correct>
HWY_INLINE void correctBlock(D d, const GearArgs& a, size_t i, hn::Vec<D>& maxF2, hn::Vec<D>& maxD2) {
  using V = hn::Vec<D>;
  const V zero = hn::Zero(d);
  V f[3], w;
  hn::LoadInterleaved4(d, a.fbuf[0] + 4 * i, f[0], f[1], f[2], w);
  hn::StoreInterleaved4(zero, zero, zero, zero, d, a.fbuf[0] + 4 * i);
  for (int u = 1; u < a.buffers; ++u) {
    V g[3];
    hn::LoadInterleaved4(d, a.fbuf[u] + 4 * i, g[0], g[1], g[2], w);
    hn::StoreInterleaved4(zero, zero, zero, zero, d, a.fbuf[u] + 4 * i);
    for (int k = 0; k < 3; ++k) f[k] = hn::Add(f[k], g[k]);
  }
  hn::StoreInterleaved4(f[0], f[1], f[2], zero, d, a.force + 4 * i);
  const V f2 = hn::Add(hn::Add(hn::Mul(f[0], f[0]), hn::Mul(f[1], f[1])), hn::Mul(f[2], f[2]));
  maxF2 = hn::IfThenElse(hn::Lt(maxF2, f2), f2, maxF2);  // std::max(maxF2, f2), NaN and all
  if constexpr (Correct) {
    V d2 = zero;
    for (int k = 0; k < 3; ++k) {
      V x0 = hn::LoadU(d, a.s[k] + i), x1 = hn::LoadU(d, a.s1[k] + i), x2 = hn::LoadU(d, a.s2[k] + i),
        x3 = hn::LoadU(d, a.s3[k] + i);
      const V dx = hn::Sub(hn::Mul(hn::Mul(f[k], hn::Set(d, a.iL[k])), hn::Set(d, a.halfDt2)), x2);
      x0 = hn::Add(x0, hn::Mul(hn::Set(d, gear::c0), dx));
      x1 = hn::Add(x1, hn::Mul(hn::Set(d, gear::c1), dx));
      x2 = hn::Add(x2, hn::Mul(hn::Set(d, gear::c2), dx));
      x3 = hn::Add(x3, hn::Mul(hn::Set(d, gear::c3), dx));
      hn::StoreU(x0, d, a.s[k] + i);
      hn::StoreU(x1, d, a.s1[k] + i);
      hn::StoreU(x2, d, a.s2[k] + i);
      hn::StoreU(x3, d, a.s3[k] + i);
      const V disp = hn::Mul(hn::Sub(x0, hn::LoadU(d, a.sb[k] + i)), hn::Set(d, a.L[k]));
      d2 = hn::Add(d2, hn::Mul(disp, disp));
    }
    maxD2 = hn::IfThenElse(hn::Lt(maxD2, d2), d2, maxD2);
  }
}

template <bool Correct>
void correctRange(const GearArgs& a, CorrectorOut& out) {
  const hn::ScalableTag<double> d;
  const hn::CappedTag<double, 1> d1;
  const size_t N = hn::Lanes(d);
  auto mf = hn::Zero(d), md = hn::Zero(d);
  auto mf1 = hn::Zero(d1), md1 = hn::Zero(d1);
  size_t i = a.b;
  for (; i + N <= a.e; i += N) correctBlock<decltype(d), Correct>(d, a, i, mf, md);
  for (; i < a.e; ++i) correctBlock<decltype(d1), Correct>(d1, a, i, mf1, md1);
  HWY_ALIGN double lf[HWY_MAX_BYTES / sizeof(double)], ld[HWY_MAX_BYTES / sizeof(double)];
  hn::Store(mf, d, lf);
  hn::Store(md, d, ld);
  CorrectorOut o;
  o.force2 = hn::GetLane(mf1);
  o.disp2 = hn::GetLane(md1);
  for (size_t l = 0; l < N; ++l) {
    if (o.force2 < lf[l]) o.force2 = lf[l];
    if (o.disp2 < ld[l]) o.disp2 = ld[l];
  }
  out = o;
}

void CorrectPoints(const GearArgs& a, bool correct, CorrectorOut& out) {
  if (correct) correctRange<true>(a, out); else correctRange<false>(a, out);
}

}  // namespace HWY_NAMESPACE
}  // namespace bp::kernel
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace bp::kernel {
HWY_EXPORT(PredictPoints);
HWY_EXPORT(CorrectPoints);

GearKernels gearKernels(const std::string& path) {
  const int64_t target = targetOf(path);
  GearKernels k;
  if (target == 0) return k;
  const size_t idx = hwy::Num0BitsBelowLS1Bit_Nonzero64(uint64_t(HWY_CHOSEN_TARGET_SHIFT(target)));
  k.predict = HWY_DISPATCH_TABLE(PredictPoints)[idx];
  k.correct = HWY_DISPATCH_TABLE(CorrectPoints)[idx];
  return k;
}
}  // namespace bp::kernel
#endif  // HWY_ONCE
