// Lesson "replay" — a recorded run file (procedure D, S, O, or imported from LAMMPS) played
// back: the packing (or its force chains) and the velocity profile of the current snapshot,
// built by the renderer's panels (render/views.h), and μ, Φ against strain with a cursor at
// the current snapshot. A time slider scrubs, play/pause, speed 0.25×–4×, loop. This is how
// the regimes too slow to simulate live (low I, large N, procedure S) reach the classroom.
//
//   beadpack-gui RUN.h5                      (opens this lesson on the file)
//   beadpack-gui --lesson replay --set file=RUN.h5 --set replay_speed=4 --set loop=off
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include <imgui.h>

#include "beadpack/contact.h"
#include "beadpack/io/run_file.h"
#include "beadpack/render/plot.h"
#include "beadpack/render/views.h"
#include "gui_util.h"
#include "lesson.h"
#include "run_common.h"

namespace bp::gui {

namespace {

/// Playback rate at speed 1× [snapshots per wall-clock second].
constexpr double kSnapshotsPerSecond = 4;

using ReplayFile = LessonRunFile;

/// Reads a run file for replay; SettingError (one line) if it cannot be read or has no snapshot.
std::shared_ptr<ReplayFile> loadReplay(const std::string& path) {
  auto r = std::make_shared<ReplayFile>();
  readLessonRunFile(*r, path, false);
  if (r->run.snapshots.empty())
    throw SettingError("file: " + path + " has no snapshots to replay (shear with --snapshot-every-strain, or a packing)");
  return r;
}

class ReplayLesson : public Lesson {
 public:
  ~ReplayLesson() override { stopWorker(); }
  void ApplyPreset(const app::Preset& p) override {
    // A preset (or settings file) made for this lesson ([gui] lesson = "replay") brings only
    // [gui.settings]; any other preset is for a simulation.
    if (p.gui.lesson != "replay")
      throw SettingError("the replay lesson plays a run file and takes no preset (use --set file=RUN.h5)");
  }
  SettingList Settings() const override {
    SettingList l;
    if (file_) l.push_back({"file", std::filesystem::absolute(file_->path).string()});  // loadable from any folder
    l.push_back({"replay_speed", settingNumber(speed_)});
    l.push_back({"loop", settingBool(loop_)});
    l.push_back({"view", forces_ ? "forces" : "packing"});
    l.push_back({"color", render::colorByName(def_.colorBy)});
    return l;
  }
  void Set(const std::string& k, const std::string& v) override {
    if (k == "file") open(v);
    else if (k == "replay_speed") speed_ = parseNumber(k, v, 0.25, 4);
    else if (k == "loop") loop_ = parseBool(k, v);
    else if (k == "view") forces_ = parseChoice(k, v, {"packing", "forces"}) == "forces";
    else if (k == "color") {
      std::string c = parseChoice(k, v, {"velocity", "contacts", "force", "uniform"});
      render::parseColorBy(c, def_.colorBy);
    } else if (k == "snapshot") {
      if (!file_) throw SettingError("snapshot: give --set file=RUN.h5 first");
      pos_ = double(parseInteger(k, v, 0, (long long)file_->run.snapshots.size() - 1));
    } else
      throw SettingError("unknown key '" + k + "' for lesson replay (keys: file, replay_speed, loop, view, color, snapshot)");
  }
  std::string Keys() const override {
    return "file (a run file: D, S, O or imported), replay_speed (0.25..4, 1 = 4 snapshots/s), loop (on|off), "
           "view (packing|forces), color (velocity|contacts|force|uniform), snapshot (index to start at)";
  }
  void Start() override {
    // The worker only turns the single-step key into a count: the replay itself is cheap and
    // runs on the UI thread (one snapshot analysed when the index changes).
    sim_.start([this] {
      if (!sim_.playing()) ++stepRequests_;
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
    });
    last_ = std::chrono::steady_clock::now();
  }
  void Reset() override {
    pos_ = 0;
    ended_ = false;
  }
  bool Ready() const override { return file_ != nullptr; }
  std::string Status() const override {
    if (!file_) return "replay: no run file (File: open one in the panel, or beadpack-gui RUN.h5)";
    const size_t n = file_->run.snapshots.size();
    return fmt("replay %s: snapshot %zu/%zu, γ = %.4f, speed %.2g×%s%s", file_->path.c_str(), index() + 1, n,
               file_->run.snapshots[index()].strain, speed_, loop_ ? ", loop" : "", ended_ ? ", end of run" : "");
  }

