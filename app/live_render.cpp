#include "live_render.h"

#include "beadpack/analysis/localization.h"

#include <cstdio>

#include "beadpack/measure.h"

namespace bp::app {

using render::Frame;
using render::FrameData;
using render::View;
using render::ViewDef;
using render::RunInfo;
using render::OffscreenRenderer;
using render::MovieWriter;
using render::MovieDef;
using render::PngSequenceWriter;
using render::ffmpegAvailable;
using render::SnapshotView;
using render::analyseSnapshot;
using render::bandColumn;
using render::buildFrame;

AnalogyRig::AnalogyRig(std::shared_ptr<const toy::Profile> profile, const render::StrainToTravel& map,
                       double muStatic, double muDynamic, std::string note) {
  toy::SliderDef sd = toy::defaultSliderDef();
  slider_ = std::make_unique<render::AnalogySlider>(std::move(profile), sd, map);
  data_.history = &slider_->history();
  data_.mapping = map;
  data_.muStatic = muStatic;
  data_.muDynamic = muDynamic;
  data_.slider = std::move(note);
  frame_ = toy::buildSliderFrame(slider_->slider());
}

void AnalogyRig::follow(double strain) {
  slider_->follow(strain);
  frame_ = toy::buildSliderFrame(slider_->slider());
}

void AnalogyRig::attach(FrameData& data) const {
  data.slider = &frame_;
  data.analogy = &data_;
}

LiveRecorder::LiveRecorder(View view, const ViewDef& def, int width, int height, const std::string& output,
                           const RunInfo& info, double strainEnd, int fps)
    : view_(view), def_(def), width_(width), height_(height), info_(info), strainEnd_(strainEnd) {
  renderer_ = std::make_unique<OffscreenRenderer>();
  const bool mp4 = output.size() > 4 && output.compare(output.size() - 4, 4, ".mp4") == 0;
  if (mp4 && ffmpegAvailable()) {
    MovieDef md;
    md.fps = fps;
    sink_ = std::make_unique<MovieWriter>(output, width, height, md);
  } else {
    std::string dir = mp4 ? output.substr(0, output.size() - 4) + "_frames" : output;
    if (mp4) std::fprintf(stderr, "beadpack: ffmpeg not found in PATH; writing PNG frames to %s/ instead\n", dir.c_str());
    sink_ = std::make_unique<PngSequenceWriter>(dir);
  }
}

Frame LiveRecorder::frameOf(const System& sys, View view, int width, int height) {
  Snapshot snap = takeSnapshot(sys);
  if (slices_ == 0) slices_ = render::viewSlices(def_, snap.cell.L[1]);
  SnapshotView sv = analyseSnapshot(snap, sys.contactLaw(), slices_, true);
  FrameData data;
  std::vector<analysis::VelocityField> averaged;
  if (window_.size() > 1) {  // the column and the profile: averaged over the frame's window
    averaged.push_back(analysis::averageFields(window_));
    data.windows = averaged;
  }
  if (bands_.empty() || bands_.back().strain != sv.snapshot.strain) {
    render::BandColumn col = bandColumn(sv);
    if (!averaged.empty()) {
      col.localRate = averaged[0].rate;
      col.localization = analysis::localization(averaged[0]).index;
    }
    bands_.push_back(std::move(col));
  }
  data.info = info_;
  data.snapshot = &sv;
  data.series = series_;
  data.bands = bands_;
  data.strain = sys.shearStrain();
  data.strainEnd = strainEnd_;
  if (view == View::Analogy) {
    if (!analogy_) throw render::ViewError("the analogy view needs its slider (LiveRecorder::setAnalogy)");
    analogy_->follow(data.strain);
    analogy_->attach(data);
  }
  return buildFrame(view, data, def_, width, height);
}

// The window trails the current state by kFieldWindow of strain: Fig. 5's 0.02, over which
// the paper's localized profile is still localized while the vibrational noise averages out.
constexpr double kFieldWindow = 0.02;

void LiveRecorder::accumulateField(const System& sys) {
  Snapshot snap = takeSnapshot(sys);
  if (slices_ == 0) slices_ = render::viewSlices(def_, snap.cell.L[1]);
  window_.push_back(analysis::velocityField(snap, slices_));
  size_t old = 0;
  while (old + 1 < window_.size() && window_[old].strain < snap.strain - kFieldWindow) ++old;
  window_.erase(window_.begin(), window_.begin() + long(old));
}

void LiveRecorder::addFrame(const System& sys) {
  last_ = renderer_->render(frameOf(sys, view_, width_, height_));
  sink_->add(last_);
}

render::Image LiveRecorder::still(const System& sys, View view, int width, int height) {
  return renderer_->render(frameOf(sys, view, width, height));
}

}  // namespace bp::app
