// Lesson "slider" — the bumpy slider of paper §III E 3 (Fig. 12): a point on a periodic
// profile pushed by a force F (it settles where the reaction R balances W + F, so F/W = tan of
// R's angle, up to μ_S) or by a piston at speed V (μ_D = work / (W × travel)). The height
// oscillates but does not grow while the travel does: friction without dilatancy.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <thread>

#include <imgui.h>

#include "beadpack/render/plot.h"
#include "beadpack/render/views.h"
#include "beadpack/toymodel/experiments.h"
#include "beadpack/toymodel/slider_frame.h"
#include "gui_util.h"
#include "lesson.h"

namespace bp::gui {

namespace {

constexpr int kDrawnPoints = 8;  // control points of a drawn profile over one period

struct SliderSettings {
  std::string profile = "sine";                  ///< sine | sawtooth | fourier | drawn
  double height = 0.1;                           ///< H [m] (sine, sawtooth); typical 0.1 λ
  double wavelength = 1.0;                       ///< λ [m]
  std::vector<double> fourier{0.0, 0.05, 0.0, 0.015};  ///< a1, b1, a2, b2 [m]
  std::vector<double> drawn;                     ///< h at k λ / 8, k = 0..7 [m]
  double damping = 0.1;                          ///< c [-] viscous damping
  double friction = 0.0;                         ///< μ0 [-] Coulomb friction at the surface
  bool piston = false;                           ///< piston drive (else force drive)
  double forceRatio = 0.15;                      ///< F/W in force mode [-]
  double velocity = 3e-3;                        ///< piston speed V [m/s]
  double speed = 0;                              ///< simulated seconds per wall second; 0: automatic
};

struct SweepPoint {
  double velocity = 0, inertia = 0, muDynamic = 0, expected = 0;
};

struct SliderData {
  bool valid = false;
  toy::SliderFrame frame;
  toy::SliderForces forces;
  std::vector<double> t, x1, x2;  ///< history for the plots
  double slope = 0;               ///< h′ at the slider
  double muStatic = -1;           ///< measured μ_S (< 0: not measured)
  double muStaticExpected = 0, muDynamicExpected = 0;
  double inertia = 0;             ///< I_toy of the piston run
  double running = 0;             ///< running μ_D
  double timeUnit = 1;            ///< √(Mλ/W): the reduced time unit [s]
  double inertiaPerVelocity = 0;  ///< I_toy / V = √(MH/W) / λ, for the μ plot's speed axis
  bool piston = false;            ///< drive of the running experiment
  std::vector<SweepPoint> sweep;
  std::string status, profileName;
  std::string error;              ///< a setting the model refused (shown in the window)
};

std::shared_ptr<const toy::Profile> buildProfile(const SliderSettings& s) {
  toy::ProfileDef d;
  d.height = s.height;
  d.wavelength = s.wavelength;
  if (s.profile == "drawn") {
    d.kind = "table";
    for (int k = 0; k <= kDrawnPoints; ++k) {
      d.tableX.push_back(s.wavelength * k / kDrawnPoints);
      d.tableH.push_back(s.drawn[size_t(k % kDrawnPoints)]);
    }
  } else {
    d.kind = s.profile;
    d.coefficients = s.fourier;
  }
  return toy::makeProfile(d);
}

class SliderLesson : public Lesson {
 public:
  SliderLesson() {
    for (int k = 0; k < kDrawnPoints; ++k)
      pending_.drawn.push_back(0.05 * std::sin(2 * M_PI * k / kDrawnPoints) + 0.02 * std::cos(4 * M_PI * k / kDrawnPoints));
  }
  ~SliderLesson() override {
    cancel_ = true;
    stopWorker();
  }

  void ApplyPreset(const app::Preset& p) override {
    if (p.slider.profile) Set("profile", *p.slider.profile);
    if (p.slider.height) pending_.height = *p.slider.height;
    if (p.slider.wavelength) pending_.wavelength = *p.slider.wavelength;
    if (p.slider.velocity) pending_.velocity = *p.slider.velocity;
    if (p.slider.damping) pending_.damping = *p.slider.damping;
    if (p.slider.friction) pending_.friction = *p.slider.friction;
  }

