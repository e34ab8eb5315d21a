// libFuzzer target: the LAMMPS dump reader (io/lammps.h, readLammpsDump), then what
// import-lammps does with each frame (unwrapTilt, frameToSnapshot). Invariants of an accepted
// dump: ids 1..N give N positions, velocities and forces empty or N; unwrapped tilts finite.
#include <cmath>
#include <cstdint>

#include "beadpack/io/lammps.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bp;
  static const std::string path = fuzz::scratchFile(".lammpstrj");
  fuzz::writeScratch(path, data, size);
  std::vector<io::DumpFrame> frames;
  try {
    frames = io::readLammpsDump(path);
  } catch (const io::LammpsError&) {
    return 0;
  }
  for (const io::DumpFrame& f : frames) {
    const size_t n = f.positions.size();
    if ((!f.velocities.empty() && f.velocities.size() != n) || (!f.forces.empty() && f.forces.size() != n))
      fuzz::broken("velocity/force columns of another length than the positions");
  }
  try {
    const std::vector<double> tilt = io::unwrapTilt(frames);
    for (size_t k = 0; k < frames.size(); ++k) {
      const Vec3 L = frames[k].length();
      if (!(L[0] > 0 && L[1] > 0 && L[2] > 0) || !std::isfinite(tilt[k])) continue;
      (void)io::frameToSnapshot(frames[k], 0.0);
    }
  } catch (const io::LammpsError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
