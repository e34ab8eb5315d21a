// Lesson "collision" — two beads colliding head on: the contact law (Eqs. 1–3) gives a
// restitution coefficient e_N that depends on ζ but not on the impact speed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <imgui.h>

#include "beadpack/collision.h"
#include "beadpack/contact.h"
#include "beadpack/render/plot.h"
#include "beadpack/run_description.h"
#include "gui_util.h"
#include "lesson.h"

namespace bp::gui {

namespace {

struct CollisionSettings {
  double kappa = RunDescription::Material{}.kappa;  ///< stiffness number κ [-] (the run description's)
  double zeta = 0.55;      ///< viscous damping ζ [-] (the lesson's: e_N ≈ 0.17, visibly inelastic)
  double velocity = 0.01;  ///< impact speed V [√(P a / m)]
};

struct Curve2 {
  std::vector<double> x, y;
};

struct CollisionData {
  bool valid = false;
  CollisionSettings s;
  CollisionResult result;           ///< the engine's collision at (κ, ζ, V)
  std::vector<double> t, h, force;  ///< contact history (own integration of the same law)
  double hmax = 0;
  double anim = 0;                  ///< animation clock [s of wall time], 0..kCycle
  std::vector<double> zetas;        ///< curves of e_N(V), one per ζ
  std::vector<Curve2> byVelocity;   ///< x = log10 V
  Curve2 byZeta;                    ///< e_N(ζ) at V
  bool computing = false;
};

constexpr double kApproach = 1.2, kContact = 1.8, kRebound = 1.5, kCycle = kApproach + kContact + kRebound;

class CollisionLesson : public Lesson {
 public:
  ~CollisionLesson() override { stopWorker(); }
  void ApplyPreset(const app::Preset& p) override {
    if (p.sets("kappa")) pending_.kappa = p.run.material.kappa;
    if (p.sets("zeta")) pending_.zeta = p.run.material.zeta;
  }
  void Set(const std::string& k, const std::string& v) override {
    if (k == "kappa") pending_.kappa = parseParameter(k, "kappa", v);
    else if (k == "zeta") pending_.zeta = parseParameter(k, "zeta", v);
    else if (k == "velocity") pending_.velocity = parseNumber(k, v, 1e-4, 1);
    else throw SettingError("unknown key '" + k + "' for lesson collision (keys: kappa, zeta, velocity)");
  }
  SettingList Settings() const override {
    return {{"kappa", settingNumber(pending_.kappa)}, {"zeta", settingNumber(pending_.zeta)},
            {"velocity", settingNumber(pending_.velocity)}};
  }
  std::string Keys() const override { return "kappa (κ), zeta (ζ, 0..2), velocity (impact speed V, 1e-4..1)"; }
  void Reset() override {
    CollisionSettings s = pending_;
    sim_.post([this, s] { compute(s); });
  }
  void Step() override { data_.take(shown_); }
  bool Ready() const override { return shown_.valid; }
  std::string Status() const override {
    if (!shown_.valid) return "computing collisions...";
    return fmt("e_N = %.4f at ζ = %.2f, V = %g  (contact time %.3g, max deflection %.3g a)", shown_.result.restitution,
               shown_.s.zeta, shown_.s.velocity, shown_.result.contactTime, shown_.result.maxDeflection);
  }

  void DrawControls() override {
    ImGui::TextWrapped("Two beads meet head on at speed V. The damping ζ of Eq. 3 sets the restitution "
                       "coefficient e_N; the impact speed does not.");
    ImGui::Separator();
    bool changed = false;
    float zeta = float(pending_.zeta), v = float(pending_.velocity), kappa = float(pending_.kappa);
    if (ImGui::SliderFloat("ζ damping", &zeta, 0.0f, 1.5f, "%.2f")) pending_.zeta = zeta;
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::SliderFloat("impact speed V", &v, 1e-4f, 0.3f, "%.4f", ImGuiSliderFlags_Logarithmic)) pending_.velocity = v;
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::SliderFloat("κ stiffness", &kappa, 1000, 100000, "%.0f", ImGuiSliderFlags_Logarithmic)) pending_.kappa = kappa;
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    if (changed) Reset();
    if (shown_.valid) {
      ImGui::Separator();
      ImGui::Text("e_N = %.4f", shown_.result.restitution);
      ImGui::Text("energy lost 1 − e_N² = %.1f %%", 100 * shown_.result.energyLoss);
      ImGui::Text("contact time %.4g √(m/aP)", shown_.result.contactTime);
      ImGui::Text("max deflection %.3g a", shown_.result.maxDeflection);
      ImGui::TextWrapped("Paper (secant damping): ζ = 0.05, 0.25, 0.55, 0.98 give e_N = 0.87, 0.49, 0.17, 0.0033.");
    }
  }

