// Periodic bumpy surfaces x2 = h(x1) for the slider toy model (paper Fig. 12).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace bp::toy {

/// Geometric summary of one period of a profile, computed once at construction.
struct ProfileStats {
  double height = 0;     ///< H = max h − min h, peak-to-trough height [m]
  double maxSlope = 0;   ///< max h′ [-]; the static friction μ_S for μ0 = 0
  double minSlope = 0;   ///< min h′ [-] (−∞ is not reported for a drop; see hasDrop)
  double totalRise = 0;  ///< sum of all ascents over one period (total variation / 2) [m]
  double lowestX = 0;    ///< a position in [0, λ) of the global minimum of h [m]
  int humps = 0;         ///< number of local maxima per period [-]
};

/// A periodic profile h(x) of wavelength λ, twice differentiable except, optionally, for a
/// vertical drop at x ≡ 0 (mod λ) (h falls from h(0⁻) to h(0⁺) = the value at the start of the
/// period, as for the sawtooth). Immutable; share it between sliders with shared_ptr.
class Profile {
 public:
  virtual ~Profile() = default;

  /// h(x) [m]. At a drop, x = kλ belongs to the low (right) side; the side is decided by
  /// floor(x/λ), the same rule the slider uses to detect that it crossed the drop.
  double h(double x) const { return hLocal(local(x)); }
  /// h′(x) [-].
  double slope(double x) const { return dhLocal(local(x)); }
  /// h″(x) [1/m].
  double curvature(double x) const { return d2hLocal(local(x)); }

  /// λ [m].
  double wavelength() const { return lambda_; }
  /// Geometric summary (H, max slope, total rise, ...).
  const ProfileStats& stats() const { return stats_; }
  /// H [m].
  double peakToTrough() const { return stats_.height; }
  /// True when h drops vertically at x ≡ 0 (mod λ).
  bool hasDrop() const { return hasDrop_; }
  /// Short description, e.g. "sine H=0.1 λ=1".
  virtual std::string describe() const = 0;
  /// The kind: "sine", "sawtooth", "fourier" or "table".
  virtual std::string kind() const = 0;

  /// floor(x/λ): the period index of x (decides the side of a drop).
  double period(double x) const;

 protected:
  Profile(double lambda, bool hasDrop) : lambda_(lambda), hasDrop_(hasDrop) {}
  /// Shape over one period, s ≈ [0, λ); must extend smoothly a few ulps outside.
  virtual double hLocal(double s) const = 0;
  virtual double dhLocal(double s) const = 0;
  virtual double d2hLocal(double s) const = 0;
  /// Fills stats_ numerically (dense sampling, then bisection on h′ and h″). Smooth profiles only.
  void computeStatsNumerically(int samples);

  double lambda_;
  bool hasDrop_;
  ProfileStats stats_;

 private:
  double local(double x) const { return x - lambda_ * period(x); }
};

/// h = (H/2) sin(2πx/λ). μ_S = πH/λ, μ_D = H/λ (paper §III E 3).
std::shared_ptr<const Profile> makeSineProfile(double height, double wavelength);
/// h = H (x/λ − floor(x/λ)) − H/2: a steady rise of slope H/λ over the whole wavelength, then a
/// vertical drop (Fig. 12b). μ_S = μ_D = H/λ.
std::shared_ptr<const Profile> makeSawtoothProfile(double height, double wavelength);
/// The equivalent slider of a packing (paper Fig. 12b): flat, then a steady rise of slope
/// s = μ_S over the fraction f = μ_D/μ_S of the wavelength, then a vertical drop of
/// H = μ_D λ. The flat-to-ramp corner is rounded over min(0.04 λ, …) by a parabolic fillet
/// (slope rising linearly) that keeps the total rise exactly H and the largest slope μ_S, so that
/// μ_S = s and, in the slow damped limit, μ_D = H/λ. f = 1 is the sawtooth.
/// Throws std::invalid_argument unless 0 < μ_D ≤ μ_S.
std::shared_ptr<const Profile> makeEquivalentProfile(double muStatic, double muDynamic, double wavelength);

/// h = Σ_k a_k cos(2πkx/λ) + b_k sin(2πkx/λ), coefficients {a1, b1, a2, b2, ...} in metres.
/// H follows from them. Throws std::invalid_argument on an odd count, non-finite or all-zero list.
std::shared_ptr<const Profile> makeFourierProfile(const std::vector<double>& coefficients,
                                                  double wavelength);
/// Periodic cubic spline through samples (x_i, h_i) over exactly one period: x strictly
/// increasing, the last row repeating the first h one wavelength later (λ = x_last − x_first).
/// Throws std::invalid_argument otherwise.
std::shared_ptr<const Profile> makeTableProfile(const std::vector<double>& x,
                                                const std::vector<double>& h);

/// Reads a two-column CSV "x,h" (an optional header line, '#' comments and blank lines are
/// allowed). Throws std::invalid_argument with a one-line message if the file is unreadable or a
/// row is not two finite numbers.
void readProfileTable(const std::string& path, std::vector<double>& x, std::vector<double>& h);

/// Which profile to build: the scene description shared by the CLI, the GUI and the tests.
struct ProfileDef {
  std::string kind = "sine";         ///< "sine", "sawtooth", "fourier", "table" or "equivalent"
  double height = 0.1;               ///< H [m] (sine, sawtooth); typical 0.1 λ
  double wavelength = 1.0;           ///< λ [m] (sine, sawtooth, fourier); typical 1
  std::vector<double> coefficients;  ///< fourier: a1, b1, a2, b2, ... [m]
  std::vector<double> tableX;        ///< table: sample positions over one period [m]
  std::vector<double> tableH;        ///< table: heights at tableX [m]
  double muStatic = 0, muDynamic = 0;  ///< equivalent: the packing's μ_stat and μ* [-]
};

/// Parses "sine", "sawtooth", "fourier:a1,b1,...", "equivalent:muS,muD" or "table:FILE.csv" (reads the file) into a
/// ProfileDef with the default H and λ. Throws std::invalid_argument on malformed input.
ProfileDef parseProfileSpec(const std::string& spec);

/// Builds the profile a ProfileDef describes. Throws std::invalid_argument on bad values.
std::shared_ptr<const Profile> makeProfile(const ProfileDef& def);

}  // namespace bp::toy
