// LAMMPS data files and dumps (io/lammps.h): the contact-law mapping, exact data-file round
// trips, dump parsing (triclinic bounds, tilt flips, columns by name), one-line errors on bad
// dumps, and the import measurement against the engine's own. No lmp needed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "beadpack/io/lammps.h"
#include "beadpack/measure.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"
#include "scratch_fixture.h"
#include "snapshot_fixture.h"

using namespace bp;

namespace {

std::string scratch(const std::string& name) { return fixture::scratchFile("test-lammps-io", name); }

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// A dense disordered configuration: an fcc lattice squeezed into overlap and shaken, in a cell
// with a Lees-Edwards offset, with random velocities.
Snapshot shakenPacking(uint64_t seed, double offsetFraction, bool velocities) {
  return bp::fixture::shakenFcc(4, 0.99, seed, offsetFraction, velocities ? 0.01 : 0.0);
}

std::string boxLine3(double lo, double hi, double t) {
  char b[200];
  std::snprintf(b, sizeof b, "%.16e %.16e %.16e\n", lo, hi, t);
  return b;
}

// A LAMMPS-style triclinic frame: bounds written as *_bound, atoms in the order given.
std::string dumpFrame(uint64_t step, double time, double lx, double ly, double lz, double xy,
                      const std::vector<std::array<double, 7>>& atoms, const std::string& cols = "id x y z vx vy vz") {
  // As LAMMPS writes it with dump_modify time yes: TIME before TIMESTEP.
  std::string s;
  if (time >= 0) { char b[64]; std::snprintf(b, sizeof b, "%.17g", time); s += "ITEM: TIME\n" + std::string(b) + "\n"; }
  s += "ITEM: TIMESTEP\n" + std::to_string(step) + "\n";
  s += "ITEM: NUMBER OF ATOMS\n" + std::to_string(atoms.size()) + "\n";
  s += "ITEM: BOX BOUNDS xy xz yz pp pp pp\n";
  s += boxLine3(0.0 + std::min(0.0, xy), lx + std::max(0.0, xy), xy);
  s += boxLine3(0.0, ly, 0.0);
  s += boxLine3(0.0, lz, 0.0);
  s += "ITEM: ATOMS " + cols + "\n";
  for (const auto& a : atoms) {
    char b[400];
    std::snprintf(b, sizeof b, "%d %.17g %.17g %.17g %.17g %.17g %.17g\n", int(a[0]), a[1], a[2], a[3], a[4], a[5], a[6]);
    s += b;
  }
  return s;
}

void expectOneLineError(const std::string& path, uint32_t expectN = 0) {
  try {
    io::readLammpsDump(path, expectN);
    ADD_FAILURE() << "no error for " << path;
  } catch (const io::LammpsError& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    EXPECT_NE(w.find(path), std::string::npos) << w;
  }
}

}  // namespace

TEST(LammpsMapping, TsujiRootGivesAlpha) {
  for (double alpha : {0.05, 0.5, 1.0, 1.2728, 1.5, 1.96, 2.4})
    EXPECT_NEAR(io::tsujiAlpha(io::tsujiCoefficient(alpha)), alpha, 1e-14) << alpha;
  MaterialDef m;  // κ = 8400, ζ = 0.98, secant
  io::GranularCoefficients g = io::granularCoefficients(m);
  EXPECT_DOUBLE_EQ(g.kn, 2.0 / 3.0 * std::pow(8400.0, 1.5));
  EXPECT_DOUBLE_EQ(g.alpha, 1.96);
  EXPECT_NEAR(g.e, -0.1162, 1e-3);  // outside [0, 1]: LAMMPS accepts it
  m.dampingForm = DampingForm::Tangent;
  EXPECT_DOUBLE_EQ(io::granularCoefficients(m).alpha, 0.98 * std::sqrt(6.0));
}

