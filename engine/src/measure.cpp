#include "beadpack/measure.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <stdexcept>

#include "beadpack/force_network.h"
#include "beadpack/neighbor_list.h"
#include "beadpack/reference/units.h"

namespace bp {

namespace {
// The parts of a row every measurement fills the same way: the contact network's p_n, z, z*,
// N_c and fabric (Appendix B), and the cell's edges, offset and γ̇.
void putNetworkAndCell(Sample& s, const std::vector<Contact>& contacts, uint32_t n, const PeriodicCell& cell) {
  const Connectivity c = connectivity(contacts, n);
  s.z = c.z;
  s.zBackbone = c.zBackbone;
  s.pn = c.pn;
  s.contacts = c.contacts;
  s.fabric = fabricTensor(contacts);
  s.L = cell.L;
  s.offset = cell.offset;
  s.shearRate = cell.shearRate();
}
}  // namespace

Sample measure(System& sys) {
  sys.evaluate();
  const Observables& o = sys.observables();
  Sample s;
  s.step = sys.stepCount();
  s.time = sys.time();
  s.strain = sys.shearStrain();
  s.stress = o.stress;
  s.mu = stressRatio(o.stress);
  s.phi = sys.packingFraction();
  putNetworkAndCell(s, sys.contacts(), sys.size(), sys.cell());
  s.kineticEnergy = o.kineticEnergy;
  s.fluctEnergy = o.kineticEnergy / sys.size();
  s.maxNetForce = o.maxNetForce;
  return s;
}

Snapshot takeSnapshot(const System& sys) {
  Snapshot s;
  s.step = sys.stepCount();
  s.time = sys.time();
  s.strain = sys.shearStrain();
  s.cell = sys.cell();
  s.positions = sys.positions();
  s.velocities = sys.velocities();
  return s;
}

namespace {
// Pairs of a snapshot within `cutoff`, each once, with the nearest-image separation.
template <class F>
void forEachPair(const Snapshot& snap, double cutoff, F&& fn) {
  const uint32_t n = uint32_t(snap.positions.size());
  PeriodicCell c = snap.cell.withCanonicalOffset();
  std::vector<double> x(n), y(n), z(n);
  for (uint32_t i = 0; i < n; ++i) {
    Vec3 r = snap.positions[i];
    c.wrap(r);
    x[i] = r[0]; y[i] = r[1]; z[i] = r[2];
  }
  NeighborList nl;
  nl.build(x.data(), y.data(), z.data(), n, c, cutoff);
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t p = nl.start[i]; p < nl.start[i + 1]; ++p) {
      const uint32_t j = nl.neighbor[p];
      const Image im = Image::fromCode(nl.image[p]);
      Vec3 dr = Vec3{x[j] - x[i], y[j] - y[i], z[j] - z[i]} + c.shiftVector(im);
      fn(i, j, im, dr, c);
    }
}
}  // namespace

std::vector<Contact> snapshotContacts(const Snapshot& snap, const ContactLaw& law) {
  std::vector<Contact> out;
  const bool haveV = snap.velocities.size() == snap.positions.size();
  forEachPair(snap, 1.0, [&](uint32_t i, uint32_t j, const Image& im, const Vec3& dr, const PeriodicCell& c) {
    const double r = norm(dr);
    if (r >= 1.0) return;
    double hdot = 0;
    if (haveV) {
      Vec3 dv = snap.velocities[j] - snap.velocities[i] + c.shiftVelocity(im);
      hdot = -dot(dv, dr) / r;
    }
    Contact ct;
    ct.i = std::min(i, j);
    ct.j = std::max(i, j);
    ct.image = im;
    ct.branch = dr;
    if (i > j) {  // keep branch from ct.i to ct.j's image
      ct.image = Image{{-im.k[0], -im.k[1], -im.k[2]}};
      ct.branch = -1.0 * dr;
    }
    ct.distance = r;
    ct.force = law.normalForce(1.0 - r, hdot);
    ct.elasticForce = law.elasticForce(1.0 - r);
    out.push_back(ct);
  });
  return out;
}

std::vector<Vec3> contactNetForces(const std::vector<Contact>& contacts, size_t n) {
  std::vector<Vec3> f(n, Vec3{0, 0, 0});
  for (const Contact& c : contacts) {
    const Vec3 g = (c.force / c.distance) * c.branch;  // on j (repulsive along i → j)
    f[c.j] = f[c.j] + g;
    f[c.i] = f[c.i] - g;
  }
  return f;
}

