// Lesson "friction" — the friction law of a frictionless bead pack (paper §III B–C, Figs. 6
// and 8): a ladder of inertial numbers I is sheared one after the other from the same
// packing (procedure O once, then procedure D at each I), and μ*(I) and Φ(I) accumulate as
// points with error bars beside the paper's fits — Eq. 12 (Table V) and Eq. 17 (Table VI) —
// and the packing's Φ_iso. The two claims are seen, not told: μ* → μ0* ≈ 0.1 ≠ 0 as I → 0
// (macroscopic friction), and Φ → Φ0 ≈ Φ_iso as I → 0 (the fall of Φ with I is inertial
// dilation, not dilatancy). Run files (e.g. a `beadpack sweep` folder) add points too; a
// procedure-Q run (`beadpack quasistatic`: athermal quasistatic shear, I = 0 exactly) adds
// the I = 0 point, drawn on the left edge of the log I axis (docs/validation.md, "Procedure Q").
//
// Every point, live or from a file, is the steady-state average of `beadpack analyze`
// (app/analysis.h, analyzeRun): the same detection of the steady part (σ12, Φ, z, δe_c) and
// the same blocking error bars, applied to the series so far.
//
//   beadpack-gui --lesson friction --set n=200 --set ladder=0.1,0.03,0.01 --set strain=1
//   beadpack-gui --lesson friction --set runs=fig6/runs      (points of a sweep, no simulation)
//   beadpack-gui --lesson friction --set runs=q.h5           (the I = 0 point of a Q run)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include <imgui.h>

#include "analysis.h"
#include "beadpack/io/run_file.h"
#include "beadpack/render/plot.h"
#include "cli.h"
#include "gui_util.h"
#include "lesson.h"
#include "paper_fits.h"
#include "shear_sim.h"

