// Run files: writing (atomic), reading (validated) and describing. Layout: run_file.h.
#include "beadpack/io/run_file.h"
#include "beadpack/io/output_guard.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <nlohmann/json.hpp>

#include "beadpack/version.h"
#include "hdf5_util.h"

namespace bp::io {

namespace fs = std::filesystem;
using h5::check;
using h5::Error;
using h5::Handle;

namespace {

constexpr const char* kKind = "beadpack-run";
const std::vector<std::string> kTensorComponents{"xx", "yy", "zz", "xy", "xz", "yz"};

// ---------------------------------------------------------------------------------------
// Sample fields ↔ observables. Each real-valued field is width doubles per row.

void getTensor(const SymTensor& t, double* v) {
  v[0] = t.xx;
  v[1] = t.yy;
  v[2] = t.zz;
  v[3] = t.xy;
  v[4] = t.xz;
  v[5] = t.yz;
}
void setTensor(SymTensor& t, const double* v) {
  t.xx = v[0];
  t.yy = v[1];
  t.zz = v[2];
  t.xy = v[3];
  t.xz = v[4];
  t.yz = v[5];
}

struct Field {
  const char* name;
  int width;  // 1: value[T]; k > 1: value[T][k]
  void (*get)(const Sample&, double*);
  void (*set)(Sample&, const double*);
  bool tensor;  // SymTensor: carries the components attribute
  bool optional = false;  // may be absent (files written before it): the Sample default stays
};

#define BEADPACK_SCALAR(NAME, MEMBER)                              \
  Field {                                                          \
    NAME, 1, [](const Sample& s, double* v) { v[0] = s.MEMBER; },  \
        [](Sample& s, const double* v) { s.MEMBER = v[0]; }, false \
  }
#define BEADPACK_TENSOR(NAME, MEMBER)                                    \
  Field {                                                                \
    NAME, 6, [](const Sample& s, double* v) { getTensor(s.MEMBER, v); }, \
        [](Sample& s, const double* v) { setTensor(s.MEMBER, v); }, true \
  }

const Field kFields[] = {
    BEADPACK_SCALAR("strain", strain),
    BEADPACK_TENSOR("stress", stress),
    BEADPACK_SCALAR("mu", mu),
    BEADPACK_SCALAR("phi", phi),
    BEADPACK_SCALAR("z", z),
    BEADPACK_SCALAR("z_backbone", zBackbone),
    Field{"pn", 13, [](const Sample& s, double* v) { std::copy(s.pn.begin(), s.pn.end(), v); },
          [](Sample& s, const double* v) { std::copy(v, v + 13, s.pn.begin()); }, false},
    BEADPACK_SCALAR("fluct_energy", fluctEnergy),
    BEADPACK_SCALAR("kinetic_energy", kineticEnergy),
    BEADPACK_TENSOR("fabric", fabric),
    Field{"L", 3, [](const Sample& s, double* v) { std::copy(s.L.begin(), s.L.end(), v); },
          [](Sample& s, const double* v) { std::copy(v, v + 3, s.L.begin()); }, false},
    BEADPACK_SCALAR("offset", offset),
    BEADPACK_SCALAR("shear_rate", shearRate),
    BEADPACK_SCALAR("max_net_force", maxNetForce),
    // Shear localization index (docs/bands.md); absent in older files → NaN.
    Field{"localization", 1, [](const Sample& s, double* v) { v[0] = s.localization; },
          [](Sample& s, const double* v) { s.localization = v[0]; }, false, true},
};
#undef BEADPACK_SCALAR
#undef BEADPACK_TENSOR
constexpr const char* kContacts = "contacts";  // uint64, the one integer field

std::vector<hsize_t> shape(size_t rows, int width) {
  if (width == 1) return {hsize_t(rows)};
  return {hsize_t(rows), hsize_t(width)};
}

// ---------------------------------------------------------------------------------------
// Writing

/// step and time of a family of H5MD time-dependent elements: written with the first
/// element, hard-linked into the others (H5MD allows shared step/time datasets).
struct Clock {
  std::vector<int64_t> step;
  std::vector<double> time;
  std::string first;  // absolute path of the element that holds the datasets
};

template <class T>
Handle writeElement(hid_t parent, const std::string& name, Clock& clock, const T* value,
                    const std::vector<hsize_t>& dims) {
  Handle g = h5::createGroup(parent, name);
  if (clock.first.empty()) {
    h5::writeDataset(g, "step", clock.step.data(), {hsize_t(clock.step.size())});
    h5::writeDataset(g, "time", clock.time.data(), {hsize_t(clock.time.size())});
    clock.first = h5::nameOf(g);
  } else {
    for (const char* d : {"step", "time"})
      check(H5Lcreate_hard(g, (clock.first + "/" + d).c_str(), g, d, H5P_DEFAULT, H5P_DEFAULT),
            "cannot link " + h5::pathOf(g, d));
  }
  h5::writeDataset(g, "value", value, dims);
  return g;
}

void writeSamples(hid_t group, const std::vector<Sample>& rows, Clock& clock) {
  const size_t T = rows.size();
  for (const Sample& s : rows) {
    clock.step.push_back(int64_t(s.step));
    clock.time.push_back(s.time);
  }
  std::vector<double> buf;
  for (const Field& f : kFields) {
    buf.assign(T * size_t(f.width), 0.0);
    for (size_t r = 0; r < T; ++r) f.get(rows[r], buf.data() + r * size_t(f.width));
    Handle g = writeElement(group, f.name, clock, buf.data(), shape(T, f.width));
    if (f.tensor) h5::writeStringArrayAttr(g, "components", kTensorComponents);
  }
  std::vector<uint64_t> contacts;
  for (const Sample& s : rows) contacts.push_back(s.contacts);
  writeElement(group, kContacts, clock, contacts.data(), shape(T, 1));
}

void writeParticles(hid_t file, const RunData& run) {
  Handle particles = h5::createGroup(file, "particles");
  Handle all = h5::createGroup(particles, "all");
  const auto& snaps = run.snapshots;
  const size_t F = snaps.size();
  const size_t N = run.params.cell.n;
  Clock clock;
  for (const Snapshot& s : snaps) {
    clock.step.push_back(int64_t(s.step));
    clock.time.push_back(s.time);
  }
  std::vector<double> buf;
  buf.reserve(F * N * 3);
  for (const Snapshot& s : snaps)
    for (const Vec3& r : s.positions) buf.insert(buf.end(), r.begin(), r.end());
  writeElement(all, "position", clock, buf.data(), {F, N, 3});
  const bool velocities = F > 0 && N > 0 && !snaps[0].velocities.empty();
  if (velocities) {
    buf.clear();
    for (const Snapshot& s : snaps)
      for (const Vec3& v : s.velocities) buf.insert(buf.end(), v.begin(), v.end());
    writeElement(all, "velocity", clock, buf.data(), {F, N, 3});
  }
  buf.clear();
  for (const Snapshot& s : snaps) buf.push_back(s.strain);
  writeElement(all, "strain", clock, buf.data(), {F});

  Handle box = h5::createGroup(all, "box");
  h5::writeAttr<int32_t>(box, "dimension", 3);
  h5::writeStringArrayAttr(box, "boundary", {"periodic", "periodic", "periodic"});
  buf.clear();
  for (const Snapshot& s : snaps) buf.insert(buf.end(), s.cell.L.begin(), s.cell.L.end());
  writeElement(box, "edges", clock, buf.data(), {F, 3});
  buf.clear();
  for (const Snapshot& s : snaps) buf.insert(buf.end(), s.cell.Ldot.begin(), s.cell.Ldot.end());
  writeElement(box, "edge_rates", clock, buf.data(), {F, 3});
  buf.clear();
  for (const Snapshot& s : snaps) buf.push_back(s.cell.offset);
  writeElement(box, "lees_edwards_offset", clock, buf.data(), {F});
  buf.clear();
  for (const Snapshot& s : snaps) buf.push_back(s.cell.offsetRate);
  writeElement(box, "lees_edwards_rate", clock, buf.data(), {F});
}

void writeObservables(hid_t file, const RunData& run) {
  Handle obs = h5::createGroup(file, "observables");
  Clock series;
  writeSamples(obs, run.series, series);
  if (!run.columns.empty()) {
    std::vector<std::string> names;
    for (const auto& [name, values] : run.columns) {
      writeElement(obs, name, series, values.data(), {values.size()});
      names.push_back(name);
    }
    h5::writeStringArrayAttr(obs, "extra_columns", names);
  }
  Handle inc = h5::createGroup(obs, "increments");
  Clock increments;
  writeSamples(inc, run.increments, increments);
  writeElement(inc, "tau", increments, run.incrementTau.data(), {run.incrementTau.size()});
}

// Attribute visitors: one attribute a field, under the key and in the order a field list
// gives — bp::forEachStoredField for /parameters, the forEach*Attr lists below for
// /checkpoint and /procedure_s — so that the writer and the reader cannot disagree.
struct AttrWriter {
  hid_t g;
  void operator()(const char* key, const std::string& v, bool) const { h5::writeStringAttr(g, key, v); }
  void operator()(const char* key, bool v, bool) const { h5::writeAttr<uint8_t>(g, key, v ? 1 : 0); }
  void operator()(const char* key, uint32_t v, bool) const { h5::writeAttr<uint32_t>(g, key, v); }
  void operator()(const char* key, uint64_t v, bool) const { h5::writeAttr<uint64_t>(g, key, v); }
  void operator()(const char* key, int32_t v, bool) const { h5::writeAttr<int32_t>(g, key, v); }
  void operator()(const char* key, double v, bool) const { h5::writeAttr<double>(g, key, v); }
  void operator()(const char* key, const Vec3& v, bool) const { h5::writeAttrArray<double>(g, key, v.data(), 3); }
};

// A field added later (`optional`: procedure Q's move_threshold, procedure S's stop_at_crystal)
// keeps its default when a file written before it has none (0.01 and false, the values those
// runs used).
struct AttrReader {
  hid_t g;
  bool absent(const char* key, bool optional) const { return optional && !h5::hasAttr(g, key); }
  void operator()(const char* key, std::string& v, bool opt) const { if (!absent(key, opt)) v = h5::readStringAttr(g, key); }
  void operator()(const char* key, bool& v, bool opt) const { if (!absent(key, opt)) v = h5::readAttr<uint8_t>(g, key) != 0; }
  void operator()(const char* key, Vec3& v, bool opt) const {
    if (absent(key, opt)) return;
    const std::vector<double> a = h5::readAttrArray<double>(g, key, 3);
    std::copy(a.begin(), a.end(), v.begin());
  }
  template <class T>
  void operator()(const char* key, T& v, bool opt) const { if (!absent(key, opt)) v = h5::readAttr<T>(g, key); }
};

// The attributes of /checkpoint (the SystemState's clock and list bookkeeping) and of
// /procedure_s (the StaticDef, then the StaticDriverState). The struct is const for the
// writer.
template <class S, class V>
void forEachCheckpointAttr(S& st, V&& v) {
  v("n", st.n, false);
  v("time", st.time, false);
  v("dt", st.dt, false);
  v("strain", st.strain, false);
  v("steps", st.steps, false);
  v("rebuilds", st.rebuilds, false);
  v("list_edges", st.listEdges, false);
  v("list_offset", st.listOffset, false);
  v("list_max_disp2", st.listMaxDisp2, false);
}

// P is RunData::StaticProgress: the StaticDef's attributes, then the driver state's.
// stop_at_crystal is optional: files from before the opt-in rule ran without it.
template <class P, class V>
void forEachStaticProgressAttr(P& sp, V&& v) {
  auto& d = sp.def;
  auto& st = sp.state;
  v("tau_step", d.tauStep, false);
  v("pressure", d.pressure, false);
  v("max_steps_per_increment", d.maxStepsPerIncrement, false);
  v("check_every", d.checkEvery, false);
  v("max_tau", d.maxTau, false);
  v("max_strain_per_increment", d.maxStrainPerIncrement, false);
  v("flow_strain", d.flowStrain, false);
  v("crystal_threshold", d.crystalThreshold, false);
  v("stop_at_crystal", d.stopAtCrystal, true);
  v("k", st.k, false);
  v("increment_open", st.incrementOpen, false);
  v("increment_start_step", st.incrementStartStep, false);
  v("increment_start_strain", st.incrementStartStrain, false);
  v("finished", st.finished, false);
}

void writeParameters(hid_t file, const RunDescription& p) {
  Handle g = h5::createGroup(file, "parameters");
  forEachStoredField(p, AttrWriter{g});
}

// /checkpoint/control's "shear": the drive's name, for the writer and the reader.
struct ShearName {
  ShearControl control;
  const char* name;
};
constexpr ShearName kShearNames[] = {
    {ShearControl::None, "none"}, {ShearControl::Rate, "rate"}, {ShearControl::Stress, "stress"}};

const char* shearName(ShearControl c) {
  for (const ShearName& e : kShearNames)
    if (e.control == c) return e.name;
  return "none";
}

void writeCheckpoint(hid_t file, const SystemState& st) {
  Handle g = h5::createGroup(file, "checkpoint");
  forEachCheckpointAttr(st, AttrWriter{g});

  h5::writeDataset(g, "id", st.id.data(), {st.id.size()});
  const size_t m = st.gear[0].size();
  std::vector<double> buf;
  buf.reserve(12 * m);
  for (const auto& row : st.gear) buf.insert(buf.end(), row.begin(), row.end());
  h5::writeDataset(g, "gear", buf.data(), {12, m});
  {
    Handle ds(check(H5Dopen2(g, "gear", H5P_DEFAULT), "cannot open /checkpoint/gear"), H5Dclose);
    h5::writeStringArrayAttr(
        ds, "rows",
        {"s1", "s2", "s3", "dt s1'", "dt s2'", "dt s3'", "dt^2/2 s1''", "dt^2/2 s2''",
         "dt^2/2 s3''", "dt^3/6 s1'''", "dt^3/6 s2'''", "dt^3/6 s3'''"});
  }
  buf.clear();
  for (const auto& e : st.edges) buf.insert(buf.end(), e.x, e.x + 4);
  h5::writeDataset(g, "edges", buf.data(), {3, 4});
  h5::writeDataset(g, "offset", st.offset.x, {4});
  const size_t ml = st.listPositions[0].size();
  buf.clear();
  for (const auto& row : st.listPositions) buf.insert(buf.end(), row.begin(), row.end());
  h5::writeDataset(g, "list_positions", buf.data(), {3, ml});

  Handle c = h5::createGroup(g, "control");
  const ControlDef& ctl = st.control;
  uint8_t sc[3] = {uint8_t(ctl.stressControlled[0]), uint8_t(ctl.stressControlled[1]),
                   uint8_t(ctl.stressControlled[2])};
  h5::writeAttrArray<uint8_t>(c, "stress_controlled", sc, 3);
  h5::writeAttrArray<double>(c, "target_stress", ctl.targetStress.data(), 3);
  h5::writeStringAttr(c, "shear", shearName(ctl.shear));
  h5::writeAttr<double>(c, "shear_rate", ctl.shearRate);
  h5::writeAttr<double>(c, "shear_stress", ctl.shearStress);
}

void writeStaticProgress(hid_t file, const RunData::StaticProgress& sp) {
  Handle g = h5::createGroup(file, "procedure_s");
  forEachStaticProgressAttr(sp, AttrWriter{g});
  const StaticDriverState& st = sp.state;
  const size_t K = st.log.size();
  std::vector<double> tau, s0, s1, fcc, hcp;
  std::vector<uint64_t> steps;
  std::vector<uint8_t> eq, flowed, cryst;
  std::vector<std::string> failure;
  for (const auto& r : st.log) {
    tau.push_back(r.tau); s0.push_back(r.strainStart); s1.push_back(r.strainEnd);
    fcc.push_back(r.fccFraction); hcp.push_back(r.hcpFraction); steps.push_back(r.steps);
    eq.push_back(r.equilibrated); flowed.push_back(r.flowed); cryst.push_back(r.crystallised);
    failure.push_back(r.failure);
  }
  h5::writeDataset(g, "tau", tau.data(), {K});
  h5::writeDataset(g, "steps", steps.data(), {K});
  h5::writeDataset(g, "strain_start", s0.data(), {K});
  h5::writeDataset(g, "strain_end", s1.data(), {K});
  h5::writeDataset(g, "equilibrated", eq.data(), {K});
  h5::writeDataset(g, "flowed", flowed.data(), {K});
  h5::writeDataset(g, "crystallised", cryst.data(), {K});
  h5::writeDataset(g, "fcc", fcc.data(), {K});
  h5::writeDataset(g, "hcp", hcp.data(), {K});
  h5::writeStringArrayAttr(g, "failure", failure);
}

RunData::StaticProgress readStaticProgress(hid_t file) {
  Handle g = h5::openGroup(file, "/procedure_s");
  RunData::StaticProgress sp;
  forEachStaticProgressAttr(sp, AttrReader{g});
  const StaticDef& d = sp.def;
  for (double v : {d.tauStep, d.pressure, d.maxTau, d.flowStrain, d.crystalThreshold, d.maxStrainPerIncrement})
    if (!std::isfinite(v) || v < 0) throw Error("/procedure_s: a driver setting is negative or not finite");
  StaticDriverState& st = sp.state;
  std::vector<hsize_t> shape;
  std::vector<double> tau = h5::readDataset<double>(g, "tau", {-1}, &shape);
  const long long K = (long long)shape[0];
  std::vector<uint64_t> steps = h5::readDataset<uint64_t>(g, "steps", {K});
  std::vector<double> s0 = h5::readDataset<double>(g, "strain_start", {K});
  std::vector<double> s1 = h5::readDataset<double>(g, "strain_end", {K});
  std::vector<uint8_t> eq = h5::readDataset<uint8_t>(g, "equilibrated", {K});
  std::vector<uint8_t> flowed = h5::readDataset<uint8_t>(g, "flowed", {K});
  std::vector<uint8_t> cryst = h5::readDataset<uint8_t>(g, "crystallised", {K});
  std::vector<double> fcc = h5::readDataset<double>(g, "fcc", {K});
  std::vector<double> hcp = h5::readDataset<double>(g, "hcp", {K});
  std::vector<std::string> failure = h5::readStringArrayAttr(g, "failure");
  if ((long long)failure.size() != K)
    throw Error("/procedure_s: " + std::to_string(failure.size()) + " failure strings for " + std::to_string(K) + " rows");
  if (st.k < 0 || st.k > 100000) throw Error("/procedure_s: increment index out of range");
  for (long long i = 0; i < K; ++i) {
    StaticIncrementRecord r;
    r.tau = tau[i]; r.steps = steps[i]; r.strainStart = s0[i]; r.strainEnd = s1[i];
    r.equilibrated = eq[i]; r.flowed = flowed[i]; r.crystallised = cryst[i];
    r.fccFraction = fcc[i]; r.hcpFraction = hcp[i]; r.failure = failure[i];
    st.log.push_back(r);
  }
  return sp;
}

std::string userName() {
  for (const char* v : {"USER", "LOGNAME"})
    if (const char* s = std::getenv(v); s && *s) return s;
  return "unknown";
}

void writeContents(hid_t file, const RunData& run) {
  {
    Handle root = h5::openGroup(file, "/");
    h5::writeAttr<int32_t>(root, "schema_version", kSchemaVersion);
    h5::writeStringAttr(root, "beadpack_version", kVersion);
    h5::writeStringAttr(root, "kind", kKind);
  }
  {
    Handle h5md = h5::createGroup(file, "h5md");
    const int32_t version[2] = {1, 1};
    h5::writeAttrArray<int32_t>(h5md, "version", version, 2);
    Handle author = h5::createGroup(h5md, "author");
    h5::writeStringAttr(author, "name", userName());
    Handle creator = h5::createGroup(h5md, "creator");
    h5::writeStringAttr(creator, "name", "beadpack");
    h5::writeStringAttr(creator, "version", kVersion);
  }
  writeParticles(file, run);
  writeObservables(file, run);
  writeParameters(file, run.params);
  if (run.checkpoint) writeCheckpoint(file, *run.checkpoint);
  if (run.staticProgress) writeStaticProgress(file, *run.staticProgress);
  Handle results = h5::createGroup(file, "results");
  h5::writeStringAttr(results, "json", run.resultsJson);
}

/// What makes a RunData impossible to store in this layout ("" if none): all frames must
/// hold params.cell.n beads, velocities all or none, increments and τ of equal length, the
/// checkpoint's arrays of consistent lengths.
std::string invalidRun(const RunData& run) {
  const size_t N = run.params.cell.n;
  const bool vel = !run.snapshots.empty() && !run.snapshots[0].velocities.empty();
  for (size_t k = 0; k < run.snapshots.size(); ++k) {
    const Snapshot& s = run.snapshots[k];
    if (s.positions.size() != N)
      return "snapshot " + std::to_string(k) + " has " + std::to_string(s.positions.size()) +
             " positions, parameters say n = " + std::to_string(N);
    if (s.velocities.size() != (vel ? N : 0))
      return "snapshot " + std::to_string(k) + " has " + std::to_string(s.velocities.size()) +
             " velocities (all snapshots need n velocities or none)";
  }
  if (run.incrementTau.size() != run.increments.size())
    return std::to_string(run.increments.size()) + " increments but " +
           std::to_string(run.incrementTau.size()) + " tau values";
  for (const auto& [name, values] : run.columns) {
    if (values.size() != run.series.size())
      return "column " + name + " has " + std::to_string(values.size()) + " rows, the series " +
             std::to_string(run.series.size());
    bool clash = name.empty() || name == kContacts || name == "increments" || name.find('/') != std::string::npos;
    for (const Field& f : kFields) clash = clash || name == f.name;
    if (clash) return "column name '" + name + "' is empty or taken";
  }
  if (run.checkpoint) {
    const SystemState& st = *run.checkpoint;
    if (st.id.size() != st.n)
      return "checkpoint: n = " + std::to_string(st.n) + " but " + std::to_string(st.id.size()) +
             " ids";
    for (const auto& g : st.gear)
      if (g.size() != st.n) return "checkpoint: a gear array does not have n entries";
    const size_t ml = st.listPositions[0].size();
    for (const auto& g : st.listPositions)
      if (g.size() != ml || (ml != 0 && ml != st.n))
        return "checkpoint: list positions do not have n (or 0) entries";
  }
  return "";
}

bool allFinite(const std::vector<double>& v) {
  for (double x : v) if (!std::isfinite(x)) return false;
  return true;
}

bool allFinite(const std::vector<Vec3>& v) {
  for (const Vec3& x : v) if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) return false;
  return true;
}

Handle fileAccess() {
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "cannot create file access properties"), H5Pclose);
  // HDF5 ≥ 1.8 format (checksummed metadata, so damage is detected), readable by h5py and
  // every current HDF5 tool.
  check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18), "cannot set the file format");
  // Close the file even if an object handle were left open.
  check(H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG), "cannot set the close degree");
