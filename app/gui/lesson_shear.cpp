// Lesson "shear" — Shear a bead pack. Procedure O (a gas compressed isotropically to a
// random close packing) runs first, then procedure D (constant inertial number I) or S
// (stepwise imposed shear stress). The worker thread owns the System; the UI receives a
// ShearData (analysed snapshot, series, band columns, averages) at the sync point.
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "beadpack/analysis/run_analysis.h"
#include "beadpack/procedures.h"
#include "beadpack/reference/paper.h"
#include "beadpack/reference/units.h"
#include "beadpack/render/plot.h"
#include "beadpack/render/views.h"
#include "gui_util.h"
#include "lesson.h"
#include "shear_sim.h"

namespace bp::gui {

namespace {

/// "Show shear bands": the regime of `beadpack demo --bands` that the GUI can run live
/// (docs/bands.md, docs/validation.md): soft beads at low I. The GUI's cell is a cube (the
/// demo's is 1:3:1 and larger), so fewer beads: 400 run at ~1 unit of strain a minute.
void applyBandsPreset(ShearSettings& s) {
  s.run.cell.n = 400;
  s.run.material.kappa = 1000;
  s.run.material.zeta = RunDescription::Material{}.zeta;
  s.run.control.inertia = 0.001;
  s.setProcedure('D');
  s.run.control.targetStrain = 1.0;
  s.stepsPerTick = 2000;
}

/// What the UI receives from the worker at the sync point.
struct ShearData {
  bool valid = false;
  std::shared_ptr<const render::SnapshotView> view;  ///< analysed current configuration
  std::vector<Sample> oSeries;                       ///< procedure O, every 200 steps (x = time)
  std::vector<Sample> series;                        ///< procedure D / S samples (x = strain)
  std::vector<render::BandColumn> bands;             ///< band map columns
  render::RunInfo info;
  std::string phase;         ///< "O", "D", "S"
  std::string status;        ///< one line: what is happening
  uint64_t steps = 0;        ///< time steps so far
  double strain = 0;         ///< γ
  double stepsPerSecond = 0; ///< measured on the worker
  double tau = 0, tauMax = 0; ///< S: current τ and the largest equilibrated τ [P]
  /// S: one point per equilibrated increment (τ/P, Φ, z, γ at equilibrium), the τ that
  /// failed (-1: none yet), the budget per increment, μ_stat, Φ_iso of the packing from O.
  struct SPoint { double tau, phi, z, strain; };
  std::vector<SPoint> sPoints;
  double failedTau = -1, muStat = 0, phiIso = 0;
  unsigned long long sBudget = 0;
  bool finished = false;     ///< target strain reached
  size_t steadyFrom = 0;     ///< first sample of the steady part
  analysis::Estimate mu, phi, z;     ///< averages over the steady part (analysis::liveSteadyState)
};

class ShearLesson : public Lesson {
 public:
  ~ShearLesson() override { stopWorker(); }

  void ApplyPreset(const app::Preset& p) override {
    applyShearPreset(pending_, p);
    if (p.view.colorBy && !render::parseColorBy(*p.view.colorBy, view_.colorBy))
      throw SettingError("preset '" + p.name + "': unknown color_by '" + *p.view.colorBy + "'");
    if (p.view.camera && !render::parseCameraPreset(*p.view.camera, view_.camera))
      throw SettingError("preset '" + p.name + "': unknown camera '" + *p.view.camera + "'");
  }

