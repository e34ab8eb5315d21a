// beadpack render: frames of a run file as a PNG, a folder of PNGs or an H.264 MP4.
//   beadpack render run.h5 --view dashboard [--size 1280x720] [--frames all|last|a:b:step] -o out.mp4
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>

#include "beadpack/io/run_file.h"
#include "beadpack/render/movie.h"
#include "beadpack/render/offscreen.h"
#include "beadpack/render/views.h"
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
  int slices = 20;
  int fps = 25;
  bool hideRattlers = false;
  bool bench = false;
};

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

// Indices selected by "all", "last", "k" or "a:b:step" (Python slice, b exclusive, parts optional).
std::vector<size_t> parseFrames(const std::string& spec, size_t count) {
  std::vector<size_t> out;
  if (spec == "all") {
    for (size_t k = 0; k < count; ++k) out.push_back(k);
    return out;
  }
  if (spec == "last") return {count - 1};
  static const std::regex single("^[0-9]{1,9}$"), slice("^([0-9]{0,9}):([0-9]{0,9})(?::([0-9]{1,9}))?$");
  std::smatch m;
  auto outside = [&] {
    return cli::InputError("--frames " + spec + " is outside the file (" + std::to_string(count) +
                           " snapshots: 0.." + std::to_string(count - 1) + ")");
  };
  if (std::regex_match(spec, m, single)) {
    size_t k = std::stoul(spec);
    if (k >= count) throw outside();
    return {k};
  }
  if (!std::regex_match(spec, m, slice))
    throw cli::InputError("--frames must be all, last, an index or a:b:step, got '" + spec + "'");
  size_t a = m[1].length() ? std::stoul(m[1]) : 0, b = m[2].length() ? std::stoul(m[2]) : count;
  size_t step = m[3].matched ? std::stoul(m[3]) : 1;
  if (step == 0) throw cli::InputError("--frames step must be >= 1");
  if (a >= count || b > count || a >= b) throw outside();
  for (size_t k = a; k < b; k += step) out.push_back(k);
  return out;
}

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

void checkParent(const std::string& out) {
  fs::path p = fs::path(out).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // "dir/" → "dir"
  fs::path parent = p.parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw cli::InputError("output folder " + parent.string() + " does not exist");
}

