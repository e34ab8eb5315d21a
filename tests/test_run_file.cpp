// Run files: exact round trips, bit-identical continuation from a checkpoint, atomic
// writes, and one-line FileErrors for every kind of unusable file.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "beadpack/io/run_file.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"
#include "packing_fixture.h"

namespace fs = std::filesystem;
using namespace bp;
using bp::io::FileError;

namespace {

/// A fresh scratch folder per test.
std::string scratch() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(BEADPACK_BINARY_DIR) / "test-scratch" / "run_file" /
                 (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

#define EXPECT_BITS(a, b) EXPECT_TRUE(sameBits((a), (b))) << #a << " = " << (a) << " vs " << (b)

// Bit-for-bit comparisons, field by field (the test's own list, independent of the io layer's
// schema). Vectors and arrays of anything comparable compare element by element.
void expectSame(double a, double b) { EXPECT_BITS(a, b); }
void expectSame(const SymTensor& a, const SymTensor& b);
void expectSame(const gear::Scalar& a, const gear::Scalar& b);
void expectSame(const Sample& a, const Sample& b);
void expectSame(const Snapshot& a, const Snapshot& b);
template <class T, size_t N>
void expectSame(const std::array<T, N>& a, const std::array<T, N>& b);

template <class T>
void expectSame(const std::vector<T>& a, const std::vector<T>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) expectSame(a[k], b[k]);
}
template <class T, size_t N>
void expectSame(const std::array<T, N>& a, const std::array<T, N>& b) {
  for (size_t k = 0; k < N; ++k) expectSame(a[k], b[k]);
}

void expectSame(const SymTensor& a, const SymTensor& b) {
  EXPECT_BITS(a.xx, b.xx);
  EXPECT_BITS(a.yy, b.yy);
  EXPECT_BITS(a.zz, b.zz);
  EXPECT_BITS(a.xy, b.xy);
  EXPECT_BITS(a.xz, b.xz);
  EXPECT_BITS(a.yz, b.yz);
}
void expectSame(const gear::Scalar& a, const gear::Scalar& b) {
  for (int k = 0; k < 4; ++k) EXPECT_BITS(a.x[k], b.x[k]);
}

void expectSame(const Sample& a, const Sample& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_BITS(a.time, b.time);
  EXPECT_BITS(a.strain, b.strain);
  expectSame(a.stress, b.stress);
  EXPECT_BITS(a.mu, b.mu);
  EXPECT_BITS(a.phi, b.phi);
  EXPECT_BITS(a.z, b.z);
  EXPECT_BITS(a.zBackbone, b.zBackbone);
  expectSame(a.pn, b.pn);
  EXPECT_BITS(a.fluctEnergy, b.fluctEnergy);
  EXPECT_BITS(a.kineticEnergy, b.kineticEnergy);
  expectSame(a.fabric, b.fabric);
  expectSame(a.L, b.L);
  EXPECT_BITS(a.offset, b.offset);
  EXPECT_BITS(a.shearRate, b.shearRate);
  EXPECT_BITS(a.maxNetForce, b.maxNetForce);
  EXPECT_BITS(a.localization, b.localization);
  EXPECT_EQ(a.contacts, b.contacts);
}

void expectSame(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_BITS(a.time, b.time);
  EXPECT_BITS(a.strain, b.strain);
  expectSame(a.cell.L, b.cell.L);
  expectSame(a.cell.Ldot, b.cell.Ldot);
  EXPECT_BITS(a.cell.offset, b.cell.offset);
  EXPECT_BITS(a.cell.offsetRate, b.cell.offsetRate);
  expectSame(a.positions, b.positions);
  expectSame(a.velocities, b.velocities);
}

void expectSame(const SystemState& a, const SystemState& b) {
  EXPECT_EQ(a.n, b.n);
  EXPECT_EQ(a.id, b.id);
  expectSame(a.gear, b.gear);
  expectSame(a.edges, b.edges);
  expectSame(a.offset, b.offset);
  EXPECT_BITS(a.time, b.time);
  EXPECT_BITS(a.dt, b.dt);
  EXPECT_BITS(a.strain, b.strain);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.control.stressControlled, b.control.stressControlled);
  expectSame(a.control.targetStress, b.control.targetStress);
  EXPECT_EQ(a.control.shear, b.control.shear);
  EXPECT_BITS(a.control.shearRate, b.control.shearRate);
  EXPECT_BITS(a.control.shearStress, b.control.shearStress);
  expectSame(a.listPositions, b.listPositions);
  expectSame(a.listEdges, b.listEdges);
  EXPECT_BITS(a.listOffset, b.listOffset);
  EXPECT_BITS(a.listMaxDisp2, b.listMaxDisp2);
  EXPECT_EQ(a.rebuilds, b.rebuilds);
}

