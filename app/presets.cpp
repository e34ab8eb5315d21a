#include "presets.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <toml++/toml.h>

#include "cli.h"

namespace bp::app {

namespace fs = std::filesystem;

std::string presetDirectory() {
  if (const char* e = std::getenv("BEADPACK_PRESETS"); e && *e) return e;
#ifdef BEADPACK_SOURCE_DIR
  fs::path p = fs::path(BEADPACK_SOURCE_DIR) / "assets" / "presets";
  if (fs::is_directory(p)) return p.string();
#endif
  return "assets/presets";
}

std::vector<std::string> listPresets() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(presetDirectory(), ec))
    if (e.path().extension() == ".toml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

namespace {
struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& what) const { throw cli::InputError(file + ": " + what); }

  void onlyKeys(const toml::table& t, const std::string& where, std::set<std::string> allowed) const {
    for (const auto& [k, v] : t) {
      (void)v;
      if (!allowed.count(std::string(k.str())))
        fail("unknown key '" + std::string(k.str()) + "'" + (where.empty() ? "" : " in [" + where + "]"));
    }
  }
  template <class T>
  std::optional<T> num(const toml::table& t, const char* key, const std::string& where, double lo, double hi) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    double v;
    if (auto i = n->as_integer()) v = double(i->get());
    else if (auto f = n->as_floating_point()) v = f->get();
    else fail("[" + where + "] " + key + " must be a number");
    if (!std::isfinite(v) || v < lo || v > hi)
      fail("[" + where + "] " + key + " = " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    if constexpr (std::is_integral_v<T>) {
      if (v != std::floor(v)) fail("[" + where + "] " + key + " must be a whole number");
    }
    return T(v);
  }
  std::optional<std::string> str(const toml::table& t, const char* key, const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (auto s = n->as_string()) return s->get();
    fail("[" + where + "] " + key + " must be a string");
  }
  template <class T>
  std::vector<T> list(const toml::table& t, const char* key, const std::string& where, double lo, double hi) const {
    std::vector<T> out;
    const toml::node* n = t.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail("[" + where + "] " + key + " must be a list");
    for (const auto& e : *a) {
      double v;
      if (auto i = e.as_integer()) v = double(i->get());
      else if (auto f = e.as_floating_point()) v = f->get();
      else fail("[" + where + "] " + key + " must hold numbers");
      if (!std::isfinite(v) || v < lo || v > hi) fail("[" + where + "] " + key + " has a value out of range");
      out.push_back(T(v));
    }
    return out;
  }
  const toml::table* sub(const toml::table& t, const char* key) const {
    const toml::node* n = t.get(key);
    if (!n) return nullptr;
    if (auto s = n->as_table()) return s;
    fail(std::string("[") + key + "] must be a table");
  }
};
}  // namespace