#if H5_VERSION_GE(1, 10, 7)
  // Lock files where the file system supports it, but do not fail where it does not (NFS).
  check(H5Pset_file_locking(fapl, true, true), "cannot set file locking");
#endif
  return fapl;
}

// ---------------------------------------------------------------------------------------
// Reading

struct Rows {
  std::vector<int64_t> step;
  std::vector<double> time;
};

/// Opens parent/name as an element, checks that step and time have `frames` entries (any
/// number if frames < 0) and returns them.
Rows readClock(hid_t parent, const std::string& name, long long frames = -1) {
  if (!h5::exists(parent, name)) throw Error("missing " + h5::pathOf(parent, name));
  Handle g = h5::openGroup(parent, name);
  Rows r;
  r.step = h5::readDataset<int64_t>(g, "step", {frames});
  r.time = h5::readDataset<double>(g, "time", {(long long)r.step.size()});
  return r;
}

/// The value of element parent/name after checking that it has `rows` rows (step, time and
/// value agree) and the trailing shape `trailing`.
template <class T>
std::vector<T> readValue(hid_t parent, const std::string& name, size_t rows,
                         std::vector<long long> trailing, bool read = true) {
  const std::string path = h5::pathOf(parent, name);
  if (!h5::exists(parent, name)) throw Error("missing " + path);
  Handle g = h5::openGroup(parent, name);
  h5::checkShape(g, "step", {(long long)rows});
  h5::checkShape(g, "time", {(long long)rows});
  trailing.insert(trailing.begin(), (long long)rows);
  if (!read) {
    h5::checkShape(g, "value", trailing);
    return {};
  }
  return h5::readDataset<T>(g, "value", trailing);
}