// pair_granular's hertz + tsuji formulas (d = 1, m = 1) reproduce ContactLaw::normalForce.
TEST(LammpsMapping, GranularHertzTsujiEqualsContactLaw) {
  for (DampingForm form : {DampingForm::Secant, DampingForm::Tangent})
    for (double kappa : {1000.0, 8400.0, 39000.0}) {
      MaterialDef m;
      m.stiffnessNumber = kappa;
      m.dampingForm = form;
      ContactLaw law(m);
      io::GranularCoefficients g = io::granularCoefficients(m);
      const double Reff = 0.25, meff = 0.5;
      for (double h : {1e-6, 1e-4, 3e-3})
        for (double hdot : {-0.1, 0.0, 0.02}) {
          const double a = std::sqrt(Reff * h);
          const double knfac = g.kn * a;
          const double lmp = knfac * h + io::tsujiAlpha(g.e) * std::sqrt(meff * knfac) * hdot;
          const double bp = law.normalForce(h, hdot);
          EXPECT_NEAR(lmp, bp, 1e-13 * (std::abs(bp) + law.elasticForce(h))) << kappa << " " << h << " " << hdot;
        }
    }
}

TEST(LammpsData, RoundTripIsExact) {
  Snapshot s = shakenPacking(3, 0.7, true);  // offset 0.7 L1 → canonical -0.3 L1
  const std::string path = scratch("round.data");
  io::writeLammpsData(path, s, "test");
  io::LammpsData d = io::readLammpsData(path);
  ASSERT_EQ(d.positions.size(), s.positions.size());
  ASSERT_EQ(d.velocities.size(), s.velocities.size());
  for (size_t i = 0; i < s.positions.size(); ++i) {
    EXPECT_EQ(d.positions[i], s.positions[i]) << i;  // bit-identical
    EXPECT_EQ(d.velocities[i], s.velocities[i]) << i;
    EXPECT_DOUBLE_EQ(d.diameters[i], 1.0);
    EXPECT_NEAR(d.densities[i] * M_PI / 6.0, 1.0, 1e-15);  // m = 1
  }
  for (int a = 0; a < 3; ++a) EXPECT_EQ(d.cell.L[a], s.cell.L[a]);
  EXPECT_DOUBLE_EQ(d.cell.offset, s.cell.withCanonicalOffset().offset);
  EXPECT_LE(std::abs(d.cell.offset), 0.5 * d.cell.L[0]);
  // Without velocities: no Velocities section.
  s.velocities.clear();
  io::writeLammpsData(path, s, "test");
  EXPECT_TRUE(io::readLammpsData(path).velocities.empty());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(LammpsDump, TriclinicFramesWithTiltFlip) {
  const double lx = 10, ly = 8, lz = 6;
  // Tilt grows by 0.15 lx per frame; LAMMPS flips it by -lx once it passes lx/2.
  const std::vector<double> xy = {0.0, 1.5, 3.0, 4.5, 6.0 - lx, 7.5 - lx};
  std::string text;
  // Atoms in shuffled id order; atom 2 outside the rectangle (inside the tilted box).
  for (size_t k = 0; k < xy.size(); ++k)
    text += dumpFrame(1000 * k, 0.5 * double(k), lx, ly, lz, xy[k],
                      {{3, 1.0, 2.0, 3.0, 0.1, 0.2, 0.3},
                       {1, 9.5, 0.5, 5.5, -0.1, 0.0, 0.0},
                       {2, xy[k] + 0.25, 7.75, 1.0, 1.0, 2.0, 3.0}});
  const std::string path = scratch("tilt.lammpstrj");
  writeFile(path, text);
  auto frames = io::readLammpsDump(path, 3);
  ASSERT_EQ(frames.size(), xy.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].step, 1000 * k);
    EXPECT_DOUBLE_EQ(frames[k].time, 0.5 * double(k));
    EXPECT_NEAR(frames[k].lo[0], 0.0, 1e-15);
    EXPECT_NEAR(frames[k].hi[0], lx, 1e-14);
    EXPECT_DOUBLE_EQ(frames[k].xy, xy[k]);
    EXPECT_EQ(frames[k].positions[2], (Vec3{1.0, 2.0, 3.0}));  // id 3
    EXPECT_EQ(frames[k].velocities[1], (Vec3{1.0, 2.0, 3.0}));  // id 2
  }
  auto u = io::unwrapTilt(frames);
  for (size_t k = 0; k < u.size(); ++k) EXPECT_NEAR(u[k], 1.5 * double(k), 1e-12) << k;
  // Wrapping into the rectangular cell: id 2 sits at x = xy + 0.25 (inside the tilted box).
  Snapshot s = io::frameToSnapshot(frames[4], 0.3);
  for (const Vec3& r : s.positions)
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(r[a], 0.0);
      EXPECT_LT(r[a], s.cell.L[a]);
    }
  EXPECT_NEAR(s.positions[1][0], std::fmod(frames[4].xy + 0.25 + 2 * lx, lx), 1e-12);
  EXPECT_DOUBLE_EQ(s.positions[1][1], 7.75);  // already inside along y: no image, no velocity change
  EXPECT_EQ(s.velocities[1], (Vec3{1.0, 2.0, 3.0}));
}

