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
#include "beadpack/analysis/run_analysis.h"
#include "beadpack/procedures.h"
#include "beadpack/render/image_io.h"
#include "beadpack/scene.h"
#include "beadpack/statistics.h"
#include "live_render.h"
#include "run_common.h"
#include "shear_start.h"

namespace bp::app {

namespace {
// The demo's command-level defaults (the classroom preset, assets/presets/classroom.toml):
// N = 400 sheared at I = 0.02 to strain 2; the rest is the run description's.
RunDescription demoDescription() {
  RunDescription d;
  d.cell.n = 400;
  d.control.procedure = "D";
  d.control.inertia = 0.02;
  d.control.targetStrain = 2.0;
  d.control.stepBudget = defaultStepBudget("O");  // procedure O's budget for the packing
  return d;
}

struct DemoOptions {
  RunDescription run = demoDescription();
  int frames = 120;
  std::string out = "out";
  std::string size = "1280x720";
  bool json = false;
  bool bands = false;
};

/// The flags of `beadpack demo`, bound to the fields above.
void declareFlags(CLI::App* sub, DemoOptions& o) {
  sub->description("Assemble, shear and film a small bead pack (what `make demo` runs)");
  // The shared flags with the demo's own, narrower ranges (a classroom run) and its --bands values.
  cli::addCell(sub, o.run.cell, cli::kN).n->check(CLI::Range(50u, 5000u))->description("beads (--bands: 1000)");
  cli::addMaterial(sub, o.run.material, cli::kKappa).kappa->description("stiffness number (--bands: 1000)");
  const cli::ControlOptions c = cli::addControl(sub, o.run.control, cli::kInertia | cli::kStrain);
  c.inertia->check(cli::inRange(1e-4, 1.0))->description("inertial number I (--bands: 0.001)")->capture_default_str();
  c.strain->check(cli::inRange(0.01, 100))->description("shear strain (--bands: 0.6)")->capture_default_str();
  sub->add_option("--frames", o.frames, "movie frames")->check(CLI::Range(1, 10000))->capture_default_str();
  sub->add_option("--size", o.size, "frame size WxH (even)")->capture_default_str();
  cli::addThreads(sub, o.run.threads);
  sub->add_option("-o,--out", o.out, "output folder")->capture_default_str();
  sub->add_flag("--bands", o.bands,
                "the shear-band regime: low I, soft beads, a 1:3:1 cell; writes shear-bands.mp4 and shear-bands.png");
  cli::addJson(sub, o.json);
}

// The --bands regime (docs/validation.md, "Shear bands"): what is used unless given.
constexpr uint32_t kBandsN = 1000;
constexpr double kBandsKappa = 1000, kBandsInertia = 1e-3, kBandsStrain = 0.6;
constexpr int kBandsFrames = 120;
const Vec3 kBandsAspect{1, 3, 1};

int runDemo(DemoOptions o, const CLI::App& sub) {
  if (o.bands) {  // the regime's values, unless given
    if (!sub.count("--n")) o.run.cell.n = kBandsN;
    if (!sub.count("--kappa")) o.run.material.kappa = kBandsKappa;
    if (!sub.count("--inertia")) o.run.control.inertia = kBandsInertia;
    if (!sub.count("--strain")) o.run.control.targetStrain = kBandsStrain;
    if (!sub.count("--frames")) o.frames = kBandsFrames;
  }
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

  const RunDescription& p = o.run;
  const SystemDef def = systemDef(p);
  const AssembleDef a = assembleDef(p);
  std::fprintf(stderr, "[1/3] procedure O: compressing a gas of %u beads to a random close packing%s...\n", o.run.cell.n,
               o.bands ? " (cell 1:3:1, tall along x2)" : "");
  Configuration gas = randomGas(a.n, a.phi0, a.seed, o.bands ? kBandsAspect : Vec3{1, 1, 1});
  System sys(def, gas.cell, gas.positions);
  AssembleResult ar = runProcedureO(sys, a, {[](const System&) { return !stopRequested(); }, {}, {}, 1000});
  Sample iso = measure(sys);
  std::fprintf(stderr, "      %s after %llu steps: Phi = %.4f, z* = %.3f (%.1f s)\n",
               ar.equilibrated ? "equilibrated" : "NOT equilibrated", (unsigned long long)ar.steps, iso.phi,
               iso.zBackbone, elapsed());

  render::RunInfo info{o.run.cell.n, o.run.control.inertia, o.run.material.kappa, def.material.viscousDamping, "D"};
  render::ViewDef vd;
  const std::string movie = (fs::path(o.out) / (o.bands ? "shear-bands.mp4" : "demo.mp4")).string();
  LiveRecorder rec(render::View::Dashboard, vd, width, height, movie, info, o.run.control.targetStrain);
  ShearDef d = shearDef(p);
  d.snapshotEveryStrain = p.control.targetStrain / o.frames;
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
  cli::Progress bar("[2/3] procedure D + movie", o.run.control.targetStrain);
  cb.progress = [&](const System& s) {
    bar.update(s.shearStrain());
    if (o.bands) rec.accumulateField(s);  // band columns averaged over the trailing 0.02 of strain
    return !stopRequested();
  };
  if (o.bands) cb.progressEvery = 100;
  std::fprintf(stderr, "[2/3] procedure D: shearing at I = %g to strain %g, rendering %d frames...\n", o.run.control.inertia,
               o.run.control.targetStrain, o.frames);
  ShearResult sr = runProcedureD(sys, d, cb);
  bar.finish();
  rec.finish();
  std::fprintf(stderr, "      %llu steps, %d frames (%.1f s)\n", (unsigned long long)sr.steps, rec.frames(), elapsed());

  std::fprintf(stderr, "[3/3] averages over the steady part\n");
  // The steady part as `beadpack analyze` finds it for this series (one rule, analysis/).
  const analysis::SteadyState st = analysis::liveSteadyState(rec.series(), d.inertia, d.sigma22);
  const analysis::Estimate &bmu = st.mu, &bphi = st.phi, &bz = st.z;
  const analysis::Estimate bloc = st.localization ? st.localization->index : analysis::Estimate{NAN, NAN};
  const std::string summary = (fs::path(o.out) / (o.bands ? "shear-bands.png" : "summary.png")).string();
  render::writePng(summary, rec.still(sys, o.bands ? render::View::Bands : render::View::Dashboard, width, height));
  const double wall = elapsed();
  if (o.json) {
    cli::printJson({{"mu", bmu.mean}, {"mu_err", bmu.error}, {"phi", bphi.mean}, {"phi_err", bphi.error},
                    {"z", bz.mean}, {"z_err", bz.error}, {"phi_iso", iso.phi}, {"steady_from_strain", st.window.fromStrain},
                    {"localization", bloc.mean}, {"localization_err", bloc.error}, {"n", o.run.cell.n}, {"kappa", o.run.material.kappa},
                    {"inertia", o.run.control.inertia}, {"strain", o.run.control.targetStrain}, {"bands", o.bands},
                    {"L", {sys.cell().L[0], sys.cell().L[1], sys.cell().L[2]}},
                    {"movie", movie}, {"summary", summary}, {"frames", rec.frames()}, {"wall_seconds", wall}});
  } else {
    std::printf("beadpack demo: N = %u frictionless beads, kappa = %g, I = %g, strain %g (%.0f s)\n", o.run.cell.n, o.run.material.kappa,
                o.run.control.inertia, o.run.control.targetStrain, wall);
    std::printf("  isotropic packing     Phi_iso = %.4f\n", iso.phi);
    std::printf("  steady shear from strain %.2f:\n", st.window.fromStrain);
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
  cli::addCommand<DemoOptions>(app, body, "demo", declareFlags, runDemo);
}

}  // namespace bp::app
