#include "presets.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <set>
#include <type_traits>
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
  // A regular file of at most 1 MiB (no /dev/zero, no FIFO), parsed from memory.
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) throw cli::InputError("preset '" + p.string() + "' is not a regular file");
  if (fs::file_size(p, ec) > (1u << 20)) throw cli::InputError("preset '" + p.string() + "' is too large (at most 1 MiB)");
  std::ifstream in(p, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw cli::InputError("preset '" + p.string() + "' cannot be read");
  if (text.size() > (1u << 20)) throw cli::InputError("preset '" + p.string() + "' is too large (at most 1 MiB)");
  Preset pr = parsePreset(text, p.string(), p.stem().string());
  pr.path = p.string();
  return pr;
}

std::string shortestNumber(double x) {
  char buf[64];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

std::string settingsToml(const std::string& title, const std::string& lesson, double scale,
                         const std::vector<std::pair<std::string, std::string>>& settings) {
  // toml++ quotes keys and strings; the scale is written by hand in its shortest exact form
  // (toml++ writes 1.4 as 1.3999999999999999).
  auto line = [](const std::string& key, const std::string& value) {
    std::ostringstream os;
    os << toml::table{{key, value}};
    return os.str() + "\n";
  };
  std::string out = "# beadpack-gui settings (the preset format, docs/gui.md): beadpack-gui --settings THIS_FILE\n";
  out += line("title", title) + "\n[gui]\n";
  if (!lesson.empty()) out += line("lesson", lesson);
  out += "scale = " + shortestNumber(scale) + "\n";
  if (!settings.empty()) {
    out += "\n[gui.settings]\n";
    for (const auto& [k, v] : settings) out += line(k, v);
  }
  return out;
}

namespace {
// The run tables of a preset are the parts of the run description (beadpack/run_description.h):
// [material], [cell], [control], [output], each key a schema key of that part, with its type and
// the parameter's range (bp::parameterRange). The procedure, the threads, source and version are
// the command's, not a preset's.
constexpr const char* kRunTables[] = {"material", "cell", "control", "output"};

// The schema keys a run table may hold.
std::set<std::string> runTableKeys(const std::string& table) {
  std::set<std::string> keys;
  size_t n = 0;
  const ParameterRange* ranges = parameterRanges(&n);
  for (size_t i = 0; i < n; ++i)
    if (table == ranges[i].group) keys.insert(ranges[i].key);
  if (table == "material") keys.insert({"damping", "clamp_tensile"});
  return keys;
}

// The tables of the first preset format, named in the error that points to their successors.
void refuseOldTable(const Reader& r, const toml::table& root) {
  static const std::pair<const char*, const char*> old[] = {
      {"packing", "[material] kappa, zeta, damping and [cell] n, seed, phi0"},
      {"shear", "[control] inertia, target_strain and [output] sample_every, snapshot_every_strain"},
      {"static", "[control] tau_step, max_steps_per_increment"}};
  for (const auto& [table, now] : old)
    if (root.get(table))
      r.fail(std::string("[") + table + "] is the first preset format's table: its keys are now " + now +
             " (the run description's parts, docs/cli.md \"Presets\")");
}

// One run table into pr.run: only its part's keys, each with its type and range.
void readRunTable(const Reader& r, const toml::table& t, const std::string& table, Preset& pr) {
  r.onlyKeys(t, table, runTableKeys(table));
  forEachStoredField(pr.run, [&](const char* key, auto& value, bool) {
    using T = std::decay_t<decltype(value)>;
    const toml::node* n = t.get(key);
    if (!n) return;
    const std::string where = "[" + table + "] " + key;
    if constexpr (std::is_same_v<T, std::string>) {
      value = *r.str(t, key, table);
    } else if constexpr (std::is_same_v<T, bool>) {
      auto b = n->as_boolean();
      if (!b) r.fail(where + " must be true or false");
      value = b->get();
    } else {
      double v = 0;
      if (auto i = n->as_integer()) v = double(i->get());
      else if (auto f = n->as_floating_point()) v = f->get();
      else r.fail(where + " must be a number");
      if (std::string why = checkParameter(key, v); !why.empty()) r.fail("[" + table + "] " + why);
      value = T(v);
    }
    pr.runKeys.insert(key);
  });
  const std::string& d = pr.run.material.damping;
  if (pr.sets("damping") && d != "secant" && d != "tangent") r.fail("[material] damping must be \"secant\" or \"tangent\"");
}
}  // namespace

Preset parsePreset(const std::string& text, const std::string& source, const std::string& name) {
  Reader r{source};
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(source));
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    throw cli::InputError(source + ":" + std::to_string(e.source().begin.line) + ":" +
                          std::to_string(e.source().begin.column) + ": malformed TOML: " + what);
  }
  Preset pr;
  pr.name = name;
  pr.path = source;
  refuseOldTable(r, root);
  r.onlyKeys(root, "", {"title", "description", "material", "cell", "control", "output", "sweep", "slider", "view", "gui"});
  pr.title = r.str(root, "title", "").value_or(pr.name);
  pr.description = r.str(root, "description", "").value_or("");
  for (const char* table : kRunTables)
    if (auto t = r.sub(root, table)) readRunTable(r, *t, table, pr);
  if (auto t = r.sub(root, "sweep")) {
    r.onlyKeys(*t, "sweep", {"inertia", "seeds", "sizes", "strain"});
    // Each value is a run's parameter: inertia, seed, n (their ranges).
    auto lo = [](const char* key) { return parameterRange(key)->lo; };
    auto hi = [](const char* key) { return parameterRange(key)->hi; };
    pr.sweep.inertia = r.list<double>(*t, "inertia", "sweep", lo("inertia"), hi("inertia"));
    pr.sweep.seeds = r.list<unsigned long long>(*t, "seeds", "sweep", lo("seed"), hi("seed"));
    pr.sweep.sizes = r.list<unsigned>(*t, "sizes", "sweep", lo("n"), hi("n"));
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
  if (auto t = r.sub(root, "gui")) {
    r.onlyKeys(*t, "gui", {"lesson", "scale", "settings"});
    pr.gui.lesson = r.str(*t, "lesson", "gui");
    if (pr.gui.lesson && pr.gui.lesson->empty()) r.fail("[gui] lesson must not be empty");
    pr.gui.scale = r.num<double>(*t, "scale", "gui", 0.5, 3);
    if (auto st = r.sub(*t, "settings")) {
      for (const auto& [k, v] : *st) {
        const std::string key(k.str());
        if (key.empty()) r.fail("[gui.settings] has an empty key");
        std::string value;
        if (auto s = v.as_string()) value = s->get();
        else if (auto i = v.as_integer()) value = std::to_string(i->get());
        else if (auto f = v.as_floating_point()) {
          if (!std::isfinite(f->get())) r.fail("[gui.settings] " + key + " is not a finite number");
          value = shortestNumber(f->get());
        } else if (auto b = v.as_boolean()) value = b->get() ? "on" : "off";
        else r.fail("[gui.settings] " + key + " must be a string, a number or a boolean");
        if (value.empty()) r.fail("[gui.settings] " + key + " is empty");
        pr.gui.settings.push_back({key, value});
      }
    }
  }
  return pr;
}

}  // namespace bp::app
