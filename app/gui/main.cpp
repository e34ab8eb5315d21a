// beadpack-gui: the classroom GUI. One window: a control panel (Dear ImGui) on the left, the
// lesson drawn by beadpack's renderer on the right. Per frame: input → Step (the sync point
// with the lesson's worker thread) → Draw (frame description → GlRenderer) → UI → swap.
//
//   beadpack-gui [--lesson shear|slider|collision|analogy|replay] [--preset P] [--set key=value ...]
//   beadpack-gui RUN.h5                                             (the replay lesson)
//   beadpack-gui --lesson NAME --frames N --screenshot out.png     (automation: exits 0)
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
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
};

const char* kUsage =
    "usage: beadpack-gui [RUN.h5] [--lesson NAME] [--preset P] [--set key=value ...] [--size WxH] [--paused]\n"
    "                    [--frames N [--screenshot out.png]] [--record out.mp4] [--samples 0..16]\n"
    "                    [--wait-ready SECONDS] [--scale 0.5..3] [--list] [--help]\n"
    "       beadpack-gui --image-info A.png | --image-diff A.png B.png   (test helpers, no display)\n"
    "Lessons: shear (Shear a bead pack), slider (Bumpy slider), collision (Two beads colliding),\n"
    "         analogy (Packing and slider side by side), replay (Replay a run file: beadpack-gui RUN.h5).\n"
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
      } catch (const gui::SettingError& e) {
        errors.push_back(e.what());
      }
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
  for (const std::string* out : {&o.screenshot, &o.record}) {
    if (out->empty()) continue;
    try {
      io::checkOutputFile(*out);
    } catch (const io::OutputError& e) {
      errors.push_back(e.what());
    }
  }
  return o;
}