  void Set(const std::string& k, const std::string& v) override {
    if (k == "profile") {
      if (v.rfind("fourier:", 0) == 0) {
        toy::ProfileDef d;
        try {
          d = toy::parseProfileSpec(v);
        } catch (const std::exception& e) {
          throw SettingError(std::string("profile: ") + e.what());
        }
        pending_.profile = "fourier";
        pending_.fourier = d.coefficients;
      } else {
        pending_.profile = parseChoice(k, v, {"sine", "sawtooth", "fourier", "drawn"});
      }
    } else if (k == "height") pending_.height = parseNumber(k, v, 1e-3, 10);
    else if (k == "wavelength") pending_.wavelength = parseNumber(k, v, 1e-2, 100);
    else if (k == "damping") pending_.damping = parseNumber(k, v, 0.01, 10);
    else if (k == "friction") pending_.friction = parseNumber(k, v, 0, 2);
    else if (k == "mode") pending_.piston = parseChoice(k, v, {"force", "piston"}) == "piston";
    else if (k == "force") pending_.forceRatio = parseNumber(k, v, 0, 5);
    else if (k == "velocity") pending_.velocity = parseNumber(k, v, 1e-5, 10);
    else if (k == "speed") pending_.speed = parseNumber(k, v, 0, 1e6);
    else if (k == "drawn_points") pending_.drawn = parseDrawn(k, v);
    else throw SettingError("unknown key '" + k + "' for lesson slider (keys: profile, height, wavelength, damping, friction, mode, force, velocity, speed, drawn_points)");
  }

  SettingList Settings() const override {
    std::string profile = pending_.profile;
    if (profile == "fourier") {
      profile = "fourier:";
      for (size_t i = 0; i < pending_.fourier.size(); ++i) profile += (i ? "," : "") + settingNumber(pending_.fourier[i]);
    }
    std::string drawn;
    for (size_t i = 0; i < pending_.drawn.size(); ++i) drawn += (i ? "," : "") + settingNumber(pending_.drawn[i]);
    return {{"profile", profile},
            {"height", settingNumber(pending_.height)},
            {"wavelength", settingNumber(pending_.wavelength)},
            {"damping", settingNumber(pending_.damping)},
            {"friction", settingNumber(pending_.friction)},
            {"mode", pending_.piston ? "piston" : "force"},
            {"force", settingNumber(pending_.forceRatio)},
            {"velocity", settingNumber(pending_.velocity)},
            {"speed", settingNumber(pending_.speed)},
            {"drawn_points", drawn}};
  }

  /// "h0,h1,...,h7": the drawn profile's eight control heights [λ], each within ±10.
  static std::vector<double> parseDrawn(const std::string& k, const std::string& v) {
    std::vector<double> h;
    size_t start = 0;
    while (start <= v.size()) {
      size_t end = v.find(',', start);
      if (end == std::string::npos) end = v.size();
      h.push_back(parseNumber(k, v.substr(start, end - start), -10, 10));
      start = end + 1;
    }
    if (h.size() != size_t(kDrawnPoints))
      throw SettingError(k + ": give " + std::to_string(kDrawnPoints) + " heights separated by commas, got " +
                         std::to_string(h.size()));
    return h;
  }

  std::string Keys() const override {
    return "profile (sine|sawtooth|fourier|fourier:a1,b1,...|drawn), height (H), wavelength (λ), damping, friction (μ0),\n"
           "mode (force|piston), force (F/W), velocity (piston V), speed (sim s per wall s, 0 = auto),\n"
           "drawn_points (the drawn profile: 8 heights h0,...,h7 over one period)";
  }

  void Reset() override {
    cancel_ = true;  // stop a sweep in progress
    SliderSettings s = pending_;
    sim_.post([this, s] {
      cancel_ = false;
      rebuild(s);
    });
  }

  void Step() override { data_.take(shown_); }

  std::string Status() const override { return shown_.status; }
  bool Ready() const override { return shown_.valid; }

