// The packing ↔ slider analogy of paper §III E 3 (Fig. 12): shear stress σ12 ↔ push F,
// normal stress σ22 ↔ weight W, shear strain γ ↔ horizontal travel x, volume ↔ height; a
// contact network holding the load ↔ the slider climbing, a rearrangement ↔ the free fall.
//
// Three small pieces shared by `beadpack render --view analogy` and the GUI lesson `analogy`:
//  - analogyStressDrops: the rearrangements the view marks on the μ(γ) series (the definition
//    is analysis/stress_drops.h's);
//  - StrainToTravel: the piston travel of the slider as a function of the packing's strain;
//  - AnalogySlider: a toy-model slider whose piston follows the packing's strain, with the
//    F/W and height history and the travels at which it fell.
// No GL; what a stress drop is, is defined once in analysis/stress_drops.h.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "beadpack/analysis/stress_drops.h"

#include "beadpack/toymodel/profile.h"
#include "beadpack/toymodel/slider.h"

namespace bp::render {

// --- Stress drops (rearrangements) ---

/// Which drops the analogy view marks. A stress drop has one definition
/// (analysis/stress_drops.h); on a procedure-D series the view applies its noise rule with
/// these numbers, and a procedure-Q run's drops are `analyze`'s (its fixed step rule),
/// found by the caller on the whole series and handed over in `given`.
struct StressDropDef {
  double sigmas = 2.5;         ///< a fall counts if larger than this many standard deviations of the increments [-]
  double minRelative = 0.02;   ///< ... and larger than this fraction of the mean |μ| (flat, noiseless series) [-]
  /// The drops of the whole series when they were found elsewhere; empty vector: no drop.
  std::optional<std::vector<analysis::StressDrop>> given;
};

/// The drops of a series mu (e.g. |σ12|/σ22 sampled along the strain) that the view marks:
/// analysis::detectStressDrops under analysis::noiseRule(mu, sigmas, minRelative); with
/// def.given, those of them that lie inside mu (a frame sees the series up to its strain).
std::vector<analysis::StressDrop> analogyStressDrops(std::span<const double> mu, const StressDropDef& def = {});

// --- Strain → piston travel ---

/// The mapping of the packing's strain onto the slider's piston travel:
///     x = (γ − γ0) · λ / γ_period      (x clamped at 0 before γ0: the piston waits)
/// one slider wavelength per γ_period of strain. chooseStrainToTravel picks γ_period and γ0 so
/// that the slider's falls line up with the packing's stress drops (see there).
struct StrainToTravel {
  double strain0 = 0;         ///< γ0, strain at which the piston starts [-]
  double strainPeriod = 0.05; ///< γ_period, strain per slider wavelength [-]; > 0
  double wavelength = 1;      ///< λ [m]
  /// x(γ) [m].
  double travel(double strain) const;
  /// γ(x) (inverse on x ≥ 0) [-].
  double strain(double travel) const;
};

/// γ_period = `period` if > 0, else the mean strain between consecutive drops (at least two
/// drops), else fallbackPeriod; γ0 such that the slider, starting at rest at startX with the
/// piston behind it, reaches its first crest ahead (crestX + kλ > startX) at the first drop's
/// strain. With no drop, γ0 = firstStrain. dropStrains must be increasing.
/// Throws std::invalid_argument unless fallbackPeriod > 0 and wavelength > 0.
StrainToTravel chooseStrainToTravel(std::span<const double> dropStrains, double firstStrain, double period,
                                    double fallbackPeriod, double wavelength, double startX, double crestX);

// --- The slider whose piston follows the packing ---

/// Where the slider is for the plots: one row per recorded sub-step.
struct SliderHistory {
  std::vector<double> travel;  ///< piston travel x [m]
  std::vector<double> force;   ///< piston force / W [-]
  std::vector<double> height;  ///< slider height x2 [m]
  std::vector<double> falls;   ///< piston travels at which the slider passed a crest and fell [m]
};

/// x of the highest point of one period in [0, λ) (the crest the slider falls from; just left
/// of λ for a profile with a drop), by dense sampling.
double crestPosition(const toy::Profile& profile);

/// A toy-model slider pushed by a piston (toy::Slider, piston drive at velocity V) whose
/// travel follows the packing: follow(γ) advances the slider's clock to x(γ)/V. The packing's
/// strain grows at a constant rate in procedure D, so the piston's constant velocity is the
/// strain rate in the slider's units. Sub-steps of at most λ/128 of travel are recorded.
class AnalogySlider {
 public:
  /// The slider starts at rest at the lowest point of the profile.
  /// Throws std::invalid_argument on bad parameters (from toy::Slider).
  AnalogySlider(std::shared_ptr<const toy::Profile> profile, const toy::SliderDef& def, const StrainToTravel& map);
  /// Moves the piston to x(strain) (no-op if the strain does not advance it).
  void follow(double strain);
  const toy::Slider& slider() const { return slider_; }
  const SliderHistory& history() const { return history_; }
  const StrainToTravel& mapping() const { return map_; }
  /// x where the slider started [m] (for chooseStrainToTravel).
  double startX() const { return startX_; }

 private:
  void record();
  toy::Slider slider_;
  StrainToTravel map_;
  SliderHistory history_;
  double startX_ = 0, crestX_ = 0, travel_ = 0;
  double crestsPassed_ = 0;  // floor((x − crest)/λ) at the last record
};

/// The paper's fits, for a lesson that varies N and I before any run has measured them:
/// μ* = μ0 + c I^α (Eq. 12 with Table V's κ1 row) and μ_stat = μ∞ + d/√N (Eq. 20), both
/// from beadpack/reference/paper.h. The paper warns that Eq. 12 is not accurate above
/// I = 0.01; both are estimates for a classroom, not measurements.
double paperDynamicFriction(double inertia);
double paperStaticFriction(unsigned n);

}  // namespace bp::render
