// Lesson "analogy" — the packing and its slider side by side (paper §III E 3, Fig. 12).
// The packing shears live (the shear lesson's simulation, shear_sim.h: procedure O, then D);
// beside it the equivalent slider of Fig. 12(b) — rise of slope μ_S over f = μ_D/μ_S of the
// wavelength, then a drop of μ_D λ — is pushed by a piston whose travel follows the packing's
// strain, x = γ λ / γ_period. The frame is the `analogy` view of the renderer
// (render::addAnalogyPanels), so the lesson and `beadpack render --view analogy` draw the same.
//
// μ_S and μ_D of the equivalent profile: the values the user sets, or by default the paper's
// fits at the lesson's N and I — μ_stat = 0.091 + 2.87/√N (Eqs. 20–21) and μ* = 0.101 + 0.40
// I^0.38 (Eq. 12, Table V) — so that changing N and I changes f and the profile as the paper
// found. They are not measured by this lesson's short run (the title says which is shown).
//
// Driven by a run file (`--set file=RUN.h5`: procedure D, or Q — athermal quasistatic
// shear, I = 0 — as `beadpack quasistatic` writes it), the lesson replays the file instead:
// the piston follows the file's strain, μ_D is the run's μ of `beadpack analyze` (the shared
// analysis, app/analysis.h), and the strain → travel map is phased on the series' stress
// drops exactly as `beadpack render --view analogy` does (render::chooseStrainToTravel), so
// each stress drop of a Q run — a plastic rearrangement at I = 0 — is one fall of the slider.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <thread>

#include <imgui.h>

#include "analysis.h"
#include "beadpack/io/run_file.h"
#include "beadpack/reference/paper.h"
#include "beadpack/render/analogy.h"
#include "beadpack/render/views.h"
#include "beadpack/toymodel/experiments.h"
#include "beadpack/toymodel/profile.h"
#include "beadpack/toymodel/slider_frame.h"
#include "gui_util.h"
#include "lesson.h"
#include "run_common.h"
#include "shear_sim.h"