std::vector<Sample> readSamples(hid_t group) {
  Rows clock = readClock(group, kFields[0].name);
  const size_t T = clock.step.size();
  std::vector<Sample> rows(T);
  for (size_t r = 0; r < T; ++r) {
    rows[r].step = uint64_t(clock.step[r]);
    rows[r].time = clock.time[r];
  }
  for (const Field& f : kFields) {
    if (f.optional && !h5::exists(group, f.name)) continue;
    std::vector<long long> trailing;
    if (f.width > 1) trailing.push_back(f.width);
    std::vector<double> v = readValue<double>(group, f.name, T, trailing);
    for (size_t r = 0; r < T; ++r) f.set(rows[r], v.data() + r * size_t(f.width));
  }
  std::vector<uint64_t> c = readValue<uint64_t>(group, kContacts, T, {});
  for (size_t r = 0; r < T; ++r) rows[r].contacts = c[r];
  return rows;
}

std::vector<Snapshot> readParticles(hid_t file, uint32_t n, bool frames) {
  Handle all = h5::openGroup(file, "/particles/all");
  Rows clock = readClock(all, "position");
  const size_t F = clock.step.size();
  const long long N = n;
  std::vector<Snapshot> snaps(F);
  for (size_t k = 0; k < F; ++k) {
    snaps[k].step = uint64_t(clock.step[k]);
    snaps[k].time = clock.time[k];
  }
  {
    // Name the inconsistency in the paper's terms rather than as a bare shape.
    Handle pos = h5::openGroup(all, "position");
    std::vector<hsize_t> s = h5::datasetShape(pos, "value");
    if (s.size() != 3 || s[0] != F || s[1] != hsize_t(N) || s[2] != 3)
      throw Error("/particles/all/position/value does not hold " + std::to_string(F) +
                  " frames of n = " + std::to_string(N) + " beads x 3");
  }
  std::vector<double> pos = readValue<double>(all, "position", F, {N, 3}, frames);
  const bool hasVel = h5::exists(all, "velocity");
  std::vector<double> vel;
  if (hasVel) vel = readValue<double>(all, "velocity", F, {N, 3}, frames);
  std::vector<double> strain = readValue<double>(all, "strain", F, {});
  Handle box = h5::openGroup(all, "box");
  if (h5::readAttr<int32_t>(box, "dimension") != 3)
    throw Error("/particles/all/box: dimension is not 3");
  std::vector<double> L = readValue<double>(box, "edges", F, {3});
  std::vector<double> Ldot = readValue<double>(box, "edge_rates", F, {3});
  std::vector<double> off = readValue<double>(box, "lees_edwards_offset", F, {});
  std::vector<double> offRate = readValue<double>(box, "lees_edwards_rate", F, {});
  for (size_t k = 0; k < F; ++k) {
    Snapshot& s = snaps[k];
    s.strain = strain[k];
    for (int a = 0; a < 3; ++a) {
      s.cell.L[a] = L[3 * k + a];
      s.cell.Ldot[a] = Ldot[3 * k + a];
    }
    s.cell.offset = off[k];
    s.cell.offsetRate = offRate[k];
    if (frames) {
      s.positions.resize(n);
      for (size_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a) s.positions[i][a] = pos[(k * n + i) * 3 + a];
      if (hasVel) {
        s.velocities.resize(n);
        for (size_t i = 0; i < n; ++i)
          for (int a = 0; a < 3; ++a) s.velocities[i][a] = vel[(k * n + i) * 3 + a];
      }
    }
  }
  return snaps;
}

