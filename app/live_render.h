// Rendering a simulation as it runs (beadpack demo, beadpack render --live): each snapshot
// is analysed once, the history (series, band columns) grows, and a frame goes to the sink.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "beadpack/analysis/velocity_field.h"
#include "beadpack/render/movie.h"
#include "beadpack/render/offscreen.h"
#include "beadpack/render/views.h"
#include "beadpack/system.h"
#include "beadpack/toymodel/slider_frame.h"

namespace bp::app {

/// The slider side of the analogy view (`beadpack render --view analogy`, file or --live): the
/// profile, the slider whose piston follows the packing's strain, its frame and the
/// AnalogyData the view reads (which points into this object: do not copy it).
class AnalogyRig {
 public:
  /// profile: the equivalent slider or any profile; note: what the title says about it.
  AnalogyRig(std::shared_ptr<const toy::Profile> profile, const render::StrainToTravel& map, double muStatic,
             double muDynamic, std::string note);
  AnalogyRig(const AnalogyRig&) = delete;
  AnalogyRig& operator=(const AnalogyRig&) = delete;
  /// Moves the piston to the travel of this strain and rebuilds the slider frame.
  void follow(double strain);
  /// Points data.slider / data.analogy here.
  void attach(render::FrameData& data) const;
  const render::AnalogySlider& slider() const { return *slider_; }

 private:
  std::unique_ptr<render::AnalogySlider> slider_;
  toy::SliderFrame frame_;
  render::AnalogyData data_;
};

class LiveRecorder {
 public:
  /// output: .mp4 (falls back to a PNG folder without ffmpeg) or a folder/.
  LiveRecorder(render::View view, const render::ViewDef& def, int width, int height, const std::string& output,
               const render::RunInfo& info, double strainEnd, int fps = 25);
  /// A time-series row (kept for the series panels).
  void addSample(const Sample& s) { series_.push_back(s); }
  /// Adds the system's instantaneous velocity field to a window trailing the current state
  /// by 0.02 of strain: the band map column and the profile overlay of the next frame are the
  /// average of the fields in it (a short-time average that removes the vibrational noise of
  /// instantaneous profiles at low I; docs/bands.md). Without calls: instantaneous.
  void accumulateField(const System& sys);
  /// Renders a frame of the system's current state.
  void addFrame(const System& sys);
  /// The last frame rendered (for a summary PNG).
  const render::Image& lastImage() const { return last_; }
  /// Renders the current state into an image without adding it to the movie.
  render::Image still(const System& sys, render::View view, int width, int height);
  void finish() { sink_->finish(); }
  /// The analogy view's slider (required before addFrame with View::Analogy).
  void setAnalogy(std::unique_ptr<AnalogyRig> rig) { analogy_ = std::move(rig); }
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
  int slices_ = 0;  // velocity-field slices, fixed by the first frame
  std::vector<analysis::VelocityField> window_;  // fields since the last frame (accumulateField)
  render::Image last_;
  std::unique_ptr<AnalogyRig> analogy_;
};

}  // namespace bp::app
