// The vectorized contact kernel (Eqs. 1-3 and the contact stress of Eq. 5), compiled for
// several x86 instruction sets with Google Highway (foreach_target) and chosen at run time
// (docs/benchmarks.md, "Vectorized contact kernel"). It computes exactly what
// System::forceRows (the scalar reference) computes, with the same IEEE operations in the same
// order, so forces, stress and trajectories are bit-identical on every path:
//
//   A  filter: for each pair of the part's rows (in list order), r_ij = (x_j - x_i) + S_k and
//      r² = (dx² + dy²) + dz², written branch-free into a compact buffer that keeps the pairs
//      in contact (r < a); then, for the buffered contacts only, the relative velocity
//      (v_j - v_i) + V_k and its dot product with r_ij;
//   B  law, on full vectors over the buffer: r = √r², 1/r, h = a - r, ḣ = -(v·r)/r,
//      F = (Ẽ/3) h √h + ζ√(2mcẼ) √√h ḣ, F/r — the three square roots and the division that
//      dominate the scalar kernel, here N lanes per instruction;
//   C  scatter, in contact order: F_ij = (F/r) r_ij added to j, subtracted from i's running sum
//      (flushed into i when its row ends), F_ij ⊗ r_ij added to the stress sums.
//
// A and C use 4-wide generic vectors for the (x, y, z, 0) triples; B uses Highway's widest
// vectors. No FMA contraction (the engine builds with -ffp-contract=off): the scalar reference
// cannot contract on baseline x86-64 and a fused multiply-add would change the last bits.

// Targets compiled in: AVX3 (AVX-512), AVX2, SSE4 and Highway's portable EMU128 fallback.
// SSSE3 and AVX3_DL would add compile time and nothing for double-precision arithmetic.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_AVX3_DL)
#endif
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "contact_kernel.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
// clang-format on

#include <algorithm>
#include <cstring>

#include "beadpack/reference/units.h"
#include "contact_kernel.h"

// The 4-wide helpers below are inline within each target: no call crosses an ABI boundary.
#pragma GCC diagnostic ignored "-Wpsabi"

HWY_BEFORE_NAMESPACE();
namespace bp::kernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

typedef double V4 __attribute__((vector_size(32)));
typedef long long I4 __attribute__((vector_size(32)));

inline V4 load4(const double* p) {
  V4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(double* p, V4 v) { std::memcpy(p, &v, sizeof v); }

// Contacts buffered between the passes (per call, on the stack: 256 × 64 bytes = 16 KB).
constexpr uint32_t kBuf = 256;
using units::kDiameter;  // a (beadpack/reference/units.h)

struct Buffer {
  alignas(64) double d[kBuf][4];  // r_ij (x, y, z, 0)
  alignas(64) double rd[kBuf + 8][2];  // r², (v_j - v_i + V_k) · r_ij
  alignas(64) double fr[kBuf + 8];   // F_N / r
  uint32_t i[kBuf], j[kBuf];
  uint8_t k[kBuf];
};

// v·r for the buffered contacts only (the filter computed r² alone).
inline void dotPass(Buffer& b, uint32_t m, const double* vel, const double (*V)[4]) {
  for (uint32_t c = 0; c < m; ++c) {
    const V4 d = load4(b.d[c]);
    const V4 u = ((load4(vel + 4 * size_t(b.j[c])) - load4(vel + 4 * size_t(b.i[c]))) + load4(V[b.k[c]])) * d;
    b.rd[c][1] = (u[0] + u[1]) + u[2];
  }
}

// Pass B over buf[0, m): F/r on full vectors (the lanes past m are padded with a harmless r²).
inline void lawPass(Buffer& b, uint32_t m, double el, double vi, bool clamp) {
  const hn::ScalableTag<double> d;
  const size_t N = hn::Lanes(d);
  for (uint32_t c = m; c < ((m + N - 1) / N) * N; ++c) {
    b.rd[c][0] = 0.25;
    b.rd[c][1] = 0;
  }
  const auto one = hn::Set(d, kDiameter), vel = hn::Set(d, el), vvi = hn::Set(d, vi), zero = hn::Zero(d);
  for (uint32_t c = 0; c < m; c += uint32_t(N)) {
    hn::Vec<decltype(d)> r2, dot;
    hn::LoadInterleaved2(d, b.rd[c], r2, dot);
    const auto r = hn::Sqrt(r2);
    const auto ir = hn::Div(one, r);
    const auto h = hn::Sub(one, r);
    const auto hdot = hn::Mul(hn::Neg(dot), ir);
    const auto sh = hn::Sqrt(h);
    auto F = hn::Add(hn::Mul(hn::Mul(vel, h), sh), hn::Mul(hn::Mul(vvi, hn::Sqrt(sh)), hdot));
    if (clamp) F = hn::IfThenElse(hn::Lt(F, zero), zero, F);  // std::max(F, 0.0)
    hn::Store(hn::Mul(F, ir), d, b.fr + c);
  }
}

// The running state of pass C across buffer flushes: the row being summed and its sum.
struct RowSum {
  uint32_t row = 0;
  V4 fi = {0, 0, 0, 0};
  V4 sa = {0, 0, 0, 0}, sb = {0, 0, 0, 0};  // stress: (xx, yy, zz, -), (xy, xz, yz, -)
};

// Pass C over buf[0, m) in contact order. A new row first adds the finished row's sum into it
// (adding +0 for rows without contacts would change nothing: buffers never hold -0).
inline void scatterPass(const Buffer& b, uint32_t m, double* f, RowSum& s) {
  const I4 ia = {0, 0, 1, 3}, ib = {1, 2, 2, 3};
  for (uint32_t c = 0; c < m; ++c) {
    const uint32_t i = b.i[c];
    if (i != s.row) {
      store4(f + 4 * size_t(s.row), load4(f + 4 * size_t(s.row)) + s.fi);
      s.row = i;
      s.fi = V4{0, 0, 0, 0};
    }
    const V4 d = load4(b.d[c]);
    const V4 g = b.fr[c] * d;
    double* fj = f + 4 * size_t(b.j[c]);
    store4(fj, load4(fj) + g);
    s.fi = s.fi - g;
    s.sa = s.sa + g * d;
    s.sb = s.sb + __builtin_shuffle(g, ia) * __builtin_shuffle(d, ib);
  }
}

void ContactRows(const ContactArgs& a, ContactOut& out) {
  Buffer b;
  RowSum s;
  s.row = a.rowBegin;
  uint32_t m = 0;
  uint64_t contacts = 0;
  auto flush = [&] {
    dotPass(b, m, a.vel, a.V);
    lawPass(b, m, a.elastic, a.viscous, a.clamp);
    scatterPass(b, m, a.f, s);
    contacts += m;
    m = 0;
  };
  for (uint32_t i = a.rowBegin; i < a.rowEnd; ++i) {
    const V4 xi = load4(a.pos + 4 * size_t(i));
    for (uint32_t p0 = a.start[i]; p0 < a.start[i + 1]; p0 += kBuf) {
      const uint32_t p1 = std::min(a.start[i + 1], p0 + kBuf);
      if (m + (p1 - p0) > kBuf) flush();
      for (uint32_t p = p0; p < p1; ++p) {
        const uint32_t j = a.nbr[p];
        const uint8_t k = a.img[p];
        const double* pj = a.pos + 4 * size_t(j);
        const V4 d = (load4(pj) - xi) + load4(a.S[k]);
        const V4 q = d * d;                                        // dx², dy², dz², 0
        const double r2 = (q[0] + q[1]) + q[2];
        store4(b.d[m], d);
        b.rd[m][0] = r2;
        b.i[m] = i;
        b.j[m] = j;
        b.k[m] = k;
        m += r2 < kDiameter * kDiameter ? 1u : 0u;
      }
    }
  }
  flush();
  if (a.rowEnd > a.rowBegin) {
    double* fr = a.f + 4 * size_t(s.row);
    store4(fr, load4(fr) + s.fi);
  }
  out.s[0] = s.sa[0]; out.s[1] = s.sa[1]; out.s[2] = s.sa[2];
  out.s[3] = s.sb[0]; out.s[4] = s.sb[1]; out.s[5] = s.sb[2];
  out.contacts = contacts;
}

}  // namespace HWY_NAMESPACE
}  // namespace bp::kernel
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <stdexcept>

