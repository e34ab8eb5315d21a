// The damaged run files of the bad-input corpus (tests/badinput/cases.txt), made from a good
// packing: each one breaks one number the readers must refuse (NaN, inf, 1e308, a negative
// parameter, a zero time step or cell edge). Usage: badinput_fixtures GOOD.h5 OUTDIR
// Not a test: a fixture generator run by tests/badinput/make_fixtures.sh before the corpus; the assertions
// are the corpus cases (exit code, one-line message) that read these files.
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include "beadpack/io/run_file.h"

using bp::io::RunData;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: badinput_fixtures GOOD.h5 OUTDIR\n");
    return 2;
  }
  const RunData good = bp::io::readRunFile(argv[1]);
  const std::string dir = argv[2];
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto make = [&](const std::string& name, const std::function<void(RunData&)>& damage) {
    RunData r = good;
    damage(r);
    bp::io::writeRunFile(dir + "/" + name, r);
  };
  auto positions = [](RunData& r, double v) {
    if (r.checkpoint) r.checkpoint->gear[0][0] = v;
    for (auto& s : r.snapshots) s.positions[0][0] = v;
  };
  make("nan_positions.h5", [&](RunData& r) { positions(r, nan); });
  make("huge_positions.h5", [&](RunData& r) {
    for (auto& s : r.snapshots) s.positions[0][2] = 1e308;
    if (r.checkpoint) r.checkpoint->gear[2][0] = 1e308;
  });
  make("inf_positions.h5", [&](RunData& r) { positions(r, inf); });
  make("nan_velocities.h5", [&](RunData& r) {
    if (r.checkpoint) r.checkpoint->gear[4][0] = nan;
    for (auto& s : r.snapshots)
      if (!s.velocities.empty()) s.velocities[0][1] = nan;
  });
  make("neg_kappa.h5", [](RunData& r) { r.params.material.kappa = -1; });
  make("nan_zeta.h5", [&](RunData& r) { r.params.material.zeta = nan; });
  make("zero_pressure.h5", [](RunData& r) { r.params.control.pressure = 0; });
  make("zero_dt.h5", [](RunData& r) {
    if (r.checkpoint) r.checkpoint->dt = 0;
  });
  make("zero_edge.h5", [](RunData& r) {
    if (r.checkpoint) r.checkpoint->edges[1].x[0] = 0;
    for (auto& s : r.snapshots) s.cell.L[1] = 0;
  });
  make("nan_offset.h5", [&](RunData& r) {
    if (r.checkpoint) r.checkpoint->offset.x[0] = nan;
    for (auto& s : r.snapshots) s.cell.offset = nan;
  });
  return 0;
}
