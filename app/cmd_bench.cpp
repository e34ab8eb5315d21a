// beadpack bench: engine throughput (particle-steps per second) on a standard dense
// packing sheared at I = 0.01, with the time split between forces, integration and
// neighbour-list rebuilds.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <sys/resource.h>

#include "beadpack/simd.h"

#include "beadpack/procedures.h"
#include "run_common.h"

namespace bp::app {

namespace {
RunDescription benchDescription() {
  RunDescription d;
  d.cell.n = 4000;
  d.control.inertia = 0.01;
  return d;
}

struct BenchOptions {
  /// --n, --kappa, --inertia, --threads and --skin (the packing's unless given, `skin`). The
  /// benchmark's command-level defaults: its standard packing of N = 4000 sheared at I = 0.01
  /// (docs/benchmarks.md); κ is the run description's.
  RunDescription run = benchDescription();
  CLI::Option* skin = nullptr;
  uint64_t steps = 3000;
  int repeat = 1;
  double dt = 0;
  std::string experiment = "shear";  // shear: procedure D (σ22 held, γ̇ = I); nve: fixed cell, no shear
  std::string packing;
  std::string simd = "auto";
  bool json = false;
};

/// The flags of `beadpack bench`, bound to the fields above.
void declareFlags(CLI::App* sub, BenchOptions& o) {
  sub->description("Engine throughput on a standard dense packing (particle-steps/s)");
  cli::addCell(sub, o.run.cell, cli::kN).n->description("beads in the standard packing");
  sub->add_option("--steps", o.steps, "time steps to time")->check(CLI::Range(uint64_t(1), uint64_t(1) << 40))->capture_default_str();
  sub->add_option("--repeat", o.repeat, "time this many times, report the fastest")->check(CLI::Range(1, 1000))->capture_default_str();
  cli::addThreads(sub, o.run.threads);
  cli::addMaterial(sub, o.run.material, cli::kKappa).kappa->description("stiffness number of the standard packing");
  sub->add_option("--dt", o.dt, "time step (default: δ rule of Eq. 4)")->check(cli::physical(cli::Quantity::TimeStep));
  o.skin = cli::addCell(sub, o.run.cell, cli::kSkin, /*inherited=*/true).skin;
  sub->add_option("--experiment", o.experiment, "shear (procedure D, sigma22 held) or nve (fixed cell, no shear)")
      ->check(CLI::IsMember({"shear", "nve"}))->capture_default_str();
  cli::addControl(sub, o.run.control, cli::kInertia).inertia->description("shear rate during the timing")->capture_default_str();
  sub->add_option("--simd", o.simd, "contact-kernel instruction set: auto, scalar (the reference), avx512, avx2, sse4")
      ->check(CLI::IsMember(simd::knownNames()))->capture_default_str();
  sub->add_option("--packing", o.packing, "use this packing (run file) instead of the cached standard one");
  cli::addJson(sub, o.json);
}

// CPU seconds used by the process so far (all threads): on a loaded machine a steadier
// measure than the wall clock of how much work a run took.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_stime.tv_usec);
}

std::string cachePath(uint32_t n, double kappa) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  std::filesystem::path dir = xdg && *xdg ? std::filesystem::path(xdg) : std::filesystem::path(home ? home : "/tmp") / ".cache";
  dir /= "beadpack";
  std::filesystem::create_directories(dir);
  char name[96];
  std::snprintf(name, sizeof name, "bench-pack-n%u-kappa%g.h5", n, kappa);
  return (dir / name).string();
}

// A dense random packing: procedure O with a bounded budget (equilibrium not required
// for a throughput measurement; the state is dense, z ≈ 6).
io::RunData makeBenchPacking(uint32_t n, double kappa, const std::string& path, bool quiet) {
  io::RunData run;
  run.params.control.procedure = "O";
  run.params.cell.n = n;
  run.params.material.kappa = kappa;
  run.params.version = kVersion;
  SystemDef def = systemDef(run.params);
  def.threads = 2;
  AssembleDef a;
  a.n = n;
  a.seed = 2024;
  a.maxSteps = 150000;
  a.criteria.force = 1e-3;
  a.criteria.stress = 1e-3;
  a.criteria.kinetic = 1e-6;
  if (!quiet) std::fprintf(stderr, "bench: building the standard packing (N = %u), cached as %s\n", n, path.c_str());
  System sys = makeGasSystem(def, a);
  AssembleResult r = runProcedureO(sys, a);
  run.checkpoint = sys.state();
  run.series = {measure(sys)};
  run.resultsJson = nlohmann::json{{"equilibrated", r.equilibrated}, {"bench_packing", true}}.dump();
  io::writeRunFile(path, run);
  return run;
}