RunDescription readParameters(hid_t file) {
  Handle g = h5::openGroup(file, "/parameters");
  RunDescription p;
  forEachStoredField(p, AttrReader{g});
  return p;
}

SystemState readCheckpoint(hid_t file) {
  Handle g = h5::openGroup(file, "/checkpoint");
  SystemState st;
  forEachCheckpointAttr(st, AttrReader{g});

  const long long n = st.n;
  st.id = h5::readDataset<uint32_t>(g, "id", {n});
  std::vector<double> gear = h5::readDataset<double>(g, "gear", {12, n});
  for (size_t k = 0; k < 12; ++k)
    st.gear[k].assign(gear.begin() + long(k * st.n), gear.begin() + long((k + 1) * st.n));
  std::vector<double> edges = h5::readDataset<double>(g, "edges", {3, 4});
  for (size_t a = 0; a < 3; ++a)
    std::copy(edges.begin() + long(4 * a), edges.begin() + long(4 * a + 4), st.edges[a].x);
  std::vector<double> off = h5::readDataset<double>(g, "offset", {4});
  std::copy(off.begin(), off.end(), st.offset.x);
  std::vector<hsize_t> ls;
  std::vector<double> lp = h5::readDataset<double>(g, "list_positions", {3, -1}, &ls);
  const size_t ml = size_t(ls[1]);
  if (ml != 0 && ml != st.n)
    throw Error("/checkpoint/list_positions does not have n = " + std::to_string(n) + " columns");
  for (size_t a = 0; a < 3; ++a)
    st.listPositions[a].assign(lp.begin() + long(a * ml), lp.begin() + long((a + 1) * ml));

  Handle c = h5::openGroup(g, "control");
  std::vector<uint8_t> sc = h5::readAttrArray<uint8_t>(c, "stress_controlled", 3);
  for (int a = 0; a < 3; ++a) st.control.stressControlled[a] = sc[a] != 0;
  std::vector<double> ts = h5::readAttrArray<double>(c, "target_stress", 3);
  std::copy(ts.begin(), ts.end(), st.control.targetStress.begin());
  const std::string shear = h5::readStringAttr(c, "shear");
  const auto known = std::find_if(std::begin(kShearNames), std::end(kShearNames),
                                  [&](const ShearName& e) { return shear == e.name; });
  if (known == std::end(kShearNames)) throw Error("/checkpoint/control: unknown shear control '" + shear + "'");
  st.control.shear = known->control;
  st.control.shearRate = h5::readAttr<double>(c, "shear_rate");
  st.control.shearStress = h5::readAttr<double>(c, "shear_stress");
  return st;
}

