// Presets: TOML files in assets/presets/ (or any path) that fill the same parameters as
// the command-line flags. Schema (every table and key optional):
//
//   title = "Classroom: shear a small bead pack"       # one line
//   description = "what it reproduces, how long it takes here"
//   [packing]  n = 400   kappa = 8400.0   zeta = 0.98   seed = 1   phi0 = 0.3   damping = "secant"
//   [shear]    inertia = 0.02   strain = 2.0   sample_every = 0   snapshot_every_strain = 0.05
//   [static]   dtau = 0.005   max_steps_per_increment = 4000000
//   [sweep]    inertia = [0.3, 0.1]   seeds = [1, 2]   sizes = [500, 1372]   strain = "auto" | 3.0
//   [slider]   profile = "sine"   height = 0.1   wavelength = 1.0   velocity = 3e-4   damping = 0.1
//              friction = 0.0   periods = 10
//   [view]     view = "dashboard"   size = "1280x720"   color_by = "velocity"   camera = "oblique"
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace bp::app {

struct Preset {
  std::string name, path, title, description;
  struct Packing {
    std::optional<unsigned> n;
    std::optional<double> kappa, zeta, phi0;
    std::optional<unsigned long long> seed;
    std::optional<std::string> damping;
  } packing;
  struct Shear {
    std::optional<double> inertia, strain, snapshotEveryStrain;
    std::optional<unsigned long long> sampleEvery;
  } shear;
  struct Static {
    std::optional<double> dtau;
    std::optional<unsigned long long> maxStepsPerIncrement;
  } statics;
  struct Sweep {
    std::vector<double> inertia;
    std::vector<unsigned long long> seeds;
    std::vector<unsigned> sizes;
    std::optional<std::string> strain;  ///< "auto" or a number as text
  } sweep;
  struct Slider {
    std::optional<std::string> profile;
    std::optional<double> height, wavelength, velocity, damping, friction;
    std::optional<int> periods;
  } slider;
  struct View {
    std::optional<std::string> view, size, colorBy, camera;
  } view;
};

/// The folder holding the presets: $BEADPACK_PRESETS, else <source>/assets/presets
/// (compiled in), else ./assets/presets.
std::string presetDirectory();
/// Names of the presets found there (file stems), sorted.
std::vector<std::string> listPresets();
/// Loads a preset by name ("classroom") or by path ("my.toml"). Throws cli::InputError
/// (one line) for a missing file, malformed TOML (with line and column), an unknown table
/// or key, a value of the wrong type, or an out-of-range number.
Preset loadPreset(const std::string& nameOrPath);

}  // namespace bp::app