void expectSame(const io::RunDescription& a, const io::RunDescription& b) {
  EXPECT_EQ(a.control.procedure, b.control.procedure);
  EXPECT_EQ(a.cell.n, b.cell.n);
  EXPECT_BITS(a.material.kappa, b.material.kappa);
  EXPECT_BITS(a.material.zeta, b.material.zeta);
  EXPECT_EQ(a.material.damping, b.material.damping);
  EXPECT_EQ(a.material.clampTensile, b.material.clampTensile);
  EXPECT_BITS(a.cell.timeStepFactor, b.cell.timeStepFactor);
  EXPECT_BITS(a.cell.cellMassFactor, b.cell.cellMassFactor);
  EXPECT_BITS(a.cell.skin, b.cell.skin);
  EXPECT_EQ(a.cell.seed, b.cell.seed);
  EXPECT_BITS(a.cell.phi0, b.cell.phi0);
  EXPECT_BITS(a.control.pressure, b.control.pressure);
  EXPECT_BITS(a.control.inertia, b.control.inertia);
  EXPECT_BITS(a.control.targetStrain, b.control.targetStrain);
  EXPECT_BITS(a.control.tauStep, b.control.tauStep);
  EXPECT_EQ(a.control.stepBudget, b.control.stepBudget);
  EXPECT_BITS(a.control.strainStep, b.control.strainStep);
  EXPECT_BITS(a.control.forceTolerance, b.control.forceTolerance);
  EXPECT_BITS(a.control.stressTolerance, b.control.stressTolerance);
  EXPECT_BITS(a.control.moveThreshold, b.control.moveThreshold);
  EXPECT_EQ(a.output.sampleEvery, b.output.sampleEvery);
  EXPECT_BITS(a.output.snapshotEveryStrain, b.output.snapshotEveryStrain);
  EXPECT_EQ(a.threads, b.threads);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.version, b.version);
}

void expectSame(const io::RunData& a, const io::RunData& b) {
  expectSame(a.params, b.params);
  expectSame(a.series, b.series);
  expectSame(a.snapshots, b.snapshots);
  expectSame(a.increments, b.increments);
  expectSame(a.incrementTau, b.incrementTau);
  ASSERT_EQ(a.checkpoint.has_value(), b.checkpoint.has_value());
  if (a.checkpoint) expectSame(*a.checkpoint, *b.checkpoint);
  EXPECT_EQ(a.resultsJson, b.resultsJson);
}

