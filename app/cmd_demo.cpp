// beadpack demo: the whole story in under two minutes — assemble a small random close
// packing (procedure O), shear it at constant inertial number (procedure D) while
// rendering the dashboard movie, and print μ*, Φ and z with blocking error bars.
// beadpack demo --bands: the same in the regime where transient shear bands show (low I,
// soft beads, a cell tall along x2; docs/bands.md, docs/validation.md), with the
// localization index: out/shear-bands.mp4 and out/shear-bands.png.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "beadpack/analysis/localization.h"
#include "beadpack/procedures.h"
#include "beadpack/render/image_io.h"
#include "beadpack/scene.h"
#include "beadpack/statistics.h"
#include "live_render.h"
#include "run_common.h"
#include "shear_start.h"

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
  bool bands = false;
};

// The --bands regime (docs/validation.md, "Shear bands"): what is used unless given.
constexpr uint32_t kBandsN = 1000;
constexpr double kBandsKappa = 1000, kBandsInertia = 1e-3, kBandsStrain = 0.6;
constexpr int kBandsFrames = 120;
const Vec3 kBandsAspect{1, 3, 1};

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
  std::fprintf(stderr, "[1/3] procedure O: compressing a gas of %u beads to a random close packing%s...\n", o.n,
               o.bands ? " (cell 1:3:1, tall along x2)" : "");
  Configuration gas = randomGas(a.n, a.phi0, a.seed, o.bands ? kBandsAspect : Vec3{1, 1, 1});
  System sys(def, gas.cell, gas.positions);
  AssembleResult ar = runProcedureO(sys, a, {[](const System&) { return !stopRequested(); }, {}, {}, 1000});
  Sample iso = measure(sys);
  std::fprintf(stderr, "      %s after %llu steps: Phi = %.4f, z* = %.3f (%.1f s)\n",
               ar.equilibrated ? "equilibrated" : "NOT equilibrated", (unsigned long long)ar.steps, iso.phi,
               iso.zBackbone, elapsed());

  render::RunInfo info{o.n, o.inertia, o.kappa, def.material.viscousDamping, "D"};
  render::ViewDef vd;
  const std::string movie = (fs::path(o.out) / (o.bands ? "shear-bands.mp4" : "demo.mp4")).string();
  LiveRecorder rec(render::View::Dashboard, vd, width, height, movie, info, o.strain);
  ShearDef d;
  d.inertia = o.inertia;
  d.targetStrain = o.strain;
  d.snapshotEveryStrain = o.strain / o.frames;
  if (o.bands || kAffineStartDefault) {  // start on the affine flow (shear --start affine), not impulsively
    sys.setControl(shearRateControl(d.inertia, d.sigma22));
    sys = affineStart(def, sys, d.inertia);
  }
  DriverCallbacks cb;
  cb.sample = [&](const Sample& s) {
    Sample t = s;
    t.localization = analysis::localizationIndex(sys);
    rec.addSample(t);
  };
  cb.snapshot = [&](const System& s) { rec.addFrame(s); };
  cli::Progress bar("[2/3] procedure D + movie", o.strain);
  cb.progress = [&](const System& s) {
    bar.update(s.shearStrain());
    if (o.bands) rec.accumulateField(s);  // band columns averaged over the trailing 0.02 of strain
    return !stopRequested();
  };
  if (o.bands) cb.progressEvery = 100;
  std::fprintf(stderr, "[2/3] procedure D: shearing at I = %g to strain %g, rendering %d frames...\n", o.inertia,
               o.strain, o.frames);
  ShearResult sr = runProcedureD(sys, d, cb);
  bar.finish();
  rec.finish();
  std::fprintf(stderr, "      %llu steps, %d frames (%.1f s)\n", (unsigned long long)sr.steps, rec.frames(), elapsed());

  std::fprintf(stderr, "[3/3] averages over the steady part\n");
  const auto& S = rec.series();
  std::vector<double> mu, phi, z, s12, loc;
  for (const Sample& s : S) {
    mu.push_back(s.mu);
    phi.push_back(s.phi);
    z.push_back(s.z);
    s12.push_back(-s.stress.xy);
  }
  bool found = false;
  size_t start = stats::steadyStart({s12, phi, z}, 2.5, found);
  for (size_t k = start; k < S.size(); ++k)
    if (std::isfinite(S[k].localization)) loc.push_back(S[k].localization);
  auto tail = [&](const std::vector<double>& x) { return std::vector<double>(x.begin() + start, x.end()); };
  auto bmu = stats::blocking(tail(mu)), bphi = stats::blocking(tail(phi)), bz = stats::blocking(tail(z));
  auto bloc = loc.empty() ? stats::BlockingResult{} : stats::blocking(loc);
  const std::string summary = (fs::path(o.out) / (o.bands ? "shear-bands.png" : "summary.png")).string();
  render::writePng(summary, rec.still(sys, o.bands ? render::View::Bands : render::View::Dashboard, width, height));
  const double wall = elapsed();
  if (o.json) {
    cli::printJson({{"mu", bmu.mean}, {"mu_err", bmu.error}, {"phi", bphi.mean}, {"phi_err", bphi.error},
                    {"z", bz.mean}, {"z_err", bz.error}, {"phi_iso", iso.phi}, {"steady_from_strain", S[start].strain},
                    {"localization", bloc.mean}, {"localization_err", bloc.error}, {"n", o.n}, {"kappa", o.kappa},
                    {"inertia", o.inertia}, {"strain", o.strain}, {"bands", o.bands},
                    {"L", {sys.cell().L[0], sys.cell().L[1], sys.cell().L[2]}},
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
    std::printf("    localization L = %.3f ± %.3f   (0: linear profile, 1: all the shear in one slice)\n", bloc.mean,
                bloc.error);
    std::printf("  open %s (movie: force chains, velocity profile, shear bands, time series)\n", movie.c_str());
    std::printf("   and %s (%s)\n", summary.c_str(), o.bands ? "the space-time map of the local shear rate" : "the final state");
  }
  return 0;
}
}  // namespace