int runBench(const BenchOptions& o) {
  std::string simdPath;
  try {
    simdPath = simd::resolve(o.simd);  // before any work: an unsupported path is bad input
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
  io::RunData pack;
  std::string source = o.packing;
  if (!o.packing.empty()) {
    pack = readRunOrFail(o.packing);
    if (!pack.checkpoint) throw cli::InputError("'" + o.packing + "' holds no state (checkpoint)");
  } else {
    source = cachePath(o.run.cell.n, o.run.material.kappa);
    if (std::filesystem::exists(source)) {
      try {
        pack = io::readUsableRunFile(source);
      } catch (const io::FileError&) {
        pack = makeBenchPacking(o.run.cell.n, o.run.material.kappa, source, o.json);
      }
    } else {
      pack = makeBenchPacking(o.run.cell.n, o.run.material.kappa, source, o.json);
    }
  }
  SystemDef def = systemDef(pack.params);
  def.threads = o.run.threads;
  def.fixedTimeStep = o.dt;
  def.simd = simdPath;
  if (o.skin->count()) def.skin = o.run.cell.skin;
  System sys(def, *pack.checkpoint);
  // nve: the cell fixed and no shear (what LAMMPS's plain fix nve/sphere integrates); the
  // beads still follow the Gear scheme of the paper.
  sys.setControl(o.experiment == "nve" ? ControlDef{} : shearRateControl(o.run.control.inertia, 1.0));
  sys.step(200);  // warm-up: first list build and sort, caches
  // Best of --repeat timings (this is shared hardware: the fastest is the least disturbed);
  // every repeat continues the same run from where the previous one stopped.
  double wall = 0, cpu = 0;
  uint64_t rebuilds = 0;
  System::PhaseTimes ph;
  for (int rep = 0; rep < o.repeat; ++rep) {
    sys.resetPhaseTimes();
    const uint64_t r0 = sys.rebuilds();
    const double c0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    sys.step(o.steps);
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (rep == 0 || w < wall) {
      wall = w;
      cpu = cpuSeconds() - c0;
      ph = sys.phaseTimes();
      rebuilds = sys.rebuilds() - r0;
    }
  }
  const double sps = o.steps / wall;
  const double z = 2.0 * double(sys.observables().contacts) / sys.size();
  nlohmann::json j{{"particle_steps_per_s", sps * sys.size()},
                   {"steps_per_s", sps},
                   {"n", sys.size()},
                   {"threads", o.run.threads},
                   {"dt", sys.timeStep()},
                   {"steps", o.steps},
                   {"wall_seconds", wall},
                   {"repeat", o.repeat},
                   {"rebuilds", rebuilds},
                   {"z", z},
                   {"skin", def.skin},
                   {"pairs_per_bead", double(sys.listPairs()) / sys.size()},
                   {"bytes_per_bead", double(sys.memoryBytes()) / sys.size()},
                   {"phi", sys.packingFraction()},
                   {"packing", source},
                   {"experiment", o.experiment},
                   {"simd", sys.simdPath()},
                   {"simd_available", simd::available()},
                   {"cpu_seconds", cpu},
                   {"contacts", sys.observables().contacts},
                   // forces phase per contact (the contact count at the end of the timing)
                   {"force_ns_per_contact", 1e9 * ph.forces / (double(o.steps) * double(std::max<uint64_t>(1, sys.observables().contacts)))},
                   {"phase_seconds", {{"forces", ph.forces}, {"integrate", ph.integrate}, {"neighbor", ph.neighbor}}}};
  if (o.json) {
    cli::printJson(j);
    return 0;
  }
  std::printf("beadpack bench: %s kernel, N = %u, %d thread(s), dt = %.3g, %llu steps (z = %.2f, Phi = %.4f)\n", sys.simdPath().c_str(), sys.size(),
              o.run.threads, sys.timeStep(), (unsigned long long)o.steps, z, sys.packingFraction());
  std::printf("  %.3g particle-steps/s  (%.0f steps/s)\n", sps * sys.size(), sps);
  std::printf("  forces %.3f s, integration %.3f s, neighbour list %.3f s (%llu rebuilds)\n", ph.forces, ph.integrate,
              ph.neighbor, (unsigned long long)rebuilds);
  std::printf("  %.1f list pairs per bead (half list), %.0f bytes of engine memory per bead\n",
              double(sys.listPairs()) / sys.size(), double(sys.memoryBytes()) / sys.size());
  return 0;
}
}  // namespace

void addBench(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<BenchOptions>(app, body, "bench", declareFlags, runBench);
}

}  // namespace bp::app