/// Opens a run file after checking, in order: it exists, is HDF5, opens (not truncated),
/// is ours, has our schema version and the required groups. Fills the root attributes.
Handle openRunFile(const std::string& path, RunSummary& head) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw FileError(path + ": no such file");
  if (fs::is_directory(st)) throw FileError(path + ": is a folder, not a run file");
  // A device or FIFO is never a run file (and opening a FIFO would block).
  if (!fs::is_regular_file(st)) throw FileError(path + ": is not a regular file, not a run file");
  if (::access(path.c_str(), R_OK) != 0)
    throw FileError(path + ": cannot read (" + std::strerror(errno) + ")");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw FileError(path + ": not an HDF5 file");
  Handle fapl = fileAccess();
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  if (f < 0) {
    const std::string m = h5::lastMessage();
    throw FileError(path + ": truncated or damaged HDF5 file" + (m.empty() ? "" : " (" + m + ")"));
  }
  Handle file(f, H5Fclose);
  {
    Handle root = h5::openGroup(file, "/");
    if (!h5::hasAttr(root, "kind") || !h5::hasAttr(root, "schema_version"))
      throw FileError(path + ": not a beadpack run file (no kind and schema_version attributes)");
    const std::string kind = h5::readStringAttr(root, "kind");
    if (kind != kKind) throw FileError(path + ": not a beadpack run file (kind is '" + kind + "')");
    head.schemaVersion = h5::readAttr<int32_t>(root, "schema_version");
    if (head.schemaVersion != kSchemaVersion)
      throw FileError(path + ": schema version " + std::to_string(head.schemaVersion) +
                      ", but this beadpack reads version " + std::to_string(kSchemaVersion));
    head.beadpackVersion =
        h5::hasAttr(root, "beadpack_version") ? h5::readStringAttr(root, "beadpack_version") : "";
  }
  for (const char* g :
       {"/h5md", "/parameters", "/particles/all", "/particles/all/box", "/observables"})
    if (!h5::exists(file, g)) throw FileError(path + ": missing required group " + g);
  {
    Handle h5md = h5::openGroup(file, "/h5md");
    std::vector<int32_t> v = h5::readAttrArray<int32_t>(h5md, "version", 2);
    if (v[0] != 1)
      throw FileError(path + ": H5MD version " + std::to_string(v[0]) + "." + std::to_string(v[1]) +
                      ", expected 1.x");
  }
  return file;
}

