// beadpack-gui: the classroom GUI. One window: a control panel (Dear ImGui) on the left, the
// lesson drawn by beadpack's renderer on the right. Per frame: input → Step (the sync point
// with the lesson's worker thread) → Draw (frame description → GlRenderer) → UI → swap.
//
//   beadpack-gui [--lesson shear|slider|collision|analogy|replay] [--preset P] [--set key=value ...]
//   beadpack-gui RUN.h5                                             (the replay lesson)
//   beadpack-gui --lesson NAME --frames N --screenshot out.png     (automation: exits 0)
//   beadpack-gui --settings FILE.toml                               (a saved lesson and its settings)
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "beadpack/io/output_guard.h"
#include "beadpack/render/font.h"
#include "beadpack/render/gl_renderer.h"
#include "beadpack/render/image_io.h"
#include "beadpack/render/movie.h"
#include "cli.h"
#include "gui_util.h"
#include "lesson.h"
#include "presets.h"

namespace {

using namespace bp;

struct Options {
  std::string lesson = "shear";
  bool lessonGiven = false;
  std::string runFile;      ///< beadpack-gui RUN.h5: the replay lesson on this file
  std::string preset;
  std::vector<std::pair<std::string, std::string>> sets;
  long frames = 0;          ///< automation: run this many frames, then exit
  std::string screenshot;   ///< automation: PNG of the last frame
  std::string record;       ///< start recording an MP4 here at once
  int width = 1600, height = 900;
  bool paused = false;
  int samples = -1;         ///< MSAA samples of the window; -1: 4, or 0 on software GL (llvmpipe)
  double waitReady = 0;     ///< automation: wait up to this many seconds for the lesson to be ready
  double scale = 1;         ///< UI scale (projector: 1.5–2)
  bool scaleGiven = false;  ///< --scale on the command line (else the settings file's, or the remembered one)
  std::string settings;     ///< --settings FILE.toml: lesson, scale and settings saved by File → Save
  std::string saveSettings; ///< --save-settings FILE.toml: File → Save settings at exit (automation, tests)
};

const char* kUsage =
    "usage: beadpack-gui [RUN.h5] [--lesson NAME] [--preset P] [--set key=value ...] [--size WxH] [--paused]\n"
    "                    [--frames N [--screenshot out.png]] [--record out.mp4] [--samples 0..16]\n"
    "                    [--wait-ready SECONDS] [--scale 0.5..3] [--settings FILE.toml] [--save-settings FILE.toml]\n"
    "                    [--list] [--help]\n"
    "       beadpack-gui --image-info A.png | --image-diff A.png B.png   (test helpers, no display)\n"
    "Lessons: shear (Shear a bead pack), slider (Bumpy slider), collision (Two beads colliding),\n"
    "         analogy (Packing and slider side by side), friction (Friction law mu*(I), Phi(I)),\n"
    "         replay (Replay a run file: beadpack-gui RUN.h5).\n"
    "Settings files (File → Save in the panel, --settings) are presets with a [gui] table (docs/gui.md);\n"
    "the UI scale is remembered in $BEADPACK_GUI_CONFIG, else $XDG_CONFIG_HOME/beadpack/gui.toml.\n"
    "Keys: space play/pause, → single step, R reset, Ctrl-P screenshot, Ctrl +/− UI scale, F1 help.\n"
    "Without a display use `beadpack render` / `beadpack demo` (offscreen).\n";

/// Parses the command line; errors go to `errors` (one line each).
Options parseArgs(int argc, char** argv, std::vector<std::string>& errors, bool& help, bool& list) {
  Options o;
  auto value = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc) {
      errors.push_back(flag + " needs a value");
      return {};
    }
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") help = true;
    else if (a == "--list") list = true;
    else if (a == "--lesson") o.lesson = value(i, a), o.lessonGiven = true;
    else if (a == "--preset") {
      o.preset = value(i, a);
      if (o.preset.empty()) errors.push_back("--preset needs a preset name or a .toml file");
    }
    else if (a == "--paused") o.paused = true;
    else if (a == "--samples") {
      try {
        o.samples = int(gui::parseInteger("--samples", value(i, a), 0, 16));
      } catch (const gui::SettingError& e) {
        errors.push_back(e.what());
      }
    } else if (a == "--wait-ready") {
      try {
        o.waitReady = gui::parseNumber("--wait-ready", value(i, a), 0, 3600);
      } catch (const gui::SettingError& e) {
        errors.push_back(e.what());
      }
    }
    else if (a == "--scale") {
      try {
        o.scale = gui::parseNumber("--scale", value(i, a), 0.5, 3);
        o.scaleGiven = true;
      } catch (const gui::SettingError& e) {
        errors.push_back(e.what());
      }
    } else if (a == "--save-settings") {
      o.saveSettings = value(i, a);
      if (std::filesystem::path(o.saveSettings).extension() != ".toml")
        errors.push_back("--save-settings needs a .toml file name, got '" + o.saveSettings + "'");
    } else if (a == "--settings") {
      o.settings = value(i, a);
      if (std::filesystem::path(o.settings).extension() != ".toml")
        errors.push_back("--settings needs a .toml file (File → Save settings writes one), got '" + o.settings + "'");
    }
    else if (a == "--screenshot") o.screenshot = value(i, a);
    else if (a == "--record") o.record = value(i, a);
    else if (a == "--set") {
      std::string kv = value(i, a);
      size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
        errors.push_back("malformed --set '" + kv + "' (expected key=value, e.g. --set n=400)");
      else
        o.sets.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
    } else if (a == "--frames") {
      try {
        o.frames = long(gui::parseInteger("--frames", value(i, a), 1, 1000000));
      } catch (const gui::SettingError& e) {
        errors.push_back(e.what());
      }
    } else if (a == "--size") {
      std::string s = value(i, a);
      if (std::sscanf(s.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 640 || o.height < 400 ||
          o.width > 4096 || o.height > 4096)
        errors.push_back("--size must be WxH within 640x400..4096x4096, got '" + s + "'");
    } else if (!a.empty() && a[0] != '-') {
      if (!o.runFile.empty()) errors.push_back("one run file to replay, got '" + o.runFile + "' and '" + a + "'");
      o.runFile = a;
    } else errors.push_back("unknown argument '" + a + "' (see --help)");
  }
  if (!o.runFile.empty()) {
    if (o.lessonGiven && o.lesson != "replay")
      errors.push_back("a run file (" + o.runFile + ") opens the replay lesson, not --lesson " + o.lesson);
    o.lesson = "replay";
    o.sets.insert(o.sets.begin(), {"file", o.runFile});
  }
  if (!o.screenshot.empty() && o.frames == 0) errors.push_back("--screenshot needs --frames N");
  // The output guard (io/output_guard.h) before the window opens: no device, FIFO or folder
  // replaced, the folder must take a new file.
  for (const std::string* out : {&o.screenshot, &o.record, &o.saveSettings}) {
    if (out->empty()) continue;
    try {
      io::checkOutputFile(*out);
    } catch (const io::OutputError& e) {
      errors.push_back(e.what());
    }
  }
  return o;
}