namespace bp::gui {

namespace {

namespace fs = std::filesystem;

struct FrictionSettings {
  ShearSettings shear;                          ///< packing (n, κ, ζ, seed) and speed; inertia unused
  std::vector<double> ladder{0.1, 0.03, 0.01};  ///< the inertial numbers, sheared in this order [-]
  std::vector<std::string> runs;                ///< run files / folders whose points are shown
  bool live = true;                             ///< simulate the ladder (off: the files' points only)
};

/// One point of the friction law: the steady-state averages of one run (analyzeRun).
struct LawPoint {
  double inertia = 0, mu = 0, muErr = 0, phi = 0, phiErr = 0, z = 0, steadyFrom = 0;
  std::string source;  ///< "live" or the file's name
  bool live = false;
  bool quasistatic = false;  ///< procedure Q: I = 0 (drawn at the left edge of the log axis)
};

/// The steady-state averages `beadpack analyze` reports for a procedure-D series.
LawPoint analysePoint(const io::RunData& run, const std::string& source) {
  app::AnalysisOptions o;
  o.microstructure = false;
  const analysis::SteadyState st = app::analyzeRun(run, source, o).steady.value();  // throws for an unsheared run
  LawPoint p;
  p.quasistatic = run.params.control.procedure == "Q";
  p.inertia = p.quasistatic ? 0.0 : run.params.control.inertia;
  p.mu = st.mu.mean, p.muErr = st.mu.error;
  p.phi = st.phi.mean, p.phiErr = st.phi.error;
  p.z = st.z.mean;
  p.steadyFrom = st.window.fromStrain;
  p.source = source;
  return p;
}

/// The points of run files: each file, or every .h5 below a folder, that is a sheared run
/// (procedure D, or imported with an inertial number). SettingError (one line) for a file
/// that cannot be read or analysed, or when no sheared run is found.
std::vector<LawPoint> loadPoints(const std::string& key, const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (const auto& e : fs::recursive_directory_iterator(p, ec))
        if (e.is_regular_file() && e.path().extension() == ".h5") files.push_back(e.path().string());
      if (ec) throw SettingError(key + ": cannot list " + p + ": " + ec.message());
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<LawPoint> out;
  for (const std::string& f : files) {
    io::RunData run;
    try {
      run = io::readUsableRunFile(f);
    } catch (const std::exception& e) {
      throw SettingError(key + ": " + e.what());
    }
    const bool sheared = run.params.control.procedure == "D" || run.params.control.procedure == "Q" ||
                         (run.params.control.procedure == "imported" && run.params.control.inertia > 0);
    if (!sheared) continue;  // packings (O), static (S) runs of a sweep folder
    try {
      out.push_back(analysePoint(run, fs::path(f).stem().string()));
    } catch (const std::exception& e) {
      throw SettingError(key + ": " + e.what());
    }
  }
  if (out.empty()) throw SettingError(key + ": no sheared run (procedure D or Q) among " + std::to_string(files.size()) + " file(s)");
  return out;
}

std::vector<std::string> splitList(const std::string& v) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= v.size()) {
    size_t end = v.find(',', start);
    if (end == std::string::npos) end = v.size();
    out.push_back(v.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

/// What the UI receives from the worker at the sync point.
struct FrictionData {
  bool valid = false;
  std::vector<LawPoint> points;        ///< finished rungs
  std::optional<LawPoint> current;     ///< the running rung, analysed so far
  std::vector<std::vector<Sample>> curves;  ///< Φ(γ) of each rung (finished and running)
  std::vector<double> curveInertia;
  double phiIso = 0;                   ///< Φ of this packing at the end of procedure O (0: not yet)
  char phase = 'O';
  size_t rung = 0, rungs = 0;
  bool done = false;
  std::string status;
};

class FrictionLesson : public Lesson {
 public:
  FrictionLesson() {
    pending_.shear.run.cell.n = 200;
    pending_.shear.run.control.targetStrain = 1.0;
    pending_.shear.stepsPerTick = 500;
  }
  ~FrictionLesson() override { stopWorker(); }

  void ApplyPreset(const app::Preset& p) override {
    applyShearPreset(pending_.shear, p);
    if (!p.sweep.inertia.empty()) pending_.ladder = checkLadder("preset [sweep] inertia", p.sweep.inertia);
    else if (p.sets("inertia")) pending_.ladder = {p.run.control.inertia};
    if (p.sweep.strain && *p.sweep.strain != "auto") Set("strain", *p.sweep.strain);
  }

  void Set(const std::string& k, const std::string& v) override {
    if (k == "n" || k == "kappa" || k == "zeta" || k == "seed" || k == "phi0" || k == "speed" || k == "threads") {
      setShearSetting(pending_.shear, k, v);
    } else if (k == "strain") {
      // The parameter's range, then the lesson's (strain per rung, the slider's 0.2..5 and beyond).
      const double g = parseParameter(k, "target_strain", v);
      if (g < 0.1 || g > 20) throw SettingError("strain = " + v + " is beyond the lesson's range 0.1..20 per inertial number");
      pending_.shear.run.control.targetStrain = g;
    } else if (k == "ladder") {
      std::vector<double> l;
      for (const std::string& x : splitList(v)) {
        const double I = parseParameter(k, "inertia", x);  // then the lesson's: I >= 1e-3 keeps a rung under minutes
        if (I < 1e-3) throw SettingError("ladder: I = " + x + " is below the lesson's 0.001 (use beadpack sweep for smaller I)");
        l.push_back(I);
      }
      pending_.ladder = checkLadder(k, l);
    } else if (k == "runs") {
      std::vector<std::string> paths = splitList(v);
      filePoints_ = loadPoints(k, paths);
      pending_.runs = paths;
    } else if (k == "live") {
      pending_.live = parseBool(k, v);
    } else {
      throw SettingError("unknown key '" + k + "' for lesson friction (keys: n, kappa, zeta, seed, phi0, ladder, strain, "
                         "speed, threads, runs, live)");
    }
  }

  std::string Keys() const override {
    return "n (50..4000), kappa (κ), zeta (ζ), seed, phi0, ladder (I values, e.g. 0.1,0.03,0.01: "
           "sheared in turn from one\n"
           "packing), strain (per I, 0.1..20), speed (steps per tick), threads, runs (run files or "
           "folders, e.g. a sweep's\n"
           "runs/: their points are shown too; a procedure-Q run gives the I = 0 point), live "
           "(off: only the files' points, no simulation)";
  }

  SettingList Settings() const override {
    const ShearSettings& s = pending_.shear;
    std::string ladder, runs;
    for (double I : pending_.ladder) ladder += (ladder.empty() ? "" : ",") + settingNumber(I);
    for (const std::string& r : pending_.runs) runs += (runs.empty() ? "" : ",") + fs::absolute(r).string();
    // The shear settings this lesson takes (the shear lessons' one formatter), then its own.
    SettingList l;
    for (const auto& kv : shearSettingList(s))
      if (std::set<std::string>{"n", "kappa", "zeta", "seed", "phi0", "strain", "speed", "threads"}.count(kv.first))
        l.push_back(kv);
    l.push_back({"ladder", ladder});
    l.push_back({"live", settingBool(pending_.live)});
    if (!runs.empty()) l.push_back({"runs", runs});
    return l;
  }

  void Reset() override {
    settings_ = pending_;
    FrictionSettings s = settings_;
    s.shear.run.control.inertia = s.ladder.front();  // procedure O hands over to D at the first I
    s.shear.setProcedure('D');
    s.shear.skipO = false;
    const std::vector<LawPoint> files = filePoints_;
    sim_.post([this, s, files] {
      settingsW_ = s;
      files_ = files;
      points_.clear();
      curves_.clear();
      curveInertia_.clear();
      rung_ = 0;
      nextLive_ = {};
      liveAnalysis_.reset();
      if (s.live) run_.reset(s.shear);
      else run_ = ShearRun{};
      publish(true);
    });
  }

  void Step() override { data_.take(shown_); }
  bool Ready() const override { return shown_.valid && (shown_.phase != 'O' || !settings_.live); }
  std::string Status() const override { return shown_.valid ? shown_.status : "preparing the gas..."; }

  void DrawControls() override;
  void Draw(render::Frame& f, const DrawContext& ctx) override;

 private:
  static std::vector<double> checkLadder(const std::string& key, std::vector<double> l) {
    if (l.empty() || l.size() > 8) throw SettingError(key + ": give 1 to 8 inertial numbers");
    for (double I : l)
      if (!(I >= 1e-3 && I <= 1)) throw SettingError(key + ": I = " + settingNumber(I) + " is out of range [0.001, 1]");
    return l;
  }

  // ---- worker side ----
  void Tick() override;
  void publish(bool force);
  io::RunData runData() const;

  // ---- UI side ----
  void drawLawPlot(render::Frame& f, const render::Rect& r, bool mu, float fs) const;
  void drawStrainPlot(render::Frame& f, const render::Rect& r, float fs) const;
  void drawCaption(render::Frame& f, const render::Rect& r, float fs) const;

  FrictionSettings pending_, settings_;  // UI: chosen / last applied
  std::vector<LawPoint> filePoints_;     // UI: points of settings' run files (analysed at Set)
  FrictionData shown_;                   // UI copy
  Latest<FrictionData> data_;
  // worker only
  FrictionSettings settingsW_;
  ShearRun run_;
  std::vector<LawPoint> files_, points_;
  std::vector<std::vector<Sample>> curves_;
  std::vector<double> curveInertia_;
  size_t rung_ = 0;
  std::optional<LawPoint> liveAnalysis_;
  std::chrono::steady_clock::time_point nextLive_{};
};

io::RunData FrictionLesson::runData() const {
  io::RunData d;
  // The live rung's run description, as `beadpack shear` would store it (procedure D, no budget).
  d.params = run_.s.run;
  d.params.control.procedure = "D";
  d.params.control.stepBudget = 0;
  d.params.output.sampleEvery = run_.sampleEvery;
  d.series = run_.series;
  return d;
}

void FrictionLesson::Tick() {
  if (settingsW_.live && !run_.sys) return;  // before the first Reset has reached the worker
  if (!settingsW_.live || rung_ >= settingsW_.ladder.size()) {
    publish(true);
    sim_.setPlaying(false);
    return;
  }
  run_.tick();  // O (once), then D at ladder[0]; reshear below starts the next I
  if (run_.phase == 'D' && run_.finished) {
    // This rung is done: its point (the analysis of `beadpack analyze`), then the next I.
    try {
      LawPoint p = analysePoint(runData(), fmt("live I = %g", run_.s.run.control.inertia));
      p.live = true;
      points_.push_back(p);
    } catch (const std::exception&) {
      // too few samples (a very short strain): no point for this rung
    }
    curves_.push_back(run_.series);
    curveInertia_.push_back(run_.s.run.control.inertia);
    liveAnalysis_.reset();
    if (++rung_ < settingsW_.ladder.size()) run_.reshear(settingsW_.ladder[rung_]);
    publish(true);
    return;
  }
  publish(false);
}

void FrictionLesson::publish(bool force) {
  if (!force && run_.sys && !run_.publishDue(false)) return;
  FrictionData d;
  d.valid = true;
  d.points = files_;
  d.points.insert(d.points.end(), points_.begin(), points_.end());
  d.curves = curves_;
  d.curveInertia = curveInertia_;
  d.rungs = settingsW_.live ? settingsW_.ladder.size() : 0;
  d.rung = rung_;
  d.done = !settingsW_.live || rung_ >= settingsW_.ladder.size();
  d.phiIso = run_.packed ? run_.phiIso : 0;
  d.phase = run_.sys ? run_.phase : 'D';
  if (run_.sys && run_.phase == 'D' && !d.done) {
    d.curves.push_back(run_.series);
    d.curveInertia.push_back(run_.s.run.control.inertia);
    // The running rung, analysed as `analyze` would now (at most twice a second).
    const auto now = std::chrono::steady_clock::now();
    if (now >= nextLive_ && run_.series.size() >= 16) {
      nextLive_ = now + std::chrono::milliseconds(500);
      try {
        liveAnalysis_ = analysePoint(runData(), "running");
        liveAnalysis_->live = true;
      } catch (const std::exception&) {
        liveAnalysis_.reset();
      }
    }
    d.current = liveAnalysis_;
  }
  if (!settingsW_.live) {
    d.status = fmt("%zu point(s) from run files:", files_.size());
    for (const LawPoint& p : files_)
      d.status += fmt("  %s%g μ* = %.4f Φ = %.4f;", p.quasistatic ? "Q, I = " : "I = ", p.inertia, p.mu, p.phi);
  }
  else if (!run_.sys || run_.phase == 'O') d.status = run_.sys ? run_.status() + "  (once, for every I)" : "";
  else if (d.done) d.status = fmt("ladder done: %zu inertial numbers from one packing (Φ_iso = %.4f)", points_.size(), run_.phiIso);
  else
    d.status = fmt("I = %g (%zu of %zu): γ = %.3f of %.2f   |   %.0f steps/s", run_.s.run.control.inertia, rung_ + 1, d.rungs,
                   run_.sys->shearStrain(), run_.s.run.control.targetStrain, run_.stepsPerSecond);
  data_.publish(std::move(d));
}

void FrictionLesson::DrawControls() {
  ImGui::TextWrapped("One packing (procedure O), sheared at each I of the ladder in turn (procedure D). Each run "
                     "gives one point of μ*(I) and Φ(I), the steady-state average of `beadpack analyze`.");
  ImGui::Separator();
  ImGui::Text("Ladder (applied on Reset)");
  int n = int(pending_.shear.run.cell.n);
  if (ImGui::SliderInt("N beads", &n, int(kMinBeads), 2000)) pending_.shear.run.cell.n = unsigned(n);
  float kappa = float(pending_.shear.run.material.kappa), strain = float(pending_.shear.run.control.targetStrain);
  if (ImGui::SliderFloat("κ stiffness", &kappa, 1000, 100000, "%.0f", ImGuiSliderFlags_Logarithmic)) pending_.shear.run.material.kappa = kappa;
  if (ImGui::SliderFloat("strain per I", &strain, 0.2f, 5.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) pending_.shear.run.control.targetStrain = strain;
  ImGui::TextUnformatted("Inertial numbers:");
  const struct {
    const char* label;
    std::vector<double> ladder;
  } ladders[] = {{"quick: 0.1, 0.03", {0.1, 0.03}}, {"0.1, 0.03, 0.01", {0.1, 0.03, 0.01}},
                 {"0.3 … 0.003 (slow)", {0.3, 0.1, 0.03, 0.01, 0.003}}};
  bool first = true;
  for (const auto& l : ladders) {
    if (!first) sameLineIfFits(l.label, true);
    first = false;
    if (ImGui::RadioButton(l.label, pending_.ladder == l.ladder)) pending_.ladder = l.ladder;
  }
  ImGui::Checkbox("simulate (off: run files only)", &pending_.live);
  if (ImGui::Button("Apply & reset (R)")) Reset();
  int spt = pending_.shear.stepsPerTick;
  if (ImGui::SliderInt("speed (steps/tick)", &spt, 1, 5000, "%d", ImGuiSliderFlags_Logarithmic)) {
    pending_.shear.stepsPerTick = spt;
    sim_.post([this, spt] { run_.s.stepsPerTick = spt; });
  }
  ImGui::Separator();
  if (!shown_.valid) return;
  const int k = paper::kappaLevel(settings_.shear.run.material.kappa);
  ImGui::TextWrapped("Paper (%s): μ0* = %.3f, Φ0 = %.4f; Φ_iso(N = %u) = %.4f", paper::kappaLevelName(k),
                     paper::kTableV[k].p0, paper::kTableVI[k].p0, settings_.shear.run.cell.n,
                     paper::isotropicPackingFraction(settings_.shear.run.cell.n));
  if (shown_.phiIso > 0) ImGui::Text("this packing: Φ_iso = %.4f", shown_.phiIso);
  for (const LawPoint& p : shown_.points)
    ImGui::TextWrapped("%sI = %-6g μ* = %.4f ± %.4f  Φ = %.4f ± %.4f  (%s)", p.quasistatic ? "Q: " : "", p.inertia, p.mu,
                       p.muErr, p.phi, p.phiErr, p.source.c_str());
  if (shown_.current)
    ImGui::TextWrapped("running, I = %g: μ* = %.4f ± %.4f, Φ = %.4f ± %.4f, steady from γ = %.2f", shown_.current->inertia,
                       shown_.current->mu, shown_.current->muErr, shown_.current->phi, shown_.current->phiErr,
                       shown_.current->steadyFrom);
}

void FrictionLesson::Draw(render::Frame& f, const DrawContext& ctx) {
  using render::Rect;
  const float fs = ctx.fontSize;
  const Rect A = ctx.area;
  std::string title = "Friction law μ*(I) and Φ(I)";
  if (settings_.live)
    title += fmt("   —   N = %u, κ = %.0f, ζ = %.2f", settings_.shear.run.cell.n, settings_.shear.run.material.kappa, settings_.shear.run.material.zeta);
  f.text({A.x + fs, A.y + 1.7f * fs}, title, fitSize(title, 1.25f * fs, A.w - 2 * fs), kInk, 0, 1);
  const float titleH = 2.4f * fs, gap = 0.5f * fs;
  const float top = A.y + titleH, H = A.h - titleH - gap;
  const float topH = 0.58f * H, botH = H - topH - gap, half = (A.w - gap) / 2;
  const Rect muR{A.x, top, half, topH}, phiR{A.x + half + gap, top, half, topH};
  const Rect strainR{A.x, top + topH + gap, half, botH}, capR{A.x + half + gap, top + topH + gap, half, botH};
  for (const Rect& r : {muR, phiR, strainR, capR}) panelBackground(f, r);
  if (!shown_.valid) {
    placeholder(f, muR, "μ*(I)", "building the gas...", fs);
    return;
  }
  drawLawPlot(f, muR, true, fs);
  drawLawPlot(f, phiR, false, fs);
  drawStrainPlot(f, strainR, fs);
  drawCaption(f, capR, fs);
}

/// μ*(I) (mu) or Φ(I): the points with error bars, the paper's fit, its I → 0 limit, Φ_iso.
void FrictionLesson::drawLawPlot(render::Frame& f, const render::Rect& r, bool mu, float fs) const {
  using render::Curve;
  const int k = paper::kappaLevel(settings_.shear.run.material.kappa);
  const FrictionData& d = shown_;
  const std::string title = mu ? fitTitle({"μ*(I): friction of frictionless beads (Eq. 12)", "μ*(I), Eq. 12"}, fs, r.w - fs)
                               : fitTitle({"Φ(I): no dilatancy (Eq. 17)", "Φ(I), Eq. 17"}, fs, r.w - fs);
  render::PlotDef p = panelPlot(r, fs, title, "inertial number I", mu ? "μ*" : "Φ");
  p.x.log = true;
  double lo = 1e-3, hi = 0.5;
  for (const LawPoint& q : d.points)
    if (!q.quasistatic) lo = std::min(lo, 0.5 * q.inertia), hi = std::max(hi, 2 * q.inertia);
  p.x.autoRange = false;
  p.x.min = lo, p.x.max = hi;
  Curve fit;
  fit.color = kGrey;
  fit.width = 2;
  fit.label = fmt("paper Eq. %d, Table %s (%s)", mu ? 12 : 17, mu ? "V" : "VI", paper::kappaLevelName(k));
  for (int i = 0; i <= 60; ++i) {
    const double I = lo * std::pow(hi / lo, i / 60.0);
    fit.x.push_back(I);
    fit.y.push_back(mu ? paper::frictionEq12(I, settings_.shear.run.material.kappa) : paper::packingFractionEq17(I, settings_.shear.run.material.kappa));
  }
  p.curves.push_back(fit);
  Curve limit;
  limit.color = kGrey;
  limit.width = 1.2f;
  limit.dash = 6;
  limit.label = mu ? fmt("I → 0: μ0* = %.3f ≠ 0", paper::kTableV[k].p0) : fmt("I → 0: Φ0 = %.4f", paper::kTableVI[k].p0);
  limit.x = {lo, hi};
  limit.y.assign(2, mu ? paper::kTableV[k].p0 : paper::kTableVI[k].p0);
  p.curves.push_back(limit);
  if (!mu && d.phiIso > 0) {
    Curve iso;
    iso.color = kGreen;
    iso.width = 1.8f;
    iso.dash = 10;
    iso.label = fmt("Φ_iso = %.4f (this packing, end of O)", d.phiIso);
    iso.x = {lo, hi};
    iso.y = {d.phiIso, d.phiIso};
    p.curves.push_back(iso);
  }
  for (int which = 0; which < 4; ++which) {  // files, live, running, procedure Q (I = 0)
    Curve pts;
    pts.line = false;
    pts.markers = true;
    pts.color = which == 0 ? kBlue : which == 1 ? kRed : which == 2 ? kOrange : kGreen;
    pts.label = which == 0   ? "run files (analyze)"
                : which == 1 ? "this class (analyze)"
                : which == 2 ? "running I"
                             : "procedure Q, I = 0 (on the left edge)";
    auto add = [&](const LawPoint& q) {
      pts.x.push_back(q.quasistatic ? lo : q.inertia);
      pts.y.push_back(mu ? q.mu : q.phi);
      pts.yErr.push_back(mu ? q.muErr : q.phiErr);
    };
    if (which == 2) {
      if (d.current) add(*d.current);
    } else {
      for (const LawPoint& q : d.points)
        if (q.quasistatic == (which == 3) && (which == 3 || q.live == (which == 1))) add(q);
    }
    if (!pts.x.empty()) p.curves.push_back(pts);
  }
  if (mu) p.y.includeZero = true;  // μ0* ≠ 0 is the point: show how far from zero
  legendAboveData(p, fs);          // points and lines are never under the legend
  render::addPlot(f, p);
}

/// Φ against strain for each I of the ladder, with Φ_iso: the fall at the start of shear is
/// the inertial dilation of Eq. 17, larger at larger I, and it stops in the steady state.
void FrictionLesson::drawStrainPlot(render::Frame& f, const render::Rect& r, float fs) const {
  const FrictionData& d = shown_;
  if (d.curves.empty()) {
    placeholder(f, r, "Φ against strain", d.phase == 'O' ? "procedure O: compressing the gas" : "no sheared run yet", fs);
    return;
  }
  render::PlotDef p = panelPlot(
      r, fs, fitTitle({"Φ(γ) at each I: the inertial dilation", "Φ(γ) at each I"}, fs, r.w - fs),
      "strain γ", "Φ");
  const render::Rgba colors[] = {kRed, kOrange, kBlue, kGreen, kInk, kGrey, kRed, kBlue};
  double gmax = settings_.shear.run.control.targetStrain;
  for (size_t c = 0; c < d.curves.size(); ++c) {
    render::Curve cu;
    cu.color = colors[c % 8];
    cu.width = 1.4f;
    cu.label = fmt("I = %g", d.curveInertia[c]);
    for (const Sample& s : d.curves[c]) cu.x.push_back(s.strain), cu.y.push_back(s.phi), gmax = std::max(gmax, s.strain);
    p.curves.push_back(cu);
  }
  if (d.phiIso > 0) {
    render::Curve iso;
    iso.color = kGreen;
    iso.width = 1.8f;
    iso.dash = 10;
    iso.label = "Φ_iso";
    iso.x = {0, gmax};
    iso.y = {d.phiIso, d.phiIso};
    p.curves.push_back(iso);
  }
  p.x.autoRange = false;
  p.x.min = 0, p.x.max = gmax;
  // Every curve starts near Φ_iso at γ = 0 and the largest I runs along the bottom: the
  // legend goes above the data.
  legendAboveData(p, fs);
  render::addPlot(f, p);
}

/// What to see, in short lines (the font shrinks until every line fits the panel).
void FrictionLesson::drawCaption(render::Frame& f, const render::Rect& r, float fs) const {
  const char* lines[] = {
      "What to see",
      "• The beads have no friction, yet μ* stays above",
      "  μ0* ≈ 0.10 as I → 0 (Eq. 12): macroscopic friction.",
      "• Φ falls as I grows: that is inertial dilation,",
      "  Φ(I) of Eq. 17, set by the shear rate.",
      "• As I → 0, Φ climbs back to Φ0 ≈ Φ_iso, the",
      "  isotropic packing's value: no dilatancy.",
      "• Left: Φ drops at the start of shear, then stays:",
      "  the steady part is what each point averages.",
  };
  const int n = int(std::size(lines));
  float size = std::min(fs, (r.h - fs) / (1.45f * float(n)));
  for (const char* l : lines) size = std::min(size, fitSize(l, size, r.w - size));
  for (int i = 0; i < n; ++i)
    f.text({r.x + 0.5f * size, r.y + (1.4f + 1.45f * float(i)) * size}, lines[i], i == 0 ? 1.1f * size : size,
           i == 0 ? kInk : kGrey, 0, 1);
}

int reg = registerLesson("friction", "Friction law μ*(I), Φ(I)", [] { return std::unique_ptr<Lesson>(new FrictionLesson); });

}  // namespace

}  // namespace bp::gui
