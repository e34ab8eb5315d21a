// Cross-check against LAMMPS (docs/lammps.md, docs/benchmarks.md "Engine vs LAMMPS"): a configuration written to a run file is
// exported with `beadpack export-lammps --run none`, LAMMPS evaluates it (run 0), and its
// per-atom forces and stress tensor must agree with beadpack's engine to 1e-9 relative.
// Built and registered only when `lmp` is installed (tests/CMakeLists.txt, LAMMPS block),
// so it never skips itself into green.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "beadpack/io/lammps.h"
#include "beadpack/io/run_file.h"
#include "beadpack/measure.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"
#include "snapshot_fixture.h"

using namespace bp;

namespace {

constexpr double kTolerance = 1e-9;

std::string scratchDir(const std::string& name) {
  auto dir = std::filesystem::path(BEADPACK_BINARY_DIR) / "test-lammps-crosscheck" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// A dense disordered configuration in a sheared (tilted) cell: an fcc lattice squeezed into
// overlap (h up to ~3e-2) and shaken; velocities optional.
Snapshot shakenPacking(uint64_t seed, double offsetFraction, bool velocities) {
  return bp::fixture::shakenFcc(5, 0.985, seed, offsetFraction, velocities ? 0.05 : 0.0);
}

int sh(const std::string& cmd) {
  int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

struct LammpsResult {
  std::vector<Vec3> force;   // by id - 1
  double total[6], virial[6];
};

LammpsResult runLammps(const Snapshot& snap, const MaterialDef& mat, const std::string& name, bool atRest) {
  const std::string dir = scratchDir(name);
  io::RunData run;
  run.params.control.procedure = "imported";
  run.params.cell.n = uint32_t(snap.positions.size());
  run.params.material.kappa = mat.stiffnessNumber;
  run.params.material.zeta = mat.viscousDamping;
  run.params.material.damping = mat.dampingForm == DampingForm::Tangent ? "tangent" : "secant";
  run.snapshots.push_back(snap);
  io::writeRunFile(dir + "/pack.h5", run);
  const std::string exp = std::string("'") + BEADPACK_EXE + "' export-lammps '" + dir + "/pack.h5' -o '" + dir +
                          "/deck' --run none --dt 1e-4" + (atRest ? " --zero-velocities" : "") + " > '" + dir +
                          "/export.log' 2>&1";
  EXPECT_EQ(sh(exp), 0) << exp;
  const std::string lmp = "cd '" + dir + "/deck' && '" + LMP_EXE + "' -in in.lammps -log log.lammps -screen none";
  EXPECT_EQ(sh(lmp), 0) << lmp;
  LammpsResult r;
  auto frames = io::readLammpsDump(dir + "/deck/forces.dump", uint32_t(snap.positions.size()));
  EXPECT_EQ(frames.size(), 1u);
  r.force = frames.at(0).forces;
  EXPECT_EQ(r.force.size(), snap.positions.size());
  std::ifstream in(dir + "/deck/stress.txt");
  std::string w;
  in >> w;
  EXPECT_EQ(w, "total");
  for (double& v : r.total) in >> v;
  in >> w;
  EXPECT_EQ(w, "virial");
  for (double& v : r.virial) in >> v;
  EXPECT_TRUE(bool(in)) << "stress.txt unreadable";
  return r;
}

void compare(const Snapshot& snap, const MaterialDef& mat, const std::string& name, bool atRest) {
  Snapshot s = snap;
  if (atRest) s.velocities.clear();
  LammpsResult L = runLammps(s, mat, name, atRest);
  SystemDef def;
  def.material = mat;
  System sys(def, s.cell, s.positions, s.velocities);
  sys.evaluate();
  const auto F = sys.forces();
  const Observables& o = sys.observables();
  double fscale = 0;
  for (const Contact& c : sys.contacts()) fscale = std::max(fscale, std::abs(c.force));
  ASSERT_GT(fscale, 0);
  double worst = 0, worstRel = 0;
  for (size_t i = 0; i < F.size(); ++i) {
    double d = norm(F[i] - L.force[i]);
    worst = std::max(worst, d / fscale);
    if (norm(F[i]) > 1e-3 * fscale) worstRel = std::max(worstRel, d / norm(F[i]));
  }
  std::printf("[%s] N = %zu, max contact force %.6g: max |F_lmp - F_bp| / max contact force = %.3g; "
              "max per-bead relative (|F| > 1e-3 max) = %.3g\n",
              name.c_str(), F.size(), fscale, worst, worstRel);
  EXPECT_LT(worst, kTolerance);
  EXPECT_LT(worstRel, kTolerance);
  // Stress: LAMMPS's pxx pyy pzz pxy pxz pyz; its kinetic part (no mean removed) is zero at rest.
  const SymTensor& mine = atRest ? o.stress : o.contactStress;
  const double* theirs = atRest ? L.total : L.virial;
  const double mv[6] = {mine.xx, mine.yy, mine.zz, mine.xy, mine.xz, mine.yz};
  const double p = std::abs(mv[0] + mv[1] + mv[2]) / 3;
  ASSERT_GT(p, 0);
  double worstS = 0;
  for (int k = 0; k < 6; ++k) worstS = std::max(worstS, std::abs(mv[k] - theirs[k]) / p);
  std::printf("[%s] %s stress: pressure %.10g (beadpack) %.10g (LAMMPS); max |d sigma| / p = %.3g\n", name.c_str(),
              atRest ? "total" : "contact", p, (theirs[0] + theirs[1] + theirs[2]) / 3, worstS);
  EXPECT_LT(worstS, kTolerance);
  for (int k = 3; k < 6; ++k) {  // shear components, relative to themselves where they are not tiny
    if (std::abs(mv[k]) > 1e-3 * p) {
      EXPECT_LT(std::abs(mv[k] - theirs[k]) / std::abs(mv[k]), 1e-8) << k;
    }
  }
}

}  // namespace

TEST(LammpsCrossCheck, ForcesAndStressAtRestInTiltedCell) {
  MaterialDef m;  // κ = 8400, ζ = 0.98, secant
  compare(shakenPacking(11, 0.3, false), m, "rest", true);
}

TEST(LammpsCrossCheck, ForcesWithVelocitiesCheckTsujiDampingMapping) {
  MaterialDef m;
  compare(shakenPacking(12, -0.45, true), m, "moving-secant", false);
  m.dampingForm = DampingForm::Tangent;
  m.stiffnessNumber = 39000;
  m.viscousDamping = 0.25;
  compare(shakenPacking(13, 0.1, true), m, "moving-tangent", false);
}
