// Frame builder: the scene description the renderer and GUI draw from.
#include "beadpack/toymodel/slider_frame.h"

#include <cmath>
#include <stdexcept>

#include "beadpack/toymodel/experiments.h"

namespace bp::toy {

SliderFrame buildSliderFrame(const Slider& slider, const FrameDef& def) {
  if (!(def.windowPeriods > 0) || def.samplesPerPeriod < 2 || !(def.forceScale >= 0))
    throw std::invalid_argument("slider frame: bad FrameDef");
  const Profile& prof = slider.profile();
  const SliderState& s = slider.state();
  const double L = prof.wavelength(), W = slider.def().weight;
  SliderFrame f;
  f.wavelength = L;
  f.height = prof.peakToTrough();
  f.windowLeft = s.position.x - 0.5 * def.windowPeriods * L;
  f.windowRight = s.position.x + 0.5 * def.windowPeriods * L;
  // Profile polyline; at each drop x = kλ, the top (just left) and the foot (x = kλ) both appear.
  const int n = int(std::ceil(def.windowPeriods * def.samplesPerPeriod));
  const double dx = (f.windowRight - f.windowLeft) / n;
  f.profile.reserve(size_t(n) + 8);
  double prevPeriod = prof.period(f.windowLeft);
  for (int i = 0; i <= n; ++i) {
    const double x = f.windowLeft + i * dx;
    const double k = prof.period(x);
    if (prof.hasDrop() && k > prevPeriod) {
      double foot = k * L;
      while (prof.period(foot) < k) foot = std::nextafter(foot, INFINITY);
      const double top = std::nextafter(foot, -INFINITY);
      f.profile.push_back({foot, prof.h(top)});
      f.profile.push_back({foot, prof.h(foot)});
    }
    prevPeriod = k;
    if (f.profile.empty() || x > f.profile.back().x) f.profile.push_back({x, prof.h(x)});
  }
  f.slider = s.position;
  f.velocity = s.velocity;
  f.hasPiston = slider.drive() == Drive::Piston;
  f.pistonTouching = f.hasPiston && s.pushed;
  f.pistonX = s.pistonX;
  const SliderForces F = slider.forces();
  const double scale = def.forceScale > 0 ? def.forceScale : 0.25 * L / W;
  auto arrow = [&](Vec2 force, const char* label) {
    ForceArrow a;
    a.origin = s.position;
    a.vector = {force.x * scale, force.y * scale};
    a.magnitude = std::hypot(force.x, force.y);
    a.label = label;
    a.visible = a.magnitude > 0;
    return a;
  };
  f.weight = arrow(F.weight, "W");
  f.drive = arrow(F.drive, f.hasPiston ? "P" : "F");
  f.reaction = arrow(F.reaction, "R");
  for (const Vec2& p : slider.trace())
    if (p.x >= f.windowLeft && p.x <= f.windowRight) f.trace.push_back(p);
  if (f.trace.empty() || f.trace.back().x != s.position.x || f.trace.back().y != s.position.y)
    f.trace.push_back(s.position);  // the trace always ends at the slider
  f.muApplied = F.drive.x / W;
  f.muRunning = slider.runningFriction();
  f.muStaticExpected = expectedStaticFriction(prof, slider.def().friction);
  f.muDynamicExpected = expectedDynamicFriction(prof);
  f.time = s.time;
  f.travel = slider.travel();
  f.contact = s.contact;
  f.takeoffs = s.takeoffs;
  return f;
}

}  // namespace bp::toy
