// The contact kernel on every instruction-set path this CPU runs (docs/benchmarks.md,
// "Vectorized contact kernel"): System::evaluate (kinematics + forces + stress + force
// reduction) on the jittered fcc of beadpack-micro's BM_Evaluate (N = 4 m³), in interleaved
// rounds, timed in thread CPU time (this machine is shared: CPU time is steadier than wall).
//
//   cmake --preset bench && cmake --build build-bench --target beadpack-simd-paths
//   build-bench/bin/beadpack-simd-paths [rounds=4] [m=10] [skin=0.2]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "beadpack/scene.h"
#include "beadpack/simd.h"
#include "beadpack/system.h"

namespace {
double cpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 4;
  const int m = argc > 2 ? std::atoi(argv[2]) : 10;
  const double skin = argc > 3 ? std::atof(argv[3]) : 0.2;
  if (rounds < 1 || m < 3 || !(skin > 0 && skin < 1)) {
    std::fprintf(stderr, "usage: beadpack-simd-paths [rounds >= 1] [m >= 3] [0 < skin < 1]\n");
    return 2;
  }
  bp::Configuration c = bp::fccLattice(m, 1.0);
  bp::Rng rng(1);
  for (auto& p : c.positions)
    for (int a = 0; a < 3; ++a) {
      p[a] += 0.04 * rng.normal();
      p[a] -= c.cell.L[a] * std::floor(p[a] / c.cell.L[a]);
    }
  std::printf("path     evaluate_us  ns_per_contact  contacts  list_pairs\n");
  for (int round = 0; round < rounds; ++round)
    for (const auto& path : bp::simd::available()) {
      bp::SystemDef def;
      def.simd = path;
      def.skin = skin;
      bp::System sys(def, c.cell, c.positions);
      for (int w = 0; w < 20; ++w) sys.evaluate();
      double best = 1e9;
      for (int k = 0; k < 5; ++k) {
        const double t0 = cpuSeconds();
        for (int it = 0; it < 50; ++it) sys.evaluate();
        best = std::min(best, (cpuSeconds() - t0) / 50);
      }
      const double contacts = double(sys.observables().contacts);
      std::printf("%-8s %11.1f %15.2f %9.0f %11llu\n", path.c_str(), best * 1e6, best * 1e9 / contacts, contacts,
                  (unsigned long long)sys.listPairs());
    }
  return 0;
}
