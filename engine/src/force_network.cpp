#include "beadpack/force_network.h"

#include <algorithm>
#include <cmath>

namespace bp {

ForceNetwork forceNetwork(const Snapshot& snap, const ContactLaw& law, double threshold) {
  return forceNetwork(snapshotContacts(snap, law), snap.positions.size(), threshold);
}

ForceNetwork forceNetwork(std::vector<Contact> contacts, size_t n, double threshold) {
  ForceNetwork net;
  net.contacts = std::move(contacts);
  net.threshold = threshold;
  net.count.assign(n, 0);
  std::vector<double> sum(n, 0.0);
  double total = 0;
  uint64_t repulsive = 0;
  for (const Contact& c : net.contacts) {
    if (c.force > 0) {
      total += c.force;
      ++repulsive;
    }
    if (!(c.force > threshold)) continue;
    ++net.count[c.i];
    ++net.count[c.j];
    sum[c.i] += c.force;
    sum[c.j] += c.force;
  }
  net.meanForce = repulsive ? total / double(repulsive) : 0.0;
  net.beadForce.assign(n, 0.0f);
  for (size_t i = 0; i < n; ++i)
    if (net.count[i] > 0 && net.meanForce > 0) net.beadForce[i] = float(sum[i] / net.count[i] / net.meanForce);
  return net;
}

std::vector<std::pair<Vec3, Vec3>> splitPeriodicSegment(const PeriodicCell& cell, const Vec3& start,
                                                        const Vec3& branch) {
  const Vec3 end = start + branch;
  auto at = [&](double t) { return start + t * branch; };
  // Crossings of the planes x_a = m L_a for a = 2, 3 (x2 faces carry the Lees-Edwards offset
  // only along x1, so they are plain planes in x2).
  auto addPlanes = [&](int axis, double t0, double t1, double origin, std::vector<double>& ts) {
    double d = branch[axis];
    if (d == 0) return;
    double a = at(t0)[axis], b = at(t1)[axis];
    double lo = std::min(a, b), hi = std::max(a, b), L = cell.L[axis];
    for (double m = std::floor((lo - origin) / L); m <= std::ceil((hi - origin) / L); m += 1) {
      double t = (origin + m * L - start[axis]) / d;
      if (t > t0 && t < t1) ts.push_back(t);
    }
  };
  std::vector<double> ts = {0.0, 1.0};
  addPlanes(1, 0, 1, 0, ts);
  addPlanes(2, 0, 1, 0, ts);
  std::sort(ts.begin(), ts.end());
  // Inside each x2 layer k2 the x1 faces sit at m L1 + (shift of image (0, k2, 0)) along x1.
  std::vector<double> all = ts;
  for (size_t s = 0; s + 1 < ts.size(); ++s) {
    Vec3 mid = at(0.5 * (ts[s] + ts[s + 1]));
    Image layer{{0, int(std::floor(mid[1] / cell.L[1])), 0}};
    addPlanes(0, ts[s], ts[s + 1], cell.shiftVector(layer)[0], all);
  }
  std::sort(all.begin(), all.end());
  std::vector<std::pair<Vec3, Vec3>> pieces;
  for (size_t s = 0; s + 1 < all.size(); ++s) {
    if (all[s + 1] - all[s] < 1e-12) continue;
    Vec3 mid = at(0.5 * (all[s] + all[s + 1]));
    Image im = cell.wrap(mid);
    Vec3 shift = cell.shiftVector(im);
    Vec3 a = s == 0 ? start : at(all[s]);
    Vec3 b = s + 2 == all.size() ? end : at(all[s + 1]);
    pieces.push_back({a + shift, b + shift});
  }
  return pieces;
}

}  // namespace bp
