// Exports for external viewers (io/export.h, docs/interop.md): LAMMPS dumps read back bit-exactly by
// the import path (readLammpsDump + frameToSnapshot), extended-XYZ frames that give back positions
// and the sheared cell, force segments that cover each contact exactly once, and the network
// counts against the time series' z. The VTK files are parsed by tests/cli/export.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "beadpack/force_network.h"
#include "beadpack/io/export.h"
#include "beadpack/io/lammps.h"
#include "beadpack/scene.h"
#include "scratch_fixture.h"
#include "snapshot_fixture.h"

using namespace bp;

namespace {

std::string scratch(const std::string& name) { return fixture::scratchFile("test-export-io", name); }

ContactLaw testLaw() {
  MaterialDef m;
  m.stiffnessNumber = 1000;
  return ContactLaw(m);
}

// Bitwise equality (== would take -0 for 0; the round trip must give the same doubles).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (a == 0 && b == 0); }
bool same(const Vec3& a, const Vec3& b) { return same(a[0], b[0]) && same(a[1], b[1]) && same(a[2], b[2]); }

}  // namespace

// Dumps of snapshots with offsets of both signs, zero and beyond ±L1/2 (a stored Δ between
// list rebuilds), several frames in one file, come back through the import path bit-exactly.
TEST(ExportLammpsDump, RoundTripsThroughImportExactly) {
  std::vector<Snapshot> snaps;
  const double fractions[] = {0.0, 0.123456789, -0.3141592653589793, 0.4999999, -0.5, 0.52, -0.61};
  uint64_t seed = 1;
  for (double fr : fractions) {
    Snapshot s = fixture::shakenFcc(3, 0.995, seed++, fr, 0.02);
    s.step = 1000 * seed;
    s.time = 0.1 * double(seed) / 3.0;
    s.cell.offsetRate = 0.01 * s.cell.L[1];
    snaps.push_back(s);
  }
  const std::string path = scratch("roundtrip.lammpstrj");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    for (const Snapshot& s : snaps) io::writeLammpsDumpFrame(out, s, forceNetwork(s, testLaw()));
  }
  const std::vector<io::DumpFrame> frames = io::readLammpsDump(path);
  ASSERT_EQ(frames.size(), snaps.size());
  for (size_t k = 0; k < snaps.size(); ++k) {
    const Snapshot& a = snaps[k];
    const Snapshot b = io::frameToSnapshot(frames[k], a.cell.offsetRate);
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(b.step, a.step);
    EXPECT_TRUE(same(b.time, a.time));
    EXPECT_TRUE(same(b.cell.L, a.cell.L)) << b.cell.L[0] - a.cell.L[0];
    EXPECT_TRUE(same(b.cell.offset, a.cell.offset));
    ASSERT_EQ(b.positions.size(), a.positions.size());
    ASSERT_EQ(b.velocities.size(), a.velocities.size());
    size_t bad = 0;
    for (size_t i = 0; i < a.positions.size(); ++i)
      bad += !same(a.positions[i], b.positions[i]) || !same(a.velocities[i], b.velocities[i]);
    EXPECT_EQ(bad, 0u);
  }
}

// The tilted x bound: L1 + Δ in a double loses L1's last bits for about half of the cells
// whose L1 + Δ crosses a power of two; the long-double bound gives every L1 back.
TEST(ExportLammpsDump, TiltedBoxEdgeIsExactForAnyCell) {
  Rng rng(7);
  int lostInDouble = 0, bad = 0;
  const std::string path = scratch("box.lammpstrj");
  for (int t = 0; t < 400; ++t) {
    Snapshot s;
    s.cell.L = {2 + 40 * rng.uniform(), 2 + 40 * rng.uniform(), 2 + 40 * rng.uniform()};
    s.cell.offset = (rng.uniform() - 0.5) * s.cell.L[0];
    if (t % 4 == 0) s.cell.offset = std::abs(s.cell.offset);
    s.positions = {{0.5 * s.cell.L[0], 0.25 * s.cell.L[1], 0.75 * s.cell.L[2]}};
    lostInDouble += (s.cell.L[0] + s.cell.offset) - s.cell.offset != s.cell.L[0];
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      io::writeLammpsDumpFrame(out, s, forceNetwork(std::vector<Contact>{}, 1));
    }
    const io::DumpFrame f = io::readLammpsDump(path).at(0);
    const Snapshot b = io::frameToSnapshot(f, 0);
    bad += !same(b.cell.L, s.cell.L) || !same(b.cell.offset, s.cell.offset) || f.lo[0] != 0 ||
           !same(b.positions[0], s.positions[0]);
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(lostInDouble, 0) << "the sample never exercised the lossy case";
}