Preset loadPreset(const std::string& nameOrPath) {
  fs::path p = nameOrPath;
  if (p.extension() != ".toml") p = fs::path(presetDirectory()) / (nameOrPath + ".toml");
  if (!fs::exists(p)) {
    std::string names;
    for (auto& n : listPresets()) names += (names.empty() ? "" : ", ") + n;
    throw cli::InputError("unknown preset '" + nameOrPath + "' (available: " + (names.empty() ? "none" : names) + ")");
  }
  Reader r{p.string()};
  toml::table root;
  // A regular file of at most 1 MiB (no /dev/zero, no FIFO), parsed from memory.
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) throw cli::InputError("preset '" + p.string() + "' is not a regular file");
  if (fs::file_size(p, ec) > (1u << 20)) throw cli::InputError("preset '" + p.string() + "' is too large (at most 1 MiB)");
  try {
    root = toml::parse_file(p.string());
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    throw cli::InputError(p.string() + ":" + std::to_string(e.source().begin.line) + ":" +
                          std::to_string(e.source().begin.column) + ": malformed TOML: " + what);
  }
  Preset pr;
  pr.name = p.stem().string();
  pr.path = p.string();
  r.onlyKeys(root, "", {"title", "description", "packing", "shear", "static", "sweep", "slider", "view"});
  pr.title = r.str(root, "title", "").value_or(pr.name);
  pr.description = r.str(root, "description", "").value_or("");
  if (auto t = r.sub(root, "packing")) {
    r.onlyKeys(*t, "packing", {"n", "kappa", "zeta", "seed", "phi0", "damping"});
    pr.packing.n = r.num<unsigned>(*t, "n", "packing", 2, 1e7);
    pr.packing.kappa = r.num<double>(*t, "kappa", "packing", 1e-3, 1e12);
    pr.packing.zeta = r.num<double>(*t, "zeta", "packing", 0, 100);
    pr.packing.seed = r.num<unsigned long long>(*t, "seed", "packing", 0, 9e15);
    pr.packing.phi0 = r.num<double>(*t, "phi0", "packing", 1e-3, 0.4);
    pr.packing.damping = r.str(*t, "damping", "packing");
    if (pr.packing.damping && *pr.packing.damping != "secant" && *pr.packing.damping != "tangent")
      r.fail("[packing] damping must be \"secant\" or \"tangent\"");
  }
  if (auto t = r.sub(root, "shear")) {
    r.onlyKeys(*t, "shear", {"inertia", "strain", "sample_every", "snapshot_every_strain"});
    pr.shear.inertia = r.num<double>(*t, "inertia", "shear", 1e-9, 10);
    pr.shear.strain = r.num<double>(*t, "strain", "shear", 1e-6, 1e6);
    pr.shear.sampleEvery = r.num<unsigned long long>(*t, "sample_every", "shear", 0, 1e12);
    pr.shear.snapshotEveryStrain = r.num<double>(*t, "snapshot_every_strain", "shear", 0, 1e6);
  }
  if (auto t = r.sub(root, "static")) {
    r.onlyKeys(*t, "static", {"dtau", "max_steps_per_increment"});
    pr.statics.dtau = r.num<double>(*t, "dtau", "static", 1e-9, 10);
    pr.statics.maxStepsPerIncrement = r.num<unsigned long long>(*t, "max_steps_per_increment", "static", 1, 1e15);
  }
  if (auto t = r.sub(root, "sweep")) {
    r.onlyKeys(*t, "sweep", {"inertia", "seeds", "sizes", "strain"});
    pr.sweep.inertia = r.list<double>(*t, "inertia", "sweep", 1e-9, 10);
    pr.sweep.seeds = r.list<unsigned long long>(*t, "seeds", "sweep", 0, 9e15);
    pr.sweep.sizes = r.list<unsigned>(*t, "sizes", "sweep", 2, 1e7);
    if (const toml::node* n = t->get("strain")) {
      if (auto s = n->as_string()) pr.sweep.strain = s->get();
      else if (auto f = n->as_floating_point()) pr.sweep.strain = std::to_string(f->get());
      else if (auto i = n->as_integer()) pr.sweep.strain = std::to_string(i->get());
      else r.fail("[sweep] strain must be \"auto\" or a number");
    }
  }
  if (auto t = r.sub(root, "slider")) {
    r.onlyKeys(*t, "slider", {"profile", "height", "wavelength", "velocity", "damping", "friction", "periods"});
    pr.slider.profile = r.str(*t, "profile", "slider");
    pr.slider.height = r.num<double>(*t, "height", "slider", 1e-9, 1e6);
    pr.slider.wavelength = r.num<double>(*t, "wavelength", "slider", 1e-9, 1e6);
    pr.slider.velocity = r.num<double>(*t, "velocity", "slider", 1e-12, 1e6);
    pr.slider.damping = r.num<double>(*t, "damping", "slider", 1e-9, 1e6);
    pr.slider.friction = r.num<double>(*t, "friction", "slider", 0, 10);
    pr.slider.periods = r.num<int>(*t, "periods", "slider", 1, 1e6);
  }
  if (auto t = r.sub(root, "view")) {
    r.onlyKeys(*t, "view", {"view", "size", "color_by", "camera"});
    pr.view.view = r.str(*t, "view", "view");
    pr.view.size = r.str(*t, "size", "view");
    pr.view.colorBy = r.str(*t, "color_by", "view");
    pr.view.camera = r.str(*t, "camera", "view");
  }
  return pr;
}

}  // namespace bp::app
