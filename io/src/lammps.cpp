// LAMMPS data files and custom dumps (see beadpack/io/lammps.h for the mapping).
#include "beadpack/io/lammps.h"
#include "beadpack/io/output_guard.h"
#include "beadpack/reference/units.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>

namespace bp::io {

std::string exactNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {

// Reads a whole file; LammpsError if it cannot be opened.
std::string slurp(const std::string& path) {
  // A regular file only (no unbounded read of /dev/zero or a FIFO), at most 64 GiB.
  try {
    return readBoundedFile(path, size_t(64) << 30);
  } catch (const std::runtime_error& e) {
    throw LammpsError(e.what());
  }
}

// A cursor over the lines of a text buffer (no copies of the buffer).
struct Lines {
  const std::string& text;
  size_t pos = 0;
  size_t lineNo = 0;
  explicit Lines(const std::string& t) : text(t) {}
  bool next(std::string_view& line) {
    if (pos >= text.size()) return false;
    size_t e = text.find('\n', pos);
    if (e == std::string::npos) e = text.size();
    line = std::string_view(text).substr(pos, e - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = e + 1;
    ++lineNo;
    return true;
  }
};

std::vector<std::string_view> fields(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    size_t b = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// A field as a floating-point number (strtod / strtold on a NUL-terminated copy): false when
// it is empty, too long, not entirely a number or not finite.
template <class T>
bool toFloating(std::string_view f, T& out) {
  char buf[64];
  if (f.empty() || f.size() >= sizeof buf) return false;
  std::memcpy(buf, f.data(), f.size());
  buf[f.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  if constexpr (std::is_same_v<T, long double>) out = std::strtold(buf, &end);
  else out = std::strtod(buf, &end);
  return end == buf + f.size() && std::isfinite(double(out));
}

bool toDouble(std::string_view f, double& out) { return toFloating(f, out); }

// Box bounds are parsed and combined with the tilt in long double: a bound written as the
// 21-digit long-double sum L + xy (io/export.h) then gives back the edge L bit-exactly.
bool toLongDouble(std::string_view f, long double& out) { return toFloating(f, out); }

bool toUint(std::string_view f, uint64_t& out) {
  if (f.empty() || f.size() > 19) return false;
  out = 0;
  for (char c : f) {
    if (c < '0' || c > '9') return false;
    out = out * 10 + uint64_t(c - '0');
  }
  return true;
}

[[noreturn]] void fail(const std::string& path, size_t line, const std::string& what) {
  throw LammpsError("'" + path + "' line " + std::to_string(line) + ": " + what);
}

}  // namespace

double tsujiAlpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * e * e * e + 27.467 * std::pow(e, 4) -
         18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

double tsujiCoefficient(double alpha) {
  // α(e) decreases monotonically on [−2, 1] (from ≈ 1558 to ≈ 0): bisect there, then polish
  // with Newton steps.
  auto d = [](double e) {
    return -4.2783 + 2 * 11.087 * e - 3 * 22.348 * e * e + 4 * 27.467 * e * e * e -
           5 * 18.022 * std::pow(e, 4) + 6 * 4.8218 * std::pow(e, 5);
  };
  // Bisection bracket on the monotone branch, then Newton polish.
  double lo = -2.0, hi = 1.0;
  for (int k = 0; k < 200; ++k) {
    double mid = 0.5 * (lo + hi);
    if (tsujiAlpha(mid) > alpha) lo = mid; else hi = mid;
  }
  double e = 0.5 * (lo + hi);
  for (int k = 0; k < 5; ++k) {
    double de = (tsujiAlpha(e) - alpha) / d(e);
    e -= de;
  }
  return e;
}

GranularCoefficients granularCoefficients(const MaterialDef& material) {
  GranularCoefficients g;
  const double E = std::pow(material.stiffnessNumber, 1.5);
  g.kn = 2.0 * E / 3.0;
  const double c = material.dampingForm == DampingForm::Secant ? 1.0 / 3.0 : 0.5;
  g.alpha = material.viscousDamping * std::sqrt(12.0 * c);
  g.e = tsujiCoefficient(g.alpha);
  return g;
}

// ---------------------------------------------------------------- data files

std::string lammpsDataText(const Snapshot& snap, const std::string& title) {
  const PeriodicCell c = snap.cell.withCanonicalOffset();
  const size_t n = snap.positions.size();
  std::string s;
  s.reserve(n * 120 + 512);
  s += "LAMMPS data file: " + title + " (beadpack; a = m = P = 1, atom_style sphere)\n\n";
  s += std::to_string(n) + " atoms\n1 atom types\n\n";
  s += "0 " + exactNumber(c.L[0]) + " xlo xhi\n";
  s += "0 " + exactNumber(c.L[1]) + " ylo yhi\n";
  s += "0 " + exactNumber(c.L[2]) + " zlo zhi\n";
  s += exactNumber(c.offset) + " 0 0 xy xz yz\n\n";
  s += "Atoms # sphere\n\n";
  const std::string dens = exactNumber(units::kDensity);
  for (size_t i = 0; i < n; ++i) {
    const Vec3& r = snap.positions[i];
    s += std::to_string(i + 1) + " 1 1 " + dens + " " + exactNumber(r[0]) + " " + exactNumber(r[1]) + " " + exactNumber(r[2]) + "\n";
  }
  if (snap.velocities.size() == n) {
    s += "\nVelocities\n\n";
    for (size_t i = 0; i < n; ++i) {
      const Vec3& v = snap.velocities[i];
      s += std::to_string(i + 1) + " " + exactNumber(v[0]) + " " + exactNumber(v[1]) + " " + exactNumber(v[2]) + " 0 0 0\n";
    }
  }
  return s;
}

void writeLammpsData(const std::string& path, const Snapshot& snap, const std::string& title) {
  const std::string text = lammpsDataText(snap, title);
  writeTextAtomically(path, text);
}

LammpsData readLammpsData(const std::string& path) {
  const std::string text = slurp(path);
  Lines L(text);
  std::string_view line;
  if (!L.next(line)) throw LammpsError("'" + path + "' is empty, not a LAMMPS data file");
  LammpsData d;
  uint64_t natoms = 0;
  bool haveAtoms = false;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool haveBox[3] = {false, false, false};
  std::string section;
  std::vector<bool> seenPos, seenVel;
  while (L.next(line)) {
    std::string_view t = line;
    size_t hash = t.find('#');
    std::string_view body = trim(hash == std::string_view::npos ? t : t.substr(0, hash));
    if (body.empty()) continue;
    auto f = fields(body);
    // Section headers.
    if (f.size() == 1 && (f[0] == "Atoms" || f[0] == "Velocities" || f[0] == "Masses")) {
      section = std::string(f[0]);
      if (!haveAtoms || !haveBox[0] || !haveBox[1] || !haveBox[2])
        fail(path, L.lineNo, "section before the header (atoms, box) is complete");
      if (section == "Atoms") {
        d.positions.assign(natoms, Vec3{0, 0, 0});
        d.diameters.assign(natoms, 0);
        d.densities.assign(natoms, 0);
        seenPos.assign(natoms, false);
      } else if (section == "Velocities") {
        d.velocities.assign(natoms, Vec3{0, 0, 0});
        seenVel.assign(natoms, false);
      }
      continue;
    }
    if (section.empty()) {
      double a, b, c;
      if (f.size() == 2 && f[1] == "atoms") {
        if (!toUint(f[0], natoms) || natoms == 0 || natoms > 0xffffffffull)
          fail(path, L.lineNo, "bad atom count");
        // An Atoms line has at least 7 fields (≥ 14 bytes): more atoms than the file could
        // hold is a damaged count, refused before anything is allocated for them.
        if (natoms > text.size() / 14)
          fail(path, L.lineNo, "atom count " + std::to_string(natoms) + " exceeds what the file can hold");
        haveAtoms = true;
      } else if (f.size() == 3 && f[1] == "atom" && f[2] == "types") {
        // one type expected; nothing to store
      } else if (f.size() == 4 && (f[2] == "xlo" || f[2] == "ylo" || f[2] == "zlo")) {
        int ax = f[2] == "xlo" ? 0 : (f[2] == "ylo" ? 1 : 2);
        if (!toDouble(f[0], a) || !toDouble(f[1], b) || !(b > a)) fail(path, L.lineNo, "bad box bounds");
        lo[ax] = a; hi[ax] = b; haveBox[ax] = true;
      } else if (f.size() == 6 && f[3] == "xy") {
        if (!toDouble(f[0], a) || !toDouble(f[1], b) || !toDouble(f[2], c)) fail(path, L.lineNo, "bad tilt factors");
        if (b != 0 || c != 0) fail(path, L.lineNo, "xz or yz tilt: not a Lees-Edwards cell");
        d.cell.offset = a;
      } else {
        fail(path, L.lineNo, "unrecognised header line '" + std::string(body) + "'");
      }
      continue;
    }
    if (section == "Masses") continue;
    uint64_t id;
    if (f.empty() || !toUint(f[0], id) || id < 1 || id > natoms) fail(path, L.lineNo, "bad atom id");
    const size_t i = size_t(id - 1);
    // The m numbers from field `first` on; then atom i is marked seen in this section (a
    // second line for it is an error).
    const auto numbers = [&](size_t first, double* v, int m, std::vector<bool>& seen, const char* what) {
      for (int k = 0; k < m; ++k)
        if (!toDouble(f[first + k], v[k])) fail(path, L.lineNo, "non-numeric field '" + std::string(f[first + k]) + "'");
      if (seen[i]) fail(path, L.lineNo, "duplicate " + std::string(what) + " id " + std::to_string(id));
      seen[i] = true;
    };
    if (section == "Atoms") {
      if (f.size() < 7) fail(path, L.lineNo, "Atoms line needs id type diameter density x y z");
      double v[5];
      numbers(2, v, 5, seenPos, "atom");
      d.diameters[i] = v[0];
      d.densities[i] = v[1];
      d.positions[i] = {v[2], v[3], v[4]};
    } else {
      if (f.size() < 4) fail(path, L.lineNo, "Velocities line needs id vx vy vz");
      double v[3];
      numbers(1, v, 3, seenVel, "velocity");
      d.velocities[i] = {v[0], v[1], v[2]};
    }
  }
  if (d.positions.size() != natoms || std::count(seenPos.begin(), seenPos.end(), true) != std::ptrdiff_t(natoms))
    throw LammpsError("'" + path + "' is truncated: fewer Atoms lines than " + std::to_string(natoms));
  if (!d.velocities.empty() && std::count(seenVel.begin(), seenVel.end(), true) != std::ptrdiff_t(natoms))
    throw LammpsError("'" + path + "' is truncated: fewer Velocities lines than " + std::to_string(natoms));
  for (int a = 0; a < 3; ++a) {
    d.origin[a] = lo[a];
    d.cell.L[a] = hi[a] - lo[a];
  }
  return d;
}

// ---------------------------------------------------------------- dumps

namespace {

// A dump being read: the text, the line cursor and the current line.
struct DumpReader {
  const std::string& path;
  const std::string& text;
  Lines L;
  std::string_view line;
  DumpReader(const std::string& p, const std::string& t) : path(p), text(t), L(t) {}
  void need(const char* what) {
    if (!L.next(line)) throw LammpsError("'" + path + "' is truncated (expected " + what + ")");
  }
  bool item(std::string_view expect) const {
    return line.rfind("ITEM: ", 0) == 0 && line.substr(6, expect.size()) == expect;
  }
  /// What follows "ITEM: <expect> " on the line (empty when the line ends there).
  std::string_view after(std::string_view expect) const {
    const size_t n = 6 + expect.size() + 1;
    return n < line.size() ? line.substr(n) : std::string_view{};
  }
  [[noreturn]] void fail(const std::string& what) const { bp::io::fail(path, L.lineNo, what); }
};

// A frame's header: TIMESTEP, and optionally TIME and UNITS (LAMMPS writes them before
// TIMESTEP with dump_modify time/units yes), in any order, then NUMBER OF ATOMS and the count.
uint64_t readFrameHeader(DumpReader& R, DumpFrame& fr, bool firstFrame) {
  bool haveStep = false;
  for (;;) {
    if (R.item("TIMESTEP")) {
      R.need("a timestep");
      auto f = fields(R.line);
      if (f.size() != 1 || !toUint(f[0], fr.step)) R.fail("bad timestep");
      haveStep = true;
    } else if (R.item("TIME")) {
      R.need("a time");
      auto f = fields(R.line);
      if (f.size() != 1 || !toDouble(f[0], fr.time)) R.fail("bad time");
    } else if (R.item("UNITS")) {
      R.need("a unit style");
    } else if (R.item("NUMBER OF ATOMS") && haveStep) {
      break;
    } else if (firstFrame && !haveStep && fr.time < 0) {
      throw LammpsError("'" + R.path + "' is not a LAMMPS dump (no 'ITEM: TIMESTEP' at line " +
                        std::to_string(R.L.lineNo) + ")");
    } else {
      R.fail(haveStep ? "expected 'ITEM: NUMBER OF ATOMS'" : "expected 'ITEM: TIMESTEP'");
    }
    R.need("ITEM: NUMBER OF ATOMS");
  }
  if (!R.item("NUMBER OF ATOMS")) R.fail("expected 'ITEM: NUMBER OF ATOMS'");
  R.need("an atom count");
  uint64_t n = 0;
  auto f = fields(R.line);
  if (f.size() != 1 || !toUint(f[0], n) || n == 0 || n > 0xffffffffull) R.fail("bad atom count");
  // An atom line has at least 4 fields (id x y z, ≥ 8 bytes): a count the rest of the file
  // cannot hold is refused before anything is allocated for it.
  if (n > R.text.size() / 8) R.fail("atom count " + std::to_string(n) + " exceeds what the file can hold");
  return n;
}

// ITEM: BOX BOUNDS (orthogonal, or triclinic with an xy tilt only), converted back from the
// *_bound form to xlo..xhi.
void readBoxBounds(DumpReader& R, DumpFrame& fr) {
  R.need("ITEM: BOX BOUNDS");
  if (!R.item("BOX BOUNDS")) R.fail("expected 'ITEM: BOX BOUNDS'");
  const bool tri = R.line.find("xy") != std::string_view::npos;
  long double bound[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int a = 0; a < 3; ++a) {
    R.need("box bounds");
    auto f = fields(R.line);
    if (f.size() != size_t(tri ? 3 : 2)) R.fail("bad box bounds line");
    for (size_t k = 0; k < f.size(); ++k)
      if (!toLongDouble(f[k], bound[a][k])) R.fail("non-numeric box bound '" + std::string(f[k]) + "'");
  }
  if (tri) {
    fr.xy = double(bound[0][2]); fr.xz = double(bound[1][2]); fr.yz = double(bound[2][2]);
    if (fr.xz != 0 || fr.yz != 0) R.fail("xz or yz tilt: not a Lees-Edwards cell");
    const long double xy = bound[0][2], xz = bound[1][2], yz = bound[2][2], zero = 0;
    fr.lo[0] = double(bound[0][0] - std::min({zero, xy, xz, xy + xz}));
    fr.hi[0] = double(bound[0][1] - std::max({zero, xy, xz, xy + xz}));
    fr.lo[1] = double(bound[1][0] - std::min(zero, yz));
    fr.hi[1] = double(bound[1][1] - std::max(zero, yz));
    fr.lo[2] = double(bound[2][0]);
    fr.hi[2] = double(bound[2][1]);
  } else {
    for (int a = 0; a < 3; ++a) { fr.lo[a] = double(bound[a][0]); fr.hi[a] = double(bound[a][1]); }
  }
  for (int a = 0; a < 3; ++a)
    if (!(fr.hi[a] > fr.lo[a]) || fr.hi[a] - fr.lo[a] > 1e12 || std::abs(fr.lo[a]) > 1e12)
      R.fail("empty or absurd box");
}

// The columns of ITEM: ATOMS: id, the position (x over xu over xs over xsu), velocity and
// force columns.
struct DumpColumns {
  size_t count = 0;
  int id = -1, x[3] = {-1, -1, -1}, v[3] = {-1, -1, -1}, f[3] = {-1, -1, -1};
  int rank[3] = {9, 9, 9};  // 0 x, 1 xu, 2 xs, 3 xsu
  bool scaled = false, haveV = false, haveF = false;
};
DumpColumns readColumns(DumpReader& R, DumpFrame& fr) {
  R.need("ITEM: ATOMS");
  if (!R.item("ATOMS")) R.fail("expected 'ITEM: ATOMS'");
  auto cols = fields(R.after("ATOMS"));
  DumpColumns C;
  C.count = cols.size();
  for (size_t k = 0; k < cols.size(); ++k) {
    const std::string_view c = cols[k];
    const int kk = int(k);
    if (c == "id") C.id = kk;
    for (int a = 0; a < 3; ++a) {
      const char ax = "xyz"[a];
      if (c.size() >= 1 && c[0] == ax) {
        std::string_view rest = c.substr(1);
        // Preference: x over xu over xs over xsu.
        const int rank = rest.empty() ? 0 : rest == "u" ? 1 : rest == "s" ? 2 : rest == "su" ? 3 : -1;
        if (rank >= 0 && (C.x[a] < 0 || rank < C.rank[a])) { C.x[a] = kk; C.rank[a] = rank; }
      }
      if (c.size() == 2 && c[0] == 'v' && c[1] == ax) C.v[a] = kk;
      if (c.size() == 2 && c[0] == 'f' && c[1] == ax) C.f[a] = kk;
    }
  }
  if (C.id < 0 || C.x[0] < 0 || C.x[1] < 0 || C.x[2] < 0)
    R.fail("dump lacks the columns id x y z (has: " + std::string(trim(R.after("ATOMS"))) + ")");
  // Mixed scaled / unscaled coordinates are not supported.
  C.scaled = C.rank[0] >= 2;
  if ((C.rank[1] >= 2) != C.scaled || (C.rank[2] >= 2) != C.scaled)
    R.fail("mixed scaled and unscaled coordinate columns");
  C.haveV = C.v[0] >= 0 && C.v[1] >= 0 && C.v[2] >= 0;
  C.haveF = C.f[0] >= 0 && C.f[1] >= 0 && C.f[2] >= 0;
  {  // beadpack export's dump: the "contacts rattler" columns only it writes
    bool contacts = false, rattler = false;
    for (const auto& c : cols) contacts = contacts || c == "contacts", rattler = rattler || c == "rattler";
    fr.stateDump = contacts && rattler;
  }
  return C;
}

// Three numeric fields (the columns idx) of an atom line.
void readTriple(const DumpReader& R, const std::vector<std::string_view>& f, const int (&idx)[3], double (&x)[3]) {
  for (int k = 0; k < 3; ++k)
    if (!toDouble(f[size_t(idx[k])], x[k])) R.fail("non-numeric field '" + std::string(f[size_t(idx[k])]) + "'");
}

// The n atom lines of a frame.
void readAtoms(DumpReader& R, const DumpColumns& C, uint64_t n, DumpFrame& fr) {
  fr.positions.assign(n, Vec3{0, 0, 0});
  if (C.haveV) fr.velocities.assign(n, Vec3{0, 0, 0});
  if (C.haveF) fr.forces.assign(n, Vec3{0, 0, 0});
  std::vector<bool> seen(n, false);
  const Vec3 len = fr.length();
  for (uint64_t a = 0; a < n; ++a) {
    if (!R.L.next(R.line))
      throw LammpsError("'" + R.path + "' is truncated: frame at step " + std::to_string(fr.step) + " has " +
                        std::to_string(a) + " of " + std::to_string(n) + " atoms");
    auto f = fields(R.line);
    if (f.size() != C.count && R.L.pos >= R.text.size() && R.text.back() != '\n')
      throw LammpsError("'" + R.path + "' is truncated: frame at step " + std::to_string(fr.step) +
                        " ends in the middle of an atom line");
    if (f.size() != C.count)
      R.fail("expected " + std::to_string(C.count) + " fields, found " + std::to_string(f.size()));
    uint64_t id;
    if (!toUint(f[size_t(C.id)], id)) R.fail("bad atom id '" + std::string(f[size_t(C.id)]) + "'");
    if (id < 1 || id > n) R.fail("atom id " + std::to_string(id) + " outside 1.." + std::to_string(n));
    const size_t i = size_t(id - 1);
    if (seen[i]) R.fail("duplicate atom id " + std::to_string(id));
    seen[i] = true;
    double x[3];
    readTriple(R, f, C.x, x);
    if (C.scaled)
      fr.positions[i] = {fr.lo[0] + x[0] * len[0] + x[1] * fr.xy + x[2] * fr.xz,
                         fr.lo[1] + x[1] * len[1] + x[2] * fr.yz, fr.lo[2] + x[2] * len[2]};
    else
      fr.positions[i] = {x[0], x[1], x[2]};
    // Wrapped coordinates lie in the box, give or take the neighbour skin; unwrapped ones
    // (xu) may be a few boxes out. Anything farther is damage (x = 1e308).
    for (int k = 0; k < 3; ++k) {
      const double margin = (C.rank[k] == 1 || C.rank[k] == 3 ? 1e6 : 1.0) * (len[k] + std::abs(fr.xy));
      if (!(fr.positions[i][k] >= fr.lo[k] - margin && fr.positions[i][k] <= fr.hi[k] + margin))
        R.fail(std::string("atom ") + std::to_string(id) + ": coordinate " + "xyz"[k] + " = " +
               exactNumber(fr.positions[i][k]) + " is far outside the box");
    }
    if (C.haveV) {
      readTriple(R, f, C.v, x);
      fr.velocities[i] = {x[0], x[1], x[2]};
      for (int k = 0; k < 3; ++k)
        if (std::abs(x[k]) > 1e6) R.fail("atom " + std::to_string(id) + ": velocity " + exactNumber(x[k]) + " is out of range (|v| <= 1e6)");
    }
    if (C.haveF) {
      readTriple(R, f, C.f, x);
      fr.forces[i] = {x[0], x[1], x[2]};
    }
  }
}

}  // namespace

std::vector<DumpFrame> readLammpsDump(const std::string& path, uint32_t expectN) {
  const std::string text = slurp(path);
  if (text.empty()) throw LammpsError("'" + path + "' is empty, not a LAMMPS dump");
  DumpReader R(path, text);
  std::vector<DumpFrame> frames;
  while (R.L.next(R.line)) {
    if (trim(R.line).empty()) continue;
    DumpFrame fr;
    const uint64_t n = readFrameHeader(R, fr, frames.empty());
    if (expectN > 0 && n != expectN)
      R.fail("dump has " + std::to_string(n) + " atoms, expected " + std::to_string(expectN));
    if (!frames.empty() && n != frames.front().positions.size())
      R.fail("atom count changes between frames (" + std::to_string(frames.front().positions.size()) +
             " then " + std::to_string(n) + ")");
    readBoxBounds(R, fr);
    const DumpColumns C = readColumns(R, fr);
    readAtoms(R, C, n, fr);
    fr.firstInFile = frames.empty();
    frames.push_back(std::move(fr));
  }
  if (frames.empty()) throw LammpsError("'" + path + "' is not a LAMMPS dump (no frames)");
  return frames;
}

std::vector<double> unwrapTilt(const std::vector<DumpFrame>& frames) {
  std::vector<double> out;
  out.reserve(frames.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    if (k == 0) { out.push_back(frames[0].xy); continue; }
    const double lx = frames[k].hi[0] - frames[k].lo[0];
    double d = frames[k].xy - frames[k - 1].xy;
    d -= lx * std::round(d / lx);  // a flip changes xy by ±lx: not strain
    out.push_back(out.back() + d);
  }
  return out;
}

Snapshot frameToSnapshot(const DumpFrame& frame, double offsetRate) {
  Snapshot s;
  s.step = frame.step;
  s.time = frame.time >= 0 ? frame.time : 0.0;
  s.cell.L = frame.length();
  s.cell.offset = frame.xy;
  s.cell.offsetRate = offsetRate;
  const size_t n = frame.positions.size();
  s.positions.resize(n);
  const bool haveV = frame.velocities.size() == n;
  if (haveV) s.velocities.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Vec3 r = frame.positions[i] - Vec3{frame.lo[0], frame.lo[1], frame.lo[2]};
    const Image im = s.cell.wrap(r);
    s.positions[i] = r;
    if (haveV) s.velocities[i] = frame.velocities[i] + s.cell.shiftVelocity(im);
  }
  return s;
}

std::vector<Vec3> halfStepVelocities(const DumpFrame& frame, double offsetRate, double dt) {
  const size_t n = frame.positions.size();
  if (frame.forces.size() != n || frame.velocities.size() != n || !(dt > 0)) return {};
  DumpFrame half;
  half.step = frame.step;
  half.time = frame.time;
  std::copy(frame.lo, frame.lo + 3, half.lo);
  std::copy(frame.hi, frame.hi + 3, half.hi);
  half.xy = frame.xy;
  half.positions = frame.positions;
  half.velocities.resize(n);
  for (size_t i = 0; i < n; ++i) half.velocities[i] = frame.velocities[i] - (0.5 * dt) * frame.forces[i];
  return frameToSnapshot(half, offsetRate).velocities;
}

}  // namespace bp::io
