// The one place every beadpack writer goes through (docs/exit-codes.md, "Outputs: the output guard"): checks on an output path made
// before any work starts, an advisory lock against a second writer, and the atomic
// temp-then-rename write that leaves either the old file or the complete new one.
//
// The rules (docs/exit-codes.md):
//  - an output is a regular file, or a name not yet taken; a device, FIFO, socket or folder
//    where a file is expected is refused (and a file where a folder is expected);
//  - an output that resolves (same device and inode, or same real path) to an input is refused;
//  - its folder must exist and accept a new file (probed by creating and removing one), so
//    -o /proc/x.h5, -o "" and a read-only folder fail before the simulation, not after;
//  - a file being written or resumed is held by flock(2) on a sidecar ".NAME.lock" (holding
//    the writer's pid): a second writer is refused naming the holder;
//  - a write goes to a unique temporary file in the same folder, is fsynced and renamed over
//    the target; on any failure (ENOSPC, EFBIG, EIO, ...) the temporary file is removed and
//    the previous file is untouched.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bp::io {

/// An output that must not or cannot be written: one line naming the path and the reason.
/// `beforeWork` is true for problems found by the checks (bad input: exit 2) and false for
/// failures of the write itself (disk full, I/O error: exit 1).
struct OutputError : std::runtime_error {
  OutputError(const std::string& what, bool beforeWork) : std::runtime_error(what), before(beforeWork) {}
  bool before;
};

/// Checks a file output before any work: non-empty path, not an existing non-regular file,
/// not one of `inputs` (same inode or real path), its folder exists and a file can be
/// created in it. Throws OutputError(before = true).
void checkOutputFile(const std::string& path, const std::vector<std::string>& inputs = {});

/// Checks a folder output: an existing folder, or a name not taken whose parent exists
/// and accepts a new entry; `create` makes it. Throws OutputError(before = true).
void checkOutputFolder(const std::string& path, bool create, const std::vector<std::string>& inputs = {});

/// An advisory exclusive lock on an output (flock on ".NAME.lock" beside it, which holds the
/// pid). Released and the sidecar removed by the destructor. Throws OutputError(before =
/// true) naming the holder's pid when another process holds it.
class OutputLock {
 public:
  OutputLock() = default;
  explicit OutputLock(const std::string& path);
  OutputLock(OutputLock&& o) noexcept;
  OutputLock& operator=(OutputLock&& o) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();
  void release();

 private:
  int fd_ = -1;
  std::string lockPath_;
};

/// The sidecar lock file of an output path (".NAME.lock" in the same folder).
std::string lockPathOf(const std::string& path);

/// Writes `path` atomically: `writeTemp(tmp)` fills a unique temporary file in the same
/// folder (it may throw), which is then fsynced and renamed over `path`. Re-checks that
/// `path` is not a non-regular file just before the rename. On failure the temporary file
/// is removed and OutputError(before = false) is thrown: "PATH: cannot write: REASON".
void writeAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& writeTemp);

/// writeAtomically with a byte string (write(2) loop; errno reported: ENOSPC, EFBIG, EIO).
void writeTextAtomically(const std::string& path, const std::string& text);

/// Reads a whole regular file of at most maxBytes. Refuses a device, FIFO or folder
/// (no unbounded read of /dev/zero) and a larger file; throws std::runtime_error with one line.
std::string readBoundedFile(const std::string& path, size_t maxBytes);

}  // namespace bp::io
