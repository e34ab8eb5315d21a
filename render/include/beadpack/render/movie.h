// Frame sinks: feed frames one at a time (from a run file or a live simulation).
//   MovieWriter        raw RGB piped to an `ffmpeg` child (spawned without a shell) → H.264 MP4
//   PngSequenceWriter  frames_dir/frame_00000.png, ...
// Both write to temporary names and publish only on finish(); abort() (or destruction without
// finish) removes everything they wrote.
#pragma once

#include <memory>
#include <string>
#include <sys/types.h>
#include <vector>

#include "beadpack/render/frame.h"
#include "beadpack/render/image_io.h"

namespace bp::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Appends a frame (all frames the same size). Throws OutputError.
  virtual void add(const Image& img) = 0;
  /// Completes the output (rename into place). Throws OutputError.
  virtual void finish() = 0;
  /// Discards everything written so far.
  virtual void abort() = 0;
  /// Frames added so far.
  virtual int frames() const = 0;
};

/// Options of the MP4 encoder.
struct MovieDef {
  int fps = 25;          ///< frames per second
  int crf = 20;          ///< x264 constant rate factor (lower = better, 18–28 typical)
  std::string preset = "veryfast";  ///< x264 preset
  std::string ffmpeg = "ffmpeg";    ///< program name or path (searched in PATH)
};

class MovieWriter : public FrameSink {
 public:
  /// Starts ffmpeg writing `path` + ".part.mp4"; width and height must be even (yuv420p).
  /// Throws OutputError if ffmpeg cannot be started (see ffmpegAvailable()).
  MovieWriter(const std::string& path, int width, int height, const MovieDef& def = {});
  ~MovieWriter() override;
  void add(const Image& img) override;
  void finish() override;
  void abort() override;
  int frames() const override { return frames_; }

 private:
  std::string path_, tmp_;
  int width_, height_, frames_ = 0;
  int fd_ = -1;
  pid_t pid_ = -1;
  bool done_ = false;
  std::string closeAndWait();
};

/// Passes every frame `copies` times to another sink (beadpack render --hold: each snapshot
/// stays on screen copies/fps seconds). Owns the inner sink.
class RepeatSink : public FrameSink {
 public:
  RepeatSink(std::unique_ptr<FrameSink> inner, int copies);
  void add(const Image& img) override;
  void finish() override { inner_->finish(); }
  void abort() override { inner_->abort(); }
  int frames() const override { return inner_->frames(); }

 private:
  std::unique_ptr<FrameSink> inner_;
  int copies_;
};

/// Real-time recording at a fixed output rate: how many copies of the frame shown at
/// `elapsed` seconds after the recording started are due, given `written` output frames so
/// far (0 drops a frame, >1 duplicates it), so that the movie plays as long as the session.
/// The first frame is always written once.
int framesDue(double elapsed, int fps, long written);

/// True if `program` (default "ffmpeg") is an executable in PATH (or an executable path).
bool ffmpegAvailable(const std::string& program = "ffmpeg");

class PngSequenceWriter : public FrameSink {
 public:
  /// Frames go to dir/prefix_00000.png, ... The folder is created if missing (its parent must
  /// exist); on abort the files written (and the folder, if created here) are removed.
  explicit PngSequenceWriter(const std::string& dir, const std::string& prefix = "frame");
  ~PngSequenceWriter() override;
  void add(const Image& img) override;
  void finish() override;
  void abort() override;
  int frames() const override { return int(written_.size()); }
  /// The file name of frame k.
  std::string framePath(int k) const;

 private:
  std::string dir_, prefix_;
  bool createdDir_ = false, done_ = false;
  std::vector<std::string> written_;
};

}  // namespace bp::render