namespace bp::gui {

namespace {

struct AnalogySettings {
  ShearSettings shear;              ///< the packing (N, I, ...); see shear_sim.h
  std::string profile = "equivalent";  ///< equivalent | sawtooth (H = μ_D λ) | sine (H = μ_D λ)
  double muStatic = 0;              ///< μ_S of the equivalent profile [-]; 0: paper's μ_stat(N)
  double muDynamic = 0;             ///< μ_D [-]; 0: paper's μ*(I)
  double strainPeriod = 0.1;        ///< strain per slider wavelength γ_period [-] (stress drops come every ~0.05–0.2 at N ~ 300)
  bool strainPeriodSet = false;     ///< file mode: use strainPeriod, not the drops' mean spacing
  std::string file;                 ///< a run file to replay instead of simulating ("" = live)
  double replaySpeed = 1;           ///< file mode: 1 = one slider wavelength every 2 s [-]; 0.25..4
};

/// A run file replayed by the lesson: its series and snapshots, the analysis's μ, the drops.
struct AnalogyRun : LessonRunFile {
  double mu = 0;                   ///< μ of `beadpack analyze` (0: too few samples to analyse)
  bool steady = false;             ///< analyze detected a steady part (else μ is over its fallback window)
  std::vector<double> dropStrains; ///< strains of the stress drops (render::analogyStressDrops)
};

/// Reads and analyses a run file for the lesson; SettingError (one line) if it cannot be
/// read, is not a sheared run (D, Q or imported), or has no snapshot to show.
std::shared_ptr<AnalogyRun> loadAnalogyRun(const std::string& path) {
  auto r = std::make_shared<AnalogyRun>();
  readLessonRunFile(*r, path, true);
  const std::string& proc = r->run.params.control.procedure;
  if (proc != "D" && proc != "Q" && proc != "imported")
    throw SettingError("file: " + path + " is a procedure-" + proc + " run; the analogy needs a sheared one (D or Q)");
  if (r->run.snapshots.empty() || r->run.series.size() < 3)
    throw SettingError("file: " + path + " needs snapshots and a series (shear with --snapshot-every-strain)");
  try {
    app::AnalysisOptions o;
    o.microstructure = false;
    const analysis::SteadyState st = app::analyzeRun(r->run, path, o).steady.value();  // D, Q or imported: sheared
    r->mu = st.mu.mean;
    r->steady = st.window.detected;
  } catch (const std::exception&) {
    r->mu = 0;  // too few samples to analyse: μ_D from the paper at the run's I (the note says so)
  }
  std::vector<double> mu;
  for (const Sample& s : r->run.series) mu.push_back(render::shearStressRatio(s));
  for (const analysis::StressDrop& k : render::analogyStressDrops(mu))
    r->dropStrains.push_back(r->run.series[k.begin].strain);
  return r;
}

/// The slider chosen for the settings (equivalent, or a profile with the same μ_D).
struct SliderChoice {
  std::shared_ptr<const toy::Profile> profile;
  double muStatic = 0, muDynamic = 0;
  std::string note;
};

SliderChoice chooseSlider(const AnalogySettings& s, const AnalogyRun* file = nullptr) {
  SliderChoice c;
  const unsigned n = file ? file->run.params.cell.n : s.shear.run.cell.n;
  c.muStatic = s.muStatic > 0 ? s.muStatic : render::paperStaticFriction(n);
  // A Q run is the limit I = 0 (Eq. 12 gives μ0* there).
  const double inertia = file ? (file->run.params.control.procedure == "Q" ? 0.0 : file->run.params.control.inertia) : s.shear.run.control.inertia;
  c.muDynamic = s.muDynamic > 0 ? s.muDynamic : render::paperDynamicFriction(inertia);
  std::string src = std::string("μ_S ") + (s.muStatic > 0 ? "set" : "from Eq. 20") + ", μ_D ";
  if (s.muDynamic > 0) src += "set";
  else if (file && file->mu > 0)
    c.muDynamic = file->mu, src += "of the run";  // analyze's μ; the panel says whether a steady part was found
  else src += "from Eq. 12";
  toy::ProfileDef pd;
  pd.wavelength = 1;
  if (s.profile == "equivalent") {
    if (c.muDynamic > c.muStatic) {
      // Fast flow: μ* above μ_stat; the equivalent profile would need f > 1. Show f = 1.
      pd.kind = "sawtooth";
      pd.height = c.muDynamic;
      c.note = "f clipped to 1 (μ_D > μ_S); " + src;
    } else {
      pd.kind = "equivalent";
      pd.muStatic = c.muStatic;
      pd.muDynamic = c.muDynamic;
      c.note = "equivalent slider; " + src;
    }
  } else {
    pd.kind = s.profile;
    pd.height = c.muDynamic;  // H/λ = μ_D for both one-hump profiles
    c.note = s.profile + ", H/λ = μ_D (not the equivalent); " + src;
  }
  c.profile = toy::makeProfile(pd);
  return c;
}

/// What the UI receives from the worker at the sync point.
struct AnalogyFrameData {
  bool valid = false;
  std::shared_ptr<const render::SnapshotView> view;
  std::vector<Sample> series;
  render::SliderHistory history;
  toy::SliderFrame slider;
  render::AnalogyData analogy;  ///< history pointer set on the UI side
  render::RunInfo info;
  std::string phase, status;
  double strain = 0, strainEnd = 0;
};

class AnalogyLesson : public Lesson {
 public:
  AnalogyLesson() {
    pending_.shear.run.cell.n = 300;
    pending_.shear.stepsPerTick = 200;
    pending_.shear.run.control.targetStrain = 1.0;
    view_.forceThreshold = 1;
  }
  ~AnalogyLesson() override { stopWorker(); }

  void ApplyPreset(const app::Preset& p) override { applyShearPreset(pending_.shear, p); }