/// Applies a preset or a settings file to a lesson before Start: its tables (ApplyPreset),
/// then its [gui.settings] as `--set key=value`. Throws (SettingError, cli::InputError).
void applyPreset(gui::Lesson& lesson, const app::Preset& p) {
  lesson.ApplyPreset(p);
  for (const auto& [k, v] : p.gui.settings) lesson.Set(k, v);
}

/// The lesson a preset opens: its [gui] lesson, else `fallback`. Throws SettingError.
const gui::LessonEntry& lessonOf(const app::Preset& p, const std::string& fallback) {
  const std::string name = p.gui.lesson.value_or(fallback);
  const gui::LessonEntry* e = gui::findLesson(name);
  if (!e) throw gui::SettingError("unknown lesson '" + name + "' (lessons: " + gui::lessonNames() + ")");
  return *e;
}

/// A new lesson from a preset or settings file (not started). Throws with one line.
std::unique_ptr<gui::Lesson> lessonFromPreset(const app::Preset& p, const std::string& fallback, std::string& name) {
  const gui::LessonEntry& e = lessonOf(p, fallback);
  auto lesson = e.create();
  applyPreset(*lesson, p);
  name = e.name;
  return lesson;
}

/// Creates the lesson and applies settings file, preset and --set (in that order); errors are
/// collected. The lesson: --lesson, else the settings file's or the preset's [gui] lesson, else shear.
std::unique_ptr<gui::Lesson> makeLesson(const Options& o, std::string& name, std::vector<std::string>& errors,
                                        std::optional<double>& fileScale) {
  std::optional<app::Preset> settings, preset;
  auto load = [&](const std::string& what, const std::string& path, std::optional<app::Preset>& into) {
    try {
      into = app::loadPreset(path);
    } catch (const std::exception& ex) {
      errors.push_back(what + ex.what());
    }
  };
  if (!o.settings.empty()) load("--settings: ", o.settings, settings);
  if (!o.preset.empty()) load("preset: ", o.preset, preset);
  std::string lessonName = o.lesson;
  if (!o.lessonGiven && settings && settings->gui.lesson) lessonName = *settings->gui.lesson;
  else if (!o.lessonGiven && preset && preset->gui.lesson) lessonName = *preset->gui.lesson;
  const gui::LessonEntry* e = gui::findLesson(lessonName);
  if (!e) {
    errors.push_back("unknown lesson '" + lessonName + "' (lessons: " + gui::lessonNames() + ")");
    e = &gui::lessons().front();
  }
  name = e->name;
  auto lesson = e->create();
  using Source = std::pair<const char*, const std::optional<app::Preset>*>;
  for (const Source& src : {Source{"--settings ", &settings}, Source{"preset ", &preset}}) {
    if (!*src.second) continue;
    try {
      applyPreset(*lesson, **src.second);
    } catch (const std::exception& ex) {
      errors.push_back(std::string(src.first) + (*src.second)->path + ": " + ex.what());
    }
  }
  if (settings && settings->gui.scale) fileScale = settings->gui.scale;
  for (const auto& [k, v] : o.sets) {
    try {
      lesson->Set(k, v);
    } catch (const gui::SettingError& ex) {
      errors.push_back(std::string("--set ") + ex.what());
    }
  }
  return lesson;
}