RunData readContents(hid_t file, bool frames) {
  RunData run;
  run.params = readParameters(file);
  run.snapshots = readParticles(file, run.params.cell.n, frames);
  {
    Handle obs = h5::openGroup(file, "/observables");
    run.series = readSamples(obs);
    if (h5::hasAttr(obs, "extra_columns"))
      for (const std::string& name : h5::readStringArrayAttr(obs, "extra_columns"))
        run.columns[name] = readValue<double>(obs, name, run.series.size(), {});
    if (h5::exists(obs, "increments")) {
      Handle inc = h5::openGroup(obs, "increments");
      run.increments = readSamples(inc);
      run.incrementTau = readValue<double>(inc, "tau", run.increments.size(), {});
    }
  }
  if (h5::exists(file, "/checkpoint")) run.checkpoint = readCheckpoint(file);
  if (h5::exists(file, "/procedure_s")) run.staticProgress = readStaticProgress(file);
  if (h5::exists(file, "/results")) {
    Handle r = h5::openGroup(file, "/results");
    run.resultsJson = h5::hasAttr(r, "json") ? h5::readStringAttr(r, "json") : "";
  }
  return run;
}

/// Runs f, turning every failure into a one-line FileError that starts with the path.
template <class F>
auto guarded(const std::string& path, F&& f) {
  h5::silenceErrors();
  try {
    return f();
  } catch (const FileError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw FileError(path + ": damaged file (a dataset is too large to read)");
  } catch (const std::exception& e) {
    throw FileError(path + ": " + e.what());
  }
}

