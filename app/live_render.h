// Rendering a simulation as it runs (beadpack demo, beadpack render --live): each snapshot
// is analysed once, the history (series, band columns) grows, and a frame goes to the sink.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "beadpack/render/movie.h"
#include "beadpack/render/offscreen.h"
#include "beadpack/render/views.h"
#include "beadpack/system.h"

namespace bp::app {

class LiveRecorder {
 public:
  /// output: .mp4 (falls back to a PNG folder without ffmpeg) or a folder/.
  LiveRecorder(render::View view, const render::ViewDef& def, int width, int height, const std::string& output,
               const render::RunInfo& info, double strainEnd, int fps = 25);
  /// A time-series row (kept for the series panels).
  void addSample(const Sample& s) { series_.push_back(s); }
  /// Renders a frame of the system's current state.
  void addFrame(const System& sys);
  /// The last frame rendered (for a summary PNG).
  const render::Image& lastImage() const { return last_; }
  /// Renders the current state into an image without adding it to the movie.
  render::Image still(const System& sys, render::View view, int width, int height);
  void finish() { sink_->finish(); }
  int frames() const { return sink_->frames(); }
  const std::vector<Sample>& series() const { return series_; }

 private:
  render::Frame frameOf(const System& sys, render::View view, int width, int height);
  render::View view_;
  render::ViewDef def_;
  int width_, height_;
  render::RunInfo info_;
  double strainEnd_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::unique_ptr<render::FrameSink> sink_;
  std::vector<Sample> series_;
  std::vector<render::BandColumn> bands_;
  render::Image last_;
};

}  // namespace bp::app