#include "beadpack/simd.h"

namespace bp::kernel {
HWY_EXPORT(ContactRows);

namespace {
struct Path {
  const char* name;
  int64_t target;
};
// HWY_AVX3 is AVX-512 F/VL/DQ/BW; the AVX3_DL extras (VNNI, VBMI2, …) do
// nothing for doubles and are not compiled (see engine/CMakeLists.txt).
constexpr Path kPaths[] = {{"avx512", HWY_AVX3}, {"avx2", HWY_AVX2}, {"sse4", HWY_SSE4}};

// The HWY_EXPORT table entry of one target (the index HWY_DYNAMIC_DISPATCH would use if that
// target were the best one), or nullptr when the target is not compiled in.
ContactFn entryFor(int64_t target) {
  if ((target & HWY_TARGETS) == 0) return nullptr;
  const size_t idx = hwy::Num0BitsBelowLS1Bit_Nonzero64(uint64_t(HWY_CHOSEN_TARGET_SHIFT(target)));
  return HWY_DISPATCH_TABLE(ContactRows)[idx];
}
}  // namespace

int64_t targetOf(const std::string& path) {
  for (const Path& p : kPaths)
    if (path == p.name && (p.target & HWY_TARGETS)) return p.target;
  return 0;
}

ContactFn contactKernel(const std::string& path) {
  const int64_t t = targetOf(path);
  return t ? entryFor(t) : nullptr;
}
}  // namespace bp::kernel

namespace bp::simd {
std::vector<std::string> available() {
  std::vector<std::string> out;
  const int64_t cpu = hwy::SupportedTargets();
  for (const auto& p : bp::kernel::kPaths)
    if ((cpu & p.target) && bp::kernel::entryFor(p.target)) out.push_back(p.name);
  out.push_back("scalar");
  return out;
}

// What "auto" picks, by what docs/benchmarks.md measured: AVX2 beat AVX-512 (the kernel's
// 512-bit square roots and divisions are no faster per lane, and its 4-wide filter and scatter
// are the same code), and the SSE4 build of the 4-wide parts is no faster than the scalar reference.
std::string best() {
  const auto av = available();
  for (const char* p : {"avx2", "avx512"})
    for (const auto& a : av)
      if (a == p) return a;
  return "scalar";
}

const std::vector<std::string>& knownNames() {
  static const std::vector<std::string> names{"auto", "scalar", "avx512", "avx2", "sse4"};
  return names;
}

std::string resolve(const std::string& name) {
  if (name == "auto") return best();
  const auto av = available();
  for (const auto& a : av)
    if (a == name) return name;
  std::string list;
  for (const auto& a : av) list += (list.empty() ? "" : ", ") + a;
  for (const auto& k : knownNames())
    if (k == name) throw std::invalid_argument("SIMD path '" + name + "' is not supported here (available: auto, " + list + ")");
  throw std::invalid_argument("unknown SIMD path '" + name + "' (available: auto, " + list + ")");
}
}  // namespace bp::simd
#endif  // HWY_ONCE
