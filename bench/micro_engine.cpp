// Microbenchmarks of the engine kernels (docs/benchmarks.md): the contact kernel (evaluate: kinematics
// + forces + stress), the neighbour-list build, and a full Gear step under shear.
//
//   cmake --preset bench && cmake --build build-bench --target beadpack-micro
//   build-bench/bin/beadpack-micro [--benchmark_filter=Step] [--benchmark_repetitions=5]
//
// Configurations are built in microseconds and are identical on every machine:
// - kernels (Evaluate, NeighborBuild): an fcc lattice at nearest-neighbour distance 1 with a
//   Gaussian jitter σ = 0.04 a per axis: about half of the 12 neighbours overlap (≈ 6 contacts
//   per bead, like a packing) and no second shell lies inside the 1.2 a list cut-off;
// - Step: an fcc lattice compressed to a deflection of 3×10⁻⁴ a (contact forces ≈ P a², as in
//   a packing at κ = 8400), jittered by 10⁻⁵ a, sheared at γ̇ = 0.01 with σ22 held. Every bead
//   has 12 contacts, twice a packing's, so a step costs more than on `beadpack bench`'s
//   standard random packing — the end-to-end number quoted in docs/benchmarks.md.
// items_per_second = particle-steps (or beads) per second.
#include <benchmark/benchmark.h>

#include <omp.h>

#include <cmath>

#include "beadpack/neighbor_list.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"

namespace {

bp::Configuration jitteredFcc(int m, uint64_t seed, double spacing = 1.0, double jitter = 0.04) {
  bp::Configuration c = bp::fccLattice(m, spacing);
  bp::Rng rng(seed);
  for (auto& p : c.positions) {
    for (int a = 0; a < 3; ++a) {
      p[a] += jitter * rng.normal();
      p[a] -= c.cell.L[a] * std::floor(p[a] / c.cell.L[a]);
    }
  }
  return c;
}

bp::SystemDef benchDef(int threads) {
  bp::SystemDef def;
  def.material.stiffnessNumber = 8400;
  def.material.viscousDamping = 0.98;
  def.threads = threads;
  return def;
}

bp::ControlDef shearAtConstantPressure(double rate) {
  bp::ControlDef ctrl;
  ctrl.stressControlled = {false, true, false};
  ctrl.shear = bp::ShearControl::Rate;
  ctrl.shearRate = rate;
  return ctrl;
}

// Contact kernel: kinematics + forces + stress at the current state. Args: m (4 m³ beads), threads.
void BM_Evaluate(benchmark::State& state) {
  const int m = int(state.range(0));
  bp::Configuration c = jitteredFcc(m, 1);
  bp::System sys(benchDef(int(state.range(1))), c.cell, c.positions);
  for (auto _ : state) {
    sys.evaluate();
    benchmark::DoNotOptimize(sys.observables().stress.xy);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * sys.size());
  state.counters["contacts_per_bead"] = 2.0 * double(sys.observables().contacts) / sys.size();
}
BENCHMARK(BM_Evaluate)->ArgsProduct({{6, 10}, {1, 2}})->UseRealTime();

// Neighbour list from bins, cut-off 1.2 a, under a Lees-Edwards offset. Arg: m.
void BM_NeighborBuild(benchmark::State& state) {
  const int m = int(state.range(0));
  bp::Configuration c = jitteredFcc(m, 2);
  c.cell.offset = 0.3 * c.cell.L[0];
  std::vector<double> x(c.positions.size()), y(x.size()), z(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    x[i] = c.positions[i][0];
    y[i] = c.positions[i][1];
    z[i] = c.positions[i][2];
  }
  bp::NeighborList list;
  for (auto _ : state) {
    list.build(x.data(), y.data(), z.data(), uint32_t(x.size()), c.cell, 1.2);
    benchmark::DoNotOptimize(list.pairCount());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(x.size()));
  state.counters["pairs_per_bead"] = double(list.pairCount()) / double(x.size());
}
BENCHMARK(BM_NeighborBuild)->Arg(6)->Arg(10);

// A full step: Gear predictor, forces at the predicted state, corrector for beads and cell
// (σ22 = P held, shear at γ̇ = 0.01), list rebuilds when the skin requires. Args: m, threads.
void BM_Step(benchmark::State& state) {
  const int m = int(state.range(0));
  bp::Configuration c = jitteredFcc(m, 3, 1.0 - 3e-4, 1e-5);
  bp::System sys(benchDef(int(state.range(1))), c.cell, c.positions);
  sys.setControl(shearAtConstantPressure(0.01));
  sys.step(200);  // let the first transients and list rebuilds pass
  for (auto _ : state) sys.step(10);
  state.SetItemsProcessed(int64_t(state.iterations()) * 10 * sys.size());
}
BENCHMARK(BM_Step)->ArgsProduct({{6, 10}, {1, 2}})->UseRealTime()->Unit(benchmark::kMicrosecond);

// OpenMP costs on this machine: an empty two-thread parallel region (fork + join), and one
// barrier inside a running region — what System::step pays once and twice per step.
void BM_OmpRegion(benchmark::State& state) {
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_OmpRegion)->UseRealTime();

void BM_OmpBarrier(benchmark::State& state) {
  const int64_t n = 20000;
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    for (int64_t k = 0; k < n; ++k) {
#pragma omp barrier
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * n);  // items = barriers
}
BENCHMARK(BM_OmpBarrier)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