  void DrawControls() override {
    ImGui::TextWrapped("A slider on a bumpy, frictionless profile needs a force to move: the profile gives it "
                       "friction, yet on average it does not rise (no dilatancy).");
    ImGui::Separator();
    const char* kinds[] = {"sine", "sawtooth", "fourier", "drawn"};
    int kind = 0;
    for (int i = 0; i < 4; ++i)
      if (pending_.profile == kinds[i]) kind = i;
    bool changed = false;
    if (ImGui::Combo("profile", &kind, kinds, 4)) pending_.profile = kinds[kind], changed = true;
    float H = float(pending_.height), damping = float(pending_.damping), mu0 = float(pending_.friction);
    if (pending_.profile == "sine" || pending_.profile == "sawtooth") {
      if (ImGui::SliderFloat("height H / λ", &H, 0.01f, 0.5f, "%.3f")) pending_.height = H;
      changed |= ImGui::IsItemDeactivatedAfterEdit();
    } else if (pending_.profile == "fourier") {
      for (size_t i = 0; i < pending_.fourier.size(); ++i) {
        float c = float(pending_.fourier[i]);
        std::string label = (i % 2 ? "b" : "a") + std::to_string(i / 2 + 1);
        if (ImGui::SliderFloat(label.c_str(), &c, -0.1f, 0.1f, "%.3f")) pending_.fourier[i] = c;
        changed |= ImGui::IsItemDeactivatedAfterEdit();
      }
    } else {
      changed |= drawEditor();
    }
    if (ImGui::SliderFloat("damping c", &damping, 0.02f, 2.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) pending_.damping = damping;
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::SliderFloat("surface μ0", &mu0, 0.0f, 0.5f, "%.2f")) pending_.friction = mu0;
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::Separator();
    int mode = pending_.piston ? 1 : 0;
    ImGui::RadioButton("force F", &mode, 0);
    sameLineIfFits("piston at speed V", true);
    ImGui::RadioButton("piston at speed V", &mode, 1);
    if ((mode == 1) != pending_.piston) pending_.piston = mode == 1, changed = true;
    if (!pending_.piston) {
      float fr = float(pending_.forceRatio);
      float hi = float(std::max(0.5, 1.3 * shown_.muStaticExpected));
      if (ImGui::SliderFloat("F / W", &fr, 0.0f, hi, "%.3f")) {
        pending_.forceRatio = fr;
        double F = fr;
        sim_.post([this, F] {
          if (slider_) slider_->setForce(F * slider_->def().weight);
        });
      }
      ImGui::TextWrapped("The slider moves to where R balances W + F. Beyond F/W = μ_S there is no equilibrium.");
    } else {
      float V = float(pending_.velocity);
      if (ImGui::SliderFloat("piston V [λ/s]", &V, 1e-4f, 1.0f, "%.4f", ImGuiSliderFlags_Logarithmic)) pending_.velocity = V;
      changed |= ImGui::IsItemDeactivatedAfterEdit();
    }
    float sp = float(pending_.speed);
    if (ImGui::SliderFloat("playback ×", &sp, 0.0f, 1000.0f, sp == 0 ? "auto" : "%.2f", ImGuiSliderFlags_Logarithmic)) {
      pending_.speed = sp;
      double s = sp;
      sim_.post([this, s] { speed_ = s > 0 ? s : autoSpeed(current_); });
    }
    if (changed) Reset();
    ImGui::Separator();
    if (ImGui::Button("Measure μ_S (force ramp)")) sim_.post([this] { measureStatic(); });
    sameLineIfFits("μ_D vs V");
    if (ImGui::Button("μ_D vs V")) sim_.post([this] { sweep(); });
    const SliderData& d = shown_;
    if (d.valid) {
      ImGui::TextWrapped("μ_S: measured %s   analytic %.4f", d.muStatic < 0 ? "—" : fmt("%.4f", d.muStatic).c_str(), d.muStaticExpected);
      if (d.piston) ImGui::TextWrapped("μ_D: running %.4f   slow limit %.4f", d.running, d.muDynamicExpected);
      else
        ImGui::TextWrapped("F/W = %.3f is %s μ_S: %s. (μ_D needs the piston; slow limit %.4f.)", d.frame.muApplied,
                           d.frame.muApplied < d.muStaticExpected ? "below" : "above",
                           d.frame.muApplied < d.muStaticExpected ? "the slider holds" : "it runs away", d.muDynamicExpected);
      if (!d.error.empty()) ImGui::TextColored({0.9f, 0.2f, 0.2f, 1}, "%s", d.error.c_str());
    }
  }