// ---- the remembered UI scale (docs/gui.md) ----

/// The UI scale (a float) as the double a person would write: 1.3, not 1.2999999523162842.
double scaleValue(float s) { return std::strtod(gui::settingNumber(s).c_str(), nullptr); }

/// The user's settings file: $BEADPACK_GUI_CONFIG, else $XDG_CONFIG_HOME/beadpack/gui.toml,
/// else ~/.config/beadpack/gui.toml ("" when there is no home).
std::string configPath() {
  if (const char* c = std::getenv("BEADPACK_GUI_CONFIG"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return std::string(x) + "/beadpack/gui.toml";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.config/beadpack/gui.toml";
  return {};
}
/// Automation runs (--frames: tests, docs) neither read nor write the user's file unless
/// $BEADPACK_GUI_CONFIG names one, so they do not depend on who runs them.
bool configUsed(bool automation) { return !automation || std::getenv("BEADPACK_GUI_CONFIG"); }

/// The remembered scale, if the file exists; a bad file is one line in `warning`.
std::optional<double> rememberedScale(std::string& warning) {
  const std::string path = configPath();
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    return app::loadPreset(path).gui.scale;
  } catch (const std::exception& e) {
    warning = std::string("remembered settings ignored: ") + e.what();
    return std::nullopt;
  }
}

/// Writes the scale to the user's file (its folder created); "" or one line of error.
std::string rememberScale(double scale) {
  const std::string path = configPath();
  if (path.empty()) return "cannot remember the UI scale: no $HOME";
  try {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    io::checkOutputFile(path);
    io::writeTextAtomically(path, app::settingsToml("beadpack-gui: remembered settings", "", scaleValue(float(scale)), {}));
  } catch (const std::exception& e) {
    return std::string("cannot remember the UI scale: ") + e.what();
  }
  return {};
}

/// Framebuffer pixels per window unit (HiDPI).
float sxEarly(GLFWwindow* w, int fbw) {
  int ww = 1, wh = 1;
  glfwGetWindowSize(w, &ww, &wh);
  return float(fbw) / float(std::max(1, ww));
}

void* glLoader(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

std::string glfwError;
void onGlfwError(int, const char* msg) { glfwError = msg ? msg : "unknown"; }

/// The back buffer as an image (rows top to bottom), cropped to even sides for the encoder.
render::Image readWindow(int w, int h, bool even) {
  if (even) w &= ~1, h &= ~1;
  render::Image img;
  img.width = w, img.height = h;
  img.rgb.resize(size_t(w) * size_t(h) * 3);
  std::vector<uint8_t> raw(img.rgb.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  for (int y = 0; y < h; ++y)
    std::copy(raw.begin() + long(y) * w * 3, raw.begin() + long(y + 1) * w * 3, img.rgb.begin() + long(h - 1 - y) * w * 3);
  return img;
}

void loadFonts() {
  ImGuiIO& io = ImGui::GetIO();
  std::string path;
  try {
    path = render::findFontFile();
  } catch (const std::exception&) {
    return;  // ImGui's built-in font (no Greek letters)
  }
  static ImVector<ImWchar> ranges;
  ImFontGlyphRangesBuilder b;
  b.AddRanges(io.Fonts->GetGlyphRangesDefault());
  static const ImWchar extra[] = {0x0370, 0x03FF, 0x2070, 0x209F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0x2010, 0x206F, 0x27E8, 0x27E9, 0};
  b.AddRanges(extra);
  b.BuildRanges(&ranges);
  io.Fonts->AddFontFromFileTTF(path.c_str(), 17.0f, nullptr, ranges.Data);
}

struct App {
  Options opt;
  std::string lessonName;
  std::unique_ptr<gui::Lesson> lesson;
  std::vector<std::string> errors;  ///< shown in the window (interactive) until dismissed
  std::string message;              ///< last screenshot / recording message
  bool help = false;
  bool screenshotRequested = false;
  float scale = 1;  ///< UI scale (--scale, Ctrl +/−, A−/A+): panel font and widgets, plot labels

  void setScale(float s) {
    scale = std::clamp(s, 0.5f, 3.0f);
    ImGui::GetIO().FontGlobalScale = scale;
    ImGuiStyle& st = ImGui::GetStyle();
    st = baseStyle;
    st.ScaleAllSizes(scale);
  }
  ImGuiStyle baseStyle;
  struct {
    bool helpVisible = true;
    float overflowX = 0, overflowY = 0;  ///< panel content beyond its width / height [px]
    float lessonOverflowX = 0;           ///< lesson text beyond the window's left/right edges [px]
  } layout;  ///< printed at the end of an automation run (tests)
  std::unique_ptr<render::MovieWriter> movie;
  std::string moviePath;
  std::chrono::steady_clock::time_point movieStart;  ///< the recording's t = 0 (frame timestamps)
  int shotCounter = 0;
  /// Output rate of recordings: window frames (~10 fps on software GL) are duplicated or
  /// dropped to this rate by their timestamps, so a 20 s session plays 20 s.
  static constexpr int kRecordFps = 20;

  /// Adds the window's back buffer to the recording as often as its timestamp asks.
  void recordFrame(int fbw, int fbh) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - movieStart).count();
    const int copies = render::framesDue(t, kRecordFps, movie->frames());
    if (copies == 0) return;
    render::Image img = readWindow(fbw, fbh, true);
    for (int k = 0; k < copies; ++k) movie->add(img);
  }

  void switchLesson(const std::string& name) { replaceLesson(gui::findLesson(name)->create(), name); }
  /// Stops the current lesson and starts `next` (already configured) in its place.
  void replaceLesson(std::unique_ptr<gui::Lesson> next, const std::string& name) {
    if (lesson) lesson->stopWorker();
    lesson.reset();
    stopRecording();
    lessonName = name;
    lesson = std::move(next);
    lesson->Start();
  }

  // ---- presets menu and settings files ----
  struct PresetEntry {
    std::string name, title, lesson;  ///< lesson: its [gui] lesson, "" = the current one
  };
  std::vector<PresetEntry> presets;   ///< read once at start (assets/presets, $BEADPACK_PRESETS)
  char settingsPath[512] = "beadpack-gui-settings.toml";
  std::optional<double> remembered;   ///< the scale read from the user's file at start
  bool remember = false;              ///< write the scale back at exit (configUsed)

  void loadPresetList() {
    for (const std::string& n : app::listPresets()) {
      try {
        app::Preset p = app::loadPreset(n);
        presets.push_back({n, p.title, p.gui.lesson.value_or("")});
      } catch (const std::exception& e) {
        presets.push_back({n, n + " (unreadable: " + e.what() + ")", "-"});
      }
    }
  }
  /// Opens a preset (File or menu) in a new lesson; on error the current lesson stays and
  /// the message is shown in the panel.
  void openPreset(const std::string& nameOrPath, bool settingsFile) {
    try {
      app::Preset p = app::loadPreset(nameOrPath);
      std::string name;
      auto next = lessonFromPreset(p, lessonName, name);
      replaceLesson(std::move(next), name);
      if (settingsFile && p.gui.scale) setScale(float(*p.gui.scale));
      message = std::string(settingsFile ? "loaded settings " : "preset ") + p.path + " → lesson " + name;
    } catch (const std::exception& e) {
      errors.push_back(std::string(settingsFile ? "load settings: " : "preset: ") + e.what());
    }
  }
  void saveSettings(const std::string& path) {
    try {
      if (std::filesystem::path(path).extension() != ".toml") throw std::runtime_error("the file name must end in .toml");
      io::checkOutputFile(path);
      const gui::LessonEntry* e = gui::findLesson(lessonName);
      io::writeTextAtomically(path, app::settingsToml("beadpack-gui: " + (e ? e->title : lessonName), lessonName,
                                                      scaleValue(scale), lesson->Settings()));
      message = "saved settings " + path + " (open with beadpack-gui --settings " + path + ")";
    } catch (const std::exception& e) {
      errors.push_back(std::string("save settings: ") + e.what());
    }
  }
  void reset() { lesson->Reset(); }
  std::string nextName(const char* ext) {
    for (;; ++shotCounter) {
      std::string p = "beadpack-gui-" + lessonName + "-" + std::to_string(shotCounter) + ext;
      if (FILE* f = std::fopen(p.c_str(), "rb")) std::fclose(f);
      else return p;
    }
  }
  void startRecording(const std::string& path, int w, int h) {
    try {
      if (!render::ffmpegAvailable()) throw render::OutputError("ffmpeg not found: recording needs ffmpeg in PATH");
      movie = std::make_unique<render::MovieWriter>(path, w & ~1, h & ~1, render::MovieDef{kRecordFps, 20, "veryfast", "ffmpeg"});
      moviePath = path;
      movieStart = std::chrono::steady_clock::now();
      message = "recording " + path + " ...";
    } catch (const std::exception& e) {
      movie.reset();
      errors.push_back(std::string("recording: ") + e.what());
    }
  }
  void stopRecording() {
    if (!movie) return;
    try {
      int n = movie->frames();
      movie->finish();
      message = "saved " + moviePath + " (" + std::to_string(n) + " frames, " + gui::fmt("%.1f s", double(n) / kRecordFps) + ")";
      if (opt.frames > 0) std::fprintf(stderr, "beadpack-gui: %s\n", message.c_str());
    } catch (const std::exception& e) {
      errors.push_back(std::string("recording: ") + e.what());
    }
    movie.reset();
  }
};

/// Lesson picker and preset menu (both span the panel: "Packing and slider side by side"
/// fits at 1024 px wide).
void drawPickers(App& app) {
  int current = 0;
  const auto& ls = gui::lessons();
  std::vector<std::string> titles;
  for (size_t i = 0; i < ls.size(); ++i) {
    titles.push_back(ls[i].title);
    if (ls[i].name == app.lessonName) current = int(i);
  }
  ImGui::TextUnformatted("Lesson:");
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##lesson", titles[size_t(current)].c_str())) {
    for (size_t i = 0; i < ls.size(); ++i)
      if (ImGui::Selectable(titles[i].c_str(), int(i) == current) && int(i) != current) app.switchLesson(ls[i].name);
    ImGui::EndCombo();
  }
  // The classroom presets (assets/presets): one opens its lesson ([gui] lesson) with its
  // settings; one without a lesson is applied to the current lesson.
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##preset", "Preset: choose one to open it", ImGuiComboFlags_HeightLarge)) {
    for (const App::PresetEntry& p : app.presets) {
      const std::string label = p.name + " — " + p.title + (p.lesson.empty() ? "" : " [" + p.lesson + "]");
      if (ImGui::Selectable(label.c_str(), false)) app.openPreset(p.name, false);
    }
    ImGui::EndCombo();
  }
}