  void Step() override {
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::min(0.25, std::chrono::duration<double>(now - last_).count());
    last_ = now;
    if (!file_) return;
    const double last = double(file_->run.snapshots.size() - 1);
    const int steps = stepRequests_.exchange(0);
    if (steps > 0) pos_ = std::min(last, std::floor(pos_ + 1e-9) + steps);
    if (playing()) {
      if (ended_) pos_ = 0, ended_ = false;  // play again from the start
      pos_ += dt * speed_ * kSnapshotsPerSecond;
      if (pos_ > last) {
        if (loop_ && last > 0) pos_ = std::fmod(pos_, last + 1);
        else pos_ = last, ended_ = true, setPlaying(false);
      }
    }
    analyse();
  }

  void DrawControls() override {
    ImGui::TextWrapped("Replay a recorded run: regimes too slow to simulate live (low I, large N, procedure S).");
    ImGui::Separator();
    ImGui::Text("File → Open (a run file .h5)");
    ImGui::SetNextItemWidth(std::max(4 * ImGui::GetFontSize(), ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("Open").x -
                                                                   2 * ImGui::GetStyle().FramePadding.x - ImGui::GetStyle().ItemSpacing.x));
    ImGui::InputText("##path", pathBuf_, sizeof pathBuf_);
    sameLineIfFits("Open");
    if (ImGui::Button("Open")) {
      try {
        open(pathBuf_);
        openError_.clear();
      } catch (const SettingError& e) {
        openError_ = e.what();
      }
    }
    if (!openError_.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.1f, 0.1f, 1));
      ImGui::TextWrapped("%s", openError_.c_str());
      ImGui::PopStyleColor();
    }
    if (!file_) return;
    ImGui::Separator();
    const auto& p = file_->run.params;
    ImGui::TextWrapped("%s: procedure %s, N = %u, κ = %g, ζ = %g%s", file_->path.c_str(), p.control.procedure.c_str(),
                       p.cell.n, p.material.kappa, p.material.zeta,
                       p.control.procedure == "D" ? fmt(", I = %g", p.control.inertia).c_str() : "");
    int k = int(index()), n = int(file_->run.snapshots.size());
    if (ImGui::SliderInt("snapshot", &k, 0, std::max(0, n - 1))) pos_ = k, ended_ = false;
    float sp = float(speed_);
    if (ImGui::SliderFloat("speed ×", &sp, 0.25f, 4.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) speed_ = sp;
    ImGui::Checkbox("loop", &loop_);
    int view = forces_ ? 1 : 0;
    ImGui::RadioButton("packing", &view, 0);
    sameLineIfFits("force chains", true);
    ImGui::RadioButton("force chains", &view, 1);
    forces_ = view == 1;
    ImGui::TextWrapped("1× = %g snapshots/s; drag the view to orbit, wheel to zoom.", kSnapshotsPerSecond);
  }

  void Mouse(const MouseInput& m, const DrawContext&) override {
    if (m.left) def_.orbit += 0.4f * m.dx;
    if (m.wheel != 0) def_.zoom = std::clamp(def_.zoom * std::pow(0.9f, m.wheel), 0.3f, 3.0f);
  }