  void Set(const std::string& k, const std::string& v) override {
    if (setShearSetting(pending_.shear, k, v)) return;
    if (k == "profile") pending_.profile = parseChoice(k, v, {"equivalent", "sawtooth", "sine"});
    else if (k == "mu_static") pending_.muStatic = parseNumber(k, v, 0, 2);
    else if (k == "mu_dynamic") pending_.muDynamic = parseNumber(k, v, 0, 2);
    else if (k == "strain_period") pending_.strainPeriod = parseNumber(k, v, 1e-3, 10), pending_.strainPeriodSet = true;
    else if (k == "file") {
      file_ = v.empty() ? nullptr : loadAnalogyRun(v);
      pending_.file = v;
    } else if (k == "replay_speed") pending_.replaySpeed = parseNumber(k, v, 0.25, 4);
    else if (k == "orbit") view_.orbit = float(parseNumber(k, v, -360, 360));
    else if (k == "zoom") view_.zoom = float(parseNumber(k, v, 0.2, 5));
    else if (k == "camera") {
      if (!render::parseCameraPreset(v, view_.camera))
        throw SettingError("camera: unknown value '" + v + "' (choose oblique, front, side, top)");
    } else
      throw SettingError("unknown key '" + k + "' for lesson analogy (keys: " + std::string(kShearKeys) +
                         ", profile, mu_static, mu_dynamic, strain_period, file, replay_speed, camera, orbit, zoom)");
  }

  SettingList Settings() const override {
    SettingList l = shearSettingList(pending_.shear);
    l.push_back({"profile", pending_.profile});
    l.push_back({"mu_static", settingNumber(pending_.muStatic)});
    l.push_back({"mu_dynamic", settingNumber(pending_.muDynamic)});
    // In file mode the period comes from the run's drops unless it was set: save it only then.
    if (pending_.file.empty() || pending_.strainPeriodSet)
      l.push_back({"strain_period", settingNumber(pending_.strainPeriod)});
    if (!pending_.file.empty()) {
      l.push_back({"file", std::filesystem::absolute(pending_.file).string()});
      l.push_back({"replay_speed", settingNumber(pending_.replaySpeed)});
    }
    l.push_back({"camera", render::cameraPresetName(view_.camera)});
    l.push_back({"orbit", settingNumber(float(std::remainder(view_.orbit, 360.0f)))});
    l.push_back({"zoom", settingNumber(view_.zoom)});
    return l;
  }

  std::string Keys() const override {
    const auto& k1 = reference::kTable5[0];  // Eq. 12 with Table V's κ1 row, as render's paperDynamicFriction
    return std::string(kShearKeys) +
           " (as in lesson shear),\n" +
           fmt("profile (equivalent|sawtooth|sine), mu_static (μ_S, 0 = paper's %.3f + %.2f/√N, Eq. 20),\n",
               reference::kEq20MuInf, reference::kEq20D) +
           fmt("mu_dynamic (μ_D, 0 = paper's %.3f + %.2f I^%.2f, Eq. 12), strain_period (strain per slider wavelength),\n",
               k1.p0, k1.c, k1.a) +
           "file (a D or Q run file to replay instead of simulating: μ_D is its μ of analyze, each stress drop a fall),\n"
           "replay_speed (file: 0.25..4, 1 = one slider wavelength every 2 s),\n"
           "camera (oblique|front|side|top), orbit (deg), zoom";
  }