/// Creates the lesson and applies preset and settings; errors are collected, the lesson is
/// created with its defaults if its name was valid (else the first lesson).
std::unique_ptr<gui::Lesson> makeLesson(const Options& o, std::string& name, std::vector<std::string>& errors) {
  const gui::LessonEntry* e = gui::findLesson(o.lesson);
  if (!e) {
    errors.push_back("unknown lesson '" + o.lesson + "' (lessons: " + gui::lessonNames() + ")");
    e = &gui::lessons().front();
  }
  name = e->name;
  auto lesson = e->create();
  if (!o.preset.empty()) {
    try {
      lesson->ApplyPreset(app::loadPreset(o.preset));
    } catch (const std::exception& ex) {
      std::string what = ex.what();
      errors.push_back("preset: " + what);
    }
  }
  for (const auto& [k, v] : o.sets) {
    try {
      lesson->Set(k, v);
    } catch (const gui::SettingError& ex) {
      errors.push_back(std::string("--set ") + ex.what());
    }
  }
  return lesson;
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

  void switchLesson(const std::string& name) {
    if (lesson) lesson->stopWorker();
    lesson.reset();
    stopRecording();
    lessonName = name;
    lesson = gui::findLesson(name)->create();
    lesson->Start();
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

void drawPanel(App& app, float width, float height) {
  ImGui::SetNextWindowPos({0, 0});
  ImGui::SetNextWindowSize({width, height});
  ImGui::Begin("beadpack", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar);
  // Widgets leave 9.5 em for their labels ("speed (steps/tick)", "I inertial no.") at every width.
  ImGui::PushItemWidth(-9.5f * ImGui::GetFontSize());
  ImGui::TextWrapped("beadpack — frictionless bead packs");
  int current = 0;
  const auto& ls = gui::lessons();
  std::vector<std::string> titles;
  for (size_t i = 0; i < ls.size(); ++i) {
    titles.push_back(ls[i].title);
    if (ls[i].name == app.lessonName) current = int(i);
  }
  // The lesson picker spans the panel (no label column): "Packing and slider side by side"
  // fits at 1024 px wide.
  ImGui::TextUnformatted("Lesson:");
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##lesson", titles[size_t(current)].c_str())) {
    for (size_t i = 0; i < ls.size(); ++i)
      if (ImGui::Selectable(titles[i].c_str(), int(i) == current) && int(i) != current) app.switchLesson(ls[i].name);
    ImGui::EndCombo();
  }
  if (!app.errors.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.1f, 0.1f, 1));
    for (const auto& e : app.errors) ImGui::TextWrapped("%s", e.c_str());
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("dismiss")) app.errors.clear();
  }
  ImGui::Separator();
  // Buttons flow onto the next line when the panel is narrow (1024x640, large --scale).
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
  if (!app.movie) {
    if (button("Record MP4")) app.startRecording(app.nextName(".mp4"), int(ImGui::GetIO().DisplaySize.x * ImGui::GetIO().DisplayFramebufferScale.x), int(ImGui::GetIO().DisplaySize.y * ImGui::GetIO().DisplayFramebufferScale.y));
  } else if (button("Stop recording")) {
    app.stopRecording();
  }
  if (button("A−")) app.setScale(app.scale / 1.15f);
  if (button("A+")) app.setScale(app.scale * 1.15f);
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
  // Bad input, one line and exit 2 (docs/exit-codes.md): a malformed command line always
  // (before any window: --frames 0, a device as --screenshot); a lesson, preset or --set
  // error as well (issue 18: also with a display, before any window opens).
  auto fail = [](const std::vector<std::string>& errs) {
    std::fprintf(stderr, "beadpack-gui: error: %s%s\n", errs.front().c_str(),
                 errs.size() > 1 ? (" (and " + std::to_string(errs.size() - 1) + " more)").c_str() : "");
    return 2;
  };
  if (!errors.empty()) return fail(errors);
  const bool automation = opt.frames > 0;
  App app;
  app.opt = opt;
  app.lesson = makeLesson(opt, app.lessonName, errors);
  // Every option and setting is checked before the window opens, with or without a display:
  // bad input is one line on stderr and exit 2 (never a window that runs with defaults).
  if (!errors.empty()) return fail(errors);

  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "beadpack-gui: no display (%s); for images and movies without a display use `beadpack render` or `beadpack demo`\n",
                 glfwError.c_str());
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, opt.samples < 0 ? 4 : opt.samples);
  GLFWwindow* window = glfwCreateWindow(opt.width, opt.height, "beadpack — frictionless bead packs", nullptr, nullptr);
  if (window && opt.samples < 0) {
    // Software GL (llvmpipe under Xvfb or in a VM) pays 3× per frame for MSAA: drop it there.
    glfwMakeContextCurrent(window);
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::string rs = r ? r : "";
    if (rs.find("llvmpipe") != std::string::npos || rs.find("softpipe") != std::string::npos) {
      glfwMakeContextCurrent(nullptr);
      glfwDestroyWindow(window);
      glfwWindowHint(GLFW_SAMPLES, 0);
      window = glfwCreateWindow(opt.width, opt.height, "beadpack — frictionless bead packs", nullptr, nullptr);
    }
  }
  if (!window) {
    glfwWindowHint(GLFW_SAMPLES, 0);
    window = glfwCreateWindow(opt.width, opt.height, "beadpack — frictionless bead packs", nullptr, nullptr);
  }
  if (!window) {
    std::fprintf(stderr, "beadpack-gui: cannot open an OpenGL 3.3 window (%s); without a display use `beadpack render`\n",
                 glfwError.c_str());
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(automation ? 0 : 1);

  int rc = 0;
  {
    std::unique_ptr<render::GlRenderer> renderer;
    try {
      renderer = std::make_unique<render::GlRenderer>(glLoader);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "beadpack-gui: %s\n", e.what());
      glfwDestroyWindow(window);
      glfwTerminate();
      return 2;
    }
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the teacher's folder
    ImGui::StyleColorsLight();
    ImGui::GetStyle().FrameRounding = 3;
    loadFonts();
    app.baseStyle = ImGui::GetStyle();
    app.setScale(float(opt.scale));
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    app.lesson->Start();
    if (opt.paused) app.lesson->setPlaying(false);
    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window, &fbw, &fbh);
    if (!opt.record.empty()) app.startRecording(opt.record, fbw, fbh);

    const auto t0 = std::chrono::steady_clock::now();
    long frame = 0;
    bool counting = opt.waitReady <= 0;  // automation: count frames from when the lesson is ready
    auto tCount = t0;
    double lastX = 0, lastY = 0;
    glfwGetCursorPos(window, &lastX, &lastY);
    while (!glfwWindowShouldClose(window)) {
      // ---- input ----
      glfwPollEvents();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      ImGuiIO& io = ImGui::GetIO();
      if (!io.WantTextInput) {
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
      glfwGetFramebufferSize(window, &fbw, &fbh);
      if (fbw <= 0 || fbh <= 0) {  // minimised
        glfwWaitEventsTimeout(0.1);
        ImGui::EndFrame();
        continue;
      }
      // ---- step: the one sync point with the worker ----
      app.lesson->Step();

      // ---- draw: the lesson's frame description through beadpack's renderer ----
      // The panel grows with the UI scale, up to 40 % of the window.
      const float panelW = std::min(420.0f * app.scale * sxEarly(window, fbw), (app.scale > 1 ? 0.4f : 0.32f) * float(fbw));
      const float statusH = 30 * app.scale;
      gui::DrawContext ctx;
      ctx.width = fbw, ctx.height = fbh;
      ctx.area = {panelW + 8, 6, float(fbw) - panelW - 14, float(fbh) - statusH - 10};
      ctx.fontSize = std::clamp(float(fbh) / 900.0f * 14.0f, 11.0f, 22.0f) * app.scale;
      ctx.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double mx = 0, my = 0;
      glfwGetCursorPos(window, &mx, &my);
      int ww = 1, wh = 1;
      glfwGetWindowSize(window, &ww, &wh);
      const float sx = float(fbw) / float(std::max(1, ww)), sy = float(fbh) / float(std::max(1, wh));
      if (!io.WantCaptureMouse) {
        gui::MouseInput m;
        m.x = float(mx) * sx, m.y = float(my) * sy;
        m.dx = float(mx - lastX) * sx, m.dy = float(my - lastY) * sy;
        m.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        m.pressed = ImGui::IsMouseClicked(0);
        m.wheel = io.MouseWheel;
        app.lesson->Mouse(m, ctx);
      }
      lastX = mx, lastY = my;
      render::Frame f;
      f.width = fbw, f.height = fbh;
      f.background = {0.92f, 0.92f, 0.94f, 1};
      try {
        app.lesson->Draw(f, ctx);
      } catch (const std::exception& e) {
        f.text({ctx.area.x + 20, ctx.area.y + 40}, std::string("cannot draw: ") + e.what(), 16, {0.8f, 0.1f, 0.1f, 1});
      }
      std::string status = (app.lesson->playing() ? "▶ running   " : "❚❚ paused   ") + app.lesson->Status();
      f.text({ctx.area.x + 6, float(fbh) - 10}, status, ctx.fontSize, {0.2f, 0.2f, 0.2f, 1}, 0, 1);
      glViewport(0, 0, fbw, fbh);
      glClearColor(0.92f, 0.92f, 0.94f, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      try {
        renderer->draw(f);
      } catch (const std::exception& e) {
        app.errors.push_back(std::string("renderer: ") + e.what());
      }

      // ---- UI ----
      drawPanel(app, panelW / sx, float(wh));
      drawHelp(app);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      // ---- screenshot / recording (the back buffer, UI included) ----
      if (automation && !counting) {
        const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (app.lesson->Ready() || waited >= opt.waitReady) {
          counting = true;
          tCount = std::chrono::steady_clock::now();
          if (!app.lesson->Ready()) std::fprintf(stderr, "beadpack-gui: warning: lesson not ready after %.0f s\n", waited);
        }
      }
      if (!automation || counting) ++frame;
      const bool last = automation && frame >= opt.frames;
      if (app.screenshotRequested || (last && !opt.screenshot.empty())) {
        std::string path = last && !opt.screenshot.empty() ? opt.screenshot : app.nextName(".png");
        try {
          render::writePng(path, readWindow(fbw, fbh, false));
          app.message = "saved " + path;
        } catch (const std::exception& e) {
          if (automation) {
            std::fprintf(stderr, "beadpack-gui: error: %s\n", e.what());
            rc = 2;
          }
          app.errors.push_back(e.what());
        }
        app.screenshotRequested = false;
      }
      if (app.movie) {
        try {
          app.recordFrame(fbw, fbh);
        } catch (const std::exception& e) {
          app.errors.push_back(std::string("recording: ") + e.what());
          app.movie->abort();
          app.movie.reset();
        }
      }
      glfwSwapBuffers(window);
      if (last) {
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tCount).count();
        std::fprintf(stderr, "beadpack-gui: lesson %s, %ld frames in %.2f s (%.1f fps), %dx%d, %s\n", app.lessonName.c_str(),
                     frame, s, double(frame) / s, fbw, fbh, app.lesson->Status().c_str());
        std::fprintf(stderr, "beadpack-gui: layout: help_visible=%d panel_overflow_x=%.0f panel_overflow_y=%.0f scale=%.2f\n",
                     int(app.layout.helpVisible), app.layout.overflowX, app.layout.overflowY, app.scale);
        break;
      }
    }
    app.stopRecording();
    app.lesson->stopWorker();
    app.lesson.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return rc;
}
