// beadpack demo: the whole story in under two minutes — assemble a small random close
// packing (procedure O), shear it at constant inertial number (procedure D) while
// rendering the dashboard movie, and print μ*, Φ and z with blocking error bars.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "beadpack/procedures.h"
#include "beadpack/render/image_io.h"
#include "beadpack/statistics.h"
#include "live_render.h"
#include "run_common.h"

namespace bp::app {

namespace {
struct DemoOptions {
  uint32_t n = 400;
  double kappa = 8400;
  double inertia = 0.02;
  double strain = 2.0;
  int frames = 120;
  std::string out = "out";
  std::string size = "1280x720";
  int threads = 1;
  bool json = false;
};

int runDemo(const DemoOptions& o) {
  namespace fs = std::filesystem;
  // The output guard (io/output_guard.h): a folder (created if its parent exists) whose two
  // files are regular or new.
  io::checkOutputFolder(o.out, false);
  if (fs::is_directory(o.out))
    for (const char* f : {"demo.mp4", "summary.png"}) io::checkOutputFile((fs::path(o.out) / f).string());
  io::checkOutputFolder(o.out, true);
  int width = 0, height = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d", &width, &height) != 2 || width < 64 || height < 64 || width > 4096 ||
      height > 4096 || width % 2 || height % 2)
    throw cli::InputError("--size must be WxH with even sides in 64..4096, got '" + o.size + "'");
  installStopHandler();
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  SystemDef def;
  def.material.stiffnessNumber = o.kappa;
  def.threads = o.threads;
  AssembleDef a;
  a.n = o.n;
  a.seed = 1;
  std::fprintf(stderr, "[1/3] procedure O: compressing a gas of %u beads to a random close packing...\n", o.n);
  System sys = makeGasSystem(def, a);
  AssembleResult ar = runProcedureO(sys, a, {[](const System&) { return !stopRequested(); }, {}, {}, 1000});
  Sample iso = measure(sys);
  std::fprintf(stderr, "      %s after %llu steps: Phi = %.4f, z* = %.3f (%.1f s)\n",
               ar.equilibrated ? "equilibrated" : "NOT equilibrated", (unsigned long long)ar.steps, iso.phi,
               iso.zBackbone, elapsed());

  render::RunInfo info{o.n, o.inertia, o.kappa, def.material.viscousDamping, "D"};
  render::ViewDef vd;
  const std::string movie = (fs::path(o.out) / "demo.mp4").string();
  LiveRecorder rec(render::View::Dashboard, vd, width, height, movie, info, o.strain);
  ShearDef d;
  d.inertia = o.inertia;
  d.targetStrain = o.strain;
  d.snapshotEveryStrain = o.strain / o.frames;
  DriverCallbacks cb;
  cb.sample = [&](const Sample& s) { rec.addSample(s); };
  cb.snapshot = [&](const System& s) { rec.addFrame(s); };
  cli::Progress bar("[2/3] procedure D + movie", o.strain);
  cb.progress = [&](const System& s) {
    bar.update(s.shearStrain());
    return !stopRequested();
  };
  std::fprintf(stderr, "[2/3] procedure D: shearing at I = %g to strain %g, rendering %d frames...\n", o.inertia,
               o.strain, o.frames);
  ShearResult sr = runProcedureD(sys, d, cb);
  bar.finish();
  rec.finish();
  std::fprintf(stderr, "      %llu steps, %d frames (%.1f s)\n", (unsigned long long)sr.steps, rec.frames(), elapsed());

  std::fprintf(stderr, "[3/3] averages over the steady part\n");
  const auto& S = rec.series();
  std::vector<double> mu, phi, z, s12;
  for (const Sample& s : S) {
    mu.push_back(s.mu);
    phi.push_back(s.phi);
    z.push_back(s.z);
    s12.push_back(-s.stress.xy);
  }
  bool found = false;
  size_t start = stats::steadyStart({s12, phi, z}, 2.5, found);
  auto tail = [&](const std::vector<double>& x) { return std::vector<double>(x.begin() + start, x.end()); };
  auto bmu = stats::blocking(tail(mu)), bphi = stats::blocking(tail(phi)), bz = stats::blocking(tail(z));
  const std::string summary = (fs::path(o.out) / "summary.png").string();
  render::writePng(summary, rec.still(sys, render::View::Dashboard, width, height));
  const double wall = elapsed();
  if (o.json) {
    cli::printJson({{"mu", bmu.mean}, {"mu_err", bmu.error}, {"phi", bphi.mean}, {"phi_err", bphi.error},
                    {"z", bz.mean}, {"z_err", bz.error}, {"phi_iso", iso.phi}, {"steady_from_strain", S[start].strain},
                    {"movie", movie}, {"summary", summary}, {"frames", rec.frames()}, {"wall_seconds", wall}});
  } else {
    std::printf("beadpack demo: N = %u frictionless beads, kappa = %g, I = %g, strain %g (%.0f s)\n", o.n, o.kappa,
                o.inertia, o.strain, wall);
    std::printf("  isotropic packing     Phi_iso = %.4f\n", iso.phi);
    std::printf("  steady shear from strain %.2f:\n", S[start].strain);
    std::printf("    friction  mu* = |sigma12|/sigma22 = %.3f ± %.3f   (frictionless beads, yet friction)\n",
                bmu.mean, bmu.error);
    std::printf("    density   Phi = %.4f ± %.4f\n", bphi.mean, bphi.error);
    std::printf("    contacts  z   = %.3f ± %.3f\n", bz.mean, bz.error);
    std::printf("  open %s (movie: force chains, velocity profile, shear bands, time series)\n", movie.c_str());
    std::printf("   and %s (the final state)\n", summary.c_str());
  }
  return 0;
}
}  // namespace

void addDemo(CLI::App& app, cli::CommandBody& body) {
  auto o = std::make_shared<DemoOptions>();
  auto* sub = app.add_subcommand("demo", "Assemble, shear and film a small bead pack (what `make demo` runs)");
  sub->add_option("--n", o->n, "beads")->check(CLI::Range(50u, 5000u))->capture_default_str();
  sub->add_option("--kappa", o->kappa, "stiffness number")->check(cli::physical(cli::Quantity::Kappa))->capture_default_str();
  sub->add_option("--inertia", o->inertia, "inertial number I")->check(cli::inRange(1e-4, 1.0))->capture_default_str();
  sub->add_option("--strain", o->strain, "shear strain")->check(cli::inRange(0.01, 100))->capture_default_str();
  sub->add_option("--frames", o->frames, "movie frames")->check(CLI::Range(1, 10000))->capture_default_str();
  sub->add_option("--size", o->size, "frame size WxH (even)")->capture_default_str();
  sub->add_option("--threads", o->threads, "OpenMP threads")->check(CLI::Range(1, 256))->capture_default_str();
  sub->add_option("-o,--out", o->out, "output folder")->capture_default_str();
  sub->add_flag("--json", o->json, "print results as JSON on stdout");
  sub->callback([o, &body] { body = [o] { return runDemo(*o); }; });
}

}  // namespace bp::app