  void Reset() override {
    AnalogySettings s = pending_;
    std::shared_ptr<const AnalogyRun> file = s.file.empty() ? nullptr : file_;
    SliderChoice c;
    render::StrainToTravel map;
    try {
      c = chooseSlider(s, file.get());
      map.strain0 = 0;  // live: the gas is not sheared during O, γ starts at 0 with D
      map.strainPeriod = s.strainPeriod;
      map.wavelength = c.profile->wavelength();
      if (file)  // as `beadpack render --view analogy`: period and phase from the file's drops
        map = render::chooseStrainToTravel(file->dropStrains, file->run.series.front().strain,
                                           s.strainPeriodSet ? s.strainPeriod : 0, s.strainPeriod,
                                           c.profile->wavelength(), c.profile->stats().lowestX,
                                           render::crestPosition(*c.profile));
    } catch (const std::invalid_argument& e) {
      error_ = e.what();
      return;
    }
    error_.clear();
    settings_ = s;
    sim_.post([this, s, c, map, file] {
      fileW_ = file;
      if (file) {
        run_ = ShearRun{};
        cursor_ = file->run.series.front().strain;
        lastTick_ = std::chrono::steady_clock::now();
        snapIndex_ = size_t(-1);
      } else {
        run_.reset(s.shear);
      }
      speedW_ = s.replaySpeed;
      slider_ = std::make_unique<render::AnalogySlider>(c.profile, toy::defaultSliderDef(), map);
      choice_ = c;
      publish(true);
    });
  }

  void Step() override { data_.take(shown_); }

  bool Ready() const override { return shown_.valid && shown_.phase != "O"; }

  std::string Status() const override { return shown_.valid ? shown_.status : "preparing the gas..."; }

  void DrawControls() override {
    ImGui::TextWrapped("Left: a frictionless bead pack sheared at constant I. Right: its equivalent slider, "
                       "pushed by a piston that travels as the packing shears. Shear stress ↔ push, "
                       "σ22 ↔ weight, strain ↔ travel, volume ↔ height, rearrangement ↔ fall.");
    ImGui::Separator();
    ImGui::Text("Packing and slider (applied on Reset)");
    const bool fromFile = !pending_.file.empty();
    if (fromFile) ImGui::BeginDisabled();  // the file's N and I
    int n = int(pending_.shear.run.cell.n);
    if (ImGui::SliderInt("N beads", &n, int(kMinBeads), 1000)) pending_.shear.run.cell.n = unsigned(n);
    float inertia = float(pending_.shear.run.control.inertia);
    if (ImGui::SliderFloat("I inertial no.", &inertia, 0.001f, 0.3f, "%.4f", ImGuiSliderFlags_Logarithmic))
      pending_.shear.run.control.inertia = inertia;
    if (fromFile) ImGui::EndDisabled();
    const char* kinds[] = {"equivalent", "sawtooth", "sine"};
    int kind = 0;
    for (int i = 0; i < 3; ++i)
      if (pending_.profile == kinds[i]) kind = i;
    if (ImGui::Combo("profile", &kind, kinds, 3)) pending_.profile = kinds[kind];
    float muS = float(pending_.muStatic), muD = float(pending_.muDynamic), per = float(pending_.strainPeriod);
    if (ImGui::SliderFloat("μ_S (0: paper)", &muS, 0.0f, 0.5f, "%.3f")) pending_.muStatic = muS;
    if (ImGui::SliderFloat("μ_D (0: paper)", &muD, 0.0f, 0.5f, "%.3f")) pending_.muDynamic = muD;
    if (ImGui::SliderFloat("strain per λ", &per, 0.005f, 0.5f, "%.3f", ImGuiSliderFlags_Logarithmic))
      pending_.strainPeriod = per, pending_.strainPeriodSet = true;
    // What the pending settings give, before Reset: f and the profile change with N and I.
    if (!pending_.file.empty())
      ImGui::TextWrapped("Replaying %s (procedure %s, N = %u): the piston follows its strain; each stress drop of "
                         "the series is a fall of the slider.",
                         pending_.file.c_str(), file_ ? file_->run.params.control.procedure.c_str() : "?",
                         file_ ? file_->run.params.cell.n : 0u);
    if (file_ && !pending_.file.empty() && pending_.muDynamic <= 0)
      ImGui::TextWrapped("μ_D = %.4f: the run's μ of `beadpack analyze`%s.", file_->mu,
                         file_->steady ? "" : " (no steady part detected: over analyze's fallback window)");
    try {
      SliderChoice c = chooseSlider(pending_, pending_.file.empty() ? nullptr : file_.get());
      ImGui::TextWrapped("μ_S = %.3f   μ_D = %.3f   f = μ_D/μ_S = %.2f", c.muStatic, c.muDynamic,
                  std::min(1.0, c.muDynamic / c.muStatic));
      ImGui::TextWrapped("%s, λ = %.3g", profileLabel(*c.profile).c_str(), c.profile->wavelength());
    } catch (const std::exception& e) {
      ImGui::TextColored({0.9f, 0.2f, 0.2f, 1}, "%s", e.what());
    }
    if (ImGui::Button("Apply & reset (R)")) Reset();
    sameLineIfFits("Skip to shear");
    if (ImGui::Button("Skip to shear")) sim_.post([this] { run_.skipO = true; });
    int spt = pending_.shear.stepsPerTick;
    if (ImGui::SliderInt("speed (steps/tick)", &spt, 1, 5000, "%d", ImGuiSliderFlags_Logarithmic)) {
      pending_.shear.stepsPerTick = spt;
      sim_.post([this, spt] { run_.s.stepsPerTick = spt; });
    }
    if (!error_.empty()) ImGui::TextColored({0.9f, 0.2f, 0.2f, 1}, "%s", error_.c_str());
    ImGui::Separator();
    ImGui::TextWrapped("As N grows, μ_S → μ_D: f → 1 and the profile tends to the sawtooth (paper Table VII).");
  }

