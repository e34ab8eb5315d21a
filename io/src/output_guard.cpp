// Output checks, locks and atomic writes (see beadpack/io/output_guard.h).
#include "beadpack/io/output_guard.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace bp::io {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw OutputError("output '" + path + "' " + why, true);
}

std::string folderOf(const std::string& path) {
  const fs::path d = fs::path(path).parent_path();
  return d.empty() ? std::string(".") : d.string();
}

std::string kindOf(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

std::string realPathOr(const std::string& p) {
  char buf[PATH_MAX];
  if (::realpath(p.c_str(), buf)) return buf;
  return {};
}

// The real path a (possibly not yet existing) output would have: real folder + name.
std::string realOutputPath(const std::string& path) {
  const std::string r = realPathOr(path);
  if (!r.empty()) return r;
  const std::string d = realPathOr(folderOf(path));
  return d.empty() ? std::string() : d + "/" + fs::path(path).filename().string();
}

void refuseInputs(const std::string& path, const std::vector<std::string>& inputs) {
  struct stat so {};
  const bool outExists = ::stat(path.c_str(), &so) == 0;
  const std::string real = realOutputPath(path);
  for (const std::string& in : inputs) {
    if (in.empty()) continue;
    struct stat si {};
    if (::stat(in.c_str(), &si) != 0) continue;
    const bool same = (outExists && so.st_dev == si.st_dev && so.st_ino == si.st_ino) ||
                      (!real.empty() && real == realPathOr(in));
    if (same) refuse(path, "is the input '" + in + "': choose another output name");
  }
}

// Creates and removes an empty file in `folder`: the folder exists and accepts new files.
void probeFolder(const std::string& path, const std::string& folder) {
  struct stat sd {};
  if (::stat(folder.c_str(), &sd) != 0) refuse(path, "cannot be created: folder '" + folder + "' does not exist");
  if (!S_ISDIR(sd.st_mode)) refuse(path, "cannot be created: '" + folder + "' is not a folder");
  static std::atomic<unsigned> counter{0};
  const std::string probe = folder + "/.beadpack-probe-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) refuse(path, std::string("cannot be created in '") + folder + "': " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void checkOutputFile(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) throw OutputError("output path is empty", true);
  if (path.back() == '/') refuse(path, "names a folder, a file is expected");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) refuse(path, "is " + kindOf(st.st_mode) + ", not a regular file: refusing to replace it");
  } else if (errno != ENOENT) {
    refuse(path, std::string("cannot be examined: ") + std::strerror(errno));
  }
  refuseInputs(path, inputs);
  probeFolder(path, folderOf(realOutputPath(path).empty() ? path : realOutputPath(path)));
}

void checkOutputFolder(const std::string& path, bool create, const std::vector<std::string>& inputs) {
  if (path.empty()) throw OutputError("output folder path is empty", true);
  refuseInputs(path, inputs);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) refuse(path, "is " + kindOf(st.st_mode) + ", a folder is expected");
    probeFolder(path, path);
    return;
  }
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  const std::string parent = folderOf(p);
  probeFolder(path, parent);
  if (create && ::mkdir(path.c_str(), 0777) != 0 && errno != EEXIST)
    refuse(path, std::string("cannot be created: ") + std::strerror(errno));
}

std::string lockPathOf(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path().empty() ? fs::path(".") : p.parent_path()).string() + "/." + p.filename().string() + ".lock";
}

OutputLock::OutputLock(const std::string& path) : lockPath_(lockPathOf(path)) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    const int fd = ::open(lockPath_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) refuse(path, std::string("cannot be locked (") + lockPath_ + "): " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char buf[32] = {0};
      const ssize_t k = ::pread(fd, buf, sizeof buf - 1, 0);
      ::close(fd);
      if (err != EWOULDBLOCK) refuse(path, std::string("cannot be locked: ") + std::strerror(err));
      const long pid = k > 0 ? std::strtol(buf, nullptr, 10) : 0;
      refuse(path, "is being written by another process" +
                       (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                       "; wait for it to finish or choose another output (lock: " + lockPath_ + ")");
    }
    // The holder before us may have removed the sidecar between our open and flock:
    // only a lock on the file that is still at lockPath_ counts.
    struct stat a {}, b {};
    if (::fstat(fd, &a) == 0 && ::stat(lockPath_.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) < 0) { /* pid is only informative */ }
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  refuse(path, "cannot be locked: the lock file keeps changing (" + lockPath_ + ")");
}

