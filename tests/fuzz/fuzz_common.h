// Shared helpers of the libFuzzer targets (tests/fuzz/README.md): a per-process scratch file
// for readers that take a path, and a loud failure for a broken invariant (an oracle, not
// only "no crash").
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <deque>

namespace bp::fuzz {

/// Removes its file when the process exits normally (libFuzzer ends a timed run with exit()).
struct ScratchRemover {
  std::string path;
  ~ScratchRemover() { std::remove(path.c_str()); }
};

/// A scratch file of this process ($TMPDIR or /tmp), rewritten with each input and removed at
/// exit (a crashing input leaves it, beside the crash file libFuzzer writes).
inline std::string scratchFile(const char* ext) {
  static std::deque<ScratchRemover> made;  // a deque never moves its elements
  const char* dir = std::getenv("TMPDIR");
  std::string& path = made.emplace_back().path;
  path = std::string(dir && *dir ? dir : "/tmp") + "/beadpack-fuzz-" + std::to_string(getpid()) + ext;
  return path;
}

inline void writeScratch(const std::string& path, const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

/// An invariant of an accepted input does not hold: report and abort (libFuzzer saves the input).
[[noreturn]] inline void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what.c_str());
  std::abort();
}

}  // namespace bp::fuzz
