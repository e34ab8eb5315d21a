// Instruction-set paths of the bead kernels, chosen at run time (docs/benchmarks.md,
// "Vectorized contact kernel"). "scalar" is the reference C++ code in system.cpp (forceRows,
// kinematicsRange, reduceRange); the other paths are the Highway kernels — the contact kernel
// (engine/src/contact_kernel.cpp) and the Gear predictor and corrector passes
// (engine/src/gear_kernel.cpp) — compiled for several x86 instruction sets in one portable
// binary, dispatched on what the CPU reports. Every path gives bit-identical forces, stress and
// trajectories (same IEEE operations in the same order).
#pragma once

#include <string>
#include <vector>

namespace bp::simd {

/// Paths this build and this CPU can run, widest first, always ending with "scalar":
/// a subset of {"avx512", "avx2", "sse4", "scalar"}.
std::vector<std::string> available();
/// What "auto" selects: "avx2" if available, else "avx512", else "scalar" — the fastest
/// measured (docs/benchmarks.md); "sse4" is never chosen automatically (no faster than scalar).
std::string best();
/// "auto" → best(); a name in available() → itself; throws std::invalid_argument naming
/// the problem for an unknown name or a path this CPU or build cannot run.
std::string resolve(const std::string& name);
/// Every name resolve() may accept on some machine ("auto", "scalar", "avx512", "avx2", "sse4").
const std::vector<std::string>& knownNames();

}  // namespace bp::simd
