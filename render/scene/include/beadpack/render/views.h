// Frame builders: the views of `beadpack render` and of the GUI, built from engine (and toy
// model) data into a plain Frame. No GL. The caller analyses each snapshot once
// (analyseSnapshot), keeps the history (series rows, band columns) and asks for frames one at
// a time, so a live simulation can feed the same builders as a run file.
#pragma once

#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "beadpack/analysis/velocity_field.h"
#include "beadpack/cell.h"
#include "beadpack/contact.h"
#include "beadpack/force_network.h"
#include "beadpack/measure.h"
#include "beadpack/render/analogy.h"
#include "beadpack/render/colormap.h"
#include "beadpack/render/frame.h"
#include "beadpack/toymodel/slider_frame.h"

namespace bp::render {

/// The views of `beadpack render --view` (the packing, its forces and profiles, the slider,
/// the analogy of paper §III E 3).
enum class View {
  Packing,    ///< 3D spheres in the periodic cell, coloured
  Forces,     ///< force chains: segments between contacting centres, f = F_N/⟨F_N⟩ > threshold
  Profile,    ///< slice-averaged v1 against x2 with the affine line (Fig. 4)
  Bands,      ///< space-time map of the local shear rate / γ̇ against strain (Fig. 5)
  Series,     ///< μ, Φ, z against strain
  Slider,     ///< the toy model (profile, slider, piston, W, F, R, trace)
  Dashboard,  ///< packing + forces, profile, bands and series under a title line
  Analogy,    ///< packing shearing (force chains, |σ12|/σ22 and Φ against γ, stress drops) beside
              ///< its equivalent slider (piston following the strain, F/W and height against travel)
};
/// "packing", "forces", ... ; parseView returns false for an unknown name.
const char* viewName(View v);
bool parseView(const std::string& name, View& v);
/// The list of names, comma separated (for help texts and errors).
std::string viewNames();
/// True if the view draws a configuration (needs a snapshot).
bool viewNeedsSnapshot(View v);

/// What colours the beads of the packing view.
enum class ColorBy {
  NonAffineVelocity,  ///< |v - γ̇ (x2 - L2/2) e1| / (γ̇ a), viridis (|v| if γ̇ = 0)
  Contacts,           ///< number of force-carrying contacts, viridis over 0..12
  MeanForce,          ///< mean F_N over the bead's contacts / ⟨F_N⟩, viridis over 0..2
  Uniform,            ///< one colour
};
const char* colorByName(ColorBy c);
bool parseColorBy(const std::string& name, ColorBy& c);

/// Camera presets for the 3D views.
enum class CameraPreset {
  Oblique,  ///< from above the x1-x3 diagonal: the three faces visible
  Front,    ///< along -x3: the shear plane x1 (right) - x2 (up)
  Side,     ///< along -x1: x3 - x2
  Top,      ///< from +x2 down
};
const char* cameraPresetName(CameraPreset c);
bool parseCameraPreset(const std::string& name, CameraPreset& c);

/// View options, with defaults (Box2D style: one line and unit per field).
struct ViewDef {
  ColorBy colorBy = ColorBy::NonAffineVelocity;  ///< bead colouring (packing view)
  CameraPreset camera = CameraPreset::Oblique;   ///< camera preset
  float orbit = 0;            ///< extra azimuth about x2 [deg] (movies: frame index × rate)
  float zoom = 1;             ///< camera distance factor (< 1 closer) [-]
  bool hideRattlers = false;  ///< hide rattlers (else drawn dimmed) [-]
  int rattlerContacts = 0;    ///< beads with at most this many force-carrying contacts are rattlers [-]
  double forceThreshold = 1;  ///< chains drawn for f = F_N/⟨F_N⟩ above this [-]; default f > 1
  double forceColorMax = 4;   ///< f at the top of the chain colour bar [-]
  float chainRadius = 0.07f;  ///< tube radius at f = 1 [a]; grows as √f
  float ghostRadius = 0.18f;  ///< bead radius in the forces view [a]
  double sliceWidth = 1;      ///< slice width of the velocity field [a] (slices = round(L2/width))
  int slices = 0;             ///< exact slice count instead (0: from sliceWidth) [-]
  std::vector<double> windows;  ///< profile view: also draw the profiles averaged over these strain windows (Fig. 5)
};

/// What the title line says about the run.
struct RunInfo {
  uint32_t n = 0;             ///< beads
  double inertia = 0;         ///< I
  double kappa = 0;           ///< κ
  double zeta = 0;            ///< ζ
  std::string procedure;      ///< "O", "D", "S", ...
};

/// One snapshot analysed once for every view: contacts, per-bead counts and forces, profile.
struct SnapshotView {
  Snapshot snapshot;
  std::vector<Contact> contacts;       ///< snapshotContacts(snapshot, law)
  std::vector<int> contactCount;       ///< contacts with F_N > 0 per bead (forceNetwork at threshold 0)
  std::vector<float> beadForce;        ///< mean F_N over the bead's contacts / ⟨F_N⟩ (0 if none)
  double meanForce = 0;                ///< ⟨F_N⟩ over contacts with F_N > 0 [P a²]
  analysis::VelocityField profile;     ///< the instantaneous velocity field (docs/bands.md)
  double localization = std::numeric_limits<double>::quiet_NaN();  ///< its localization index L (NaN without shear)
};
/// withContacts = false skips the contact search (profile-only views). slices: the exact
/// slice count of the velocity field; <= 0: round(L2 / 1 a) (analysis::kDefaultSliceWidth).
SnapshotView analyseSnapshot(const Snapshot& snap, const ContactLaw& law, int slices = 0, bool withContacts = true);
/// The slice count a view definition asks for at edge L2 (def.slices, else from def.sliceWidth).
int viewSlices(const ViewDef& def, double L2);

/// One column of the space-time band map: the local rate per x2 slice at a strain.
struct BandColumn {
  double strain = 0;               ///< γ
  std::vector<double> localRate;   ///< (∂v1/∂x2)/γ̇ per slice (slice-centred), bottom (x2 = 0) first
  double localization = std::numeric_limits<double>::quiet_NaN();  ///< localization index L of the column (NaN: none)
};
BandColumn bandColumn(const SnapshotView& sv);

struct AnalogyData;

/// Everything a view may read for one frame. Pointers/spans may be empty when a view does
/// not need them (buildFrame throws ViewError if a needed part is missing).
struct FrameData {
  RunInfo info;
  const SnapshotView* snapshot = nullptr;  ///< current configuration
  std::span<const Sample> series;          ///< time series up to now
  std::span<const BandColumn> bands;       ///< band columns up to now
  double strain = 0;                       ///< current strain γ (title line)
  double strainEnd = 0;                    ///< strain axis end for series/bands (0: fit the data)
  std::span<const analysis::VelocityField> windows;  ///< profile view: window-averaged fields (Fig. 5)
  const toy::SliderFrame* slider = nullptr;  ///< the toy model (slider, analogy views)
  const AnalogyData* analogy = nullptr;          ///< the slider side of the analogy view
};

/// The slider side of the analogy view (FrameData::slider holds its current frame).
struct AnalogyData {
  const SliderHistory* history = nullptr;  ///< F/W, height against travel; the falls
  StrainToTravel mapping;                  ///< x = (γ − γ0) λ / γ_period (drawn on the plots)
  double muStatic = 0, muDynamic = 0;      ///< μ_S, μ_D of the packing (= of the equivalent profile) [-]
  std::string slider;                      ///< what the slider is, e.g. "equivalent slider" or a fallback note
  StressDropDef drops;                     ///< how the packing's stress drops are detected
};

/// A view that cannot be drawn from the data given (e.g. no snapshot). One line.
struct ViewError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Builds a whole frame of the view at width × height pixels.
Frame buildFrame(View view, const FrameData& data, const ViewDef& def, int width, int height);

// --- The pieces, for composing other layouts (GUI panels) and for tests ---

/// Camera for a preset, looking at the cell centre from a distance that fits the cell.
Camera cameraFor(CameraPreset preset, const PeriodicCell& cell, float aspect, float orbit = 0, float zoom = 1);

/// The twelve cell edges as thin tubes.
void addCellOutline(Scene3D& scene, const PeriodicCell& cell, float radius, const Rgba& color);

/// Splits a contact segment at the cell faces (the engine's, shared with the exporters).
using bp::splitPeriodicSegment;

/// Packing view scene: spheres coloured per def.colorBy, rattlers dimmed or hidden, outline.
Scene3D buildPackingScene(const SnapshotView& sv, const ViewDef& def, const Rect& viewport);
/// Force-chain scene: tubes for f > threshold, split at faces, small grey beads, outline.
Scene3D buildForceScene(const SnapshotView& sv, const ViewDef& def, const Rect& viewport);

/// Colour of a bead in the packing view and the range shown on its colour bar.
struct BeadColoring {
  std::vector<float> value;  ///< per bead
  double lo = 0, hi = 1;     ///< colour bar range
  std::string label;         ///< colour bar label
};
BeadColoring beadColoring(const SnapshotView& sv, ColorBy by);

/// 3D panels with a caption above and a colour bar on the right (the packing and forces
/// views; the GUI's replay lesson).
void addPackingPanel(Frame& f, const Rect& rect, const SnapshotView& sv, const ViewDef& def, float fontSize,
                     const std::string& caption);
void addForcePanel(Frame& f, const Rect& rect, const SnapshotView& sv, const ViewDef& def, float fontSize,
                   const std::string& caption);

/// Plot panels (each fills `rect`, fontSize the tick-label size in px).
/// The velocity profile; with `windows`, also the profiles averaged over strain windows from
/// the same instant (Fig. 5), one curve each.
void addProfilePanel(Frame& f, const Rect& rect, const analysis::VelocityField& profile, float fontSize,
                     std::span<const analysis::VelocityField> windows = {});
void addBandsPanel(Frame& f, const Rect& rect, std::span<const BandColumn> bands, double strainEnd,
                   const ViewDef& def, float fontSize);
void addSeriesPanel(Frame& f, const Rect& rect, std::span<const Sample> series, double strainEnd, float fontSize);
void addSliderPanel(Frame& f, const Rect& rect, const toy::SliderFrame& s, float fontSize);
/// The whole analogy layout inside rect (the analogy view, and the GUI lesson's area): title
/// line, packing (force chains; |σ12|/σ22 and Φ against γ with the stress drops marked) on the
/// left, the slider (scene; F/W and height against travel with its falls and the packing's
/// drops mapped to travel) on the right. Needs data.snapshot, data.slider and data.analogy.
void addAnalogyPanels(Frame& f, const Rect& rect, const FrameData& data, const ViewDef& def, float fontSize);

/// |σ12|/σ22 of a sample (the paper's μ, whatever the sign convention of σ12).
double shearStressRatio(const Sample& s);

/// Colours of the analogy markers: the packing's stress drops, the slider's falls.
inline constexpr Rgba kStressDropColor{0.85f, 0.10f, 0.10f, 0.85f};
inline constexpr Rgba kSliderFallColor{0.95f, 0.50f, 0.00f, 0.95f};

/// The analogy's title line: "N = 400   I = 0.02   μ_S = 0.210   μ_D = 0.143   f = μ_D/μ_S = 0.68   γ = 0.520".
std::string analogyTitleLine(const RunInfo& info, double muStatic, double muDynamic, double strain);

/// The dashboard's title line: "N = 4000   I = 0.0032   κ = 39000   ζ = 0.98   γ = 1.25".
std::string titleLine(const RunInfo& info, double strain);

}  // namespace bp::render