RunData readRun(const std::string& path, bool frames, RunSummary& head) {
  return guarded(path, [&] {
    Handle file = openRunFile(path, head);
    RunData run = readContents(file, frames);
    check(file.close(), "cannot close the file");
    return run;
  });
}

/// min and max of the finite entries (left at 0, 0 if there are none).
void range(const std::vector<double>& v, double out[2]) {
  bool any = false;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    out[0] = any ? std::min(out[0], x) : x;
    out[1] = any ? std::max(out[1], x) : x;
    any = true;
  }
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string procedureName(const std::string& p) {
  if (p == "O") return "O (isotropic compression: preparing a packing)";
  if (p == "D") return "D (steady shear at constant inertial number)";
  if (p == "S") return "S (quasistatic shear by stress increments)";
  if (p == "Q") return "Q (athermal quasistatic shear: strain steps, enthalpy minimised)";
  if (p == "imported") return "imported";
  return p;
}

}  // namespace

void writeRunFile(const std::string& path, const RunData& run) {
  h5::silenceErrors();
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw FileError(path + ": folder " + folder.string() + " does not exist");
  if (const std::string why = invalidRun(run); !why.empty())
    throw FileError(path + ": cannot write: " + why);
  if (fs::is_directory(path, ec)) throw FileError(path + ": cannot write: it is a folder");
  writeAtomically(path, [&](const std::string& tmp) {
    try {
      Handle fapl = fileAccess();
      const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl);
      Handle file(check(f, "cannot create " + tmp), H5Fclose);
      writeContents(file, run);
      check(H5Fflush(file, H5F_SCOPE_GLOBAL), "cannot flush the file");
      check(file.close(), "cannot close the file");
    } catch (const std::exception& e) {
      // HDF5's message carries the system error as "errno = N": report that one reason.
      const std::string w = e.what();
      const size_t k = w.find("errno = ");
      if (k != std::string::npos) {
        const int err = std::atoi(w.c_str() + k + 8);
        if (err > 0) {
          errno = err;
          throw std::runtime_error(std::strerror(err));
        }
      }
      throw;
    }
  });
}