/// Awkward doubles: irrational-looking values, a subnormal, -0, a NaN with a payload.
double value(Rng& rng, int k) {
  switch (k % 7) {
    case 0:
      return 4.9e-322;  // subnormal
    case 1:
      return -0.0;
    case 2: {
      uint64_t bits = 0x7ff8000000000123ull;
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    default:
      return (rng.uniform() - 0.3) * std::pow(10.0, double(k % 11) - 5);
  }
}

Sample makeSample(Rng& rng, uint64_t step) {
  Sample s;
  int k = int(step);
  s.step = step;
  s.time = value(rng, k++) + 1;
  s.strain = value(rng, k++);
  s.stress = {value(rng, k++), value(rng, k++), value(rng, k++),
              value(rng, k++), value(rng, k++), value(rng, k++)};
  s.mu = value(rng, k++);
  s.phi = value(rng, k++);
  s.z = value(rng, k++);
  s.zBackbone = value(rng, k++);
  for (auto& p : s.pn) p = value(rng, k++);
  s.fluctEnergy = value(rng, k++);
  s.kineticEnergy = value(rng, k++);
  s.fabric = {value(rng, k++), value(rng, k++), value(rng, k++),
              value(rng, k++), value(rng, k++), value(rng, k++)};
  s.L = {value(rng, k++), value(rng, k++), value(rng, k++)};
  s.offset = value(rng, k++);
  s.shearRate = value(rng, k++);
  s.maxNetForce = value(rng, k++);
  s.localization = value(rng, k++);
  s.contacts = 1234567890123ull + step;
  return s;
}

/// A RunData with every field away from its default.
io::RunData fullRun() {
  Rng rng(77);
  io::RunData run;
  auto& p = run.params;
  p.control.procedure = "S";
  p.cell.n = 5;
  p.material.kappa = 39000.5;
  p.material.zeta = 0.123456789;
  p.material.damping = "tangent";
  p.material.clampTensile = true;
  p.cell.timeStepFactor = 0.0375;
  p.cell.cellMassFactor = 1e-3;
  p.cell.skin = 0.31;
  p.cell.seed = 0xfedcba9876543210ull;
  p.cell.phi0 = 0.27;
  p.control.pressure = 2.5;
  p.control.inertia = 1e-3;
  p.control.targetStrain = 7.5;
  p.control.tauStep = 0.0025;
  p.control.stepBudget = 123456789012ull;
  p.output.sampleEvery = 17;
  p.output.snapshotEveryStrain = 0.05;
  p.threads = 3;
  p.source = "prepared/φ=0.64 run.h5";  // non-ASCII survives (UTF-8)
  p.version = "9.8.7-test";
  for (uint64_t k = 0; k < 4; ++k) run.series.push_back(makeSample(rng, 100 * k + 3));
  for (uint64_t k = 0; k < 3; ++k) {
    Snapshot s;
    s.step = 1000 + k;
    s.time = value(rng, int(k) + 3);
    s.strain = value(rng, int(k) + 4);
    s.cell.L = {value(rng, 5), value(rng, 6), value(rng, 7)};
    s.cell.Ldot = {value(rng, 8), value(rng, 9), value(rng, 10)};
    s.cell.offset = value(rng, 11);
    s.cell.offsetRate = value(rng, 12);
    for (uint32_t i = 0; i < p.cell.n; ++i) {
      s.positions.push_back({value(rng, int(i)), value(rng, int(i) + 1), value(rng, int(i) + 2)});
      s.velocities.push_back(
          {value(rng, int(i) + 3), value(rng, int(i) + 4), value(rng, int(i) + 5)});
    }
    run.snapshots.push_back(s);
  }
  for (uint64_t k = 0; k < 2; ++k) {
    run.increments.push_back(makeSample(rng, 5000 + k));
    run.incrementTau.push_back(0.0025 * double(k + 1));
  }
  SystemState st;
  st.n = p.cell.n;
  st.id = {3, 1, 4, 0, 2};
  for (int g = 0; g < 12; ++g)
    for (uint32_t i = 0; i < st.n; ++i) st.gear[g].push_back(value(rng, g + int(i)));
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 4; ++k) st.edges[a].x[k] = value(rng, 3 + a + k);
  for (int k = 0; k < 4; ++k) st.offset.x[k] = value(rng, 5 + k);
  st.time = 123.456;
  st.dt = 0.00731;
  st.strain = 0.75;
  st.steps = 987654321;
  st.control.stressControlled = {true, false, true};
  st.control.targetStress = {1.5, 2.5, 3.5};
  st.control.shear = ShearControl::Stress;
  st.control.shearRate = 0.01;
  st.control.shearStress = 0.3;
  for (int a = 0; a < 3; ++a)
    for (uint32_t i = 0; i < st.n; ++i) st.listPositions[a].push_back(value(rng, 10 + a + int(i)));
  st.listEdges = {4.1, 4.2, 4.3};
  st.listOffset = -0.25;
  st.listMaxDisp2 = 0.0016;
  st.rebuilds = 4242;
  run.checkpoint = st;
  run.resultsJson = R"({"mu": 0.1, "phi": 0.58, "note": "∆ and τ"})";
  return run;
}