/// Play/step/reset/help/screenshot/record/scale buttons; they flow onto the next line when
/// the panel is narrow (1024x640, large --scale).
void drawButtons(App& app) {
  bool first = true;
  auto button = [&](const char* label) {
    if (!first) gui::sameLineIfFits(label);
    first = false;
    return ImGui::Button(label);
  };
  bool playing = app.lesson->playing();
  if (button(playing ? "Pause (space)" : "Play (space)")) app.lesson->setPlaying(!playing);
  if (button("Step (→)")) app.lesson->singleStep();
  if (button("Reset (R)")) app.reset();
  if (button("Help (F1)")) app.help = !app.help;
  {
    // Layout check for the tests: the Help button lies inside the panel.
    const ImVec2 mx = ImGui::GetItemRectMax(), wp = ImGui::GetWindowPos(), ws = ImGui::GetWindowSize();
    app.layout.helpVisible = mx.x <= wp.x + ws.x + 0.5f && mx.y <= wp.y + ws.y + 0.5f;
  }
  if (button("Screenshot (Ctrl-P)")) app.screenshotRequested = true;
  const ImGuiIO& io = ImGui::GetIO();
  if (!app.movie) {
    if (button("Record MP4"))
      app.startRecording(app.nextName(".mp4"), int(io.DisplaySize.x * io.DisplayFramebufferScale.x),
                         int(io.DisplaySize.y * io.DisplayFramebufferScale.y));
  } else if (button("Stop recording")) {
    app.stopRecording();
  }
  if (button("A−")) app.setScale(app.scale / 1.15f);
  if (button("A+")) app.setScale(app.scale * 1.15f);
}