void addDemo(CLI::App& app, cli::CommandBody& body) {
  auto o = std::make_shared<DemoOptions>();
  auto* sub = app.add_subcommand("demo", "Assemble, shear and film a small bead pack (what `make demo` runs)");
  auto* n = sub->add_option("--n", o->n, "beads (--bands: 1000)")->check(CLI::Range(50u, 5000u))->capture_default_str();
  auto* kappa = sub->add_option("--kappa", o->kappa, "stiffness number (--bands: 1000)")->check(cli::physical(cli::Quantity::Kappa))->capture_default_str();
  auto* inertia = sub->add_option("--inertia", o->inertia, "inertial number I (--bands: 0.001)")
                      ->check(cli::inRange(1e-4, 1.0))->capture_default_str();
  auto* strain = sub->add_option("--strain", o->strain, "shear strain (--bands: 0.6)")->check(cli::inRange(0.01, 100))->capture_default_str();
  auto* frames = sub->add_option("--frames", o->frames, "movie frames")->check(CLI::Range(1, 10000))->capture_default_str();
  sub->add_option("--size", o->size, "frame size WxH (even)")->capture_default_str();
  cli::addThreads(sub, o->threads);
  sub->add_option("-o,--out", o->out, "output folder")->capture_default_str();
  sub->add_flag("--bands", o->bands,
                "the shear-band regime: low I, soft beads, a 1:3:1 cell; writes shear-bands.mp4 and shear-bands.png");
  cli::addJson(sub, o->json);
  sub->callback([o, n, kappa, inertia, strain, frames, &body] {
    if (o->bands) {  // the regime's values, unless given
      if (!n->count()) o->n = kBandsN;
      if (!kappa->count()) o->kappa = kBandsKappa;
      if (!inertia->count()) o->inertia = kBandsInertia;
      if (!strain->count()) o->strain = kBandsStrain;
      if (!frames->count()) o->frames = kBandsFrames;
    }
    body = [o] { return runDemo(*o); };
  });
}

}  // namespace bp::app