  void Draw(render::Frame& f, const DrawContext& ctx) override {
    using render::Rect;
    const float fs = ctx.fontSize;
    const Rect A = ctx.area;
    const CollisionData& d = shown_;
    f.text({A.x + fs, A.y + 1.7f * fs}, "Two beads colliding: restitution e_N against impact speed and ζ", 1.25f * fs, kInk, 0, 1);
    const float top = A.y + 2.4f * fs, gap = 0.5f * fs, H = A.h - 2.4f * fs - gap;
    Rect anim{A.x, top, 0.55f * A.w, 0.48f * H}, hist{anim.x + anim.w + gap, top, A.w - anim.w - gap, anim.h};
    Rect pv{A.x, top + anim.h + gap, 0.5f * (A.w - gap), H - anim.h - gap}, pz{pv.x + pv.w + gap, pv.y, pv.w, pv.h};
    panelBackground(f, anim, false);
    for (const Rect& r : {hist, pv, pz}) panelBackground(f, r);
    if (!d.valid) {
      placeholder(f, anim, "", "computing...", fs);
      return;
    }
    drawAnimation(f, anim, d, fs);
    // Contact history: F_N(t) and h(t), normalised, with the current instant marked.
    {
      render::PlotDef p =
          panelPlot(hist, fs, "During the contact", "t / contact time", "normalised");
      p.legend = render::Legend::TopRight;
      render::Curve cf, ch;
      cf.color = kRed, cf.label = "F_N / max F_N";
      ch.color = kBlue, ch.label = "h / max h", ch.dash = 6;
      double tc = d.t.empty() ? 1 : d.t.back();
      double fmax = 0;
      for (double x : d.force) fmax = std::max(fmax, std::abs(x));
      for (size_t i = 0; i < d.t.size(); ++i) {
        cf.x.push_back(d.t[i] / tc), cf.y.push_back(d.force[i] / std::max(fmax, 1e-300));
        ch.x.push_back(d.t[i] / tc), ch.y.push_back(d.h[i] / std::max(d.hmax, 1e-300));
      }
      p.curves = {cf, ch};
      render::PlotArea pa = render::addPlot(f, p);
      double u = (d.anim - kApproach) / kContact;
      if (u >= 0 && u <= 1) f.line(pa.map(u, pa.y0), pa.map(u, pa.y1), kInk, 1.5f, pa.area);
    }
    {
      render::PlotDef p =
          panelPlot(pv, fs, "e_N against impact speed (one curve per ζ)", "log₁₀ V", "e_N");
      p.y.autoRange = false, p.y.min = 0, p.y.max = 1.05;
      p.legend = render::Legend::TopRight;
      const render::Rgba cols[] = {kBlue, kGreen, kOrange, kRed, kInk};
      for (size_t i = 0; i < d.byVelocity.size(); ++i) {
        render::Curve c;
        c.x = d.byVelocity[i].x, c.y = d.byVelocity[i].y;
        c.color = cols[i % 5];
        c.markers = true;
        c.label = fmt("ζ = %.2f", d.zetas[i]);
        if (i + 1 == d.byVelocity.size()) c.width = 3, c.label += " (yours)";
        p.curves.push_back(c);
      }
      render::PlotArea pa = render::addPlot(f, p);
      double lv = std::log10(d.s.velocity);
      f.line(pa.map(lv, 0), pa.map(lv, 1.05), kGrey, 1.2f, pa.area);
    }
    {
      render::PlotDef p =
          panelPlot(pz, fs, fmt("e_N against ζ at V = %g", d.s.velocity), "ζ", "e_N");
      p.y.autoRange = false, p.y.min = 0, p.y.max = 1.05;
      p.legend = render::Legend::TopRight;
      render::Curve c, paper, you;
      c.x = d.byZeta.x, c.y = d.byZeta.y, c.color = kBlue, c.label = "beadpack";
      paper.x = {0.05, 0.25, 0.55, 0.98}, paper.y = {0.87, 0.49, 0.17, 3.3e-3};
      paper.color = kRed, paper.markers = true, paper.line = false, paper.label = "paper";
      you.x = {d.s.zeta}, you.y = {d.result.restitution}, you.color = kInk, you.markers = true, you.line = false,
      you.label = "yours";
      p.curves = {c, paper, you};
      render::addPlot(f, p);
    }
  }