  void Draw(render::Frame& f, const DrawContext& ctx) override {
    const float fs = ctx.fontSize;
    const render::Rect A = ctx.area;
    AnalogyFrameData& d = shown_;
    if (!d.valid || !d.view) {
      placeholder(f, A, "Packing and slider", "building the gas...", fs);
      return;
    }
    d.analogy.history = &d.history;
    render::FrameData data;
    data.info = d.info;
    data.snapshot = d.view.get();
    data.series = d.series;
    data.strain = d.strain;
    data.strainEnd = d.strainEnd;
    data.slider = &d.slider;
    data.analogy = &d.analogy;
    render::addAnalogyPanels(f, A, data, view_, fs);
    if (d.phase == "O")
      // Two short lines centred in the packing half (one long line ran off its left edge at 1024 px).
      for (int line = 0; line < 2; ++line)
        f.text({A.x + A.w / 4, A.y + 0.5f * A.h + (float(line) - 0.5f) * 1.4f * fs},
               line == 0 ? "procedure O: compressing the gas" : "(shearing starts when it is packed)", 1.1f * fs, kGrey, 0.5f, 0.5f);
  }

 private:
  // ---- worker side ----
  void Tick() override {
    if (fileW_) return tickFile();
    if (!run_.sys) return;
    run_.tick();
    if (run_.phase != 'O' && slider_) slider_->follow(run_.sys->shearStrain());
    if (run_.finished) sim_.setPlaying(false);
    publish(!sim_.playing() || run_.finished);
  }

  /// File mode: the strain cursor advances one slider wavelength (γ_period of strain) every
  /// 2 s at speed 1; the piston follows it; the run ends at the series' last strain.
  void tickFile() {
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::min(0.25, std::chrono::duration<double>(now - lastTick_).count());
    lastTick_ = now;
    const std::vector<Sample>& S = fileW_->run.series;
    if (!slider_) return;
    const double period = slider_->mapping().strainPeriod;
    cursor_ = std::min(S.back().strain, cursor_ + dt * speedW_ * period / 2);
    slider_->follow(cursor_);
    const bool end = cursor_ >= S.back().strain;
    if (end) sim_.setPlaying(false);
    publish(!sim_.playing() || end);
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
  }