/// File → Save / Load settings: the lesson, its settings and the UI scale in a TOML file of
/// the preset format (the same file `--settings FILE` opens).
void drawSettingsFile(App& app) {
  if (!ImGui::CollapsingHeader("File: settings, save / load")) return;
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##settings_path", app.settingsPath, sizeof app.settingsPath);
  if (ImGui::Button("Save settings")) app.saveSettings(app.settingsPath);
  gui::sameLineIfFits("Load settings");
  if (ImGui::Button("Load settings")) app.openPreset(app.settingsPath, true);
}

void drawPanel(App& app, float width, float height) {
  ImGui::SetNextWindowPos({0, 0});
  ImGui::SetNextWindowSize({width, height});
  ImGui::Begin("beadpack", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar);
  // Widgets leave 9.5 em for their labels ("speed (steps/tick)", "I inertial no.") at every width.
  ImGui::PushItemWidth(-9.5f * ImGui::GetFontSize());
  ImGui::TextWrapped("beadpack — frictionless bead packs");
  drawPickers(app);
  if (!app.errors.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.1f, 0.1f, 1));
    for (const auto& e : app.errors) ImGui::TextWrapped("%s", e.c_str());
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("dismiss")) app.errors.clear();
  }
  ImGui::Separator();
  drawButtons(app);
  drawSettingsFile(app);
  if (!app.message.empty()) ImGui::TextWrapped("%s", app.message.c_str());
  ImGui::Separator();
  app.lesson->DrawControls();
  ImGui::PopItemWidth();
  app.layout.overflowX = ImGui::GetScrollMaxX();
  app.layout.overflowY = ImGui::GetScrollMaxY();
  ImGui::End();
}

void drawHelp(App& app) {
  if (!app.help) return;
  ImGui::SetNextWindowSize({620 * app.scale, 0}, ImGuiCond_Appearing);
  ImGui::Begin("Help", &app.help);
  const gui::LessonEntry* e = gui::findLesson(app.lessonName);
  const gui::LessonHelp h = gui::lessonHelp(app.lessonName);
  ImGui::Text("%s", e ? e->title.c_str() : app.lessonName.c_str());
  ImGui::Separator();
  ImGui::TextUnformatted("What to look for");
  ImGui::TextWrapped("%s", h.look.c_str());
  ImGui::Spacing();
  ImGui::TextUnformatted("Three questions for the class");
  for (int i = 0; i < 3; ++i) ImGui::TextWrapped("%d. %s", i + 1, h.questions[i].c_str());
  ImGui::Separator();
  ImGui::TextWrapped("Keys: space play/pause, → single step, R reset (applies the settings), Ctrl-P screenshot "
                     "(PNG in the current folder), Ctrl +/− UI scale, F1 this help.");
  ImGui::TextWrapped("Settings of this lesson (--set key=value):\n%s", app.lesson->Keys().c_str());
  ImGui::End();
}

}  // namespace