TEST(LammpsDump, ImageAcrossYCarriesLeesEdwardsVelocity) {
  const double lx = 10, ly = 8, lz = 6, xy = 2.0, rate = 0.4;
  // id 1 below y = 0 (LAMMPS keeps atoms slightly outside between reneighbourings).
  writeFile(scratch("below.lammpstrj"), dumpFrame(0, 0, lx, ly, lz, xy, {{1, 1.0, -0.5, 1.0, 0.0, 0.0, 0.0}}));
  auto f = io::readLammpsDump(scratch("below.lammpstrj"));
  Snapshot s = io::frameToSnapshot(f[0], rate);
  EXPECT_NEAR(s.positions[0][1], ly - 0.5, 1e-12);
  EXPECT_NEAR(s.positions[0][0], 1.0 + xy, 1e-12);  // moved to the image at y + L2: x + Δ
  EXPECT_NEAR(s.velocities[0][0], rate, 1e-15);     // and its velocity + Δ̇
}

TEST(LammpsDump, ColumnsByNameScaledAndOrthogonal) {
  const std::string path = scratch("cols.lammpstrj");
  writeFile(path,
            "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n"
            "1 5\n0 2\n-1 1\nITEM: ATOMS type zs id ys xs c_extra\n"
            "1 0.5 2 0.5 0.25 7\n1 0 1 0 0 8\n");
  auto f = io::readLammpsDump(path);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_DOUBLE_EQ(f[0].time, -1);
  EXPECT_TRUE(f[0].velocities.empty());
  EXPECT_EQ(f[0].positions[1], (Vec3{2.0, 1.0, 0.0}));
  EXPECT_EQ(f[0].positions[0], (Vec3{1.0, 0.0, -1.0}));
  Snapshot s = io::frameToSnapshot(f[0], 0);
  EXPECT_EQ(s.positions[1], (Vec3{1.0, 1.0, 1.0}));
}

