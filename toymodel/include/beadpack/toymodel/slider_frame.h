// A plain description of one frame of the slider toy model, for the renderer and the GUI
// (they only read it; no GL here). Built from a Slider by buildSliderFrame.
#pragma once

#include <string>
#include <vector>

#include "beadpack/toymodel/slider.h"

namespace bp::toy {

/// A force drawn as an arrow: from origin, along vector (force × FrameDef::forceScale).
struct ForceArrow {
  Vec2 origin;          ///< tail [m]
  Vec2 vector;          ///< arrow [m] = force [N] × forceScale [m/N]
  double magnitude = 0; ///< |force| [N]
  std::string label;    ///< "W", "F", "P" or "R"
  bool visible = false; ///< false for a zero force (no piston contact, flight reaction, ...)
};

/// Frame options.
struct FrameDef {
  double windowPeriods = 2.5;  ///< width of the profile window around the slider [λ]
  int samplesPerPeriod = 256;  ///< polyline samples per wavelength [-]
  double forceScale = 0;       ///< arrow length per newton [m/N]; 0 → 0.25 λ / W
};

/// Everything a renderer needs to draw the slider scene at one instant.
struct SliderFrame {
  double windowLeft = 0, windowRight = 0;  ///< horizontal extent of the window [m]
  std::vector<Vec2> profile;      ///< surface polyline over the window [m]; a drop is a vertical segment
  Vec2 slider;                    ///< slider position [m]
  Vec2 velocity;                  ///< slider velocity [m/s]
  bool hasPiston = false;         ///< piston drive
  bool pistonTouching = false;    ///< the piston pushes the slider now
  double pistonX = 0;             ///< piston face position [m]
  ForceArrow weight;              ///< W, at the slider
  ForceArrow drive;               ///< F (force drive) or P (piston), at the slider
  ForceArrow reaction;            ///< R, surface reaction (normal + friction), at the slider
  std::vector<Vec2> trace;        ///< recent trajectory inside the window, oldest first [m]
  double muApplied = 0;           ///< current drive force / W [-]
  double muRunning = 0;           ///< piston work / (W × travel) so far (μ_D estimate) [-]
  double muStaticExpected = 0;    ///< tan(φ0 + ψ_max) [-]
  double muDynamicExpected = 0;   ///< total rise / λ [-]
  double time = 0;                ///< t [s]
  double travel = 0;              ///< piston travel (piston drive) or slider travel from start [m]
  double height = 0;              ///< H [m], for scaling
  double wavelength = 0;          ///< λ [m], for scaling
  ContactState contact = ContactState::Slide;  ///< contact state
  long takeoffs = 0;              ///< take-offs so far [-]
};

/// Samples the profile around the slider and collects positions, forces and μ values.
SliderFrame buildSliderFrame(const Slider& slider, const FrameDef& def = {});

}  // namespace bp::toy