  void Draw(render::Frame& f, const DrawContext& ctx) override {
    using render::Rect;
    const float fs = ctx.fontSize;
    const Rect A = ctx.area;
    const SliderData& d = shown_;
    const std::string title =
        "Bumpy slider — friction without dilatancy" + (d.valid ? "   (" + d.profileName + ")" : std::string());
    f.text({A.x + fs, A.y + 1.7f * fs}, title, fitSize(title, 1.25f * fs, A.w - 2 * fs), kInk, 0, 1);
    const float top = A.y + 2.4f * fs, gap = 0.5f * fs, H = A.h - 2.4f * fs - gap;
    Rect scene{A.x, top, A.w, 0.5f * H};
    panelBackground(f, scene);
    if (!d.valid) {
      placeholder(f, scene, "", d.error.empty() ? "starting..." : d.error, fs);
      return;
    }
    render::addSliderPanel(f, {scene.x, scene.y, scene.w, scene.h - 3.2f * fs}, d.frame, fs);
    // The force balance: W, F, R and R's angle from the vertical against the local slope.
    const auto& fo = d.forces;
    double R = std::hypot(fo.reaction.x, fo.reaction.y);
    double ang = std::atan2(fo.reaction.x, fo.reaction.y) * 180 / M_PI;  // from vertical, + leans back against F
    double slopeAng = std::atan(d.slope) * 180 / M_PI;
    auto noNegZero = [](double v, double eps) { return std::abs(v) < eps ? 0.0 : v; };  // no "-0.0°"
    const double W = std::hypot(fo.weight.x, fo.weight.y), tilt = noNegZero(-ang, 0.05);
    const double tanTilt = noNegZero(std::tan(-ang * M_PI / 180), 5e-4), slope = noNegZero(slopeAng, 0.05);
    const std::string push = d.frame.hasPiston ? fmt("P = %.3f", fo.piston) : fmt("F = %.3f", fo.drive.x);
    // A narrow lesson area (1024x640 with a UI scale) takes the shorter wording of each line.
    const float lineW = scene.w - 2 * fs;
    const std::string l = fitLine({fmt("W = %.3f    %s    R = %.3f    R tilted %.1f° (tan = %.3f)    slope %.1f°", W,
                                       push.c_str(), R, tilt, tanTilt, slope),
                                   fmt("W = %.3f   %s   R = %.3f   R tilt %.1f°   slope %.1f°", W, push.c_str(), R, tilt, slope)},
                                  1.1f * fs, lineW);
    f.text({scene.x + fs, scene.y + scene.h - 1.2f * fs}, l, fitSize(l, 1.1f * fs, lineW), kInk, 0, 1);
    const std::string measured = d.muStatic < 0 ? "(press Measure)" : fmt("%.4f", d.muStatic);
    const std::string tail =
        d.piston ? fmt("μ_D running %.4f, slow limit (total rise / λ) = %.4f", d.running, d.muDynamicExpected)
                 : fmt("F/W = %.3f %s μ_S", d.frame.muApplied, d.frame.muApplied < d.muStaticExpected ? "<" : "≥");
    const std::string tailShort = d.piston ? fmt("μ_D %.4f, slow limit %.4f", d.running, d.muDynamicExpected) : tail;
    const std::string m =
        fitLine({fmt("μ_S measured %s, analytic tan(φ0+ψmax) = %.4f      %s", measured.c_str(), d.muStaticExpected, tail.c_str()),
                 fmt("μ_S measured %s, analytic %.4f   %s", d.muStatic < 0 ? "—" : measured.c_str(), d.muStaticExpected,
                     tailShort.c_str())},
                1.05f * fs, lineW);
    f.text({scene.x + fs, scene.y + scene.h - 2.6f * fs}, m, fitSize(m, 1.05f * fs, lineW), kGrey, 0, 1);

    const float by = top + scene.h + gap, bh = A.h - (by - A.y);
    const float w = (A.w - 2 * gap) / 3;
    auto plot = [&](float x, const std::vector<std::string>& titles, const std::string& ylab, const std::vector<double>& xs,
                    const std::vector<double>& ys, const render::Rgba& c) {
      Rect pr{x, by, w, bh};
      panelBackground(f, pr);
      render::PlotDef p = panelPlot(pr, fs, "", "time t / √(Mλ/W)", ylab);
      p.title = fitTitle(titles, fs, titleRoom(p));  // the room the labels leave
      p.legend = render::Legend::None;
      render::Curve cv;
      cv.x = xs, cv.y = ys, cv.color = c;
      p.curves.push_back(cv);
      if (xs.size() < 2) {
        placeholder(f, pr, p.title, "press play", fs);
        return;
      }
      render::addPlot(f, p);
    };
    std::vector<double> tr(d.t);
    for (double& t : tr) t /= d.timeUnit;
    plot(A.x, {"Height of the slider x₂(t)", "Height x₂(t)", "x₂(t)"}, "x₂ / λ", tr, d.x2, kBlue);
    plot(A.x + w + gap, {"Horizontal travel x₁(t)", "Travel x₁(t)", "x₁(t)"}, "x₁ / λ", tr, d.x1, kRed);
    drawFriction(f, {A.x + 2 * (w + gap), by, w, bh}, d, fs);
  }

