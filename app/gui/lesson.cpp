#include "lesson.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "beadpack/run_description.h"

namespace bp::gui {

void readLessonRunFile(LessonRunFile& r, const std::string& path, bool usable) {
  r.path = path;
  try {
    r.run = usable ? io::readUsableRunFile(path) : io::readRunFile(path);
  } catch (const std::exception& e) {
    throw SettingError(std::string("file: ") + e.what());
  }
  r.law = std::make_unique<ContactLaw>(materialDef(r.run.params.material));
}

namespace {
std::vector<LessonEntry>& registry() {
  static std::vector<LessonEntry> r;
  return r;
}
}  // namespace

int registerLesson(const std::string& name, const std::string& title, std::function<std::unique_ptr<Lesson>()> create) {
  auto& r = registry();
  r.push_back({name, title, std::move(create)});
  // Fixed teaching order whatever the link order: shear, slider, collision, then others by name.
  auto rank = [](const std::string& n) { return n == "shear" ? 0 : n == "slider" ? 1 : n == "collision" ? 2 : 3; };
  std::sort(r.begin(), r.end(), [&](const LessonEntry& a, const LessonEntry& b) {
    return rank(a.name) != rank(b.name) ? rank(a.name) < rank(b.name) : a.name < b.name;
  });
  return int(r.size());
}

const std::vector<LessonEntry>& lessons() { return registry(); }

const LessonEntry* findLesson(const std::string& name) {
  for (const auto& e : registry())
    if (e.name == name) return &e;
  return nullptr;
}

std::string lessonNames() {
  std::string s;
  for (const auto& e : registry()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

LessonHelp lessonHelp(const std::string& name) {
  if (name == "shear")
    return {"Procedure O first compresses a gas (Φ = 0.3) into a packing: Φ and z climb. Then shear at constant "
            "inertial number I: the beads have no friction, yet μ = −σ₁₂/σ₂₂ settles near 0.1 (plus a part that grows "
            "with I, Eq. 12). Φ falls a little at the start of shear: that is the inertial dilation Φ(I) of Eq. 17, "
            "which vanishes as I → 0 (Φ → Φ_iso) — no dilatancy in the quasi-static limit. The velocity profile "
            "is nearly affine; the space-time map shows transient shear bands. With procedure S (preset "
            "classroom-static) τ is raised step by step instead: the bottom plots show Φ, z and γ against τ/P, one "
            "point per increment in equilibrium — Φ stays on the Φ_iso line while τ rises (Fig. 11: no dilatancy) "
            "until a τ fails to equilibrate within the step budget (orange line; μ_stat = τ_max/P, Eq. 19).",
            {"The contacts are frictionless. Where does the resistance to shear (μ ≈ 0.1) come from?",
             "Φ drops when shearing starts. Is that dilatancy? Run at a lower I: does the drop shrink?",
             "Colour by contacts: how many contacts does a bead have (z), and where are the rattlers?"}};
  if (name == "slider")
    return {"A point pushed over a frictionless bumpy profile. With a force F it holds until F/W reaches μ_S "
            "(the steepest slope); with a piston it keeps moving with an average push μ_D = total rise / λ at slow "
            "speed. For a sine μ_S > μ_D; for a sawtooth they are equal. The height x₂ goes up and down but does "
            "not grow, while the travel x₁ does: friction without dilatancy.",
            {"Raise F/W slowly in force mode. At which value does the slider run away, and where on the profile "
             "was it just before?",
             "Press “μ_D vs V”: why is μ_D below μ_S at slow speed? What happens at high speed?",
             "Switch to the sawtooth: why do μ_S and μ_D become equal? What does that say about a very large packing?"}};
  if (name == "collision")
    return {"Two beads meet head on. The contact law (Eqs. 1–3) is a spring with a viscous damper: the damping ζ "
            "sets the restitution coefficient e_N, and e_N does not depend on the impact speed (flat lines in the "
            "left plot). The paper's values: ζ = 0.05, 0.25, 0.55, 0.98 give e_N = 0.87, 0.49, 0.17, 0.0033.",
            {"Change the impact speed V: does e_N change? Why is that convenient for a simulation?",
             "Which ζ makes the collision almost perfectly inelastic? What does that do to a dense flow?",
             "Raise κ: the contact gets shorter and stiffer. What does κ → ∞ mean for the beads?"}};
  if (name == "analogy")
    return {"Left, a small packing sheared; right, its equivalent slider (Fig. 12b) pushed as the packing shears. "
            "The shear stress builds up while the force network holds, then drops at a rearrangement (red), as the "
            "slider climbs and falls (orange). Φ wanders but does not keep growing; the slider's height comes back.",
            {"No contact has friction. Which part of the slider plays the role of the force network?",
             "Does the packing, on average, swell as it is sheared? Compare Φ with the slider's height.",
             "Why is μ_S larger than μ_D, and what happens to the difference as N grows?"}};
  if (name == "friction")
    return {"One packing, sheared at several inertial numbers I in turn. Each run gives a point of μ*(I) and of Φ(I) "
            "with its error bar (the analysis of `beadpack analyze`), beside the paper's fits: Eq. 12 for μ* and "
            "Eq. 17 for Φ. μ* stays above μ0* ≈ 0.1 as I falls: friction without contact friction. Φ falls as I "
            "grows (inertial dilation) and climbs back to Φ0 ≈ Φ_iso, the isotropic packing's value, as I → 0: no "
            "dilatancy. The Φ(γ) plot shows the drop at the start of each shear, larger at larger I.",
            {"Extrapolate the red points to I → 0. Is μ* zero there? What does that say about a frictionless pack?",
             "Φ is lower at larger I. Is the packing dilating because it is sheared, or because it flows fast?",
             "Compare Φ at the smallest I with the green Φ_iso line: what would Φ be for a very slow shear?"}};
  if (name == "replay")
    return {"A recorded run played back: the packing (or its force chains) and the velocity profile of each "
            "snapshot, with μ and Φ against strain and a red cursor at the snapshot shown. Use it for what is too "
            "slow live: low I, large N, procedure S (Φ flat while τ rises, Fig. 11). Scrub with the slider, change "
            "the speed (0.25×–4×), loop.",
            {"Scrub to where μ stops growing. From which strain is the flow steady?",
             "Does Φ keep falling during the steady part, or fluctuate around a value?",
             "Compare two runs at different I: which has the larger μ and the lower Φ (Eqs. 12 and 17)?"}};
  return {};
}

double parseNumber(const std::string& key, const std::string& v, double lo, double hi) {
  errno = 0;
  char* end = nullptr;
  double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE || !std::isfinite(x))
    throw SettingError(key + ": '" + v + "' is not a finite number");
  if (x < lo || x > hi) {
    char buf[128];
    std::snprintf(buf, sizeof buf, " is out of range [%g, %g]", lo, hi);
    throw SettingError(key + " = " + v + buf);
  }
  return x;
}

long long parseInteger(const std::string& key, const std::string& v, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE) throw SettingError(key + ": '" + v + "' is not an integer");
  if (x < lo || x > hi)
    throw SettingError(key + " = " + v + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

double parseParameter(const std::string& key, const char* parameter, const std::string& v) {
  const double x = parseNumber(key, v, -HUGE_VAL, HUGE_VAL);
  if (std::string why = checkParameter(parameter, x); !why.empty())
    throw SettingError(key == parameter ? why : key + ": " + why);
  return x;
}

bool parseBool(const std::string& key, const std::string& v) {
  if (v == "1" || v == "true" || v == "on" || v == "yes") return true;
  if (v == "0" || v == "false" || v == "off" || v == "no") return false;
  throw SettingError(key + ": '" + v + "' is not on/off (use on, off, true, false, 1, 0)");
}

std::string parseChoice(const std::string& key, const std::string& v, const std::vector<std::string>& choices) {
  for (const auto& c : choices)
    if (c == v) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw SettingError(key + ": unknown value '" + v + "' (choose " + list + ")");
}

}  // namespace bp::gui
