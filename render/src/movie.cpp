#include "beadpack/render/movie.h"
#include "beadpack/io/output_guard.h"

#include <algorithm>
#include <cmath>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace bp::render {

namespace fs = std::filesystem;

bool ffmpegAvailable(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  size_t start = 0;
  while (start <= p.size()) {
    size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    std::string dir = p.substr(start, end - start);
    if (dir.empty()) dir = ".";
    if (access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

MovieWriter::MovieWriter(const std::string& path, int width, int height, const MovieDef& def)
    : path_(path), tmp_(path + ".part.mp4"), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw OutputError("MP4 (yuv420p) needs an even width and height, got " + std::to_string(width) + "x" +
                      std::to_string(height));
  // The output guard (io/output_guard.h): refuse a device, FIFO or folder, or a folder that
  // cannot take a new file, before ffmpeg starts.
  try {
    io::checkOutputFile(path);
  } catch (const io::OutputError& e) {
    throw OutputError(e.what());
  }
  if (!ffmpegAvailable(def.ffmpeg)) throw OutputError("ffmpeg not found in PATH");
  // A dead ffmpeg must give a write error, not kill us.
  signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (pipe(fds) != 0) throw OutputError(std::string("pipe: ") + std::strerror(errno));
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args = {def.ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", std::to_string(def.fps),
                                   "-i", "pipe:0", "-an", "-c:v", "libx264", "-preset", def.preset,
                                   "-crf", std::to_string(def.crf), "-pix_fmt", "yuv420p", "-threads", "1",
                                   "-movflags", "+faststart", "-f", "mp4", tmp_};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], 0);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  int rc = posix_spawnp(&pid_, def.ffmpeg.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    pid_ = -1;
    throw OutputError("cannot start " + def.ffmpeg + ": " + std::strerror(rc));
  }
  fd_ = fds[1];
}

MovieWriter::~MovieWriter() {
  if (!done_) abort();
}

void MovieWriter::add(const Image& img) {
  if (done_ || fd_ < 0) throw OutputError("movie already finished");
  if (img.width != width_ || img.height != height_)
    throw OutputError("frame size " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                      " differs from the movie's");
  const uint8_t* p = img.rgb.data();
  size_t left = img.rgb.size();
  while (left > 0) {
    ssize_t n = write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      std::string why = closeAndWait();
      throw OutputError("ffmpeg stopped while encoding " + path_ + (why.empty() ? "" : ": " + why));
    }
    p += n;
    left -= size_t(n);
  }
  ++frames_;
}

std::string MovieWriter::closeAndWait() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  std::string why;
  if (pid_ > 0) {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      why = WIFEXITED(status) ? "ffmpeg exit code " + std::to_string(WEXITSTATUS(status)) : "ffmpeg killed";
    pid_ = -1;
  }
  return why;
}

void MovieWriter::finish() {
  if (done_) return;
  std::string why = closeAndWait();
  done_ = true;
  std::error_code ec;
  if (!why.empty() || frames_ == 0) {
    fs::remove(tmp_, ec);
    throw OutputError("encoding " + path_ + " failed: " + (why.empty() ? "no frames" : why));
  }
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    fs::remove(tmp_, ec);
    throw OutputError("output '" + path_ + "' is not a regular file: refusing to replace it");
  }
  fs::rename(tmp_, path_, ec);
  if (ec) {
    fs::remove(tmp_, ec);
    throw OutputError("cannot rename the movie into " + path_);
  }
}

void MovieWriter::abort() {
  if (pid_ > 0) kill(pid_, SIGTERM);
  closeAndWait();
  done_ = true;
  std::error_code ec;
  fs::remove(tmp_, ec);
}

// --- repeated and real-time frames ---

RepeatSink::RepeatSink(std::unique_ptr<FrameSink> inner, int copies) : inner_(std::move(inner)), copies_(copies) {
  if (!inner_ || copies_ < 1) throw OutputError("RepeatSink needs a sink and copies >= 1");
}

void RepeatSink::add(const Image& img) {
  for (int k = 0; k < copies_; ++k) inner_->add(img);
}

int framesDue(double elapsed, int fps, long written) {
  if (written == 0) return 1;
  if (!(elapsed > 0) || fps <= 0) return 0;
  // Output frame j covers [j/fps, (j+1)/fps): the frame at `elapsed` fills every slot up to it.
  const long upTo = long(std::floor(elapsed * double(fps))) + 1;
  return upTo > written ? int(std::min<long>(upTo - written, 10L * fps)) : 0;
}

// --- PNG sequences ---

PngSequenceWriter::PngSequenceWriter(const std::string& dir, const std::string& prefix) : dir_(dir), prefix_(prefix) {
  std::error_code ec;
  if (fs::is_directory(dir_, ec)) return;
  fs::path norm = fs::path(dir_).lexically_normal();
  if (!norm.has_filename()) norm = norm.parent_path();  // "frames/" → "frames"
  fs::path parent = norm.parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec)) throw OutputError("folder " + parent.string() + " does not exist");
  if (!fs::create_directory(dir_, ec) || ec) throw OutputError("cannot create folder " + dir_);
  createdDir_ = true;
}

PngSequenceWriter::~PngSequenceWriter() {
  if (!done_) abort();
}

std::string PngSequenceWriter::framePath(int k) const {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%05d.png", prefix_.c_str(), k);
  return (fs::path(dir_) / name).string();
}

void PngSequenceWriter::add(const Image& img) {
  std::string p = framePath(int(written_.size()));
  writePng(p, img);
  written_.push_back(p);
}

void PngSequenceWriter::finish() { done_ = true; }

void PngSequenceWriter::abort() {
  std::error_code ec;
  for (auto& p : written_) fs::remove(p, ec);
  written_.clear();
  if (createdDir_) fs::remove(dir_, ec);
  done_ = true;
}

}  // namespace bp::render
