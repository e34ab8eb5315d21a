// beadpack render: frames of a run file as a PNG, a folder of PNGs or an H.264 MP4.
//   beadpack render run.h5 --view dashboard [--size 1280x720] [--frames all|last|a:b:step] -o out.mp4
#include <chrono>
#include <functional>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>

#include "analysis.h"
#include "beadpack/io/run_file.h"
#include "beadpack/render/movie.h"
#include "beadpack/render/offscreen.h"
#include "beadpack/render/views.h"
#include "beadpack/procedures.h"
#include "beadpack/quasistatic.h"
#include "beadpack/toymodel/experiments.h"
#include "beadpack/toymodel/profile.h"
#include "beadpack/toymodel/slider_frame.h"
#include "live_render.h"
#include "quasistatic.h"
#include "run_common.h"
#include "cli.h"

namespace bp::app {

namespace {
namespace fs = std::filesystem;
using namespace bp::render;

struct RenderOptions {
  std::string input;
  std::string view = "dashboard";
  std::string size = "1280x720";
  std::string frames;  // "" → last (png) or all (folder, mp4)
  std::string output;
  std::string colorBy = "velocity";
  std::string camera = "oblique";
  double orbit = 0;       // degrees per frame
  double threshold = 1;   // f > threshold
  int slices = 0;
  double sliceWidth = 1.0;
  std::vector<double> windows;
  int fps = 25;
  double hold = 0;  // seconds each snapshot stays on screen in a movie (0: one frame)
  bool hideRattlers = false;
  bool bench = false;
  // --live: simulate procedure D from a packing and render as it runs.
  bool live = false;
  RunDescription liveRun;  ///< --inertia, --strain, --threads (the run description's groups, app/cli.h)
  int liveFrames = 100;
  // --slider: simulate the toy model (piston drive) and render it.
  bool slider = false;
  std::string profile = "sine";
  cli::SliderParameters toy{.velocity = 3e-3};  ///< --slider: a movie moves faster than a measurement
  int periods = 4;
  const CLI::Option* profileFlag = nullptr;  ///< --profile (given: the analogy view takes it)
  // --view analogy: the equivalent slider's μ_S (S run or value), μ_D (default: the D run's μ*)
  // and the strain per slider wavelength (0: the mean spacing of the packing's stress drops).
  std::string staticFile;
  double muStatic = 0, muDynamic = 0, strainPeriod = 0;
};

/// The flags of `beadpack render`, bound to the fields above.
void declareFlags(CLI::App* sub, RenderOptions& o) {
  sub->description("Render a run file: packing, force chains, profiles, bands, series, dashboard");
  sub->add_option("run", o.input, "run file (.h5); with --live, a packing from 'beadpack prepare'");
  sub->add_option("--view", o.view, "view: " + viewNames())->capture_default_str();
  sub->add_option("--size", o.size, "frame size WxH in pixels (32..8192 each)")->capture_default_str();
  sub->add_option("--frames", o.frames,
                  "snapshots to render: all, last, an index, or a:b:step (b exclusive); default last for .png, all otherwise");
  sub->add_option("-o,--output", o.output, "out.png (one frame), frames_dir/ (PNG per frame) or out.mp4 (H.264)")
      ->required();
  sub->add_option("--color-by", o.colorBy, "bead colour in the packing view: velocity (non-affine), contacts, force, uniform")
      ->capture_default_str();
  sub->add_option("--camera", o.camera, "camera preset: oblique, front (shear plane), side, top")->capture_default_str();
  sub->add_option("--orbit", o.orbit, "camera orbit in degrees per frame")->check(cli::inRange(-360, 360))->capture_default_str();
  sub->add_option("--threshold", o.threshold, "force chains drawn for f = F_N/<F_N> above this")
      ->check(cli::inRange(0, 1000))->capture_default_str();
  sub->add_option("--slice-width", o.sliceWidth, "slice width of the velocity field in units of a (slices = round(L2/width))")
      ->check(cli::positive())->capture_default_str();
  sub->add_option("--slices", o.slices, "exact number of x2 slices instead of --slice-width")->check(CLI::Range(3, 1000));
  sub->add_option("--windows", o.windows, "--view profile: also the profiles averaged over these strain windows (Fig. 5: 0.004,0.02,0.1)")
      ->delimiter(',')->check(cli::positive());
  sub->add_option("--fps", o.fps, "movie frame rate")->check(CLI::Range(1, 240))->capture_default_str();
  sub->add_option("--hold", o.hold, "seconds each snapshot stays on screen in an .mp4 (frames repeated at --fps; default one frame)")
      ->check(cli::inRange(0, 3600));
  sub->add_flag("--hide-rattlers", o.hideRattlers, "hide rattlers (default: drawn dimmed)");
  sub->add_flag("--bench", o.bench, "print ms per frame (build and render) on stderr");
  sub->add_flag("--live", o.live, "simulate procedure D from the packing and render as it runs (no big run file)");
  const cli::ControlOptions live = cli::addControl(sub, o.liveRun.control, cli::kInertia | cli::kStrain);
  live.inertia->description("--live: inertial number I");
  live.strain->description("--live: shear strain to reach");
  sub->add_option("--live-frames", o.liveFrames, "--live / --slider: frames to render")->check(CLI::Range(1, 100000))->capture_default_str();
  cli::addThreads(sub, o.liveRun.threads, "--live: OpenMP threads");
  sub->add_flag("--slider", o.slider, "render the bumpy slider pushed by a piston (toy model) instead of a run");
  o.profileFlag = sub->add_option("--profile", o.profile,
                                  "--slider / --view analogy: sine, sawtooth, fourier:a1,b1,..., equivalent:muS,muD, table:FILE.csv")
                      ->capture_default_str();
  sub->add_option("--static", o.staticFile, "--view analogy: a completed procedure-S run; its mu_stat is the slider's μ_S");
  sub->add_option("--mu-static", o.muStatic, "--view analogy: μ_S of the equivalent slider")->check(cli::physical(cli::Quantity::Friction));
  sub->add_option("--mu-dynamic", o.muDynamic, "--view analogy: μ_D of the equivalent slider (default: the run's μ*)")
      ->check(cli::physical(cli::Quantity::Friction));
  sub->add_option("--strain-period", o.strainPeriod,
                  "--view analogy: strain per slider wavelength (default: mean spacing of the stress drops; --live: 0.05)")
      ->check(cli::physical(cli::Quantity::Strain));
  cli::addSlider(sub, o.toy, "--slider: ");
  sub->add_option("--periods", o.periods, "--slider: wavelengths of piston travel")->check(CLI::Range(1, 10000))->capture_default_str();
}

// The slider beside the packing in the analogy view.
//  - --profile P: that profile (any kind), H and λ from --height / --wavelength;
//  - else, with μ_S (--static S.h5 or --mu-static) and μ_D (--mu-dynamic, or the run's μ* —
//    the steady-part mean, as `beadpack analyze`): the equivalent slider, profile
//    "equivalent:μ_S,μ_D" (Fig. 12b);
//  - else (no μ_S): the default sawtooth (H/λ = --height), with a note on stderr and in the
//    frame that this is not the packing's equivalent slider. μ_S is never guessed from μ*.
// Default strain per wavelength when the stress drops cannot set it (fewer than two drops, or
// --live where they are not known in advance) [-].
constexpr double kDefaultStrainPeriod = 0.05;

struct AnalogyChoice {
  std::shared_ptr<const toy::Profile> profile;
  double muStatic = 0, muDynamic = 0;  // shown in the title (0: not known)
  std::string note;
};

// runMuStar: the run's μ* (throws cli::InputError without a steady part); not called when
// --mu-dynamic or --profile make it unnecessary.
AnalogyChoice chooseAnalogySlider(const RenderOptions& o, const std::function<double()>& runMuStar) {
  using namespace bp::toy;
  if (!o.staticFile.empty() && o.muStatic > 0) throw cli::InputError("give --static or --mu-static, not both");
  AnalogyChoice c;
  c.muStatic = o.staticFile.empty() ? o.muStatic : staticFrictionOf(o.staticFile);
  char buf[160];
  try {
    if (o.profileFlag->count()) {
      ProfileDef pd = parseProfileSpec(o.profile);
      pd.height = o.toy.height;
      pd.wavelength = o.toy.wavelength;
      c.profile = makeProfile(pd);
      c.muDynamic = o.muDynamic;
      std::snprintf(buf, sizeof buf, "slider: %s, μ_S = %.3f, μ_D = %.3f", c.profile->describe().c_str(),
                    expectedStaticFriction(*c.profile, 0), expectedDynamicFriction(*c.profile));
      c.note = buf;
      return c;
    }
    if (c.muStatic > 0) {
      c.muDynamic = o.muDynamic > 0 ? o.muDynamic : runMuStar();
      if (c.muDynamic > c.muStatic)
        throw cli::InputError("μ_D = " + std::to_string(c.muDynamic) + " exceeds μ_S = " + std::to_string(c.muStatic) +
                              ": no equivalent slider (a packing has μ_stat ≥ μ*)");
      ProfileDef pd;
      pd.kind = "equivalent";
      pd.muStatic = c.muStatic;
      pd.muDynamic = c.muDynamic;
      pd.wavelength = o.toy.wavelength;
      c.profile = makeProfile(pd);
      c.note = "the packing's equivalent slider (Fig. 12b)";
      return c;
    }
    ProfileDef pd;
    pd.kind = "sawtooth";
    pd.height = o.toy.height;
    pd.wavelength = o.toy.wavelength;
    c.profile = makeProfile(pd);
    c.muDynamic = o.muDynamic;
    std::snprintf(buf, sizeof buf, "no μ_S given: default sawtooth H/λ = %.3g, not the packing's equivalent slider",
                  o.toy.height / o.toy.wavelength);
    c.note = buf;
    std::fprintf(stderr, "beadpack render: %s (give --static S.h5 or --mu-static for it)\n", c.note.c_str());
    return c;
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
}

std::unique_ptr<AnalogyRig> makeAnalogyRig(const AnalogyChoice& c, const render::StrainToTravel& map) {
  try {
    return std::make_unique<AnalogyRig>(c.profile, map, c.muStatic, c.muDynamic, c.note);
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
}

enum class OutputKind { Png, Folder, Movie };

void parseSize(const std::string& s, int& w, int& h) {
  static const std::regex re("^([0-9]{1,6})x([0-9]{1,6})$");
  std::smatch m;
  if (!std::regex_match(s, m, re)) throw cli::InputError("--size must be WxH (e.g. 1280x720), got '" + s + "'");
  w = std::stoi(m[1]);
  h = std::stoi(m[2]);
  if (w < 32 || h < 32 || w > 8192 || h > 8192)
    throw cli::InputError("--size " + s + " is out of range (each side 32..8192 pixels)");
}

using cli::parseFrames;

OutputKind outputKind(const std::string& out) {
  auto ends = [&](const char* s) {
    std::string e = s;
    return out.size() >= e.size() && out.compare(out.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".png")) return OutputKind::Png;
  if (ends(".mp4")) return OutputKind::Movie;
  std::error_code ec;
  if (ends("/") || fs::is_directory(out, ec)) return OutputKind::Folder;
  throw cli::InputError("-o must name a .png, a .mp4 or a folder (ending in /), got '" + out + "'");
}

// The output guard (io/output_guard.h) before any rendering: a .png/.mp4 must be a regular
// file or a new name in a writable folder, never a device or one of the inputs; a frames
// folder must be a folder or a new name.
void checkParent(const std::string& out, OutputKind kind, const std::vector<std::string>& inputs) {
  if (kind == OutputKind::Folder) io::checkOutputFolder(out, false, inputs);
  else io::checkOutputFile(out, inputs);
}

// Frames per snapshot in a movie: --hold seconds at --fps (at least one).
int holdCopies(const RenderOptions& o) { return o.hold > 0 ? std::max(1, int(std::lround(o.hold * o.fps))) : 1; }

// The movie sink (ffmpeg, else a PNG folder next to it), each frame repeated for --hold.
std::unique_ptr<FrameSink> movieSink(const RenderOptions& o, int width, int height) {
  if (!ffmpegAvailable()) {
    std::string dir = o.output.substr(0, o.output.size() - 4) + "_frames";
    std::fprintf(stderr, "beadpack render: ffmpeg not found in PATH; writing PNG frames to %s/ instead\n", dir.c_str());
    return std::make_unique<PngSequenceWriter>(dir);
  }
  MovieDef md;
  md.fps = o.fps;
  std::unique_ptr<FrameSink> sink = std::make_unique<MovieWriter>(o.output, width, height, md);
  if (holdCopies(o) > 1) sink = std::make_unique<RepeatSink>(std::move(sink), holdCopies(o));
  return sink;
}

// beadpack render --live PACK --inertia I --strain G: procedure D with a frame every G/frames.
int runLive(const RenderOptions& o, View view, const ViewDef& def, int width, int height, OutputKind kind) {
  if (!(o.liveRun.control.inertia > 0)) throw cli::InputError("--live needs --inertia I > 0");
  if (!(o.liveRun.control.targetStrain > 0)) throw cli::InputError("--live needs --strain G > 0");
  if (kind == OutputKind::Png) throw cli::InputError("--live writes a movie or a folder of frames, not one .png");
  if (!viewNeedsSnapshot(view) && view != View::Series)
    throw cli::InputError("--live renders packing, forces, profile, bands, series or dashboard views");
  io::RunData pack = readRunOrFail(o.input);
  if (!isEquilibratedPacking(pack))
    throw cli::InputError("'" + o.input + "' is not an equilibrated packing from procedure O");
  installStopHandler();
  SystemDef sd = systemDef(pack.params);
  sd.threads = o.liveRun.threads;
  System sys(sd, *pack.checkpoint);
  RunInfo info{pack.params.cell.n, o.liveRun.control.inertia, pack.params.material.kappa, pack.params.material.zeta, "D"};
  LiveRecorder rec(view, def, width, height, o.output, info, o.liveRun.control.targetStrain, o.fps);
  if (view == View::Analogy) {
    // μ* is not known before the run ends: the equivalent slider needs --mu-dynamic here.
    if ((o.muStatic > 0 || !o.staticFile.empty()) && !o.profileFlag->count() && !(o.muDynamic > 0))
      throw cli::InputError("--live --view analogy: the equivalent slider needs --mu-dynamic (the run's μ* is not known before it ends)");
    AnalogyChoice c = chooseAnalogySlider(o, [] { return 0.0; });
    // Stress drops are not known in advance: a fixed strain per wavelength, from γ = 0.
    render::StrainToTravel map;
    map.strain0 = sys.shearStrain();
    map.strainPeriod = o.strainPeriod > 0 ? o.strainPeriod : kDefaultStrainPeriod;
    map.wavelength = c.profile->wavelength();
    rec.setAnalogy(makeAnalogyRig(c, map));
  }
  ShearDef d = shearDef(o.liveRun);
  d.snapshotEveryStrain = o.liveRun.control.targetStrain / o.liveFrames;
  DriverCallbacks cb;
  cb.sample = [&](const Sample& s) { rec.addSample(s); };
  cb.snapshot = [&](const System& s) { rec.addFrame(s); };
  cli::Progress bar("simulating + rendering", o.liveRun.control.targetStrain);
  cb.progress = [&](const System& s) {
    bar.update(s.shearStrain());
    return !stopRequested();
  };
  ShearResult r = runProcedureD(sys, d, cb);
  bar.finish();
  if (r.interrupted) throw cli::InputError("interrupted: no movie written");
  rec.finish();
  std::fprintf(stderr, "beadpack render --live: %d frames of %s, strain %.3f, %llu steps -> %s\n", rec.frames(),
               viewName(view), sys.shearStrain(), (unsigned long long)r.steps, o.output.c_str());
  return 0;
}

// beadpack render --slider: the bumpy slider pushed by a piston, a frame every
// (periods λ)/frames of piston travel.
int runSliderMovie(const RenderOptions& o, int width, int height, OutputKind kind) {
  using namespace bp::toy;
  std::shared_ptr<const Profile> profile;
  SliderDef sdef;
  sdef.damping = o.toy.damping;
  sdef.friction = o.toy.friction;
  sdef.pistonVelocity = o.toy.velocity;
  try {
    ProfileDef pd = parseProfileSpec(o.profile);
    pd.height = o.toy.height;
    pd.wavelength = o.toy.wavelength;
    profile = makeProfile(pd);
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
  std::unique_ptr<Slider> slider;
  try {
    slider = std::make_unique<Slider>(profile, sdef);
  } catch (const std::invalid_argument& e) {
    throw cli::InputError(e.what());
  }
  slider->startPiston();
  const double L = profile->wavelength();
  const double tEnd = o.periods * L / o.toy.velocity;
  const int nFrames = kind == OutputKind::Png ? 1 : o.liveFrames;
  OffscreenRenderer renderer;
  std::unique_ptr<FrameSink> sink;
  if (kind == OutputKind::Movie) sink = movieSink(o, width, height);
  else if (kind == OutputKind::Folder) sink = std::make_unique<PngSequenceWriter>(o.output);
  ViewDef vd;
  cli::Progress bar("slider movie", nFrames);
  for (int k = 1; k <= nFrames; ++k) {
    slider->advanceTo(tEnd * k / nFrames);
    SliderFrame sf = buildSliderFrame(*slider);
    FrameData data;
    data.info.procedure = "slider";
    data.slider = &sf;
    render::Image img = renderer.render(buildFrame(View::Slider, data, vd, width, height));
    if (sink) sink->add(img);
    else writePng(o.output, img);
    bar.update(k);
    if (stopRequested()) throw cli::InputError("interrupted: no movie written");
  }
  bar.finish();
  if (sink) sink->finish();
  std::fprintf(stderr, "beadpack render --slider: %d frames, %s profile, %d periods, running mu_D = %.4f (H/lambda = %.4f)\n",
               nFrames, o.profile.c_str(), o.periods, slider->runningFriction(), expectedDynamicFriction(*profile));
  return 0;
}

// The cheap options of every render, checked before any file is read.
struct RenderSetup {
  View view;
  ViewDef def;
  int width = 0, height = 0;
  OutputKind kind = OutputKind::Png;
};
RenderSetup parseRenderSetup(const RenderOptions& o) {
  RenderSetup r;
  if (!parseView(o.view, r.view)) throw cli::InputError("unknown view '" + o.view + "' (choose " + viewNames() + ")");
  ViewDef& def = r.def;
  if (!parseColorBy(o.colorBy, def.colorBy)) throw cli::InputError("unknown --color-by '" + o.colorBy + "'");
  if (!parseCameraPreset(o.camera, def.camera)) throw cli::InputError("unknown --camera '" + o.camera + "'");
  def.forceThreshold = o.threshold;
  def.forceColorMax = std::max(o.threshold + 1, 4.0);
  def.slices = o.slices;
  def.sliceWidth = o.sliceWidth;
  def.windows = o.windows;
  def.hideRattlers = o.hideRattlers;
  if (!o.windows.empty() && r.view != View::Profile) throw cli::InputError("--windows belongs to --view profile");
  if (!o.windows.empty() && o.live) throw cli::InputError("--windows needs a run file (not --live)");
  parseSize(o.size, r.width, r.height);
  r.kind = outputKind(o.output);
  checkParent(o.output, r.kind, {o.input, o.staticFile});
  if (r.kind == OutputKind::Movie && (r.width % 2 || r.height % 2))
    throw cli::InputError("an .mp4 needs an even width and height (H.264 yuv420p), got " + o.size);
  if (o.live && o.slider) throw cli::InputError("--live and --slider exclude each other");
  if (o.hold > 0 && r.kind != OutputKind::Movie) throw cli::InputError("--hold sets how long each frame stays in an .mp4; the output is not one");
  if (o.hold > 0 && o.live) throw cli::InputError("--hold is for movies of a run file or --slider, not --live (use --live-frames and --fps)");
  return r;
}

// The analogy view's slider for a run file: its μ* (unless given) and the strain → travel map
// from the stress drops of the whole series, phased so the first fall meets the first drop.
// A procedure-Q run (I = 0): μ* is μ_Q, averaged from qWindowStart (the sweep's window), and the
// drops are analyze's (analysis::quasistaticStressDrops), returned in `given` for the view to draw.
std::unique_ptr<AnalogyRig> runAnalogyRig(const RenderOptions& o, const io::RunData& run,
                                          std::optional<std::vector<analysis::StressDrop>>& given) {
  const bool q = run.params.control.procedure == "Q";
  AnalogyChoice c = chooseAnalogySlider(o, [&] {
    AnalysisOptions ao;
    ao.microstructure = false;
    if (q) ao.fromStrain = qWindowStart(run.series.back().strain);
    const analysis::RunAnalysis a = analyzeRun(run, o.input, ao);
    if (!a.steady || (!q && !a.steady->window.detected))
      throw cli::InputError("'" + o.input + "' has no steady part for μ* (shear it longer, or give --mu-dynamic)");
    return a.steady->mu.mean;
  });
  std::vector<double> mu, drops;
  if (q) {
    // analyze's drops (its definition and threshold) on the whole series: each is one slider fall.
    given = analysis::quasistaticStressDrops(analysisInput(run, o.input), AnalysisOptions{}.dropThreshold);
    for (const analysis::StressDrop& k : *given) drops.push_back(run.series[k.begin].strain);
  } else {
    for (const Sample& s : run.series) mu.push_back(shearStressRatio(s));
    for (const analysis::StressDrop& k : analogyStressDrops(mu)) drops.push_back(run.series[k.begin].strain);
  }
  const double L = c.profile->wavelength();
  render::StrainToTravel map = chooseStrainToTravel(drops, run.series.front().strain, o.strainPeriod,
                                                    kDefaultStrainPeriod, L, c.profile->stats().lowestX,
                                                    crestPosition(*c.profile));
  return makeAnalogyRig(c, map);
}

// Frames: one per selected snapshot (the series view without snapshots: one frame).
std::vector<size_t> selectFrames(const RenderOptions& o, OutputKind kind, size_t nSnap) {
  std::vector<size_t> frames;
  if (nSnap > 0)
    frames = parseFrames(o.frames.empty() ? (kind == OutputKind::Png ? "last" : "all") : o.frames, nSnap);
  else if (!o.frames.empty() && o.frames != "all" && o.frames != "last" && o.frames != "0")
    throw cli::InputError("--frames " + o.frames + " is outside the file (no snapshots: one frame)");
  else
    frames = {0};
  if (kind == OutputKind::Png && frames.size() != 1)
    throw cli::InputError("a .png output holds one frame but --frames selects " + std::to_string(frames.size()) +
                          " (write to a folder/ or an .mp4)");
  return frames;
}

// A run file being rendered: what every frame reads.
struct RunScene {
  const io::RunData& run;
  ContactLaw law;
  bool needContacts = false, needBands = false;
  int slices = 0;                  // one slice count for the whole movie
  std::vector<BandColumn> bands;   // the band map: every snapshot's field
  std::vector<analysis::VelocityField> windowFields;  // the current frame's Fig. 5 windows
  std::optional<SnapshotView> sv;  // the current frame's snapshot
  RunScene(const io::RunData& r, const ContactLaw& l) : run(r), law(l) {}
};

RunScene prepareScene(const RenderOptions& o, const RenderSetup& r, const io::RunData& run,
                      const std::vector<size_t>& frames) {
  const View view = r.view;
  RunScene sc(run, ContactLaw(materialDef(run.params.material)));
  sc.needContacts = view == View::Packing || view == View::Forces || view == View::Dashboard || view == View::Analogy;
  sc.needBands = view == View::Bands || view == View::Dashboard;
  // One slice count for the whole movie (from the first snapshot's L2), so that the band
  // map's rows stay put.
  if (!run.snapshots.empty()) {
    try {
      sc.slices = viewSlices(r.def, run.snapshots.front().cell.L[1]);
    } catch (const std::invalid_argument& e) {
      throw cli::InputError(std::string("--slice-width: ") + e.what());
    }
  }
  // Fig. 5 windows: each must fit between every selected frame and the last snapshot.
  for (double w : o.windows)
    for (size_t k : frames)
      if (run.snapshots[k].strain + w > run.snapshots.back().strain + 1e-9)
        throw cli::InputError("--windows " + std::to_string(w) + " from snapshot " + std::to_string(k) + " (strain " +
                              std::to_string(run.snapshots[k].strain) + ") runs past the last snapshot");
  // The band map reads every snapshot's field (cheap: no contacts).
  if (sc.needBands)
    for (const Snapshot& s : run.snapshots) sc.bands.push_back(bandColumn(analyseSnapshot(s, sc.law, sc.slices, false)));
  return sc;
}

// The frame data of snapshot k (or of the whole series without snapshots).
void snapshotFrameData(const RenderOptions& o, RunScene& sc, size_t k, FrameData& data) {
  const io::RunData& run = sc.run;
  if (run.snapshots.empty()) {
    data.series = run.series;
    data.strain = run.series.empty() ? 0 : run.series.back().strain;
    return;
  }
  sc.sv = analyseSnapshot(run.snapshots[k], sc.law, sc.slices, sc.needContacts);
  data.snapshot = &*sc.sv;
  sc.windowFields.clear();
  for (double w : o.windows) {
    const analysis::SnapshotRange r = analysis::windowRange(run.snapshots, run.snapshots[k].strain, w);
    std::vector<analysis::VelocityField> fs;
    for (size_t i = r.first; i <= r.last; ++i) fs.push_back(analysis::velocityField(run.snapshots[i], sc.slices));
    sc.windowFields.push_back(analysis::averageFields(fs));
    sc.windowFields.back().window = run.snapshots[r.last].strain - run.snapshots[r.first].strain;
  }
  data.windows = sc.windowFields;
  data.strain = run.snapshots[k].strain;
  uint64_t step = run.snapshots[k].step;
  size_t rows = 0;
  while (rows < run.series.size() && run.series[rows].step <= step) ++rows;
  data.series = std::span<const Sample>(run.series.data(), rows);
  data.bands = std::span<const BandColumn>(sc.bands.data(), sc.needBands ? k + 1 : 0);
}

// The frames of a run file to a PNG, a folder of PNGs or an MP4.
int renderRunFile(const RenderOptions& o, RenderSetup& r) {
  const View view = r.view;
  io::RunData run;
  try {
    run = io::readUsableRunFile(o.input);
  } catch (const io::FileError& e) {
    throw cli::InputError(e.what());
  }
  const size_t nSnap = run.snapshots.size();
  if (viewNeedsSnapshot(view) && nSnap == 0)
    throw cli::InputError("the " + o.view + " view needs snapshots and " + o.input + " has none");
  if ((view == View::Series || view == View::Analogy) && run.series.empty())
    throw cli::InputError("the " + o.view + " view needs a time series and " + o.input + " has none");
  std::unique_ptr<AnalogyRig> analogy;
  std::optional<std::vector<analysis::StressDrop>> givenDrops;  // a Q run's: analyze's definition
  render::AnalogyData qAnalogy;  // the rig's AnalogyData with those drops
  if (view == View::Analogy) analogy = runAnalogyRig(o, run, givenDrops);
  const std::vector<size_t> frames = selectFrames(o, r.kind, nSnap);
  RunScene sc = prepareScene(o, r, run, frames);

  FrameData data;
  data.info.n = run.params.cell.n;
  data.info.inertia = run.params.control.inertia;
  data.info.kappa = run.params.material.kappa;
  data.info.zeta = run.params.material.zeta;
  data.info.procedure = run.params.control.procedure;
  data.strainEnd = nSnap ? run.snapshots.back().strain : 0.0;
  if (!run.series.empty()) data.strainEnd = std::max(data.strainEnd, run.series.back().strain);

  OffscreenRenderer renderer;
  std::unique_ptr<FrameSink> sink;
  if (r.kind == OutputKind::Movie) sink = movieSink(o, r.width, r.height);
  else if (r.kind == OutputKind::Folder) sink = std::make_unique<PngSequenceWriter>(o.output);

  cli::Progress progress("rendering " + o.view, double(frames.size()));
  double buildMs = 0, drawMs = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    auto t0 = std::chrono::steady_clock::now();
    snapshotFrameData(o, sc, frames[f], data);
    r.def.orbit = float(o.orbit * double(f));
    if (analogy) {
      analogy->follow(data.strain);
      analogy->attach(data);
      if (givenDrops) {
        qAnalogy = *data.analogy;
        qAnalogy.drops.given = givenDrops;
        data.analogy = &qAnalogy;
      }
    }
    Frame frame;
    try {
      frame = buildFrame(view, data, r.def, r.width, r.height);
    } catch (const ViewError& e) {
      throw cli::InputError(e.what());
    }
    auto t1 = std::chrono::steady_clock::now();
    render::Image img = renderer.render(frame);
    auto t2 = std::chrono::steady_clock::now();
    buildMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
    drawMs += std::chrono::duration<double, std::milli>(t2 - t1).count();
    if (sink) sink->add(img);
    else writePng(o.output, img);
    progress.update(double(f + 1));
  }
  if (sink) sink->finish();  // on an exception the sink's destructor removes its output
  progress.finish();
  if (givenDrops) {
    size_t shown = 0;  // the drops up to the last frame's strain
    for (const analysis::StressDrop& k : *givenDrops) shown += run.series[k.end].strain <= data.strain + 1e-12 ? 1 : 0;
    std::fprintf(stderr,
                 "beadpack render: analogy on a procedure-Q run: %zu stress drops (analyze's definition, %zu up to the "
                 "last frame) as slider falls, strain %.3g per wavelength; the slider fell %zu times\n",
                 givenDrops->size(), shown, analogy->slider().mapping().strainPeriod,
                 analogy->slider().history().falls.size());
  }
  if (o.bench)
    std::fprintf(stderr, "beadpack render: %zu frames, %dx%d, build %.2f ms/frame, render %.2f ms/frame (%s)\n",
                 frames.size(), r.width, r.height, buildMs / double(frames.size()), drawMs / double(frames.size()),
                 renderer.renderer().glInfo().c_str());
  return 0;
}

int runRender(const RenderOptions& o) {
  // Validate everything cheap before reading the file.
  RenderSetup r = parseRenderSetup(o);
  if (o.slider) {
    if (!o.input.empty()) throw cli::InputError("--slider simulates the toy model: give no run file");
    return runSliderMovie(o, r.width, r.height, r.kind);
  }
  if (o.input.empty()) throw cli::InputError("give a run file (or --slider)");
  if (o.live) return runLive(o, r.view, r.def, r.width, r.height, r.kind);
  if (r.view == View::Slider)
    throw cli::InputError("the slider view draws the toy model, not a run file (use --slider)");
  if (r.view != View::Analogy && (!o.staticFile.empty() || o.muStatic > 0 || o.muDynamic > 0 || o.strainPeriod > 0))
    throw cli::InputError("--static, --mu-static, --mu-dynamic and --strain-period belong to --view analogy");
  return renderRunFile(o, r);
}
}  // namespace

void addRender(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<RenderOptions>(app, body, "render", declareFlags, runRender);
}

}  // namespace bp::app