/// Test helpers: how much of an image is not background, and how two images differ.
int imageTool(int argc, char** argv) {
  try {
    std::string mode = argv[1];
    if (mode == "--image-info" && argc == 3) {
      render::Image a = render::readPng(argv[2]);
      std::map<uint32_t, long> hist;
      for (size_t i = 0; i + 2 < a.rgb.size(); i += 3)
        ++hist[(uint32_t(a.rgb[i] >> 3) << 10) | (uint32_t(a.rgb[i + 1] >> 3) << 5) | uint32_t(a.rgb[i + 2] >> 3)];
      long top = 0;
      for (auto& [c, n] : hist) top = std::max(top, n);
      const double px = double(a.width) * a.height;
      std::printf("width=%d height=%d colours=%zu non_background=%.4f\n", a.width, a.height, hist.size(), 1 - double(top) / px);
      return 0;
    }
    if (mode == "--image-diff" && argc == 4) {
      render::ImageDiff d = render::compareImages(render::readPng(argv[2]), render::readPng(argv[3]), 16);
      std::printf("same_size=%d max_diff=%d fraction_over=%.5f\n", int(d.sameSize), d.maxDiff, d.fractionOver);
      return 0;
    }
    std::fprintf(stderr, "beadpack-gui: error: usage --image-info A.png | --image-diff A.png B.png\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "beadpack-gui: error: %s\n", e.what());
  }
  return 2;
}

namespace {

/// Opens the window with an OpenGL 3.3 core context (MSAA off on software GL); nullptr and
/// a message on failure.
GLFWwindow* openWindow(const Options& opt) {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, opt.samples < 0 ? 4 : opt.samples);
  const char* title = "beadpack — frictionless bead packs";
  GLFWwindow* window = glfwCreateWindow(opt.width, opt.height, title, nullptr, nullptr);
  if (window && opt.samples < 0) {
    // Software GL (llvmpipe under Xvfb or in a VM) pays 3× per frame for MSAA: drop it there.
    glfwMakeContextCurrent(window);
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::string rs = r ? r : "";
    if (rs.find("llvmpipe") != std::string::npos || rs.find("softpipe") != std::string::npos) {
      glfwMakeContextCurrent(nullptr);
      glfwDestroyWindow(window);
      glfwWindowHint(GLFW_SAMPLES, 0);
      window = glfwCreateWindow(opt.width, opt.height, title, nullptr, nullptr);
    }
  }
  if (!window) {
    glfwWindowHint(GLFW_SAMPLES, 0);
    window = glfwCreateWindow(opt.width, opt.height, title, nullptr, nullptr);
  }
  if (!window)
    std::fprintf(stderr, "beadpack-gui: cannot open an OpenGL 3.3 window (%s); without a display use `beadpack render`\n",
                 glfwError.c_str());
  return window;
}

/// The keys of every lesson (when no text field has the keyboard).
void handleKeys(App& app) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) app.lesson->setPlaying(!app.lesson->playing());
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT, true)) app.lesson->singleStep();
  if (ImGui::IsKeyPressed(GLFW_KEY_R, false) && !io.KeyCtrl) app.reset();
  if (ImGui::IsKeyPressed(GLFW_KEY_P, false) && io.KeyCtrl) app.screenshotRequested = true;
  if (io.KeyCtrl && (ImGui::IsKeyPressed(GLFW_KEY_EQUAL, false) || ImGui::IsKeyPressed(GLFW_KEY_KP_ADD, false)))
    app.setScale(app.scale * 1.15f);
  if (io.KeyCtrl && (ImGui::IsKeyPressed(GLFW_KEY_MINUS, false) || ImGui::IsKeyPressed(GLFW_KEY_KP_SUBTRACT, false)))
    app.setScale(app.scale / 1.15f);
  if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) app.help = !app.help;
}

/// The state of the frame loop.
struct Loop {
  GLFWwindow* window = nullptr;
  render::GlRenderer* renderer = nullptr;
  std::chrono::steady_clock::time_point t0, tCount;
  long frame = 0;
  bool counting = true;  ///< automation: frames are counted from when the lesson is ready
  double lastX = 0, lastY = 0;
  int fbw = 0, fbh = 0;
  int rc = 0;
};

/// How far the lesson's horizontal texts run past the window's left or right edge [px] (0: none),
/// measured with the renderer's font: the layout check of the tests (a clipped label).
float textOverflowX(const render::Frame& f) {
  float over = 0;
  for (const render::Text& t : f.texts) {
    if (t.vertical || t.text.empty()) continue;
    const float w = gui::textWidth(t.text, t.size), x0 = t.pos.x - t.alignX * w;
    over = std::max({over, -x0, x0 + w - float(f.width)});
  }
  return std::max(0.0f, std::floor(over));
}

