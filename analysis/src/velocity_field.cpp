#include "beadpack/analysis/velocity_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace bp::analysis {

double sphereSliceVolume(double z, double R, double lo, double hi) {
  const double a = std::max(lo, z - R), b = std::min(hi, z + R);
  if (!(b > a)) return 0.0;
  // ∫ π (R² − u²) du with u = x − z
  auto F = [R](double u) { return std::numbers::pi * (R * R * u - u * u * u / 3.0); };
  return F(b - z) - F(a - z);
}

int sliceCount(double L2, double width) {
  if (!std::isfinite(width) || !(width > 0))
    throw std::invalid_argument("slice width must be a finite number > 0");
  if (!(L2 > 0) || width > L2)
    throw std::invalid_argument("slice width " + std::to_string(width) + " exceeds the cell edge L2 = " +
                                std::to_string(L2));
  if (L2 / width > kMaxSlices)
    throw std::invalid_argument("slice width " + std::to_string(width) + " gives more than " +
                                std::to_string(kMaxSlices) + " slices across L2 = " + std::to_string(L2));
  return std::max(3, int(std::lround(L2 / width)));
}

namespace {
// Face rates (v1[k+1] − v1[k]) / w, periodic with the jump Δ̇ at the top face, and the
// slice-centred rates as the mean of the two faces next to each slice; all / γ̇.
void computeRates(VelocityField& f) {
  const int n = f.slices();
  f.faceX2.resize(n);
  f.faceRate.resize(n);
  f.rate.resize(n);
  const double norm = f.shearRate != 0 ? 1.0 / (f.width * f.shearRate) : 0.0;
  for (int k = 0; k < n; ++k) {
    const double up = k + 1 < n ? f.v1[k + 1] : f.v1[0] + f.offsetRate;
    f.faceX2[k] = (k + 1) * f.width;
    f.faceRate[k] = (up - f.v1[k]) * norm;
  }
  for (int k = 0; k < n; ++k) f.rate[k] = 0.5 * (f.faceRate[k] + f.faceRate[(k + n - 1) % n]);
}

void setGeometry(VelocityField& f, int n) {
  f.width = f.L2 / n;
  f.x2.resize(n);
  for (int k = 0; k < n; ++k) f.x2[k] = (k + 0.5) * f.width;
}
}  // namespace

VelocityField velocityField(const Snapshot& snap, int n) {
  if (n < 3) throw std::invalid_argument("a velocity field needs at least 3 slices");
  const PeriodicCell& c = snap.cell;
  VelocityField f;
  f.L2 = c.L[1];
  f.shearRate = c.shearRate();
  f.offsetRate = c.offsetRate;
  f.strain = snap.strain;
  f.snapshots = 1;
  setGeometry(f, n);
  std::vector<double> sum(n, 0.0);
  f.volume.assign(n, 0.0);
  const size_t N = std::min(snap.positions.size(), snap.velocities.size());
  constexpr double R = 0.5;  // bead radius [a]
  const double w = f.width;
  double com = 0;
  for (size_t i = 0; i < N; ++i) {
    Vec3 r = snap.positions[i];
    const Image im = c.wrap(r);
    const double v1 = snap.velocities[i][0] + c.shiftVelocity(im)[0];
    com += v1;
    const double y = std::clamp(r[1], 0.0, f.L2);
    const int k0 = int(std::floor((y - R) / w)), k1 = int(std::floor((y + R) / w));
    for (int k = k0; k <= k1; ++k) {
      const double vol = sphereSliceVolume(y, R, k * w, (k + 1) * w);
      if (vol <= 0) continue;
      // k < 0: the part below x2 = 0 is the image at x2 + L2, moving at v1 + Δ̇ (k >= n: − Δ̇).
      const int wraps = int(std::floor(double(k) / n));
      const int kk = k - wraps * n;
      sum[kk] += vol * (v1 - wraps * c.offsetRate);
      f.volume[kk] += vol;
    }
  }
  if (N) com /= double(N);
  f.v1.resize(n);
  for (int k = 0; k < n; ++k) f.v1[k] = f.volume[k] > 0 ? sum[k] / f.volume[k] - com : std::nan("");
  computeRates(f);
  return f;
}

VelocityField velocityFieldWidth(const Snapshot& snap, double width) {
  return velocityField(snap, sliceCount(snap.cell.L[1], width));
}

VelocityField averageFields(std::span<const VelocityField> fields) {
  if (fields.empty()) throw std::invalid_argument("no velocity fields to average");
  const int n = fields[0].slices();
  VelocityField f;
  f.v1.assign(n, 0.0);
  f.volume.assign(n, 0.0);
  f.strain = fields.front().strain;
  f.window = fields.back().strain + fields.back().window - fields.front().strain;
  const double m = 1.0 / double(fields.size());
  for (const VelocityField& g : fields) {
    if (g.slices() != n) throw std::invalid_argument("velocity fields with different slice counts");
    f.L2 += g.L2 * m;
    f.shearRate += g.shearRate * m;
    f.offsetRate += g.offsetRate * m;
    f.snapshots += g.snapshots;
    for (int k = 0; k < n; ++k) {
      f.v1[k] += g.v1[k] * m;
      f.volume[k] += g.volume[k] * m;
    }
  }
  setGeometry(f, n);
  computeRates(f);
  return f;
}

SnapshotRange windowRange(std::span<const Snapshot> snaps, double atStrain, double window) {
  if (snaps.empty()) throw std::invalid_argument("no snapshots");
  SnapshotRange r;
  for (size_t i = 1; i < snaps.size(); ++i)
    if (std::abs(snaps[i].strain - atStrain) < std::abs(snaps[r.first].strain - atStrain)) r.first = i;
  // Snapshots are taken at the first step past each strain mark: allow a quarter of the
  // local spacing so that a window of k spacings takes k + 1 snapshots.
  double spacing = 0;
  if (r.first + 1 < snaps.size()) spacing = snaps[r.first + 1].strain - snaps[r.first].strain;
  else if (r.first > 0) spacing = snaps[r.first].strain - snaps[r.first - 1].strain;
  const double end = snaps[r.first].strain + window + 0.25 * std::abs(spacing);
  r.last = r.first;
  if (window > 0)
    while (r.last + 1 < snaps.size() && snaps[r.last + 1].strain <= end) ++r.last;
  return r;
}

VelocityField windowField(std::span<const Snapshot> snaps, double atStrain, double window, double width) {
  const SnapshotRange r = windowRange(snaps, atStrain, window);
  const int n = sliceCount(snaps[r.first].cell.L[1], width);
  std::vector<VelocityField> fields;
  for (size_t i = r.first; i <= r.last; ++i) fields.push_back(velocityField(snaps[i], n));
  VelocityField f = averageFields(fields);
  f.window = snaps[r.last].strain - snaps[r.first].strain;
  return f;
}

}  // namespace bp::analysis
