// libFuzzer target: the TOML preset / GUI settings reader (app/presets.h, parsePreset).
// Invariants of an accepted input: every number inside the range the reader promises, and
// the [gui] part survives a write (settingsToml) and a re-read unchanged.
#include <cmath>
#include <cstdint>
#include <string>

#include "cli.h"
#include "fuzz_common.h"
#include "presets.h"

namespace {
template <class T>
void inRange(const std::optional<T>& v, double lo, double hi, const char* what) {
  if (v && !(double(*v) >= lo && double(*v) <= hi)) bp::fuzz::broken(std::string(what) + " out of range");
}
// A run-table field the preset set (Preset::runKeys), within the range the reader promises.
void inRange(const bp::app::Preset& p, const char* key, double v, double lo, double hi, const char* what) {
  if (p.sets(key) && !(v >= lo && v <= hi)) bp::fuzz::broken(std::string(what) + " out of range");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bp;
  const std::string text(reinterpret_cast<const char*>(data), size);
  app::Preset p;
  try {
    p = app::parsePreset(text, "fuzz.toml", "fuzz");
  } catch (const cli::InputError&) {
    return 0;  // refused with one line: fine
  }
  inRange(p, "n", p.run.cell.n, 2, 1e7, "packing.n");
  inRange(p, "kappa", p.run.material.kappa, 1e-3, 1e12, "packing.kappa");
  inRange(p, "phi0", p.run.cell.phi0, 1e-3, 0.4, "packing.phi0");
  inRange(p, "inertia", p.run.control.inertia, 1e-9, 10, "shear.inertia");
  inRange(p, "target_strain", p.run.control.targetStrain, 1e-6, 1e6, "shear.strain");
  inRange(p.gui.scale, 0.5, 3, "gui.scale");
  for (double I : p.sweep.inertia)
    if (!(I >= 1e-9 && I <= 10)) bp::fuzz::broken("sweep.inertia out of range");
  // Round trip of the GUI part, as File → Save / Load settings does it.
  const std::string saved = app::settingsToml(p.title, p.gui.lesson.value_or(""), p.gui.scale.value_or(1.0), p.gui.settings);
  app::Preset q;
  try {
    q = app::parsePreset(saved, "saved.toml", "saved");
  } catch (const cli::InputError& e) {
    bp::fuzz::broken(std::string("settingsToml wrote a file parsePreset refuses: ") + e.what());
  }
  if (q.title != p.title || q.gui.settings != p.gui.settings || q.gui.lesson != p.gui.lesson)
    bp::fuzz::broken("settings changed in a save/load round trip");
  return 0;
}