int runRender(const RenderOptions& o) {
  // Validate everything cheap before reading the file.
  View view;
  if (!parseView(o.view, view)) throw cli::InputError("unknown view '" + o.view + "' (choose " + viewNames() + ")");
  ViewDef def;
  if (!parseColorBy(o.colorBy, def.colorBy)) throw cli::InputError("unknown --color-by '" + o.colorBy + "'");
  if (!parseCameraPreset(o.camera, def.camera)) throw cli::InputError("unknown --camera '" + o.camera + "'");
  def.forceThreshold = o.threshold;
  def.forceColorMax = std::max(o.threshold + 1, 4.0);
  def.slices = o.slices;
  def.hideRattlers = o.hideRattlers;
  int width = 0, height = 0;
  parseSize(o.size, width, height);
  OutputKind kind = outputKind(o.output);
  checkParent(o.output);
  if (kind == OutputKind::Movie && (width % 2 || height % 2))
    throw cli::InputError("an .mp4 needs an even width and height (H.264 yuv420p), got " + o.size);
  if (view == View::Slider)
    throw cli::InputError("the slider view draws the toy model, not a run file (see beadpack slider)");

  io::RunData run;
  try {
    run = io::readRunFile(o.input);
  } catch (const io::FileError& e) {
    throw cli::InputError(e.what());
  }
  const size_t nSnap = run.snapshots.size();
  if (viewNeedsSnapshot(view) && nSnap == 0)
    throw cli::InputError("the " + o.view + " view needs snapshots and " + o.input + " has none");
  if (view == View::Series && run.series.empty())
    throw cli::InputError("the series view needs a time series and " + o.input + " has none");

  // Frames: one per selected snapshot (the series view without snapshots: one frame).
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

  MaterialDef mat;
  mat.stiffnessNumber = run.params.kappa;
  mat.viscousDamping = run.params.zeta;
  mat.dampingForm = run.params.damping == "tangent" ? DampingForm::Tangent : DampingForm::Secant;
  mat.clampTensile = run.params.clampTensile;
  ContactLaw law(mat);
  bool needContacts = view == View::Packing || view == View::Forces || view == View::Dashboard;
  bool needBands = view == View::Bands || view == View::Dashboard;

  // The band map reads every snapshot's profile (cheap: no contacts).
  std::vector<BandColumn> bands;
  if (needBands)
    for (const Snapshot& s : run.snapshots) {
      BandColumn c;
      c.strain = s.strain;
      c.localRate = velocityProfile(s, def.slices).localRate;
      bands.push_back(std::move(c));
    }
  double strainEnd = 0;
  if (nSnap) strainEnd = run.snapshots.back().strain;
  if (!run.series.empty()) strainEnd = std::max(strainEnd, run.series.back().strain);

  FrameData data;
  data.info.n = run.params.n;
  data.info.inertia = run.params.inertia;
  data.info.kappa = run.params.kappa;
  data.info.zeta = run.params.zeta;
  data.info.procedure = run.params.procedure;
  data.strainEnd = strainEnd;

  OffscreenRenderer renderer;
  std::unique_ptr<FrameSink> sink;
  std::string pngTarget;
  if (kind == OutputKind::Movie) {
    if (ffmpegAvailable()) {
      MovieDef md;
      md.fps = o.fps;
      sink = std::make_unique<MovieWriter>(o.output, width, height, md);
    } else {
      std::string dir = o.output.substr(0, o.output.size() - 4) + "_frames";
      std::fprintf(stderr, "beadpack render: ffmpeg not found in PATH; writing PNG frames to %s/ instead\n", dir.c_str());
      sink = std::make_unique<PngSequenceWriter>(dir);
    }
  } else if (kind == OutputKind::Folder) {
    sink = std::make_unique<PngSequenceWriter>(o.output);
  }

  cli::Progress progress("rendering " + o.view, double(frames.size()));
  double buildMs = 0, drawMs = 0;
  std::optional<SnapshotView> sv;
  for (size_t f = 0; f < frames.size(); ++f) {
    auto t0 = std::chrono::steady_clock::now();
    size_t k = frames[f];
    if (nSnap) {
      sv = analyseSnapshot(run.snapshots[k], law, def.slices, needContacts);
      data.snapshot = &*sv;
      data.strain = run.snapshots[k].strain;
      uint64_t step = run.snapshots[k].step;
      size_t rows = 0;
      while (rows < run.series.size() && run.series[rows].step <= step) ++rows;
      data.series = std::span<const Sample>(run.series.data(), rows);
      data.bands = std::span<const BandColumn>(bands.data(), needBands ? k + 1 : 0);
    } else {
      data.series = run.series;
      data.strain = run.series.empty() ? 0 : run.series.back().strain;
    }
    def.orbit = float(o.orbit * double(f));
    Frame frame;
    try {
      frame = buildFrame(view, data, def, width, height);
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
  if (o.bench)
    std::fprintf(stderr, "beadpack render: %zu frames, %dx%d, build %.2f ms/frame, render %.2f ms/frame (%s)\n",
                 frames.size(), width, height, buildMs / double(frames.size()), drawMs / double(frames.size()),
                 renderer.renderer().glInfo().c_str());
  return 0;
}
}  // namespace

void addRender(CLI::App& app, cli::CommandBody& body) {
  auto o = std::make_shared<RenderOptions>();
  auto* sub = app.add_subcommand("render", "Render a run file: packing, force chains, profiles, bands, series, dashboard");
  sub->add_option("run", o->input, "run file (.h5)")->required();
  sub->add_option("--view", o->view, "view: " + viewNames())->capture_default_str();
  sub->add_option("--size", o->size, "frame size WxH in pixels (32..8192 each)")->capture_default_str();
  sub->add_option("--frames", o->frames,
                  "snapshots to render: all, last, an index, or a:b:step (b exclusive); default last for .png, all otherwise");
  sub->add_option("-o,--output", o->output, "out.png (one frame), frames_dir/ (PNG per frame) or out.mp4 (H.264)")
      ->required();
  sub->add_option("--color-by", o->colorBy, "bead colour in the packing view: velocity (non-affine), contacts, force, uniform")
      ->capture_default_str();
  sub->add_option("--camera", o->camera, "camera preset: oblique, front (shear plane), side, top")->capture_default_str();
  sub->add_option("--orbit", o->orbit, "camera orbit in degrees per frame")->check(cli::inRange(-360, 360))->capture_default_str();
  sub->add_option("--threshold", o->threshold, "force chains drawn for f = F_N/<F_N> above this")
      ->check(cli::nonNegative())->capture_default_str();
  sub->add_option("--slices", o->slices, "x2 slabs of the profile and band map")->check(CLI::Range(2, 1000))->capture_default_str();
  sub->add_option("--fps", o->fps, "movie frame rate")->check(CLI::Range(1, 240))->capture_default_str();
  sub->add_flag("--hide-rattlers", o->hideRattlers, "hide rattlers (default: drawn dimmed)");
  sub->add_flag("--bench", o->bench, "print ms per frame (build and render) on stderr");
  sub->callback([o, &body] { body = [o] { return runRender(*o); }; });
}

}  // namespace bp::app