// Extended XYZ: the Lattice is (L1,0,0), (Δ,L2,0), (0,0,L3); the columns give back positions,
// velocities, the non-affine velocities, contacts and rattler flags.
TEST(ExportExtxyz, FramesGiveBackPositionsAndCell) {
  std::vector<Snapshot> snaps = {fixture::jitteredShearedFcc(3, 5, 0.7, 0.3, 0.002),
                                 fixture::shakenFcc(3, 0.995, 9, -0.2, 0.01)};
  snaps[1].cell.offsetRate = -0.02;
  std::ostringstream out;
  std::vector<ForceNetwork> nets;
  for (const Snapshot& s : snaps) {
    nets.push_back(forceNetwork(s, testLaw()));
    io::writeExtxyzFrame(out, s, nets.back());
  }
  std::istringstream in(out.str());
  for (size_t k = 0; k < snaps.size(); ++k) {
    const Snapshot& s = snaps[k];
    size_t n = 0;
    std::string line;
    in >> n;
    std::getline(in, line);
    ASSERT_EQ(n, s.positions.size());
    std::getline(in, line);
    const size_t a = line.find("Lattice=\"") + 9, b = line.find('"', a);
    ASSERT_NE(b, std::string::npos);
    std::istringstream lat(line.substr(a, b - a));
    double m[9];
    for (double& x : m) ASSERT_TRUE(lat >> x);
    const double expect[9] = {s.cell.L[0], 0, 0, s.cell.offset, s.cell.L[1], 0, 0, 0, s.cell.L[2]};
    for (int q = 0; q < 9; ++q) EXPECT_TRUE(same(m[q], expect[q])) << q;
    EXPECT_NE(line.find("pos:R:3:radius:R:1:velo:R:3:nonaffine_velo:R:3:contacts:I:1:rattler:I:1"), std::string::npos);
    size_t bad = 0, rattlers = 0;
    for (size_t i = 0; i < n; ++i) {
      std::string species;
      Vec3 r, v, w;
      double radius;
      int contacts, rattler;
      in >> species >> r[0] >> r[1] >> r[2] >> radius >> v[0] >> v[1] >> v[2] >> w[0] >> w[1] >> w[2] >> contacts >> rattler;
      ASSERT_TRUE(in);
      bad += species != "X" || radius != 0.5 || !same(r, s.positions[i]) || !same(v, s.velocities[i]) ||
             !same(w, nonAffineVelocity(s.cell, s.positions[i], s.velocities[i])) || contacts != nets[k].count[i] ||
             rattler != (contacts == 0);
      rattlers += rattler;
    }
    EXPECT_EQ(bad, 0u);
    // The count is the series' force-carrying count: mean = z, rattlers = p0.
    const Connectivity c = connectivity(nets[k].contacts, uint32_t(n));
    EXPECT_DOUBLE_EQ(double(rattlers) / double(n), c.pn[0]);
    double sum = 0;
    for (int x : nets[k].count) sum += x;
    EXPECT_DOUBLE_EQ(sum / double(n), c.z);
  }
}

// Each contact with F_N > 0 is drawn once: its pieces lie in the cell, join end to end and add up
// to its length; a contact across a face (periodic or Lees-Edwards) is split.
TEST(ExportForceSegments, CoverEachRepulsiveContactOnce) {
  Snapshot s = fixture::shakenFcc(3, 0.99, 3, 0.37, 0.0);
  const ForceNetwork net = forceNetwork(s, testLaw());
  const std::vector<io::ForceSegment> segs = io::forceSegments(s, net);
  std::map<size_t, std::vector<const io::ForceSegment*>> by;
  for (const auto& g : segs) by[g.contact].push_back(&g);
  size_t repulsive = 0, split = 0;
  for (size_t k = 0; k < net.contacts.size(); ++k) {
    if (!(net.contacts[k].force > 0)) {
      EXPECT_EQ(by.count(k), 0u);
      continue;
    }
    ++repulsive;
    ASSERT_EQ(by.count(k), 1u);
    double len = 0;
    for (const auto* g : by[k]) {
      len += norm(g->b - g->a);
      for (const Vec3& p : {g->a, g->b})
        for (int ax = 0; ax < 3; ++ax) {
          EXPECT_GE(p[ax], -1e-9);
          EXPECT_LE(p[ax], s.cell.L[ax] + 1e-9);
        }
    }
    EXPECT_NEAR(len, net.contacts[k].distance, 1e-12);
    split += by[k].size() > 1;
  }
  EXPECT_GT(repulsive, s.positions.size());  // a dense packing: z > 2
  EXPECT_GT(split, 0u);                      // some cross a face
}

// A snapshot without velocities is written without velocity columns (not zeros) and comes back
// without velocities.
TEST(ExportLammpsDump, NoVelocitiesNoColumns) {
  Snapshot s = fixture::shakenFcc(2, 0.995, 4, 0.2, 0.0);
  ASSERT_TRUE(s.velocities.empty());
  const ForceNetwork net = forceNetwork(s, testLaw());
  std::ostringstream xyz;
  io::writeExtxyzFrame(xyz, s, net);
  EXPECT_EQ(xyz.str().find("velo"), std::string::npos);
  const std::string path = scratch("novel.lammpstrj");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    io::writeLammpsDumpFrame(out, s, net);
  }
  const io::DumpFrame f = io::readLammpsDump(path).at(0);
  EXPECT_TRUE(f.velocities.empty());
  const Snapshot b = io::frameToSnapshot(f, 0);
  EXPECT_TRUE(b.velocities.empty());
  size_t bad = 0;
  for (size_t i = 0; i < s.positions.size(); ++i) bad += !same(b.positions[i], s.positions[i]);
  EXPECT_EQ(bad, 0u);
}
