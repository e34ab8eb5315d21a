// Lessons of beadpack-gui (Box2D samples style): each lesson is a class derived from Lesson
// with Step / DrawControls / Reset / Draw, and registers itself with one line:
//
//   static int reg = registerLesson("shear", "Shear a bead pack", [] { return make<ShearLesson>(); });
//
// The base class owns the lesson's worker thread (SimThread) and handles play / pause /
// single step; Step() is the one sync point where the UI takes the worker's latest frame data.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "beadpack/contact.h"
#include "beadpack/io/run_file.h"
#include "beadpack/render/frame.h"
#include "presets.h"
#include "sim_thread.h"

namespace bp::gui {

/// Bad input for a lesson: unknown key, malformed or out-of-range value, unusable preset. One line.
struct SettingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A run file a lesson shows: its path, its data and the contact law of its material.
struct LessonRunFile {
  std::string path;
  io::RunData run;
  std::unique_ptr<ContactLaw> law;
};
/// Reads `path` into r (io::readUsableRunFile when `usable`: its values checked; else
/// io::readRunFile); SettingError "file: <why>" (one line) if it cannot be read.
void readLessonRunFile(LessonRunFile& r, const std::string& path, bool usable);

/// `key=value` settings of a lesson, in the order Set() should take them.
using SettingList = std::vector<std::pair<std::string, std::string>>;

/// A number as settings text: the shortest form that reads back exactly.
inline std::string settingNumber(double x) { return app::shortestNumber(x); }
/// A float setting (orbit, zoom): the shortest form that reads back as the same float.
inline std::string settingNumber(float x) {
  char buf[32];
  for (int digits = 6; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, double(x));
    if (std::strtof(buf, nullptr) == x) break;
  }
  return buf;
}
inline std::string settingBool(bool b) { return b ? "on" : "off"; }

/// Where and how large the lesson draws this frame.
struct DrawContext {
  int width = 0, height = 0;  ///< framebuffer [px] (the Frame's size)
  render::Rect area;          ///< the lesson's part of the window (right of the control panel) [px]
  float fontSize = 14;        ///< tick-label size [px]
  double time = 0;            ///< wall-clock seconds since start (animations)
};

/// Mouse state over the lesson area, this frame (only when ImGui does not want the mouse).
struct MouseInput {
  float x = 0, y = 0;     ///< cursor [px]
  float dx = 0, dy = 0;   ///< motion since last frame [px]
  bool left = false;      ///< left button held
  bool pressed = false;   ///< left button went down this frame
  float wheel = 0;        ///< scroll steps this frame
};

class Lesson {
 public:
  virtual ~Lesson() = default;
  /// Fills settings from a preset before Start (throws SettingError).
  virtual void ApplyPreset(const app::Preset& p) = 0;
  /// One `key=value` setting before Start (throws SettingError naming the key).
  virtual void Set(const std::string& key, const std::string& value) = 0;
  /// "key — meaning" lines for --help, F1 and errors.
  virtual std::string Keys() const = 0;
  /// The lesson's chosen settings as `key=value` pairs that Set() takes back, so that
  /// Set(k, v) for each pair on a fresh lesson reproduces them (File → Save settings).
  virtual SettingList Settings() const = 0;
  /// Starts the worker with the current settings: by default a loop of Tick() on the worker
  /// thread, then Reset() posts the first job.
  virtual void Start() {
    sim_.start([this] { Tick(); });
    Reset();
  }
  /// Per frame, UI thread: take the worker's newest data (the sync point). Never blocks.
  virtual void Step() = 0;
  /// The lesson's ImGui controls (inside the control panel).
  virtual void DrawControls() = 0;
  /// Restart the simulation with the current settings.
  virtual void Reset() = 0;
  /// Describe this frame for the renderer (scenes, plots, text) inside ctx.area.
  virtual void Draw(render::Frame& f, const DrawContext& ctx) = 0;
  /// Mouse over the lesson area (orbit, zoom, dragging).
  virtual void Mouse(const MouseInput&, const DrawContext&) {}
  /// True once the lesson shows what it is about (shear: procedure O done); --wait-ready.
  virtual bool Ready() const { return true; }
  /// One line for the status bar (phase, steps/s).
  virtual std::string Status() const { return {}; }

  // Play / pause / single step, common to all lessons.
  void setPlaying(bool p) { sim_.setPlaying(p); }
  bool playing() const { return sim_.playing(); }
  void singleStep() { sim_.requestStep(); }
  /// Stops the worker (before destruction of the derived members).
  void stopWorker() { sim_.stop(); }

 protected:
  /// One turn of the worker's loop (worker thread), for the default Start.
  virtual void Tick() {}

  SimThread sim_;
};

struct LessonEntry {
  std::string name;   ///< "shear" (the --lesson name)
  std::string title;  ///< "Shear a bead pack"
  std::function<std::unique_ptr<Lesson>()> create;
};
/// Registers a lesson; returns its index (use: static int reg = registerLesson(...)).
int registerLesson(const std::string& name, const std::string& title, std::function<std::unique_ptr<Lesson>()> create);
/// All registered lessons, in registration order (sorted by name for determinism).
const std::vector<LessonEntry>& lessons();
/// The entry of a lesson, or nullptr.
const LessonEntry* findLesson(const std::string& name);
/// "shear, slider, collision".
std::string lessonNames();

/// The Help window of a lesson: what to look for, and three questions for the class.
struct LessonHelp {
  std::string look;          ///< "What to look for" (a paragraph)
  std::string questions[3];  ///< three questions for the class
};
/// The help of a lesson by name (every registered lesson has one; empty for an unknown name).
LessonHelp lessonHelp(const std::string& name);

/// printf into a std::string.
template <class... A>
std::string fmt(const char* f, A... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

// ---- value parsing for Set (throw SettingError with the key named) ----
double parseNumber(const std::string& key, const std::string& v, double lo, double hi);
long long parseInteger(const std::string& key, const std::string& v, long long lo, long long hi);
/// A setting that is a run-description parameter (its schema key `parameter`, e.g. "tau_step"
/// for the lesson's dtau): a finite number inside the parameter's range (bp::parameterRange,
/// the CLI's and the presets' check), whole where the parameter is.
double parseParameter(const std::string& key, const char* parameter, const std::string& v);
bool parseBool(const std::string& key, const std::string& v);
/// One of the choices (exact), else SettingError listing them.
std::string parseChoice(const std::string& key, const std::string& v, const std::vector<std::string>& choices);

}  // namespace bp::gui