/// Mouse, the lesson's frame description through beadpack's renderer, and the status line.
/// Returns the panel width [framebuffer px].
float drawLesson(App& app, Loop& L) {
  const ImGuiIO& io = ImGui::GetIO();
  // The panel grows with the UI scale, up to 40 % of the window.
  const float panelW = std::min(420.0f * app.scale * sxEarly(L.window, L.fbw), (app.scale > 1 ? 0.4f : 0.32f) * float(L.fbw));
  const float statusH = 30 * app.scale;
  gui::DrawContext ctx;
  ctx.width = L.fbw, ctx.height = L.fbh;
  ctx.area = {panelW + 8, 6, float(L.fbw) - panelW - 14, float(L.fbh) - statusH - 10};
  ctx.fontSize = std::clamp(float(L.fbh) / 900.0f * 14.0f, 11.0f, 22.0f) * app.scale;
  ctx.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - L.t0).count();
  double mx = 0, my = 0;
  glfwGetCursorPos(L.window, &mx, &my);
  int ww = 1, wh = 1;
  glfwGetWindowSize(L.window, &ww, &wh);
  const float sx = float(L.fbw) / float(std::max(1, ww)), sy = float(L.fbh) / float(std::max(1, wh));
  if (!io.WantCaptureMouse) {
    gui::MouseInput m;
    m.x = float(mx) * sx, m.y = float(my) * sy;
    m.dx = float(mx - L.lastX) * sx, m.dy = float(my - L.lastY) * sy;
    m.left = glfwGetMouseButton(L.window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    m.pressed = ImGui::IsMouseClicked(0);
    m.wheel = io.MouseWheel;
    app.lesson->Mouse(m, ctx);
  }
  L.lastX = mx, L.lastY = my;
  render::Frame f;
  f.width = L.fbw, f.height = L.fbh;
  f.background = {0.92f, 0.92f, 0.94f, 1};
  try {
    app.lesson->Draw(f, ctx);
    app.layout.lessonOverflowX = textOverflowX(f);
  } catch (const std::exception& e) {
    f.text({ctx.area.x + 20, ctx.area.y + 40}, std::string("cannot draw: ") + e.what(), 16, {0.8f, 0.1f, 0.1f, 1});
  }
  std::string status = (app.lesson->playing() ? "▶ running   " : "❚❚ paused   ") + app.lesson->Status();
  f.text({ctx.area.x + 6, float(L.fbh) - 10}, status, ctx.fontSize, {0.2f, 0.2f, 0.2f, 1}, 0, 1);
  glViewport(0, 0, L.fbw, L.fbh);
  glClearColor(0.92f, 0.92f, 0.94f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  try {
    L.renderer->draw(f);
  } catch (const std::exception& e) {
    app.errors.push_back(std::string("renderer: ") + e.what());
  }
  return panelW / sx;
}

/// Screenshot and recording of the back buffer (UI included); automation's frame count.
/// Returns true when automation has drawn its last frame.
bool captureFrame(App& app, Loop& L) {
  const Options& opt = app.opt;
  const bool automation = opt.frames > 0;
  if (automation && !L.counting) {
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - L.t0).count();
    if (app.lesson->Ready() || waited >= opt.waitReady) {
      L.counting = true;
      L.tCount = std::chrono::steady_clock::now();
      if (!app.lesson->Ready()) std::fprintf(stderr, "beadpack-gui: warning: lesson not ready after %.0f s\n", waited);
    }
  }
  if (!automation || L.counting) ++L.frame;
  const bool last = automation && L.frame >= opt.frames;
  if (app.screenshotRequested || (last && !opt.screenshot.empty())) {
    std::string path = last && !opt.screenshot.empty() ? opt.screenshot : app.nextName(".png");
    try {
      render::writePng(path, readWindow(L.fbw, L.fbh, false));
      app.message = "saved " + path;
    } catch (const std::exception& e) {
      if (automation) {
        std::fprintf(stderr, "beadpack-gui: error: %s\n", e.what());
        L.rc = 2;
      }
      app.errors.push_back(e.what());
    }
    app.screenshotRequested = false;
  }
  if (app.movie) {
    try {
      app.recordFrame(L.fbw, L.fbh);
    } catch (const std::exception& e) {
      app.errors.push_back(std::string("recording: ") + e.what());
      app.movie->abort();
      app.movie.reset();
    }
  }
  return last;
}

/// The automation run's two stderr lines: frames and fps, and the layout check.
void reportAutomation(const App& app, const Loop& L) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - L.tCount).count();
  std::fprintf(stderr, "beadpack-gui: lesson %s, %ld frames in %.2f s (%.1f fps), %dx%d, %s\n", app.lessonName.c_str(),
               L.frame, s, double(L.frame) / s, L.fbw, L.fbh, app.lesson->Status().c_str());
  std::fprintf(stderr,
               "beadpack-gui: layout: help_visible=%d panel_overflow_x=%.0f panel_overflow_y=%.0f scale=%.2f "
               "lesson_overflow_x=%.0f\n",
               int(app.layout.helpVisible), app.layout.overflowX, app.layout.overflowY, app.scale,
               app.layout.lessonOverflowX);
  for (const std::string& e : app.errors) std::fprintf(stderr, "beadpack-gui: shown in the window: %s\n", e.c_str());
}