OutputLock::OutputLock(OutputLock&& o) noexcept : fd_(o.fd_), lockPath_(std::move(o.lockPath_)) { o.fd_ = -1; }

OutputLock& OutputLock::operator=(OutputLock&& o) noexcept {
  if (this != &o) {
    release();
    fd_ = o.fd_;
    lockPath_ = std::move(o.lockPath_);
    o.fd_ = -1;
  }
  return *this;
}

OutputLock::~OutputLock() { release(); }

void OutputLock::release() {
  if (fd_ < 0) return;
  ::unlink(lockPath_.c_str());  // before unlocking: a waiter then sees a stale inode and retries
  ::close(fd_);
  fd_ = -1;
}

void writeAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& writeTemp) {
  if (path.empty()) throw OutputError("output path is empty", true);
  // Through a symbolic link, the file it points to is replaced (not the link).
  std::string target = path;
  struct stat ls {};
  if (::lstat(path.c_str(), &ls) == 0 && S_ISLNK(ls.st_mode)) {
    const std::string r = realPathOr(path);
    if (!r.empty()) target = r;
  }
  static std::atomic<unsigned> counter{0};
  const std::string tmp = target + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  auto fail = [&](const std::string& why) {
    ::unlink(tmp.c_str());
    throw OutputError(path + ": cannot write: " + why + " (any previous file is unchanged)", false);
  };
  errno = 0;
  try {
    writeTemp(tmp);
  } catch (const OutputError&) {
    ::unlink(tmp.c_str());
    throw;
  } catch (const std::exception& e) {
    const int err = errno;
    std::string why = e.what();
    if (err == ENOSPC || err == EFBIG || err == EDQUOT || err == EIO)
      if (why.find(std::strerror(err)) == std::string::npos) why += " (" + std::string(std::strerror(err)) + ")";
    fail(why);
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(std::string("cannot reopen the temporary file: ") + std::strerror(errno));
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail(std::string("cannot sync: ") + std::strerror(err));
  }
  ::close(fd);
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    ::unlink(tmp.c_str());
    refuse(path, "is " + kindOf(st.st_mode) + ", not a regular file: refusing to replace it");
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) fail(std::string("cannot rename the temporary file: ") + std::strerror(errno));
  const int dfd = ::open(folderOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& tmp) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(std::string("cannot create a temporary file: ") + std::strerror(errno));
    size_t done = 0;
    while (done < text.size()) {
      const ssize_t k = ::write(fd, text.data() + done, text.size() - done);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) {
        const int err = k < 0 ? errno : ENOSPC;
        ::close(fd);
        errno = err;
        throw std::runtime_error(std::strerror(err));
      }
      done += size_t(k);
    }
    if (::close(fd) != 0) throw std::runtime_error(std::strerror(errno));
  });
}

std::string readBoundedFile(const std::string& path, size_t maxBytes) {
  if (path.empty()) throw std::runtime_error("empty file name");
  // O_NONBLOCK: opening a FIFO without a writer must not hang; regular files ignore it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const mode_t m = st.st_mode;
    ::close(fd);
    throw std::runtime_error("'" + path + "' is " + kindOf(m) + ", not a regular file");
  }
  if (size_t(st.st_size) > maxBytes) {
    ::close(fd);
    throw std::runtime_error("'" + path + "' is too large (" + std::to_string(st.st_size) + " bytes; at most " +
                             std::to_string(maxBytes) + ")");
  }
  std::string out;
  out.resize(size_t(st.st_size));
  size_t done = 0;
  for (;;) {
    if (done == out.size()) {
      if (out.size() >= maxBytes + 1) break;
      out.resize(std::min(maxBytes + 1, out.size() + 65536));
    }
    const ssize_t k = ::read(fd, &out[done], out.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) {
      const int err = errno;
      ::close(fd);
      throw std::runtime_error("cannot read '" + path + "': " + std::strerror(err));
    }
    if (k == 0) break;
    done += size_t(k);
  }
  ::close(fd);
  if (done > maxBytes) throw std::runtime_error("'" + path + "' is too large (more than " + std::to_string(maxBytes) + " bytes)");
  out.resize(done);
  return out;
}

}  // namespace bp::io
