// The packing ↔ slider analogy: the stress drops the view marks, the strain → travel mapping and the
// slider that follows the packing. No GL.
#include "beadpack/render/analogy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "beadpack/reference/paper.h"

namespace bp::render {

std::vector<analysis::StressDrop> analogyStressDrops(std::span<const double> mu, const StressDropDef& def) {
  if (def.given) return analysis::dropsWithin(*def.given, mu.size());
  return analysis::detectStressDrops({.mu = mu}, analysis::noiseRule(mu, def.sigmas, def.minRelative));
}

double StrainToTravel::travel(double g) const {
  return std::max(0.0, (g - strain0) * wavelength / strainPeriod);
}

double StrainToTravel::strain(double x) const { return strain0 + x * strainPeriod / wavelength; }

StrainToTravel chooseStrainToTravel(std::span<const double> drops, double firstStrain, double period,
                                    double fallbackPeriod, double wavelength, double startX, double crestX) {
  if (!(fallbackPeriod > 0) || !(wavelength > 0)) throw std::invalid_argument("strain period and wavelength must be > 0");
  StrainToTravel m;
  m.wavelength = wavelength;
  m.strainPeriod = fallbackPeriod;
  m.strain0 = firstStrain;
  if (period > 0)
    m.strainPeriod = period;
  else if (drops.size() >= 2 && drops.back() > drops.front())
    m.strainPeriod = (drops.back() - drops.front()) / double(drops.size() - 1);
  if (!drops.empty()) {
    // Travel from the start to the first crest ahead: (crest − start) mod λ, in (0, λ].
    double d = std::fmod(crestX - startX, wavelength);
    if (d <= 0) d += wavelength;
    m.strain0 = drops.front() - d * m.strainPeriod / wavelength;
  }
  return m;
}

double paperDynamicFriction(double inertia) {
  return reference::eq12Mu(std::max(0.0, inertia), reference::kTable5[0]);  // Eq. 12, Table V, κ1
}
double paperStaticFriction(unsigned n) { return reference::eq20StaticFriction(double(std::max(1u, n))); }  // Eq. 20

double crestPosition(const toy::Profile& p) {
  const int samples = 4096;
  const double L = p.wavelength();
  double best = -INFINITY, x = 0;
  for (int k = 0; k < samples; ++k) {
    const double s = (k + 0.5) * L / samples;
    const double h = p.h(s);
    if (h > best) best = h, x = s;
  }
  return x;
}

AnalogySlider::AnalogySlider(std::shared_ptr<const toy::Profile> profile, const toy::SliderDef& def,
                             const StrainToTravel& map)
    : slider_(profile, def), map_(map) {
  if (!(map.strainPeriod > 0) || !(map.wavelength > 0)) throw std::invalid_argument("strain period must be > 0");
  startX_ = slider_.state().position.x;
  crestX_ = crestPosition(*profile);
  crestsPassed_ = std::floor((startX_ - crestX_) / profile->wavelength());
  slider_.startPiston();
  record();
}

void AnalogySlider::follow(double strain) {
  const double target = map_.travel(strain);
  if (!(target > travel_)) return;
  const double V = slider_.def().pistonVelocity, L = slider_.profile().wavelength();
  const double t0 = slider_.state().time - travel_ / V;  // clock when the piston started
  const double maxStep = L / 128;
  while (travel_ < target) {
    travel_ = std::min(target, travel_ + maxStep);
    slider_.advanceTo(t0 + travel_ / V);
    record();
  }
}

void AnalogySlider::record() {
  const toy::SliderState& s = slider_.state();
  const double W = slider_.def().weight, L = slider_.profile().wavelength();
  history_.travel.push_back(travel_);
  history_.force.push_back(slider_.forces().piston / W);
  history_.height.push_back(s.position.y);
  const double k = std::floor((s.position.x - crestX_) / L);
  for (; crestsPassed_ < k; crestsPassed_ += 1) history_.falls.push_back(travel_);
}

}  // namespace bp::render
