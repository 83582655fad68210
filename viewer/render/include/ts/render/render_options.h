// How the scene is drawn: the fast path (the default: the transparent passes at a lower
// resolution, composited) or the full-quality path (every pass at full resolution, as before the
// fast path existed: for comparison and capture), and the optional overlays. Plain value.
#pragma once

#include <string>

namespace ts::render {

enum class Quality { kFast = 0, kFull = 1 };

// The analysis view's default thinning of the smoke: a fifth of the physics' extinction, so that
// 100 m of smoke with a 5 m sight distance (K = 0.6/m, C = 3) passes exp(-12) instead of exp(-60)
// and the layer's shape stays readable from tens of metres.
inline constexpr float kDefaultAnalysisThinning = 0.2f;

struct RenderOptions {
  Quality quality = Quality::kFast;
  // Fast path: the smoke, flames and particles are drawn at 1/volume_scale of the picture's size
  // per side (volume_layer.h). 1 draws them at full size through the layer.
  int volume_scale = 2;
  // Fast path: the tunnel's lamp and fire light computed at the vertices of a mesh graded finer
  // near the camera and interpolated (tunnel_mesh.h); false computes it per pixel, as kFull does.
  bool vertex_light = true;
  // Distance markers every metre at eye height (visibility_markers.h).
  bool markers = false;
  // The effects, each on by default (the viewer's effects panel switches them):
  bool smoke = true;               // smoke and flame slices, and the particles among them
  bool lamps_follow_smoke = true;  // false: every lamp at full strength, whatever the smoke below
  bool fire_light = true;          // the fire's warm, flickering light on the tunnel
  // The view: realistic (false: the smoke as opaque as the physics says) or analysis (true: the
  // smoke's extinction drawn times `analysis_thinning`, so that the smoke layer, the back-layering
  // front and the flames stay visible, and the cross-section drawn over the smoke).
  bool analysis = false;
  float analysis_thinning = kDefaultAnalysisThinning;
};

// The HUD's line for the view: "realistic view (smoke as measured)" or "analysis view: smoke
// thinned x0.20".
std::string ViewLabel(const RenderOptions& options);

// Milliseconds each pass of the last Scene::Draw took, measured by waiting for the renderer
// (Renderer::Finish) after each pass: only when Scene::set_measure_passes(true), since waiting
// costs the overlap of CPU and rasterizer.
struct PassTimes {
  double setup_ms = 0;        // per-frame sampling, particles, uniforms (CPU)
  double opaque_ms = 0;       // tunnel, fire box, cross-section, markers, sensors
  double transparent_ms = 0;  // smoke slices, flames and particles (into the layer on the fast path)
  double composite_ms = 0;    // the layer over the picture (fast path)
};

}  // namespace ts::render
