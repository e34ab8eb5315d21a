// libFuzzer target: the run-file reader (io/run_file.h, readUsableRunFile: HDF5 via the
// H5MD layout, then the finiteness checks). Invariant of an accepted file: nonFiniteIn finds
// nothing (every command may use its numbers).
#include <cstdint>
#include <stdexcept>

#include "beadpack/io/run_file.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bp;
  static const std::string path = fuzz::scratchFile(".h5");
  fuzz::writeScratch(path, data, size);
  io::RunData run;
  try {
    run = io::readUsableRunFile(path);
  } catch (const std::exception&) {
    return 0;  // FileError (one line) or another refusal
  }
  const std::string bad = io::nonFiniteIn(run);
  if (!bad.empty()) fuzz::broken("readUsableRunFile accepted a file with " + bad);
  return 0;
}