  void Set(const std::string& k, const std::string& v) override {
    if (setShearSetting(pending_, k, v)) return;
    if (k == "chains") chains_ = parseBool(k, v);
    else if (k == "color") {
      if (!render::parseColorBy(v, view_.colorBy))
        throw SettingError("color: unknown value '" + v + "' (choose velocity, contacts, force, uniform)");
    } else if (k == "camera") {
      if (!render::parseCameraPreset(v, view_.camera))
        throw SettingError("camera: unknown value '" + v + "' (choose oblique, front, side, top)");
    } else if (k == "orbit") orbit_ = float(parseNumber(k, v, -360, 360));
    else if (k == "zoom") view_.zoom = float(parseNumber(k, v, 0.2, 5));
    else if (k == "right_view") rightBands_ = parseChoice(k, v, {"profile", "bands"}) == "bands";
    else if (k == "bands") {
      if (parseBool(k, v)) applyBandsPreset(pending_);
    }
    else throw SettingError("unknown key '" + k + "' for lesson shear (keys: " + keyList() + ")");
  }

  SettingList Settings() const override {
    SettingList l = shearSettingList(pending_);
    l.push_back({"chains", settingBool(chains_)});
    l.push_back({"color", render::colorByName(view_.colorBy)});
    l.push_back({"camera", render::cameraPresetName(view_.camera)});
    l.push_back({"orbit", settingNumber(float(std::remainder(orbit_, 360.0f)))});
    l.push_back({"zoom", settingNumber(view_.zoom)});
    l.push_back({"right_view", rightBands_ ? "bands" : "profile"});
    return l;
  }

  static std::string keyList() {
    return std::string(kShearKeys) + ", chains, color, camera, orbit, zoom, bands, right_view";
  }
  std::string Keys() const override {
    return "n (50..4000 beads), kappa (κ), zeta (ζ), inertia (I), seed, phi0, procedure (D|S), strain (stop at γ),\n"
           "dtau (S: τ step), s_budget (S: steps per τ increment, 1000..5e7; paper 5e7),\n"
           "speed (steps per tick), threads, chains (on|off), color (velocity|contacts|force|uniform),\n"
           "camera (oblique|front|side|top), orbit (deg), zoom, skip_o (on: shear without waiting for O's equilibrium),\n"
           "bands (on: the 'show shear bands' preset: N 400, κ 1000, I 0.001),\n"
           "right_view (profile|bands: what a narrow window shows beside the packing)";
  }

  void Start() override {
    settings_ = pending_;
    sim_.start([this] { Tick(); });
    post(settings_);
  }

  void Reset() override {
    settings_ = pending_;
    post(settings_);
  }

  void Step() override {
    if (data_.take(shown_)) ++received_;
  }

  bool Ready() const override { return shown_.valid && shown_.phase != "O" && shown_.view; }

  std::string Status() const override {
    if (!shown_.valid) return "preparing the gas...";
    return shown_.status + fmt("   |   %.0f steps/s", shown_.stepsPerSecond);
  }