std::vector<Vec3> snapshotForces(const Snapshot& snap, const ContactLaw& law) {
  return contactNetForces(snapshotContacts(snap, law), snap.positions.size());
}

namespace {
// Σ F_N r n⊗n over the contacts (Eq. 5 without 1/Ω).
SymTensor contactStressSum(const std::vector<Contact>& contacts) {
  SymTensor cs;
  for (const Contact& ct : contacts) {
    const double fr = ct.force / ct.distance;
    const Vec3& d = ct.branch;
    const Vec3 g = fr * d;
    cs.xx += g[0] * d[0]; cs.yy += g[1] * d[1]; cs.zz += g[2] * d[2];
    cs.xy += g[0] * d[1]; cs.xz += g[0] * d[2]; cs.yz += g[1] * d[2];
  }
  return cs;
}

// Σ m ṽ⊗ṽ with ṽ the velocity relative to the affine flow less its mean (zero without velocities).
SymTensor kineticStressSum(const Snapshot& snap) {
  SymTensor kin;
  const size_t n = snap.positions.size();
  if (snap.velocities.size() != n || n == 0) return kin;
  double u[3] = {0, 0, 0}, uu[6] = {0, 0, 0, 0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    const Vec3 v = nonAffineVelocity(snap.cell, snap.positions[i], snap.velocities[i]);
    u[0] += v[0]; u[1] += v[1]; u[2] += v[2];
    uu[0] += v[0] * v[0]; uu[1] += v[1] * v[1]; uu[2] += v[2] * v[2];
    uu[3] += v[0] * v[1]; uu[4] += v[0] * v[2]; uu[5] += v[1] * v[2];
  }
  const double in = 1.0 / double(n);
  kin.xx = units::kMass * (uu[0] - u[0] * u[0] * in);
  kin.yy = units::kMass * (uu[1] - u[1] * u[1] * in);
  kin.zz = units::kMass * (uu[2] - u[2] * u[2] * in);
  kin.xy = units::kMass * (uu[3] - u[0] * u[1] * in);
  kin.xz = units::kMass * (uu[4] - u[0] * u[2] * in);
  kin.yz = units::kMass * (uu[5] - u[1] * u[2] * in);
  return kin;
}
}  // namespace

Sample measureSnapshot(const Snapshot& snap, const ContactLaw& law, const std::vector<Vec3>& contactVelocities) {
  Sample s;
  s.step = snap.step;
  s.time = snap.time;
  s.strain = snap.strain;
  const uint32_t n = uint32_t(snap.positions.size());
  const PeriodicCell& c = snap.cell;
  std::vector<Contact> contacts;
  if (contactVelocities.size() == n && n > 0) {
    Snapshot forSnap = snap;
    forSnap.velocities = contactVelocities;
    contacts = snapshotContacts(forSnap, law);
  } else {
    contacts = snapshotContacts(snap, law);
  }
  const double iv = 1.0 / c.volume();
  const SymTensor kin = kineticStressSum(snap);
  s.stress = contactStressSum(contacts) * iv;
  s.stress += kin * iv;
  s.kineticEnergy = 0.5 * kin.trace();
  s.fluctEnergy = n > 0 ? s.kineticEnergy / n : 0.0;
  s.mu = stressRatio(s.stress);
  s.phi = units::packingFraction(n, c.volume());
  putNetworkAndCell(s, contacts, n, c);
  double mx = 0;
  for (const Vec3& f : contactNetForces(contacts, n)) mx = std::max(mx, norm(f));
  s.maxNetForce = mx;
  return s;
}

Connectivity connectivity(const std::vector<Contact>& contacts, uint32_t n, double threshold) {
  Connectivity c;
  c.count.assign(n, 0);
  for (const Contact& ct : contacts) {
    if (ct.force <= threshold) continue;
    ++c.count[ct.i];
    ++c.count[ct.j];
    ++c.contacts;
  }
  for (int k : c.count) c.pn[std::min(k, 12)] += 1.0;
  for (double& p : c.pn) p /= n;
  c.z = 2.0 * double(c.contacts) / n;
  c.rattlers = c.pn[0];
  c.zBackbone = c.rattlers < 1 ? c.z / (1.0 - c.rattlers) : 0.0;
  return c;
}