  /// μ_S and μ_D on one plot: μ_D against piston speed (the sweep's points), μ_S as a
  /// horizontal line (analytic; the measured value dashed when measured), and the slow-speed
  /// limit μ_D → total rise / λ marked. Before a sweep the lines alone show μ_S > μ_D.
  static void drawFriction(render::Frame& f, const render::Rect& pr, const SliderData& d, float fs) {
    panelBackground(f, pr);
    render::PlotDef p = panelPlot(pr, fs, "", "log₁₀ I_toy", "μ");  // I_toy = (V/λ)√(MH/W) (docs/gui.md)
    p.title = fitTitle({"μ_S and μ_D vs speed", "μ_S, μ_D vs speed", "μ_S, μ_D"}, fs, titleRoom(p));
    // Room above μ_S for its label; zero at the bottom; lines labelled at their ends (no
    // legend over the data).
    double top = std::max(d.muStaticExpected, d.muStatic);
    for (const auto& s : d.sweep) top = std::max(top, s.muDynamic);
    p.y.autoRange = false, p.y.min = 0, p.y.max = 1.25 * top;
    p.legend = render::Legend::None;
    // Speed axis: the sweep's speeds, else V = 1e-3..1 λ/s (the sweep's range).
    double x0 = std::log10(std::max(1e-12, 1e-3 * d.inertiaPerVelocity)), x1 = std::log10(std::max(1e-11, d.inertiaPerVelocity));
    for (const auto& s : d.sweep) x0 = std::min(x0, std::log10(s.inertia)), x1 = std::max(x1, std::log10(s.inertia));
    x0 -= 0.2, x1 += 0.2;
    p.x.autoRange = false, p.x.min = x0, p.x.max = x1;
    render::Curve ms, lim, meas, msMeas;
    ms.color = kBlue, ms.label = fmt("μ_S = %.3f (analytic)", d.muStaticExpected), ms.x = {x0, x1}, ms.y = {d.muStaticExpected, d.muStaticExpected};
    lim.color = kInk, lim.dash = 6, lim.label = fmt("slow limit μ_D = %.3f", d.muDynamicExpected);
    lim.x = {x0, x1}, lim.y = {d.muDynamicExpected, d.muDynamicExpected};
    meas.color = kRed, meas.markers = true, meas.label = "μ_D measured (piston)";
    for (const auto& s : d.sweep) meas.x.push_back(std::log10(s.inertia)), meas.y.push_back(s.muDynamic);
    p.curves = {ms, lim};
    if (d.muStatic >= 0) {
      msMeas.color = kBlue, msMeas.dash = 4, msMeas.label = fmt("μ_S = %.3f (measured)", d.muStatic);
      msMeas.x = {x0, x1}, msMeas.y = {d.muStatic, d.muStatic};
      p.curves.push_back(msMeas);
    }
    if (!meas.x.empty()) p.curves.push_back(meas);
    render::PlotArea pa = render::addPlot(f, p);
    // Labels just above the lines, at the left; the slow-speed limit marked at the slow end.
    render::P2 s0 = pa.map(x0, d.muStaticExpected), l0 = pa.map(x0, d.muDynamicExpected);
    // Inside the plot area, in the shorter wording (then smaller) when the plot is narrow.
    const std::string sLab = fmt("μ_S = %.3f", d.muStaticExpected);
    const std::string lLab = fitLine({fmt("μ_D slow limit = %.3f", d.muDynamicExpected), fmt("μ_D = %.3f", d.muDynamicExpected)},
                                     fs, pa.area.w - 1.3f * fs);
    f.text({s0.x + 0.4f * fs, s0.y - 0.3f * fs}, sLab, fitSize(sLab, fs, pa.area.w - 0.7f * fs), kBlue, 0, 1);
    f.text({l0.x + 1.0f * fs, l0.y - 0.3f * fs}, lLab, fitSize(lLab, fs, pa.area.w - 1.3f * fs), kInk, 0, 1);
    f.fillRect({l0.x, l0.y - 0.35f * fs, 0.7f * fs, 0.7f * fs}, kInk, true);
    const std::string hint = fitLine(d.sweep.empty() ? std::vector<std::string>{"press “μ_D vs V”", "“μ_D vs V”"}
                                                     : std::vector<std::string>{"red: μ_D measured", "red: μ_D"},
                                     fs, pa.area.w - 0.6f * fs);
    f.text({pa.area.x + pa.area.w - 0.3f * fs, pa.area.y + pa.area.h - 0.4f * fs}, hint,
           fitSize(hint, fs, pa.area.w - 0.6f * fs), d.sweep.empty() ? kGrey : kRed, 1, 1);
  }

