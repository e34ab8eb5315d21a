// The output guard (io/output_guard.h, docs/exit-codes.md): devices, FIFOs, folders and inputs refused;
// unwritable folders found before work; a second writer refused naming the holder; a failed
// write (EFBIG under RLIMIT_FSIZE) leaves the previous file and no temporary file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "beadpack/io/output_guard.h"

namespace fs = std::filesystem;
using namespace bp::io;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("bp-guard-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool before(const std::function<void()>& f) {
  try {
    f();
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.before;
  }
  ADD_FAILURE() << "no OutputError";
  return false;
}

size_t entries(const fs::path& d) {
  size_t n = 0;
  for (auto it = fs::directory_iterator(d); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

}  // namespace

TEST(OutputGuard, RefusesNonRegularTargets) {
  const fs::path d = scratch("nonreg");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0644), 0);
  fs::create_directory(d / "dir");
  fs::create_symlink("/dev/full", d / "devlink");
  for (const std::string p : {std::string("/dev/full"), std::string("/dev/null"), (d / "fifo").string(), (d / "dir").string(),
                              (d / "devlink").string(), (d / "dir/").string(), std::string()})
    EXPECT_TRUE(before([&] { checkOutputFile(p); })) << p;
  EXPECT_TRUE(before([&] { checkOutputFile((d / "no/such/x.h5").string()); }));
  EXPECT_TRUE(before([&] { checkOutputFile("/proc/x.h5"); }));
  EXPECT_NO_THROW(checkOutputFile((d / "new.h5").string()));
  EXPECT_EQ(entries(d), 3u);  // the probe left nothing
  // writeAtomically re-checks just before the rename: the FIFO is not replaced.
  EXPECT_TRUE(before([&] { writeTextAtomically((d / "fifo").string(), "x"); }));
  EXPECT_TRUE(fs::is_fifo(d / "fifo"));
  EXPECT_EQ(entries(d), 3u);
  fs::remove_all(d);
}

TEST(OutputGuard, RefusesTheInputUnderAnyName) {
  const fs::path d = scratch("input");
  std::ofstream(d / "in.h5") << "data";
  fs::create_symlink(d / "in.h5", d / "link.h5");
  fs::create_hard_link(d / "in.h5", d / "hard.h5");
  const std::string in = (d / "in.h5").string();
  for (const fs::path& p : {d / "in.h5", d / "link.h5", d / "hard.h5", d / "." / "in.h5", d / "sub" / ".." / "in.h5"})
    EXPECT_TRUE(before([&] { checkOutputFile(p.string(), {in}); })) << p;
  EXPECT_NO_THROW(checkOutputFile((d / "out.h5").string(), {in}));
  fs::remove_all(d);
}

TEST(OutputGuard, SecondWriterIsRefusedNamingTheHolder) {
  const fs::path d = scratch("lock");
  const std::string out = (d / "run.h5").string();
  int ready[2], done[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(done), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    OutputLock lock(out);
    char c = 1;
    if (::write(ready[1], &c, 1) != 1) ::_exit(3);
    if (::read(done[0], &c, 1) != 1) ::_exit(4);
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  try {
    OutputLock second(out);
    ADD_FAILURE() << "second lock taken";
  } catch (const OutputError& e) {
    EXPECT_TRUE(e.before);
    EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(child)), std::string::npos) << e.what();
  }
  ASSERT_EQ(::write(done[1], &c, 1), 1);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  {
    OutputLock again(out);  // released with the holder: taken at once
  }
  EXPECT_FALSE(fs::exists(lockPathOf(out)));  // the sidecar is removed on release
  fs::remove_all(d);
}

TEST(OutputGuard, FailedWriteKeepsThePreviousFileAndNoTemporary) {
  const fs::path d = scratch("efbig");
  const std::string out = (d / "out.txt").string();
  writeTextAtomically(out, "previous");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim {4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    try {
      writeTextAtomically(out, std::string(1 << 20, 'x'));
    } catch (const OutputError& e) {
      const std::string w = e.what();
      ::_exit(!e.before && w.find("too large") != std::string::npos ? 0 : 5);
    }
    ::_exit(6);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(slurp(out), "previous");
  EXPECT_EQ(entries(d), 1u);  // no temporary file left
  fs::remove_all(d);
}

TEST(OutputGuard, BoundedReadRefusesDevicesAndLargeFiles) {
  const fs::path d = scratch("read");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0644), 0);
  for (const std::string p : {std::string("/dev/zero"), std::string("/dev/urandom"), (d / "fifo").string(), d.string(), (d / "missing").string()})
    EXPECT_THROW(readBoundedFile(p, 1 << 20), std::runtime_error) << p;
  std::ofstream(d / "big") << std::string(2000, 'a');
  EXPECT_THROW(readBoundedFile((d / "big").string(), 1000), std::runtime_error);
  EXPECT_EQ(readBoundedFile((d / "big").string(), 2000).size(), 2000u);
  fs::remove_all(d);
}