  void Draw(render::Frame& f, const DrawContext& ctx) override {
    using render::Rect;
    const float fs = ctx.fontSize;
    const Rect A = ctx.area;
    if (!file_ || !view_) {
      panelBackground(f, A);
      placeholder(f, A, "Replay a run file", "open a run file in the panel (File → Open), or start beadpack-gui RUN.h5", fs);
      return;
    }
    const io::RunData& run = file_->run;
    const Snapshot& snap = run.snapshots[index()];
    render::RunInfo info{run.params.cell.n, run.params.control.inertia, run.params.material.kappa, run.params.material.zeta, run.params.control.procedure};
    f.text({A.x + fs, A.y + 1.7f * fs},
           render::titleLine(info, snap.strain) + fmt("   snapshot %zu/%zu", index() + 1, run.snapshots.size()), 1.2f * fs,
           kInk, 0, 1);
    const float top = A.y + 2.6f * fs, gap = 0.5f * fs, H = A.h - 2.6f * fs;
    Rect scene{A.x, top, 0.58f * A.w, 0.56f * H}, prof{scene.x + scene.w + gap, top, A.w - scene.w - gap, scene.h};
    Rect series{A.x, top + scene.h + gap, A.w, H - scene.h - gap};
    panelBackground(f, scene, false);
    panelBackground(f, prof);
    panelBackground(f, series);
    if (forces_) render::addForcePanel(f, scene, *view_, def_, fs, "Force chains, f > 1");
    else render::addPackingPanel(f, scene, *view_, def_, fs, "Packing, coloured by " + std::string(render::colorByName(def_.colorBy)));
    render::addProfilePanel(f, {prof.x + 0.3f * fs, prof.y, prof.w - 0.6f * fs, prof.h}, view_->profile, fs);
    drawSeries(f, {series.x + 0.3f * fs, series.y, series.w - 0.6f * fs, series.h}, snap.strain, fs);
  }

 private:
  std::shared_ptr<ReplayFile> file_;
  std::optional<render::SnapshotView> view_;
  size_t viewIndex_ = size_t(-1);
  render::ViewDef def_;
  double pos_ = 0, speed_ = 1;
  bool loop_ = true, forces_ = false, ended_ = false;
  std::atomic<int> stepRequests_{0};
  std::chrono::steady_clock::time_point last_;
  char pathBuf_[512] = "";
  std::string openError_;

  size_t index() const {
    if (!file_) return 0;
    return std::min(file_->run.snapshots.size() - 1, size_t(std::max(0.0, std::floor(pos_ + 1e-9))));
  }
  void open(const std::string& path) {
    auto r = loadReplay(path);  // throws before anything changes
    file_ = std::move(r);
    view_.reset();
    viewIndex_ = size_t(-1);
    pos_ = 0;
    ended_ = false;
    std::snprintf(pathBuf_, sizeof pathBuf_, "%s", path.c_str());
    analyse();
  }
  void analyse() {
    if (!file_ || index() == viewIndex_) return;
    viewIndex_ = index();
    view_ = render::analyseSnapshot(file_->run.snapshots[viewIndex_], *file_->law, def_.slices, true);
  }
  /// μ and Φ against strain over the whole run, the current snapshot as a vertical cursor.
  void drawSeries(render::Frame& f, const render::Rect& r, double strain, float fs) const {
    const auto& series = file_->run.series;
    if (series.empty()) {
      placeholder(f, r, "μ and Φ against strain", "this run file has no time series (an imported or bare packing)", fs);
      return;
    }
    std::vector<render::StackRow> rows(2);
    rows[0].yLabel = "μ = −σ₁₂/σ₂₂";
    rows[0].curve.color = kBlue;
    rows[1].yLabel = "Φ";
    rows[1].curve.color = kGreen;
    for (const Sample& s : series) {
      rows[0].curve.x.push_back(s.strain), rows[0].curve.y.push_back(s.mu);
      rows[1].curve.x.push_back(s.strain), rows[1].curve.y.push_back(s.phi);
    }
    for (auto& row : rows) {
      row.curve.width = 1.6f;
      row.markers = {strain};
      row.markerColor = kRed;
    }
    double g0 = series.front().strain, g1 = std::max(series.back().strain, file_->run.snapshots.back().strain);
    render::addStackedPlots(f, r, "μ and Φ against strain (red: this snapshot)", "strain γ", g0, g1, rows, fs);
  }
};

int reg = registerLesson("replay", "Replay a run file", [] { return std::make_unique<ReplayLesson>(); });

}  // namespace

}  // namespace bp::gui