 private:
  static double autoSpeed(const SliderSettings& s) {
    // Force mode: a few times real time; piston: about one wavelength every 4 s.
    return s.piston ? std::max(1.0, 0.25 * s.wavelength / s.velocity) : 3.0;
  }

  /// The drawn profile's editor: drag the control points up and down. Returns true on release.
  bool drawEditor() {
    ImGui::Text("drag the points (one period):");
    const ImVec2 size(ImGui::GetContentRegionAvail().x, 110);
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("profile-editor", size);
    const bool active = ImGui::IsItemActive();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, {p0.x + size.x, p0.y + size.y}, IM_COL32(245, 240, 230, 255));
    const double hmax = 0.15;  // ± range of the editor [λ]
    auto toScreen = [&](int k, double h) {
      return ImVec2(p0.x + size.x * float(k) / kDrawnPoints, p0.y + size.y * float(0.5 - 0.5 * h / hmax));
    };
    if (ImGui::IsItemClicked()) {
      float mx = ImGui::GetIO().MousePos.x;
      drag_ = std::clamp(int(std::lround((mx - p0.x) / size.x * kDrawnPoints)), 0, kDrawnPoints) % kDrawnPoints;
    }
    if (active && drag_ >= 0) {
      double h = (0.5 - (ImGui::GetIO().MousePos.y - p0.y) / size.y) * 2 * hmax;
      pending_.drawn[size_t(drag_)] = std::clamp(h, -hmax, hmax);
    }
    for (int k = 0; k < kDrawnPoints; ++k) {
      ImVec2 a = toScreen(k, pending_.drawn[size_t(k)]), b = toScreen(k + 1, pending_.drawn[size_t((k + 1) % kDrawnPoints)]);
      dl->AddLine(a, b, IM_COL32(90, 64, 30, 255), 2.0f);
    }
    for (int k = 0; k <= kDrawnPoints; ++k)
      dl->AddCircleFilled(toScreen(k, pending_.drawn[size_t(k % kDrawnPoints)]), 5.0f,
                          k % kDrawnPoints == drag_ ? IM_COL32(220, 60, 40, 255) : IM_COL32(40, 80, 160, 255));
    bool released = ImGui::IsItemDeactivated() && drag_ >= 0;
    if (!active) drag_ = -1;
    return released;
  }

  // ---- worker side ----
  void rebuild(const SliderSettings& s) {
    current_ = s;
    error_.clear();
    history_t_.clear(), history_x1_.clear(), history_x2_.clear();
    muStatic_ = -1;
    sweep_.clear();
    try {
      profile_ = buildProfile(s);
      toy::SliderDef def = toy::defaultSliderDef();
      def.damping = s.damping;
      def.friction = s.friction;
      def.pistonVelocity = s.velocity;
      slider_ = std::make_unique<toy::Slider>(profile_, def);
      if (s.piston) slider_->startPiston();
      else slider_->setForce(s.forceRatio * def.weight);
    } catch (const std::exception& e) {
      slider_.reset();
      error_ = std::string("this profile cannot be used: ") + e.what();
    }
    speed_ = s.speed > 0 ? s.speed : autoSpeed(s);
    last_ = std::chrono::steady_clock::now();
    publish();
  }