  void publish(bool force) {
    if (fileW_) return publishFile(force);
    if (!run_.publishDue(force) || !slider_) return;
    System& sys = *run_.sys;
    AnalogyFrameData d;
    d.valid = true;
    d.view = std::make_shared<render::SnapshotView>(render::analyseSnapshot(takeSnapshot(sys), sys.contactLaw(), 20, true));
    d.series = run_.series;
    fillSlider(d);
    d.phase = std::string(1, run_.phase);
    d.info = {sys.size(), run_.s.run.control.inertia, run_.s.run.material.kappa, run_.s.run.material.zeta, d.phase};
    d.strain = sys.shearStrain();
    d.strainEnd = std::max(d.strain, std::min(run_.s.run.control.targetStrain, d.strain + 0.25));
    d.status = run_.status() + fmt("   |   %.0f steps/s", run_.stepsPerSecond);
    data_.publish(std::move(d));
  }

  /// The slider half of a frame (live and file mode alike): its history, drawing and analogy.
  void fillSlider(AnalogyFrameData& d) const {
    d.history = slider_->history();
    d.slider = toy::buildSliderFrame(slider_->slider());
    d.analogy.mapping = slider_->mapping();
    d.analogy.muStatic = choice_.muStatic;
    d.analogy.muDynamic = choice_.muDynamic;
    d.analogy.slider = choice_.note;
  }

  /// File mode's frame: the series up to the cursor, the last snapshot at or before it.
  void publishFile(bool force) {
    if (!run_.publishDue(force) || !slider_) return;
    const AnalogyRun& fr = *fileW_;
    const io::RunData& run = fr.run;
    size_t k = 0;
    while (k + 1 < run.snapshots.size() && run.snapshots[k + 1].strain <= cursor_ + 1e-12) ++k;
    if (k != snapIndex_ || !snapView_) {
      snapView_ = std::make_shared<render::SnapshotView>(render::analyseSnapshot(run.snapshots[k], *fr.law, 20, true));
      snapIndex_ = k;
    }
    AnalogyFrameData d;
    d.valid = true;
    d.view = snapView_;
    for (const Sample& s : run.series)
      if (s.strain <= cursor_ + 1e-12) d.series.push_back(s);
    fillSlider(d);
    d.phase = run.params.control.procedure;
    d.info = {run.params.cell.n, run.params.control.procedure == "Q" ? 0.0 : run.params.control.inertia, run.params.material.kappa, run.params.material.zeta,
              d.phase};
    d.strain = cursor_;
    d.strainEnd = run.series.back().strain;
    const bool end = cursor_ >= run.series.back().strain;
    d.status = fmt("analogy replay %s (procedure %s): γ = %.4f of %.4f, snapshot %zu/%zu, %zu stress drops, speed %.2g×%s",
                   fr.path.c_str(), run.params.control.procedure.c_str(), cursor_, run.series.back().strain, k + 1,
                   run.snapshots.size(), fr.dropStrains.size(), speedW_, end ? ", end of run" : "");
    data_.publish(std::move(d));
  }

  AnalogySettings pending_, settings_;  // UI: chosen / last applied
  std::shared_ptr<const AnalogyRun> file_;  // UI: the file of settings (read at Set)
  render::ViewDef view_;
  std::string error_;
  AnalogyFrameData shown_;  // UI copy
  Latest<AnalogyFrameData> data_;
  ShearRun run_;            // worker only
  std::unique_ptr<render::AnalogySlider> slider_;  // worker only
  SliderChoice choice_;     // worker only
  std::shared_ptr<const AnalogyRun> fileW_;  // worker only: file mode's run (null: live)
  double cursor_ = 0, speedW_ = 1;           // worker only: file mode's strain cursor, speed
  std::chrono::steady_clock::time_point lastTick_{};
  size_t snapIndex_ = size_t(-1);
  std::shared_ptr<const render::SnapshotView> snapView_;
};

int reg = registerLesson("analogy", "Packing and slider side by side",
                         [] { return std::unique_ptr<Lesson>(new AnalogyLesson); });

}  // namespace

}  // namespace bp::gui