TEST(LammpsDump, BadFilesGiveOneLineErrors) {
  const std::vector<std::array<double, 7>> two = {{1, 1, 1, 1, 0, 0, 0}, {2, 2, 2, 2, 0, 0, 0}};
  const std::string good = dumpFrame(0, 0, 4, 4, 4, 0.5, two);
  expectOneLineError(scratch("does-not-exist.lammpstrj"));
  writeFile(scratch("empty.lammpstrj"), "");
  expectOneLineError(scratch("empty.lammpstrj"));
  writeFile(scratch("foreign.lammpstrj"), "\x89HDF\r\n\x1a\n garbage\n");
  expectOneLineError(scratch("foreign.lammpstrj"));
  writeFile(scratch("truncated.lammpstrj"), good.substr(0, good.size() - 10));
  expectOneLineError(scratch("truncated.lammpstrj"));
  writeFile(scratch("truncated2.lammpstrj"), good + good.substr(0, good.find("ITEM: BOX")));
  expectOneLineError(scratch("truncated2.lammpstrj"));
  std::string nonNum = good;
  nonNum.replace(nonNum.rfind("2 2 2 2"), 7, "2 2 x 2");
  writeFile(scratch("nonnum.lammpstrj"), nonNum);
  expectOneLineError(scratch("nonnum.lammpstrj"));
  writeFile(scratch("nocols.lammpstrj"), dumpFrame(0, 0, 4, 4, 4, 0, {{1, 1, 1, 1, 0, 0, 0}}, "id x y vz vx vy q"));
  expectOneLineError(scratch("nocols.lammpstrj"));
  writeFile(scratch("dupid.lammpstrj"), dumpFrame(0, 0, 4, 4, 4, 0, {{1, 1, 1, 1, 0, 0, 0}, {1, 2, 2, 2, 0, 0, 0}}));
  expectOneLineError(scratch("dupid.lammpstrj"));
  writeFile(scratch("good.lammpstrj"), good);
  expectOneLineError(scratch("good.lammpstrj"), 3);  // N mismatch
  writeFile(scratch("xz.lammpstrj"),
            "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS xy xz yz pp pp pp\n"
            "0 5 0\n0 4 0.5\n0 4 0\nITEM: ATOMS id x y z\n1 1 1 1\n");
  expectOneLineError(scratch("xz.lammpstrj"));
  // "ITEM: ATOMS" with nothing after it (found by fuzz_dump: it used to throw out_of_range).
  writeFile(scratch("bareatoms.lammpstrj"), "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n"
                                            "0 4\n0 4\n0 4\nITEM: ATOMS\n1 1 1 1\n");
  expectOneLineError(scratch("bareatoms.lammpstrj"));
  writeFile(scratch("changingN.lammpstrj"), good + dumpFrame(1, 1, 4, 4, 4, 0, {{1, 1, 1, 1, 0, 0, 0}}));
  expectOneLineError(scratch("changingN.lammpstrj"));
  EXPECT_NO_THROW(io::readLammpsDump(scratch("good.lammpstrj"), 2));
  // A huge atom count in a small file is refused before anything is allocated for it.
  writeFile(scratch("hugeN.lammpstrj"), "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n4294967295\n"
                                        "ITEM: BOX BOUNDS pp pp pp\n0 4\n0 4\n0 4\nITEM: ATOMS id x y z\n1 1 1 1\n");
  expectOneLineError(scratch("hugeN.lammpstrj"));
  writeFile(scratch("hugeN.data"), "title\n\n4294967295 atoms\n1 atom types\n0 4 xlo xhi\n0 4 ylo yhi\n"
                                   "0 4 zlo zhi\n\nAtoms # sphere\n\n1 1 1 1 1 1 1\n");
  try {
    io::readLammpsData(scratch("hugeN.data"));
    ADD_FAILURE() << "no error for a data file claiming 2^32 - 1 atoms";
  } catch (const io::LammpsError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds what the file can hold"), std::string::npos) << e.what();
  }
}

// The import measurement (measureSnapshot) agrees with the engine's evaluate() on the same
// state: contact stress with damping, kinetic stress, z, fabric.
TEST(LammpsImport, MeasureSnapshotMatchesEngine) {
  Snapshot s = shakenPacking(7, 0.3, true);
  SystemDef def;
  System sys(def, s.cell, s.positions, s.velocities);
  Sample e = measure(sys);
  Snapshot t = takeSnapshot(sys);
  Sample m = measureSnapshot(t, sys.contactLaw());
  const double scale = std::abs(e.stress.trace()) / 3;
  ASSERT_GT(scale, 0);
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) EXPECT_NEAR(m.stress(i, j), e.stress(i, j), 1e-12 * scale) << i << j;
  EXPECT_EQ(m.contacts, e.contacts);
  EXPECT_DOUBLE_EQ(m.z, e.z);
  EXPECT_NEAR(m.fabric.xy, e.fabric.xy, 1e-14);
  EXPECT_NEAR(m.kineticEnergy, e.kineticEnergy, 1e-12 * e.kineticEnergy);
  EXPECT_NEAR(m.phi, e.phi, 1e-15);
  // Per-bead net forces from the snapshot contacts equal the engine's.
  auto fs = snapshotForces(t, sys.contactLaw());
  auto fe = sys.forces();
  double fscale = 0;
  for (const Contact& c : sys.contacts()) fscale = std::max(fscale, std::abs(c.force));
  for (size_t i = 0; i < fe.size(); ++i)
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(fs[i][a], fe[i][a], 1e-12 * fscale) << i;
}