  void DrawControls() override {
    ImGui::TextWrapped("A random gas is compressed to a packing (procedure O), then sheared at constant "
                       "inertial number I (D) or by raising the shear stress step by step (S).");
    ImGui::Separator();
    ImGui::Text("Packing (applied on Reset)");
    int n = int(pending_.run.cell.n);
    if (ImGui::SliderInt("N beads", &n, int(kMinBeads), int(kMaxBeads))) pending_.run.cell.n = unsigned(n);
    float kappa = float(pending_.run.material.kappa), zeta = float(pending_.run.material.zeta), inertia = float(pending_.run.control.inertia);
    if (ImGui::SliderFloat("κ stiffness", &kappa, 1000, 100000, "%.0f", ImGuiSliderFlags_Logarithmic))
      pending_.run.material.kappa = kappa;
    if (ImGui::SliderFloat("ζ damping", &zeta, 0.0f, 1.5f, "%.2f")) pending_.run.material.zeta = zeta;
    int seed = int(pending_.run.cell.seed);
    if (ImGui::InputInt("seed", &seed)) pending_.run.cell.seed = (unsigned long long)std::max(0, seed);
    ImGui::Text("Shear");
    int proc = pending_.procedureS() ? 1 : 0;
    ImGui::RadioButton("D: constant I", &proc, 0);
    ImGui::SameLine();
    ImGui::RadioButton("S: stepwise τ", &proc, 1);
    pending_.setProcedure((proc == 1) ? 'S' : 'D');
    if (ImGui::SliderFloat("I inertial no.", &inertia, 0.001f, 0.3f, "%.4f", ImGuiSliderFlags_Logarithmic))
      pending_.run.control.inertia = inertia;
    float strain = float(pending_.run.control.targetStrain), dtau = float(pending_.run.control.tauStep);
    if (ImGui::SliderFloat("stop at strain", &strain, 0.1f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic))
      pending_.run.control.targetStrain = strain;
    if (pending_.procedureS() && ImGui::SliderFloat("δτ / P", &dtau, 0.002f, 0.1f, "%.3f", ImGuiSliderFlags_Logarithmic))
      pending_.run.control.tauStep = dtau;
    if (pending_.procedureS()) {
      float budget = float(pending_.run.control.stepBudget);
      if (ImGui::SliderFloat("S budget (steps)", &budget, float(kMinSBudget), float(kMaxSBudget), "%.2g",
                             ImGuiSliderFlags_Logarithmic))
        pending_.run.control.stepBudget = (unsigned long long)std::llround(budget);
    }
    if (ImGui::Button("Show shear bands")) {
      applyBandsPreset(pending_);
      Reset();
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Soft beads (κ = 1000) at low I = 0.001: transient bands in the space-time map (live)");
    if (ImGui::Button("Apply & reset all (R)")) Reset();
    ImGui::SameLine();
    bool inO = shown_.valid && shown_.phase == "O";
    if (!inO) ImGui::BeginDisabled();
    if (ImGui::Button("Skip to shear")) sim_.post([this] { run_.skipO = true; });
    if (!inO) ImGui::EndDisabled();
    int spt = pending_.stepsPerTick;
    if (ImGui::SliderInt("speed (steps/tick)", &spt, 1, 5000, "%d", ImGuiSliderFlags_Logarithmic)) {
      pending_.stepsPerTick = spt;
      sim_.post([this, spt] { run_.s.stepsPerTick = spt; });
    }
    ImGui::Separator();
    ImGui::Text("View (drag to orbit, wheel to zoom)");
    const char* colors[] = {"non-affine velocity", "contacts", "mean force", "uniform"};
    int c = int(view_.colorBy);
    if (ImGui::Combo("colour", &c, colors, 4)) view_.colorBy = render::ColorBy(c);
    ImGui::Checkbox("force chains", &chains_);
    if (narrow_) {
      // Narrow window (projector): one panel beside the packing.
      int rv = rightBands_ ? 1 : 0;
      ImGui::RadioButton("profile", &rv, 0);
      sameLineIfFits("shear-rate map", true);
      ImGui::RadioButton("shear-rate map", &rv, 1);
      rightBands_ = rv == 1;
    }
    const char* cams[] = {"oblique", "front", "side", "top"};
    int cam = int(view_.camera);
    if (ImGui::Combo("camera", &cam, cams, 4)) {
      view_.camera = render::CameraPreset(cam);
      orbit_ = 0, elevation_ = 0, view_.zoom = 1;
    }
    ImGui::Separator();
    if (shown_.valid) {
      ImGui::Text("phase %s   steps %llu   γ = %.3f", shown_.phase.c_str(), (unsigned long long)shown_.steps,
                  shown_.strain);
      if (shown_.phase == "D" && shown_.series.size() >= analysis::kMinSteadySamples) {
        ImGui::Text("steady part from γ = %.2f:", shown_.series[shown_.steadyFrom].strain);
        ImGui::Text("  μ = %.4f ± %.4f", shown_.mu.mean, shown_.mu.error);
        ImGui::Text("  Φ = %.4f ± %.4f", shown_.phi.mean, shown_.phi.error);
        ImGui::Text("  z = %.3f ± %.3f", shown_.z.mean, shown_.z.error);
      }
      if (shown_.phase == "S") drawStaticText(shown_);
    }
  }

  /// The S panel text: the budget against the paper's, the points so far, μ_stat at the end.
  static void drawStaticText(const ShearData& d) {
    ImGui::TextWrapped("Budget %s steps per τ increment — the paper uses 5×10⁷ (§II B 3). A τ that does not "
                       "reach equilibrium within it ends the run, so a smaller budget can only stop earlier.",
                       powerOfTen(double(d.sBudget)).c_str());
    ImGui::TextWrapped("τ = %.3f P, largest equilibrated τ = %.3f P; %zu increments in equilibrium", d.tau, d.tauMax,
                       d.sPoints.size());
    if (d.sPoints.size() >= 2) {
      const ShearData::SPoint &a = d.sPoints.front(), &b = d.sPoints.back();
      ImGui::TextWrapped("Φ: %.4f at τ = 0, %.4f at τ = %.3f P (ΔΦ = %+.4f); γ grew by %.3f", a.phi, b.phi, b.tau,
                         b.phi - a.phi, b.strain - a.strain);
    }
    if (d.failedTau >= 0) {
      // The paper's value at the nearest size of Table VII, and Eq. 20 at this N.
      const auto& rows = reference::kTable7;
      const auto* near = &rows[0];
      for (const auto& r : rows)
        if (std::abs(std::log(double(r.n) / d.info.n)) < std::abs(std::log(double(near->n) / d.info.n))) near = &r;
      ImGui::TextWrapped("Done: τ = %.3f P did not equilibrate; μ_stat = τ_max/P = %.3f (Eq. 19; Table VII: "
                         "%.3f ± %.3f at N = %u; Eq. 20 at N = %u: %.3f)",
                         d.failedTau, d.muStat, near->mu, near->sd, near->n, unsigned(d.info.n),
                         reference::eq20StaticFriction(double(d.info.n)));
    }
  }

  /// "2×10⁵" for 200000 (a budget on screen).
  static std::string powerOfTen(double v) {
    if (!(v > 0)) return "0";
    const int e = int(std::floor(std::log10(v) + 1e-9));
    const double m = v / std::pow(10.0, e);
    static const char* sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string exp;
    for (char c : std::to_string(e)) exp += c == '-' ? "⁻" : sup[c - '0'];
    const std::string mant = std::abs(m - 1) < 1e-9 ? "" : fmt("%g×", std::round(m * 100) / 100);
    return mant + "10" + exp;
  }

  void Mouse(const MouseInput& m, const DrawContext&) override {
    if (!inside(view3d_, m.x, m.y) && !dragging_) return;
    if (m.pressed) dragging_ = true;
    if (!m.left) dragging_ = false;
    if (dragging_) {
      orbit_ += 0.4f * m.dx;
      elevation_ = std::clamp(elevation_ + 0.3f * m.dy, -80.0f, 70.0f);
    }
    if (m.wheel != 0 && inside(view3d_, m.x, m.y)) view_.zoom = std::clamp(view_.zoom * std::pow(0.9f, m.wheel), 0.2f, 5.0f);
  }

  void Draw(render::Frame& f, const DrawContext& ctx) override {
    using render::Rect;
    const float fs = ctx.fontSize;
    const Rect A = ctx.area;
    const float titleH = 2.4f * fs;
    const ShearData& d = shown_;
    std::string title = "Shear a bead pack";
    if (d.valid) title += "   —   " + render::titleLine(d.info, d.strain);
    f.text({A.x + fs, A.y + 1.7f * fs}, title, fitSize(title, 1.25f * fs, A.w - 2 * fs), kInk, 0, 1);
    const float gap = 0.5f * fs;
    const float top = A.y + titleH, H = A.h - titleH - gap;
    const float topH = 0.56f * H, botH = H - topH - gap;
    // A narrow lesson area (1024x640, or a large UI scale) has room for the packing and one
    // more panel: the profile or the shear-rate map (panel choice, `right_view`), each wide
    // enough for its title, legend and colour bar. A wide one shows all three.
    narrow_ = A.w < 70 * fs;
    const float w3d = (narrow_ ? 0.48f : 0.44f) * A.w;
    const float wProf = narrow_ ? A.w - w3d - gap : 0.22f * A.w;
    const float wBand = narrow_ ? wProf : A.w - w3d - wProf - 2 * gap;
    view3d_ = {A.x, top, w3d, topH};
    Rect prof{A.x + w3d + gap, top, wProf, topH};
    Rect band{narrow_ ? prof.x : prof.x + wProf + gap, top, wBand, topH};
    Rect bot{A.x, top + topH + gap, A.w, botH};
    const bool showProf = !narrow_ || !rightBands_, showBand = !narrow_ || rightBands_;
    panelBackground(f, view3d_, false);
    if (showProf) panelBackground(f, prof);
    if (showBand) panelBackground(f, band);
    if (!d.valid || !d.view) {
      placeholder(f, view3d_, "Packing", "building the gas...", fs);
      return;
    }
    draw3D(f, d, fs);
    if (!showProf) {
    } else if (d.phase == "O") {
      placeholder(f, prof, "Velocity profile (cf. Fig. 4)", "shows once shearing starts", fs);
    } else {
      render::addProfilePanel(f, prof, d.view->profile, fs);
    }
    if (!showBand) {
    } else if (d.bands.size() < 2) {
      placeholder(f, band, "Local shear rate, space-time (cf. Fig. 5)", "fills in as the strain grows", fs);
    } else {
      render::addBandsPanel(f, band, d.bands, std::max(settings_.run.control.targetStrain, d.strain), view_, fs);
    }
    if (d.phase == "S") drawStatic(f, bot, d, fs);
    else drawSeries(f, bot, d, fs);
  }

 private:
  static bool inside(const render::Rect& r, float x, float y) {
    return x >= r.x && y >= r.y && x < r.x + r.w && y < r.y + r.h;
  }

  void post(const ShearSettings& s) {
    sim_.post([this, s] {
      run_.reset(s);
      publish(true);
    });
  }

  // ---- worker side ----
  void Tick() override {
    if (!run_.sys) return;
    run_.tick();
    // The band map's columns: the same field and slice width as `beadpack render --view
    // bands` (analysis layer, 1 a slices), one column each time the simulation adds one
    // (every 0.02 of strain), from the state at the end of that tick.
    if (run_.bands.size() < bands_.size()) bands_.clear();  // a reset
    if (run_.bands.size() > bands_.size()) {
      const System& sy = *run_.sys;
      render::SnapshotView sv = render::analyseSnapshot(takeSnapshot(sy), sy.contactLaw(), 0, false);
      bands_.push_back(render::bandColumn(sv));
      while (bands_.size() < run_.bands.size()) bands_.push_back(bands_.back());
    }
    if (run_.finished) sim_.setPlaying(false);
    publish(!sim_.playing() || run_.finished);
  }

  void publish(bool force) {
    ShearRun& r = run_;
    if (!r.publishDue(force)) return;
    System& sys = *r.sys;
    ShearData d;
    d.valid = true;
    d.view = std::make_shared<render::SnapshotView>(render::analyseSnapshot(takeSnapshot(sys), sys.contactLaw(), 0, true));
    d.oSeries = r.oSeries;
    d.series = r.series;
    if (r.bands.empty()) bands_.clear();
    d.bands = bands_;
    d.phase = std::string(1, r.phase);
    d.info = {sys.size(), r.phase == 'D' ? r.s.run.control.inertia : 0.0, r.s.run.material.kappa, r.s.run.material.zeta, d.phase};
    d.steps = sys.stepCount();
    d.strain = sys.shearStrain();
    d.stepsPerSecond = r.stepsPerSecond;
    d.tau = r.tau;
    d.tauMax = r.tauMax;
    d.finished = r.finished;
    d.status = r.status();
    for (const StaticIncrement& inc : r.increments)
      d.sPoints.push_back({inc.tau, inc.state.phi, inc.state.z, inc.state.strain});
    d.failedTau = r.failedTau;
    d.muStat = r.statics ? r.statics->summary().muStat : 0.0;
    d.phiIso = r.phiIso;
    d.sBudget = r.s.run.control.stepBudget;
    if (r.phase == 'D' && r.series.size() >= analysis::kMinSteadySamples) {
      // The steady part and its averages as `beadpack analyze` finds them for this series.
      const analysis::SteadyState st = analysis::liveSteadyState(r.series, r.s.run.control.inertia, r.s.run.control.pressure);
      d.steadyFrom = st.window.start;
      d.mu = st.mu;
      d.phi = st.phi;
      d.z = st.z;
    }
    data_.publish(std::move(d));
  }

  // ---- UI side ----
  void draw3D(render::Frame& f, const ShearData& d, float fs) {
    using render::Rect;
    const Rect r = view3d_;
    const float capH = 1.9f * fs, barW = 6.0f * fs;
    // The scene fills the whole panel (its white background is the panel); caption and colour
    // bar are drawn over it (texts and fills come after scenes). The camera frames the inner part.
    Rect vp{r.x, r.y + capH, r.w - barW, r.h - capH};
    render::ViewDef vd = view_;
    vd.orbit = orbit_;
    render::Scene3D sc = chains_ ? render::buildForceScene(*d.view, vd, vp) : render::buildPackingScene(*d.view, vd, vp);
    sc.viewport = r;
    sc.camera = render::cameraFor(vd.camera, d.view->snapshot.cell, r.w / std::max(1.0f, r.h), orbit_, vd.zoom * 1.1f);
    sc.camera.elevation = std::clamp(sc.camera.elevation + elevation_, -85.0f, 85.0f);
    f.scenes.push_back(std::move(sc));
    std::string cap = chains_ ? "Force chains, f = F_N/⟨F_N⟩ > 1" : std::string("Packing, coloured by ") + render::colorByName(vd.colorBy);
    cap += fmt("    Φ = %.3f", d.view->snapshot.positions.empty() ? 0.0 : packingFraction(d));
    f.text({r.x + 0.5f * fs, r.y + 1.35f * fs}, cap, fitSize(cap, 1.1f * fs, r.w - fs), kInk, 0, 1);
    render::ColorBar bar;
    bar.map = render::ColorMap::Viridis;
    bar.fontSize = fs;
    if (chains_) {
      bar.label = "f = F_N / ⟨F_N⟩";
      bar.ticks = render::linearTicks(vd.forceThreshold, vd.forceColorMax, 4);
    } else if (vd.colorBy != render::ColorBy::Uniform) {
      render::BeadColoring bc = render::beadColoring(*d.view, vd.colorBy);
      bar.label = bc.label;
      bar.ticks = render::linearTicks(bc.lo, bc.hi, vd.colorBy == render::ColorBy::Contacts ? 6 : 4);
    } else {
      return;
    }
    bar.rect = {r.x + r.w - barW - 0.4f * fs, vp.y + 0.12f * vp.h, 0.9f * fs, 0.76f * vp.h};
    render::addColorBar(f, bar);
  }

  static double packingFraction(const ShearData& d) {
    const Snapshot& s = d.view->snapshot;
    return units::packingFraction(double(s.positions.size()), s.cell.volume());
  }

  // Panel i of three side by side in r (its background drawn): a plot filling it.
  static render::PlotDef plotInPanel(render::Frame& f, const render::Rect& r, int i, float fs) {
    const float gap = 0.5f * fs, w = (r.w - 2 * gap) / 3;
    const render::Rect pr{r.x + float(i) * (w + gap), r.y, w, r.h};
    panelBackground(f, pr);
    return panelPlot(pr, fs);
  }

  void drawSeries(render::Frame& f, const render::Rect& r, const ShearData& d, float fs) {
    using render::Curve;
    const bool o = d.phase == "O" || d.series.empty();
    const std::vector<Sample>& S = o ? d.oSeries : d.series;
    struct Q {
      const char* name;
      const char* symbol;
      double Sample::*field;
      render::Rgba color;
      const analysis::Estimate* avg;
    } qs[3] = {{"friction μ = −σ₁₂/σ₂₂", "μ", &Sample::mu, kRed, &d.mu},
               {"packing fraction Φ", "Φ", &Sample::phi, kBlue, &d.phi},
               {"coordination z", "z", &Sample::z, kGreen, &d.z}};
    for (int i = 0; i < 3; ++i) {
      render::PlotDef p = plotInPanel(f, r, i, fs);
      const render::Rect pr = p.rect;
      p.x.label = o ? "time t (procedure O)" : "strain γ";
      p.y.label = qs[i].symbol;
      Curve raw;
      raw.color = qs[i].color;
      raw.width = 1.5f;
      raw.label = qs[i].symbol;
      for (const Sample& s : S) {
        raw.x.push_back(o ? s.time : s.strain);
        raw.y.push_back(s.*qs[i].field);
      }
      if (raw.x.empty()) {
        placeholder(f, pr, qs[i].name, "no samples yet", fs);
        continue;
      }
      const bool stats = !o && d.series.size() >= 16;
      // At 1024x640 a third of the lesson is ~220 px: the long title, then the short one.
      if (stats) {
        const std::string value = fmt("%.4f ± %.4f", qs[i].avg->mean, qs[i].avg->error);
        p.title = fitTitle({std::string(qs[i].name) + "  =  " + value, std::string(qs[i].symbol) + " = " + value}, fs,
                           pr.w - fs);
      } else {
        p.title = fitTitle({qs[i].name, qs[i].symbol}, fs, pr.w - fs);
      }
      p.curves.push_back(raw);
      if (stats) {
        Curve run;
        run.color = kInk;
        run.width = 2.2f;
        run.dash = 6;
        run.label = "running mean";
        double sum = 0;
        for (size_t k = d.steadyFrom; k < S.size(); ++k) {
          sum += S[k].*qs[i].field;
          run.x.push_back(S[k].strain);
          run.y.push_back(sum / double(k - d.steadyFrom + 1));
        }
        p.curves.push_back(run);
      }
      if (!o) {
        p.x.autoRange = false;
        p.x.min = 0;
        p.x.max = std::max(settings_.run.control.targetStrain, d.strain);
      }
      legendAboveData(p, fs);  // the series fills the plot's width as the strain grows
      render::PlotArea pa = render::addPlot(f, p);
      if (stats) errorBar(f, pa, S.back().strain, qs[i].avg->mean, qs[i].avg->error, kInk, fs);
    }
  }

  /// Procedure S (§II B 3, Fig. 11): Φ, z and γ against τ/P, one point per equilibrated
  /// increment, the failing τ marked once the driver stops; Φ_iso (the packing O made) as a
  /// line, so "no dilatancy" is seen: Φ stays flat while τ rises to τ_max.
  void drawStatic(render::Frame& f, const render::Rect& r, const ShearData& d, float fs) {
    struct Q {
      const char* name;
      const char* shortName;
      const char* symbol;
      double ShearData::SPoint::*field;
      render::Rgba color;
    } qs[3] = {{"packing fraction Φ against τ/P (cf. Fig. 11)", "Φ against τ/P", "Φ", &ShearData::SPoint::phi, kBlue},
               {"coordination z against τ/P", "z against τ/P", "z", &ShearData::SPoint::z, kGreen},
               {"shear strain γ against τ/P", "γ against τ/P", "γ", &ShearData::SPoint::strain, kRed}};
    const double tauHi = std::max({d.tau, d.failedTau, 0.05}) + 0.5 * settings_.run.control.tauStep;
    for (int i = 0; i < 3; ++i) {
      render::PlotDef p = plotInPanel(f, r, i, fs);
      const render::Rect pr = p.rect;
      p.x.label = "τ / P";
      p.y.label = qs[i].symbol;
      p.title = fitTitle({qs[i].name, qs[i].shortName, qs[i].symbol}, fs, titleRoom(p));
      p.x.autoRange = false;
      p.x.min = 0;
      p.x.max = tauHi;
      render::Curve c;
      c.color = qs[i].color;
      c.width = 1.5f;
      c.markers = true;
      c.label = std::string(qs[i].symbol) + " at equilibrium";
      for (const ShearData::SPoint& s : d.sPoints) c.x.push_back(s.tau), c.y.push_back(s.*qs[i].field);
      if (c.x.empty()) {
        placeholder(f, pr, p.title, d.failedTau >= 0 ? "τ = 0 did not equilibrate" : "waiting for τ = 0", fs);
        continue;
      }
      p.curves.push_back(c);
      if (i == 0 && d.phiIso > 0) {
        render::Curve iso;
        iso.color = kInk;
        iso.dash = 6;
        iso.x = {0, tauHi};
        iso.y = {d.phiIso, d.phiIso};
        iso.label = "Φ_iso (after O)";
        p.curves.push_back(iso);
      }
      legendAboveData(p, fs);
      if (i == 0) {
        // Φ on the scale of the inertial dilation the D lesson shows (ΔΦ ≈ 0.01 at I = 0.02,
        // Eq. 17): a fixed span of ±0.005 at least, else a scatter of 10⁻⁴ fills the plot and
        // looks like a trend. The data in the lower part, the legend above it.
        double lo = d.phiIso > 0 ? d.phiIso : c.y.front(), hi = lo;
        for (double y : c.y) lo = std::min(lo, y), hi = std::max(hi, y);
        const double half = std::max(0.005, 0.6 * (hi - lo)), mid = 0.5 * (lo + hi);
        p.y.autoRange = false;
        p.y.min = mid - half;
        p.y.max = mid + 1.6 * half;
      }
      render::PlotArea pa = render::addPlot(f, p);
      if (d.failedTau >= 0) {
        render::addVerticalMarkers(f, pa, {d.failedTau}, kOrange, 2.0f, 5);
        const std::string lab = fmt("fails at τ = %.3f P", d.failedTau);
        const float x = std::max(pa.map(d.failedTau, pa.y0).x - 0.3f * fs, pa.area.x + textWidth(lab, 0.8f * fs));
        f.text({x, pa.area.y + pa.area.h - 0.4f * fs}, lab, 0.8f * fs, kOrange, 1, 1);
      }
    }
  }

  ShearSettings pending_, settings_;  // UI: chosen / last applied
  render::ViewDef view_;
  bool chains_ = false;
  bool rightBands_ = false;  ///< narrow window: the panel beside the packing shows the shear-rate map
  bool narrow_ = false;      ///< the last Draw had a narrow area (the panel offers the choice)
  float orbit_ = 0, elevation_ = 0;
  bool dragging_ = false;
  render::Rect view3d_;
  ShearData shown_;      // UI copy
  long received_ = 0;
  Latest<ShearData> data_;
  ShearRun run_;         // worker only
  std::vector<render::BandColumn> bands_;  // worker only: band columns (analysis field, 1 a slices)
};

int reg = registerLesson("shear", "Shear a bead pack", [] { return std::unique_ptr<Lesson>(new ShearLesson); });

}  // namespace

}  // namespace bp::gui
