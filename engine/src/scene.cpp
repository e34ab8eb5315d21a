#include "beadpack/scene.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bp {

namespace {
uint64_t splitmix(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
inline uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

Rng::Rng(uint64_t seed) {
  for (auto& s : s_) s = splitmix(seed);
}

uint64_t Rng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0]; s_[3] ^= s_[1]; s_[1] ^= s_[2]; s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::normal() {
  double u1 = uniform();
  while (u1 <= 0) u1 = uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// Random sequential addition with a grid of unit bins (bead diameter 1): a candidate is
// accepted when no bead in the 27 surrounding bins is closer than 1 (periodic images).
Configuration randomGas(uint32_t n, double phi, uint64_t seed) { return randomGas(n, phi, seed, {1, 1, 1}); }

Configuration randomGas(uint32_t n, double phi, uint64_t seed, const Vec3& aspect) {
  if (n < 2) throw std::invalid_argument("a gas needs at least 2 beads");
  if (!(phi > 0 && phi <= 0.4)) throw std::invalid_argument("gas packing fraction must be in (0, 0.4] (random sequential addition jams near 0.38)");
  for (double a : aspect)
    if (!(a >= 1e-3 && a <= 1e3)) throw std::invalid_argument("cell aspect ratios must be in [1e-3, 1e3]");
  Configuration cfg;
  // Edges proportional to the aspect, volume n π / (6 φ) (the cube: all three the same L).
  const double scale = std::cbrt(n * M_PI / (6.0 * phi) / (aspect[0] * aspect[1] * aspect[2]));
  const Vec3 L{scale * aspect[0], scale * aspect[1], scale * aspect[2]};
  const bool cube = aspect[0] == aspect[1] && aspect[1] == aspect[2];
  for (double e : L)
    if (!cube && !(e > 2.0)) throw std::invalid_argument("a cell edge of " + std::to_string(e) + " a is too short (more beads or a milder aspect)");
  cfg.cell.L = L;
  int nb[3];
  double w[3];
  for (int k = 0; k < 3; ++k) {
    nb[k] = std::max(1, int(std::floor(L[k])));
    w[k] = L[k] / nb[k];
  }
  std::vector<std::vector<uint32_t>> bins(size_t(nb[0]) * nb[1] * nb[2]);
  auto binOf = [&](double c, int k) { return std::min(nb[k] - 1, std::max(0, int(c / w[k]))); };
  Rng rng(seed);
  const uint64_t maxTries = uint64_t(n) * 100000;
  uint64_t tries = 0;
  cfg.positions.reserve(n);
  while (cfg.positions.size() < n) {
    if (++tries > maxTries)
      throw std::runtime_error("could not place " + std::to_string(n) + " beads at phi = " + std::to_string(phi));
    Vec3 p{rng.uniform() * L[0], rng.uniform() * L[1], rng.uniform() * L[2]};
    const int b[3] = {binOf(p[0], 0), binOf(p[1], 1), binOf(p[2], 2)};
    bool ok = true;
    int span[3];
    for (int k = 0; k < 3; ++k) span[k] = nb[k] >= 3 ? 1 : nb[k];  // small cells: scan everything
    for (int d0 = -span[0]; d0 <= span[0] && ok; ++d0)
      for (int d1 = -span[1]; d1 <= span[1] && ok; ++d1)
        for (int d2 = -span[2]; d2 <= span[2] && ok; ++d2) {
          const int c0 = ((b[0] + d0) % nb[0] + nb[0]) % nb[0], c1 = ((b[1] + d1) % nb[1] + nb[1]) % nb[1],
                    c2 = ((b[2] + d2) % nb[2] + nb[2]) % nb[2];
          for (uint32_t j : bins[(size_t(c0) * nb[1] + c1) * nb[2] + c2]) {
            Vec3 dr = cfg.positions[j] - p;
            cfg.cell.minimumImage(dr);
            if (dot(dr, dr) < 1.0) { ok = false; break; }
          }
        }
    if (!ok) continue;
    bins[(size_t(b[0]) * nb[1] + b[1]) * nb[2] + b[2]].push_back(uint32_t(cfg.positions.size()));
    cfg.positions.push_back(p);
  }
  return cfg;
}

Configuration fccLattice(int m, double d) {
  Configuration cfg;
  const double a = d * std::sqrt(2.0);
  cfg.cell.L = {m * a, m * a, m * a};
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        for (auto& b : basis)
          cfg.positions.push_back({(i + b[0] + 0.25) * a, (j + b[1] + 0.25) * a, (k + b[2] + 0.25) * a});
  return cfg;
}

// hcp with close-packed layers in the (1,3) plane stacked ABAB along axis 2.
// Orthorhombic cell: d along 1, √3 d along 3, 2√(2/3) d along 2; 4 beads per cell.
Configuration hcpLattice(int m, double d) {
  Configuration cfg;
  const double a1 = d, a3 = std::sqrt(3.0) * d, a2 = 2.0 * std::sqrt(2.0 / 3.0) * d;
  cfg.cell.L = {m * a1, m * a2, m * a3};
  // (x1, x3) in-layer positions of layer A; layer B offset by (1/2, 1/6 of a3·... ) standard.
  const double A[2][2] = {{0.0, 0.0}, {0.5, 0.5}};
  const double B[2][2] = {{0.0, 1.0 / 3.0}, {0.5, 5.0 / 6.0}};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        for (auto& p : A) cfg.positions.push_back({(i + p[0] + 0.1) * a1, (j + 0.1) * a2, (k + p[1] + 0.1) * a3});
        for (auto& p : B)
          cfg.positions.push_back({(i + p[0] + 0.1) * a1, (j + 0.6) * a2, (k + p[1] + 0.1) * a3});
      }
  return cfg;
}

Configuration simpleCubicLattice(int m, double d) {
  Configuration cfg;
  cfg.cell.L = {m * d, m * d, m * d};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) cfg.positions.push_back({(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d});
  return cfg;
}

}  // namespace bp