/// Expect f() to throw a one-line FileError whose message names `path` and contains `reason`.
template <class F>
void expectFileError(F&& f, const std::string& path, const std::string& reason) {
  testing::internal::CaptureStderr();
  try {
    f();
    ADD_FAILURE() << "no FileError for " << path;
  } catch (const FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a FileError: " << e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "HDF5 printed to stderr";
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(RunFile, RoundTripKeepsEveryFieldBitForBit) {
  const std::string path = scratch() + "/full.h5";
  const io::RunData run = fullRun();
  io::writeRunFile(path, run);
  const io::RunData back = io::readRunFile(path);
  expectSame(run, back);
}

TEST(RunFile, EmptyRunStaysEmpty) {
  const std::string path = scratch() + "/empty.h5";
  io::RunData run;
  run.params.cell.n = 7;
  io::writeRunFile(path, run);
  const io::RunData back = io::readRunFile(path);
  expectSame(run, back);
  EXPECT_TRUE(back.series.empty());
  EXPECT_TRUE(back.snapshots.empty());
  EXPECT_TRUE(back.increments.empty());
  EXPECT_TRUE(back.incrementTau.empty());
  EXPECT_FALSE(back.checkpoint.has_value());
  EXPECT_EQ(back.resultsJson, "");
}

TEST(RunFile, SnapshotsWithoutVelocitiesStayWithout) {
  const std::string path = scratch() + "/novel.h5";
  io::RunData run = fullRun();
  for (auto& s : run.snapshots) s.velocities.clear();
  run.checkpoint.reset();
  io::writeRunFile(path, run);
  expectSame(run, io::readRunFile(path));
}

TEST(RunFile, CheckpointContinuesBitIdentically) {
  const SystemDef def{};
  System a = fixture::compressedShearingGas(def, 200, 0.3, 31, 1500, 0.05);
  a.step(500);

  io::RunData run;
  run.params.control.procedure = "D";
  run.params.cell.n = a.size();
  run.checkpoint = a.state();
  const std::string path = scratch() + "/checkpoint.h5";
  io::writeRunFile(path, run);
  const io::RunData back = io::readRunFile(path);
  ASSERT_TRUE(back.checkpoint.has_value());
  expectSame(*run.checkpoint, *back.checkpoint);

  System b(def, back.checkpoint.value());
  EXPECT_EQ(a.stateHash(), b.stateHash());
  a.step(2000);
  b.step(2000);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_EQ(a.rebuilds(), b.rebuilds());
  EXPECT_GT(a.shearStrain(), 0);
}

TEST(RunFile, SummaryAndDescription) {
  const std::string path = scratch() + "/full.h5";
  io::writeRunFile(path, fullRun());
  const io::RunSummary s = io::summarizeRunFile(path);
  EXPECT_EQ(s.schemaVersion, io::kSchemaVersion);
  EXPECT_EQ(s.params.control.procedure, "S");
  EXPECT_EQ(s.seriesRows, 4u);
  EXPECT_EQ(s.snapshots, 3u);
  EXPECT_EQ(s.increments, 2u);
  EXPECT_TRUE(s.hasCheckpoint);
  EXPECT_EQ(s.checkpointStep, 987654321u);
  EXPECT_EQ(s.incrementTau[0], 0.0025);
  EXPECT_EQ(s.incrementTau[1], 0.005);
  const std::string d = io::describeRunFile(path);
  for (const char* want :
       {"procedure", "N = 5", "kappa = 39000.5", "zeta = 0.123457", "I = 0.001", "4 rows",
        "snapshots   3", "increments  2", "step 987654321", "mu, note, phi"})
    EXPECT_NE(d.find(want), std::string::npos) << want << " not in:\n" << d;
}

TEST(RunFile, WriteIsAtomicAndLeavesNoTempFile) {
  const std::string dir = scratch();
  const std::string path = dir + "/run.h5";
  io::writeRunFile(path, fullRun());
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  // Overwriting replaces the file whole.
  io::RunData small;
  small.params.cell.n = 3;
  io::writeRunFile(path, small);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(io::readRunFile(path).params.cell.n, 3u);
  // A write that fails leaves the previous file untouched and no temporary behind.
  const std::string before = readBytes(path);
  io::RunData bad = fullRun();
  bad.snapshots[1].positions.pop_back();
  expectFileError([&] { io::writeRunFile(path, bad); }, path, "snapshot 1");
  EXPECT_EQ(readBytes(path), before);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  // A write that fails inside HDF5 (the target is a folder: rename fails) cleans up too.
  const std::string folderTarget = dir + "/a-folder";
  fs::create_directories(folderTarget);
  expectFileError([&] { io::writeRunFile(folderTarget, small); }, folderTarget, "cannot write");
  EXPECT_FALSE(fs::exists(folderTarget + ".tmp"));
}

TEST(RunFile, WriteIntoMissingFolderFails) {
  const std::string dir = scratch() + "/no/such/folder";
  const std::string path = dir + "/run.h5";
  expectFileError([&] { io::writeRunFile(path, fullRun()); }, path,
                  "folder " + dir + " does not exist");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(RunFile, MissingFile) {
  const std::string path = scratch() + "/absent.h5";
  expectFileError([&] { io::readRunFile(path); }, path, "no such file");
  expectFileError([&] { io::describeRunFile(path); }, path, "no such file");
}

TEST(RunFile, TextFileIsNotHdf5) {
  const std::string path = scratch() + "/notes.h5";
  writeBytes(path, "this is a text file\nwith two lines\n");
  expectFileError([&] { io::readRunFile(path); }, path, "not an HDF5 file");
}

TEST(RunFile, RandomBytesAreNotHdf5) {
  const std::string path = scratch() + "/noise.h5";
  Rng rng(5);
  std::string bytes(8192, '\0');
  for (char& c : bytes) c = char(rng.next() & 0xff);
  writeBytes(path, bytes);
  expectFileError([&] { io::readRunFile(path); }, path, "not an HDF5 file");
  writeBytes(path, "");
  expectFileError([&] { io::readRunFile(path); }, path, "not an HDF5 file");
}

TEST(RunFile, TruncatedFile) {
  const std::string dir = scratch();
  const std::string full = dir + "/full.h5";
  io::RunData run = fullRun();
  io::writeRunFile(full, run);
  const std::string bytes = readBytes(full);
  for (double fraction : {0.5, 0.9, 0.1}) {
    const std::string path = dir + "/cut-" + std::to_string(int(fraction * 100)) + ".h5";
    writeBytes(path, bytes.substr(0, size_t(double(bytes.size()) * fraction)));
    expectFileError([&] { io::readRunFile(path); }, path, "");
    expectFileError([&] { io::describeRunFile(path); }, path, "");
  }
}

TEST(RunFile, ForeignHdf5File) {
  const std::string path = scratch() + "/foreign.h5";
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  hid_t g = H5Gcreate2(f, "/data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(g);
  H5Fclose(f);
  expectFileError([&] { io::readRunFile(path); }, path, "not a beadpack run file");
}

namespace {
/// Opens a valid run file for editing with the plain HDF5 API.
template <class F>
void editFile(const std::string& path, F&& edit) {
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  H5Fclose(f);
}
void setIntAttr(hid_t obj, const char* name, int value) {
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  H5Awrite(a, H5T_NATIVE_INT, &value);
  H5Aclose(a);
}
}  // namespace

TEST(RunFile, OtherSchemaVersion) {
  const std::string path = scratch() + "/v2.h5";
  io::writeRunFile(path, fullRun());
  editFile(path, [](hid_t f) { setIntAttr(f, "schema_version", 2); });
  expectFileError([&] { io::readRunFile(path); }, path, "schema version 2");
}

TEST(RunFile, WrongKind) {
  const std::string path = scratch() + "/kind.h5";
  io::writeRunFile(path, fullRun());
  editFile(path, [](hid_t f) { H5Adelete(f, "kind"); });
  expectFileError([&] { io::readRunFile(path); }, path, "not a beadpack run file");
}

TEST(RunFile, MissingRequiredGroup) {
  const std::string dir = scratch();
  for (const char* group : {"/parameters", "/h5md", "/observables"}) {
    const std::string path = dir + "/no" + std::string(group + 1) + ".h5";
    io::writeRunFile(path, fullRun());
    editFile(path, [group](hid_t f) { H5Ldelete(f, group, H5P_DEFAULT); });
    expectFileError([&] { io::readRunFile(path); }, path,
                    std::string("missing required group ") + group);
  }
}

// Files written before the localization series existed read with NaN in its place; the
// other series are untouched.
TEST(RunFile, MissingLocalizationColumnReadsAsNaN) {
  const std::string path = scratch() + "/old.h5";
  const io::RunData run = fullRun();
  io::writeRunFile(path, run);
  editFile(path, [](hid_t f) { H5Ldelete(f, "/observables/localization", H5P_DEFAULT); });
  const io::RunData back = io::readRunFile(path);
  ASSERT_EQ(back.series.size(), run.series.size());
  for (size_t k = 0; k < run.series.size(); ++k) {
    EXPECT_TRUE(std::isnan(back.series[k].localization));
    EXPECT_BITS(back.series[k].mu, run.series[k].mu);
  }
}

TEST(RunFile, InconsistentDimensions) {
  const std::string dir = scratch();
  // Frames of 5 beads but n = 6.
  const std::string path = dir + "/n.h5";
  io::writeRunFile(path, fullRun());
  editFile(path, [](hid_t f) {
    hid_t g = H5Gopen2(f, "/parameters", H5P_DEFAULT);
    hid_t a = H5Aopen(g, "n", H5P_DEFAULT);
    unsigned n = 6;
    H5Awrite(a, H5T_NATIVE_UINT, &n);
    H5Aclose(a);
    H5Gclose(g);
  });
  expectFileError([&] { io::readRunFile(path); }, path, "/particles/all/position");
  expectFileError([&] { io::describeRunFile(path); }, path, "/particles/all/position");
  // An observable with fewer rows than its step dataset.
  const std::string path2 = dir + "/rows.h5";
  io::writeRunFile(path2, fullRun());
  editFile(path2, [](hid_t f) {
    H5Ldelete(f, "/observables/mu/value", H5P_DEFAULT);
    hsize_t d = 2;
    hid_t s = H5Screate_simple(1, &d, nullptr);
    hid_t ds = H5Dcreate2(f, "/observables/mu/value", H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT);
    double v[2] = {0, 0};
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(ds);
    H5Sclose(s);
  });
  expectFileError([&] { io::readRunFile(path2); }, path2,
                  "/observables/mu/value has shape [2], expected [4]");
}

TEST(RunFile, FolderIsNotARunFile) {
  const std::string dir = scratch();
  expectFileError([&] { io::readRunFile(dir); }, dir, "folder");
}

TEST(RunFile, LargeResultsJsonRoundTrips) {
  // Larger than the 64 KiB a compact attribute can hold.
  const std::string path = scratch() + "/big.h5";
  io::RunData run;
  run.params.cell.n = 2;
  run.resultsJson = "{\"profile\": [";
  for (int k = 0; k < 40000; ++k) run.resultsJson += (k ? ", " : "") + std::to_string(k * 0.001);
  run.resultsJson += "]}";
  io::writeRunFile(path, run);
  EXPECT_EQ(io::readRunFile(path).resultsJson, run.resultsJson);
}

TEST(RunFile, ExtraColumnsAndQuasistaticParametersRoundTrip) {
  const std::string path = scratch() + "/columns.h5";
  io::RunData run = fullRun();
  run.params.control.procedure = "Q";
  run.params.control.strainStep = 1.25e-4;
  run.params.control.forceTolerance = 3e-5;
  run.params.control.stressTolerance = 7e-5;
  for (size_t k = 0; k < run.series.size(); ++k) {
    run.columns["iterations"].push_back(100.0 + k);
    run.columns["energy"].push_back(0.1 * k + 1e-17);
  }
  io::writeRunFile(path, run);
  const io::RunData back = io::readRunFile(path);
  expectSame(run, back);
  EXPECT_EQ(back.columns, run.columns);
  EXPECT_EQ(back.params.control.strainStep, 1.25e-4);
  EXPECT_EQ(back.params.control.forceTolerance, 3e-5);
  EXPECT_EQ(back.params.control.stressTolerance, 7e-5);
  // A file from before procedure Q (no column list, no Q attributes) reads with the defaults.
  editFile(path, [](hid_t f) {
    hid_t g = H5Gopen2(f, "/observables", H5P_DEFAULT);
    H5Adelete(g, "extra_columns");
    H5Gclose(g);
    g = H5Gopen2(f, "/parameters", H5P_DEFAULT);
    for (const char* a : {"strain_step", "force_tolerance", "stress_tolerance"}) H5Adelete(g, a);
    H5Gclose(g);
  });
  const io::RunData old = io::readRunFile(path);
  EXPECT_TRUE(old.columns.empty());
  EXPECT_EQ(old.params.control.strainStep, 0.0);
  EXPECT_EQ(old.params.control.forceTolerance, 1e-4);
  EXPECT_EQ(old.series.size(), run.series.size());
}

TEST(RunFile, ExtraColumnOfWrongLengthOrNameIsRefused) {
  io::RunData run = fullRun();
  run.columns["iterations"] = std::vector<double>(run.series.size() + 1, 1.0);
  EXPECT_THROW(io::writeRunFile(scratch() + "/badcol.h5", run), io::FileError);
  run.columns.clear();
  run.columns["mu"] = std::vector<double>(run.series.size(), 1.0);  // a Sample field's name
  EXPECT_THROW(io::writeRunFile(scratch() + "/badcol2.h5", run), io::FileError);
  EXPECT_FALSE(std::filesystem::exists(scratch() + "/badcol.h5"));
}