/// Per frame: input → Step (the sync point with the worker) → Draw → UI → capture → swap.
int runLoop(App& app, Loop& L) {
  L.t0 = L.tCount = std::chrono::steady_clock::now();
  L.counting = app.opt.waitReady <= 0;
  glfwGetCursorPos(L.window, &L.lastX, &L.lastY);
  while (!glfwWindowShouldClose(L.window)) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    handleKeys(app);
    glfwGetFramebufferSize(L.window, &L.fbw, &L.fbh);
    if (L.fbw <= 0 || L.fbh <= 0) {  // minimised
      glfwWaitEventsTimeout(0.1);
      ImGui::EndFrame();
      continue;
    }
    app.lesson->Step();
    const float panelW = drawLesson(app, L);
    int ww = 1, wh = 1;
    glfwGetWindowSize(L.window, &ww, &wh);
    drawPanel(app, panelW, float(wh));
    drawHelp(app);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    const bool last = captureFrame(app, L);
    glfwSwapBuffers(L.window);
    if (last) {
      reportAutomation(app, L);
      break;
    }
  }
  return L.rc;
}

/// Dear ImGui on the window, the lesson started, the loop run, everything shut down.
int runWindow(App& app, GLFWwindow* window) {
  std::unique_ptr<render::GlRenderer> renderer;
  try {
    renderer = std::make_unique<render::GlRenderer>(glLoader);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "beadpack-gui: %s\n", e.what());
    return 2;
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the teacher's folder
  ImGui::StyleColorsLight();
  ImGui::GetStyle().FrameRounding = 3;
  loadFonts();
  app.baseStyle = ImGui::GetStyle();
  app.setScale(float(app.opt.scale));
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  app.lesson->Start();
  if (app.opt.paused) app.lesson->setPlaying(false);
  Loop L;
  L.window = window;
  L.renderer = renderer.get();
  glfwGetFramebufferSize(window, &L.fbw, &L.fbh);
  if (!app.opt.record.empty()) app.startRecording(app.opt.record, L.fbw, L.fbh);
  int rc = runLoop(app, L);
  if (!app.opt.saveSettings.empty()) {
    app.saveSettings(app.opt.saveSettings);
    std::fprintf(stderr, "beadpack-gui: %s\n", (app.errors.empty() ? app.message : app.errors.back()).c_str());
    if (!app.errors.empty() && app.errors.back().rfind("save settings", 0) == 0) rc = 2;
  }
  app.stopRecording();
  app.lesson->stopWorker();
  app.lesson.reset();
  // The scale in use at exit is remembered (written only when it changed).
  if (app.remember && std::abs(app.remembered.value_or(1.0) - app.scale) > 1e-6) {
    const std::string err = rememberScale(app.scale);
    if (!err.empty()) std::fprintf(stderr, "beadpack-gui: warning: %s\n", err.c_str());
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return rc;
}

/// Bad input, one line and exit 2 (docs/exit-codes.md).
int fail(const std::vector<std::string>& errs) {
  std::fprintf(stderr, "beadpack-gui: error: %s%s\n", errs.front().c_str(),
               errs.size() > 1 ? (" (and " + std::to_string(errs.size() - 1) + " more)").c_str() : "");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (std::string(argv[1]) == "--image-info" || std::string(argv[1]) == "--image-diff")) return imageTool(argc, argv);
  std::vector<std::string> errors;
  bool help = false, list = false;
  Options opt = parseArgs(argc, argv, errors, help, list);
  if (help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (list) {
    for (const auto& e : gui::lessons()) std::printf("%-10s %s\n", e.name.c_str(), e.title.c_str());
    for (const auto& p : app::listPresets()) std::printf("preset     %s\n", p.c_str());
    return 0;
  }
  // Every option, preset, settings file and --set is checked before the window opens, with
  // or without a display (docs/gui.md, "Start it"): never a window that runs with defaults.
  if (!errors.empty()) return fail(errors);
  App app;
  std::optional<double> fileScale;
  app.lesson = makeLesson(opt, app.lessonName, errors, fileScale);
  if (!errors.empty()) return fail(errors);
  // The UI scale: --scale, else the settings file's, else the remembered one (docs/gui.md).
  app.remember = configUsed(opt.frames > 0);
  if (app.remember) {
    std::string warning;
    app.remembered = rememberedScale(warning);
    if (!warning.empty()) app.errors.push_back(warning);
  }
  if (!opt.scaleGiven) opt.scale = fileScale ? *fileScale : app.remembered.value_or(1.0);
  app.opt = opt;
  app.loadPresetList();

  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "beadpack-gui: no display (%s); for images and movies without a display use `beadpack render` or `beadpack demo`\n",
                 glfwError.c_str());
    return 2;
  }
  GLFWwindow* window = openWindow(opt);
  if (!window) {
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(opt.frames > 0 ? 0 : 1);
  const int rc = runWindow(app, window);
  glfwDestroyWindow(window);
  glfwTerminate();
  return rc;
}
