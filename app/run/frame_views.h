// From engine state to render views: the one place that knows both engine/ and render/
// types (style-anchors.md R10). Frames of a run share one camera, fixed when the run starts
// (the specimen between the platens' start planes, plus a margin), so the animation does not
// jump as the specimen deforms.
#pragma once

#include <string>
#include <vector>

#include "app/config/scenario_config.h"
#include "app/run/curves.h"
#include "engine/model.h"
#include "engine/state.h"
#include "render/overlay.h"
#include "render/view.h"

namespace rockfrac::app {

struct FrameGeometry {
  int width = 0, height = 0;
  render::FrameLayout layout;
  render::Camera camera;
  double platen_thickness = 0.0;  // drawn bar height [m]
  double splat_half_width = 0.0;  // what each particle is drawn as [m] (lattice.h splat_half_width)
};

// Camera margin around the loaded specimen, of its larger extent [DEFAULT].
inline constexpr double frame_margin_fraction = 0.08;

FrameGeometry frame_geometry(const Model& model, const ScenarioConfig& config);

// The pixels of a frame that show the specimen and the platens' start planes with the camera
// margin: the box frame_geometry fits the camera to (what `rockfrac report` cuts its tiles from).
render::PixelRect specimen_pixels(const Model& model, const ScenarioConfig& config);

// The view of one field of the state. Particles whose position is not finite (a diverged
// step) are left out; non-finite values are drawn in the view's invalid colour.
render::View field_view(RenderField field, const Model& model, const State& state,
                        const OutputConfig& output, const FrameGeometry& geometry);

// The per-particle values of a scalar field, in its SI unit.
std::vector<double> field_values(RenderField field, const State& state);
std::string field_unit(RenderField field);   // "Pa", "m/s", "" (dimensionless)
std::string field_label(RenderField field);  // "damage D", "sigma_yy", ...

// What the overlay shows besides the state: the curve so far and a status message.
struct OverlayInputs {
  std::string scenario;
  const ScenarioConfig* config = nullptr;
  const Model* model = nullptr;
  const State* state = nullptr;
  const std::vector<CurveRow>* curves = nullptr;
  std::string message;
  bool message_is_error = false;
};
render::Overlay run_overlay(const OverlayInputs& in);

}  // namespace rockfrac::app