  void Tick() override {
    auto now = std::chrono::steady_clock::now();
    double wall = std::min(0.05, std::chrono::duration<double>(now - last_).count());
    last_ = now;
    if (!sim_.playing()) wall = 1.0 / 60;  // single step: one display frame of simulated time
    if (slider_) {
      slider_->step(std::max(1e-6, wall * speed_));
      const auto& st = slider_->state();
      history_t_.push_back(st.time);
      history_x1_.push_back(st.position.x / profile_->wavelength());
      history_x2_.push_back(st.position.y / profile_->wavelength());
      if (history_t_.size() > 4000) {  // keep every other point: the whole run stays visible
        auto thin = [](std::vector<double>& v) {
          std::vector<double> w;
          for (size_t i = 0; i < v.size(); i += 2) w.push_back(v[i]);
          v.swap(w);
        };
        thin(history_t_), thin(history_x1_), thin(history_x2_);
      }
    }
    publish();
    std::this_thread::sleep_for(std::chrono::milliseconds(8));  // the model is cheap: do not spin
  }

  void measureStatic() {
    if (!profile_) return;
    status_ = "measuring μ_S...";
    publish();
    toy::StaticFrictionResult r = toy::measureStaticFriction(profile_, slider_->def());
    muStatic_ = r.muStatic;
    status_.clear();
    publish();
  }

  void sweep() {
    if (!profile_) return;
    sweep_.clear();
    const double vs[] = {1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0};
    for (double v : vs) {
      if (cancel_) break;
      status_ = fmt("μ_D sweep: piston at V = %g ...", v);
      publish();
      toy::SliderDef def = slider_->def();
      def.pistonVelocity = v * profile_->wavelength();
      toy::PistonRunDef run;
      run.transientPeriods = 1;
      run.periods = 3;
      toy::DynamicResult r = toy::measureDynamicFriction(profile_, def, run);
      sweep_.push_back({def.pistonVelocity, r.inertia, r.muDynamic, r.muDynamicExpected});
    }
    status_.clear();
    publish();
  }

  void publish() {
    SliderData d;
    d.error = error_;
    d.status = status_;
    if (slider_) {
      d.valid = true;
      d.frame = toy::buildSliderFrame(*slider_);
      d.forces = slider_->forces();
      d.t = history_t_, d.x1 = history_x1_, d.x2 = history_x2_;
      d.slope = profile_->slope(slider_->state().position.x);
      d.muStatic = muStatic_;
      d.muStaticExpected = toy::expectedStaticFriction(*profile_, slider_->def().friction);
      d.muDynamicExpected = toy::expectedDynamicFriction(*profile_);
      d.running = slider_->runningFriction();
      d.inertia = slider_->inertiaNumber();
      d.sweep = sweep_;
      d.profileName = profileLabel(*profile_);
      d.piston = current_.piston;
      const toy::SliderDef& sd = slider_->def();
      d.timeUnit = std::sqrt(sd.mass * profile_->wavelength() / sd.weight);
      d.inertiaPerVelocity = std::sqrt(sd.mass * profile_->stats().height / sd.weight) / profile_->wavelength();
      if (d.status.empty())
        d.status = current_.piston ? fmt("piston at V = %g, I_toy = %.3g, playback ×%.3g", current_.velocity, d.inertia, speed_)
                                   : fmt("force F/W = %.3f (%s), playback ×%.3g", d.frame.muApplied,
                                         toy::contactName(d.frame.contact), speed_);
    }
    data_.publish(std::move(d));
  }

  SliderSettings pending_;  // UI
  int drag_ = -1;
  SliderData shown_;
  Latest<SliderData> data_;
  std::atomic<bool> cancel_{false};
  // worker only
  SliderSettings current_;
  std::shared_ptr<const toy::Profile> profile_;
  std::unique_ptr<toy::Slider> slider_;
  double speed_ = 1;
  std::chrono::steady_clock::time_point last_{};
  std::vector<double> history_t_, history_x1_, history_x2_;
  double muStatic_ = -1;
  std::vector<SweepPoint> sweep_;
  std::string status_, error_;
};

int reg = registerLesson("slider", "Bumpy slider", [] { return std::unique_ptr<Lesson>(new SliderLesson); });

}  // namespace

}  // namespace bp::gui
