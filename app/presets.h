// Presets: TOML files in assets/presets/ (or any path) that fill the same parameters as
// the command-line flags. The tables [material], [cell], [control] and [output] are a file of
// the run description (beadpack/run_description.h): each is one of its parts, each key a schema
// key of that part (the run file's /parameters attribute of the same name), checked against the
// parameter's range (bp::parameterRange); read into Preset::run with the keys it set in
// Preset::runKeys. Schema (every table and key optional):
//
//   title = "Classroom: shear a small bead pack"       # one line
//   description = "what it reproduces, how long it takes here"
//   [material] kappa = 8400.0   zeta = 0.98   damping = "secant"   clamp_tensile = false
//   [cell]     n = 400   seed = 1   phi0 = 0.3   time_step_factor = 0.05   cell_mass_factor = 1   skin = 0.3
//   [control]  inertia = 0.02   target_strain = 2.0   pressure = 1   tau_step = 0.005
//              max_steps_per_increment = 4000000   strain_step = 1e-3   force_tolerance = 1e-4 ...
//   [output]   sample_every = 0   snapshot_every_strain = 0.05
//   [sweep]    inertia = [0.3, 0.1]   seeds = [1, 2]   sizes = [500, 1372]   strain = "auto" | 3.0
//   [slider]   profile = "sine"   height = 0.1   wavelength = 1.0   velocity = 3e-4   damping = 0.1
//              friction = 0.0   periods = 10
//   [view]     view = "dashboard"   size = "1280x720"   color_by = "velocity"   camera = "oblique"
//   [gui]      lesson = "friction"   scale = 1.5            # beadpack-gui only (docs/gui.md)
//   [gui.settings]  inertia = 0.02   ladder = "0.1,0.03,0.01"   # the lesson's --set key = value
//
// beadpack-gui's settings files (File → Save settings, --settings FILE) are presets of this
// schema too: a [gui] table with the lesson, the UI scale and every setting of the lesson.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "beadpack/run_description.h"

namespace bp::app {

struct Preset {
  std::string name, path, title, description;
  /// [material], [cell], [control], [output]: the run description they describe (the struct's defaults
  /// where they say nothing) and the schema keys (forEachStoredField) of the fields they set.
  RunDescription run;
  std::set<std::string> runKeys;
  /// True when the preset gives the field of schema key `key` ("kappa", "target_strain", ...).
  bool sets(const std::string& key) const { return runKeys.count(key) > 0; }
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
  /// [gui]: read by beadpack-gui only (the CLI ignores it).
  struct Gui {
    std::optional<std::string> lesson;  ///< the lesson to open ("shear", "friction", ...)
    std::optional<double> scale;        ///< UI scale, 0.5..3
    /// [gui.settings]: key = value pairs for the lesson's `--set key=value`, in key order (TOML tables are unordered);
    /// numbers and booleans are turned into their text (a number keeps its shortest exact form).
    std::vector<std::pair<std::string, std::string>> settings;
  } gui;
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
/// The same checks on TOML text in memory (`source` names it in messages; the preset's name
/// is `name`). Throws cli::InputError. (The fuzz target tests/fuzz/fuzz_preset.cpp uses it.)
Preset parsePreset(const std::string& text, const std::string& source, const std::string& name);

/// A GUI settings file in the preset format: title, [gui] lesson, scale and settings.
/// Values are written as TOML strings (read back exactly by parsePreset); an empty lesson or
/// setting list is left out.
std::string settingsToml(const std::string& title, const std::string& lesson, double scale,
                         const std::vector<std::pair<std::string, std::string>>& settings);
/// The shortest text of x that reads back as the same double ("0.01", not "0.0100000000000000002").
std::string shortestNumber(double x);

}  // namespace bp::app