 private:
  void drawAnimation(render::Frame& f, const render::Rect& r, const CollisionData& d, float fs) {
    // Approach at V, contact slowed down, rebound at e_N V; the overlap is exaggerated so that
    // a deflection of ~1e-3 a can be seen.
    const float capH = 1.9f * fs;
    render::Scene3D sc;
    sc.viewport = r;  // caption drawn over the scene
    (void)capH;
    sc.background = {0.97f, 0.97f, 0.98f, 1};
    sc.camera.target = {0, 0, 0};
    sc.camera.distance = 6.5f;
    sc.camera.azimuth = 0;
    sc.camera.elevation = 12;
    const double exaggerate = d.hmax > 0 ? 0.2 / d.hmax : 1;
    double gap = 0, overlap = 0;  // surface gap [a] (drawn), overlap (drawn)
    const double t = d.anim;
    if (t < kApproach) gap = 1.2 * (1 - t / kApproach);
    else if (t < kApproach + kContact) {
      double u = (t - kApproach) / kContact * (d.t.empty() ? 0 : d.t.back());
      size_t i = size_t(std::lower_bound(d.t.begin(), d.t.end(), u) - d.t.begin());
      if (i < d.h.size()) overlap = std::max(0.0, d.h[i]) * exaggerate;
    } else gap = 1.2 * d.result.restitution * (t - kApproach - kContact) / kApproach;
    const float half = float(0.5 + 0.5 * gap - 0.5 * overlap);
    sc.spheres.push_back({{-half, 0, 0}, 0.5f, {0.20f, 0.45f, 0.75f, 1}});
    sc.spheres.push_back({{half, 0, 0}, 0.5f, {0.85f, 0.45f, 0.15f, 1}});
    f.scenes.push_back(std::move(sc));
    const char* phase = t < kApproach ? "approach at V" : t < kApproach + kContact ? "contact (slowed down)" : "rebound at e_N V";
    f.text({r.x + 0.5f * fs, r.y + 1.35f * fs}, fmt("Head-on collision: %s", phase), 1.1f * fs, kInk, 0, 1);
    f.text({r.x + 0.5f * fs, r.y + r.h - 0.8f * fs}, fmt("e_N = %.4f    deflection drawn ×%.0f", d.result.restitution, exaggerate),
           fs, kGrey, 0, 1);
  }

  // ---- worker side ----
  void compute(const CollisionSettings& s) {
    CollisionData d;
    d.s = s;
    d.computing = true;
    CollisionDef def;
    def.material.stiffnessNumber = s.kappa;
    def.material.viscousDamping = s.zeta;
    def.impactVelocity = s.velocity;
    d.result = simulateCollision(def);
    contactHistory(s, d);
    d.zetas = {0.05, 0.25, 0.55, 0.98, s.zeta};
    for (double z : d.zetas) {
      Curve2 c;
      for (double lv = -3; lv <= -0.99; lv += 0.5) {
        CollisionDef cd = def;
        cd.material.viscousDamping = z;
        cd.impactVelocity = std::pow(10.0, lv);
        c.x.push_back(lv);
        c.y.push_back(simulateCollision(cd).restitution);
      }
      d.byVelocity.push_back(c);
    }
    for (double z = 0; z <= 1.5001; z += 0.1) {
      CollisionDef cd = def;
      cd.material.viscousDamping = z;
      d.byZeta.x.push_back(z);
      d.byZeta.y.push_back(simulateCollision(cd).restitution);
    }
    d.valid = true;
    d.computing = false;
    current_ = std::move(d);
    anim_ = 0;
    data_.publish(CollisionData(current_));
  }

  /// h(t) and F_N(t) over the contact: RK4 on μ ḧ = −F_N(h, ḣ) with μ = m/2 (reduced mass),
  /// the same contact law as the engine (for the picture; e_N comes from simulateCollision).
  static void contactHistory(const CollisionSettings& s, CollisionData& d) {
    MaterialDef md;
    md.stiffnessNumber = s.kappa;
    md.viscousDamping = s.zeta;
    ContactLaw law(md);
    const double hm = hertzMaxDeflection(s.kappa, s.velocity);
    const double tc = 3.3 * hm / s.velocity, dt = tc / 3000;
    double h = 0, v = s.velocity, t = 0;
    auto acc = [&](double hh, double vv) { return -2.0 * law.normalForce(hh, vv); };
    for (int i = 0; i < 60000; ++i) {
      d.t.push_back(t), d.h.push_back(h), d.force.push_back(law.normalForce(h, v));
      d.hmax = std::max(d.hmax, h);
      double k1h = v, k1v = acc(h, v);
      double k2h = v + 0.5 * dt * k1v, k2v = acc(h + 0.5 * dt * k1h, v + 0.5 * dt * k1v);
      double k3h = v + 0.5 * dt * k2v, k3v = acc(h + 0.5 * dt * k2h, v + 0.5 * dt * k2v);
      double k4h = v + dt * k3v, k4v = acc(h + dt * k3h, v + dt * k3v);
      h += dt / 6 * (k1h + 2 * k2h + 2 * k3h + k4h);
      v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      t += dt;
      if (h <= 0 && i > 10) break;
    }
  }

  void Tick() override {
    anim_ += 1.0 / 60;
    if (anim_ >= kCycle) anim_ -= kCycle;
    if (current_.valid) {
      CollisionData d = current_;
      d.anim = anim_;
      data_.publish(std::move(d));
    }
    if (sim_.playing()) std::this_thread::sleep_for(std::chrono::milliseconds(16));
  }

  CollisionSettings pending_;
  CollisionData shown_;
  Latest<CollisionData> data_;
  // worker only
  CollisionData current_;
  double anim_ = 0;
};

int reg = registerLesson("collision", "Two beads colliding", [] { return std::unique_ptr<Lesson>(new CollisionLesson); });

}  // namespace

}  // namespace bp::gui