std::string nonFiniteIn(const RunData& run) {
  if (std::string why = run.params.validate(); !why.empty()) return why;
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  for (size_t k = 0; k < run.snapshots.size(); ++k) {
    const Snapshot& s = run.snapshots[k];
    const std::string where = "snapshot " + std::to_string(k);
    for (int a = 0; a < 3; ++a)
      if (!positive(s.cell.L[a])) return where + ": cell edge L" + std::to_string(a + 1) + " = " + fmt(s.cell.L[a]);
    if (!std::isfinite(s.cell.offset) || !std::isfinite(s.cell.offsetRate)) return where + ": non-finite Lees-Edwards offset";
    if (!allFinite(s.positions)) return where + ": non-finite positions";
    for (const Vec3& r : s.positions)
      for (int a = 0; a < 3; ++a)
        if (std::abs(r[a]) > 1e3 * s.cell.L[a] + 1e3) return where + ": a position (" + fmt(r[a]) + ") is far outside the cell";
    if (!allFinite(s.velocities)) return where + ": non-finite velocities";
  }
  if (run.checkpoint) {
    const SystemState& st = *run.checkpoint;
    for (const auto& g : st.gear)
      if (!allFinite(g)) return "checkpoint: non-finite positions or derivatives";
    for (int a = 0; a < 3; ++a)  // scaled positions s (gear[0..2]) lie in [0, 1) up to a drift
      for (double s : st.gear[size_t(a)])
        if (std::abs(s) > 1e3) return "checkpoint: a scaled position (" + fmt(s) + ") is far outside the cell";
    for (int a = 0; a < 3; ++a) {
      if (!positive(st.edges[size_t(a)].x[0])) return "checkpoint: cell edge L" + std::to_string(a + 1) + " = " + fmt(st.edges[size_t(a)].x[0]);
      for (double d : st.edges[size_t(a)].x) if (!std::isfinite(d)) return "checkpoint: non-finite cell edge derivative";
    }
    for (double d : st.offset.x) if (!std::isfinite(d)) return "checkpoint: non-finite Lees-Edwards offset";
    if (!positive(st.dt) || !std::isfinite(st.time) || !std::isfinite(st.strain))
      return "checkpoint: time step " + fmt(st.dt) + ", time " + fmt(st.time) + ", strain " + fmt(st.strain);
  }
  return "";
}

RunData readRunFile(const std::string& path) {
  RunSummary head;
  return readRun(path, true, head);
}

RunData readUsableRunFile(const std::string& path) {
  RunData run = readRunFile(path);
  if (const std::string why = nonFiniteIn(run); !why.empty()) throw FileError(path + ": unusable values: " + why);
  return run;
}

RunSummary summarizeRunFile(const std::string& path) {
  RunSummary s;
  RunData run = readRun(path, false, s);
  s.params = run.params;
  s.seriesRows = run.series.size();
  s.snapshots = run.snapshots.size();
  s.increments = run.increments.size();
  std::vector<double> v;
  for (const Sample& r : run.series) v.push_back(r.strain);
  range(v, s.seriesStrain);
  v.clear();
  for (const Snapshot& r : run.snapshots) v.push_back(r.strain);
  range(v, s.snapshotStrain);
  range(run.incrementTau, s.incrementTau);
  if (run.checkpoint) {
    s.hasCheckpoint = true;
    s.checkpointStep = run.checkpoint->steps;
    s.checkpointTime = run.checkpoint->time;
    s.checkpointStrain = run.checkpoint->strain;
  }
  s.resultsJson = run.resultsJson;
  return s;
}

std::string describeRunFile(const std::string& path) {
  const RunSummary s = summarizeRunFile(path);
  const RunDescription& p = s.params;
  std::string out =
      path + ": beadpack run file (schema " + std::to_string(s.schemaVersion) +
      (s.beadpackVersion.empty() ? "" : ", written by beadpack " + s.beadpackVersion) + ")\n";
  auto line = [&out](const char* key, const std::string& text) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "  %-11s ", key);
    out += buf + text + "\n";
  };
  line("procedure", procedureName(p.control.procedure));
  line("beads", "N = " + std::to_string(p.cell.n));
  line("material", "kappa = " + fmt(p.material.kappa) + ", zeta = " + fmt(p.material.zeta) + ", " + p.material.damping +
                       " damping" + (p.material.clampTensile ? ", tensile forces clamped" : ""));
  line("driving", "I = " + fmt(p.control.inertia) + ", P = " + fmt(p.control.pressure) +
                      (p.control.targetStrain > 0 ? ", target strain " + fmt(p.control.targetStrain) : ""));
  auto span = [](const double r[2]) { return fmt(r[0]) + " to " + fmt(r[1]); };
  line("series", std::to_string(s.seriesRows) + (s.seriesRows == 1 ? " row" : " rows") +
                     (s.seriesRows ? ", strain " + span(s.seriesStrain) : ""));
  line("snapshots",
       std::to_string(s.snapshots) + (s.snapshots ? ", strain " + span(s.snapshotStrain) : ""));
  line("increments",
       std::to_string(s.increments) + (s.increments ? ", tau " + span(s.incrementTau) : ""));
  line("checkpoint", s.hasCheckpoint
                         ? "step " + std::to_string(s.checkpointStep) + ", strain " +
                               fmt(s.checkpointStrain) + ", time " + fmt(s.checkpointTime)
                         : "none");
  std::string results = "none";
  if (!s.resultsJson.empty()) {
    nlohmann::json j = nlohmann::json::parse(s.resultsJson, nullptr, false);
    if (j.is_discarded()) {
      results = "(not valid JSON)";
    } else if (j.is_object()) {
      results.clear();
      for (auto it = j.begin(); it != j.end(); ++it)
        results += (results.empty() ? "" : ", ") + it.key();
      if (results.empty()) results = "(empty)";
    } else {
      results = "(a JSON " + std::string(j.type_name()) + ")";
    }
  }
  line("results", results);
  if (!p.source.empty()) line("source", p.source);
  return out;
}

}  // namespace bp::io