SymTensor fabricTensor(const std::vector<Contact>& contacts, double minForce, double maxForce) {
  double mean = 0;
  uint64_t m = 0;
  for (const Contact& ct : contacts)
    if (ct.force > 0) { mean += ct.force; ++m; }
  SymTensor F;
  if (m == 0) return F;
  mean /= m;
  uint64_t used = 0;
  for (const Contact& ct : contacts) {
    if (ct.force <= 0) continue;
    const double f = ct.force / mean;
    if (f < minForce || f > maxForce) continue;
    const Vec3 n = (1.0 / ct.distance) * ct.branch;
    F.xx += n[0] * n[0]; F.yy += n[1] * n[1]; F.zz += n[2] * n[2];
    F.xy += n[0] * n[1]; F.xz += n[0] * n[2]; F.yz += n[1] * n[2];
    ++used;
  }
  return used ? F * (1.0 / used) : F;
}

std::vector<double> normalisedForces(const std::vector<Contact>& contacts) {
  std::vector<double> f;
  for (const Contact& ct : contacts)
    if (ct.force > 0) f.push_back(ct.force);
  if (f.empty()) return f;
  const double mean = std::accumulate(f.begin(), f.end(), 0.0) / f.size();
  for (double& x : f) x /= mean;
  return f;
}

GapNetwork gapNetwork(const Snapshot& snap, const std::vector<double>& gaps) {
  GapNetwork g;
  if (gaps.empty()) return g;
  const double hmax = *std::max_element(gaps.begin(), gaps.end());
  const uint32_t n = uint32_t(snap.positions.size());
  std::vector<double> gap;
  std::vector<double> n12;
  forEachPair(snap, 1.0 + hmax + 1e-12, [&](uint32_t, uint32_t, const Image&, const Vec3& dr, const PeriodicCell&) {
    const double r = norm(dr);
    gap.push_back(r - 1.0);
    n12.push_back(dr[0] * dr[1] / (r * r));
  });
  for (double h : gaps) {
    uint64_t cnt = 0;
    double f12 = 0;
    for (size_t k = 0; k < gap.size(); ++k)
      if (gap[k] <= h) { ++cnt; f12 += n12[k]; }
    g.h.push_back(h);
    g.z.push_back(2.0 * double(cnt) / n);
    g.F12.push_back(cnt ? f12 / cnt : 0.0);
  }
  return g;
}

namespace {
// Σ_m |q_lm|² with Y_lm normalised (4π) and without the Condon-Shortley phase (it cancels).
double steinhardt(int l, const std::vector<Vec3>& bonds) {
  if (bonds.empty()) return 0.0;
  std::vector<std::complex<double>> q(l + 1, 0.0);
  for (const Vec3& b : bonds) {
    const double r = norm(b);
    const double ct = std::clamp(b[2] / r, -1.0, 1.0);
    const double ph = std::atan2(b[1], b[0]);
    for (int m = 0; m <= l; ++m) {
      double fac = 1.0;  // (l-m)!/(l+m)!
      for (int k = l - m + 1; k <= l + m; ++k) fac /= k;
      const double norm_lm = std::sqrt((2 * l + 1) / (4 * M_PI) * fac);
      q[m] += norm_lm * std::assoc_legendre(unsigned(l), unsigned(m), ct) *
              std::polar(1.0, m * ph);
    }
  }
  double sum = std::norm(q[0]);
  for (int m = 1; m <= l; ++m) sum += 2 * std::norm(q[m]);
  const double nb = double(bonds.size());
  return std::sqrt(4 * M_PI / (2 * l + 1) * sum / (nb * nb));
}
}  // namespace

BondOrder bondOrder(const Snapshot& snap, double rcut, double window, double crystalThreshold) {
  const uint32_t n = uint32_t(snap.positions.size());
  std::vector<std::vector<Vec3>> bonds(n);
  forEachPair(snap, rcut, [&](uint32_t i, uint32_t j, const Image&, const Vec3& dr, const PeriodicCell&) {
    bonds[i].push_back(dr);
    bonds[j].push_back(-1.0 * dr);
  });
  BondOrder b;
  b.q4.resize(n);
  b.q6.resize(n);
  uint32_t fcc = 0, hcp = 0;
  for (uint32_t i = 0; i < n; ++i) {
    b.q4[i] = steinhardt(4, bonds[i]);
    b.q6[i] = steinhardt(6, bonds[i]);
    if (std::abs(b.q4[i] - 0.191) <= window && std::abs(b.q6[i] - 0.574) <= window) ++fcc;
    else if (std::abs(b.q4[i] - 0.097) <= window && std::abs(b.q6[i] - 0.485) <= window) ++hcp;
  }
  b.fccFraction = double(fcc) / n;
  b.hcpFraction = double(hcp) / n;
  b.crystallised = b.fccFraction + b.hcpFraction > crystalThreshold;
  return b;
}

}  // namespace bp
