#include "lesson.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace bp::gui {

namespace {
std::vector<LessonEntry>& registry() {
  static std::vector<LessonEntry> r;
  return r;
}
}  // namespace

int registerLesson(const std::string& name, const std::string& title, std::function<std::unique_ptr<Lesson>()> create) {
  auto& r = registry();
  r.push_back({name, title, std::move(create)});
  // Fixed teaching order whatever the link order: shear, slider, collision, then others by name.
  auto rank = [](const std::string& n) { return n == "shear" ? 0 : n == "slider" ? 1 : n == "collision" ? 2 : 3; };
  std::sort(r.begin(), r.end(), [&](const LessonEntry& a, const LessonEntry& b) {
    return rank(a.name) != rank(b.name) ? rank(a.name) < rank(b.name) : a.name < b.name;
  });
  return int(r.size());
}

const std::vector<LessonEntry>& lessons() { return registry(); }

const LessonEntry* findLesson(const std::string& name) {
  for (const auto& e : registry())
    if (e.name == name) return &e;
  return nullptr;
}

std::string lessonNames() {
  std::string s;
  for (const auto& e : registry()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

double parseNumber(const std::string& key, const std::string& v, double lo, double hi) {
  errno = 0;
  char* end = nullptr;
  double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE || !std::isfinite(x))
    throw SettingError(key + ": '" + v + "' is not a finite number");
  if (x < lo || x > hi) {
    char buf[128];
    std::snprintf(buf, sizeof buf, " is out of range [%g, %g]", lo, hi);
    throw SettingError(key + " = " + v + buf);
  }
  return x;
}

long long parseInteger(const std::string& key, const std::string& v, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE) throw SettingError(key + ": '" + v + "' is not an integer");
  if (x < lo || x > hi)
    throw SettingError(key + " = " + v + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

bool parseBool(const std::string& key, const std::string& v) {
  if (v == "1" || v == "true" || v == "on" || v == "yes") return true;
  if (v == "0" || v == "false" || v == "off" || v == "no") return false;
  throw SettingError(key + ": '" + v + "' is not on/off (use on, off, true, false, 1, 0)");
}

std::string parseChoice(const std::string& key, const std::string& v, const std::vector<std::string>& choices) {
  for (const auto& c : choices)
    if (c == v) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw SettingError(key + ": unknown value '" + v + "' (choose " + list + ")");
}

}  // namespace bp::gui
