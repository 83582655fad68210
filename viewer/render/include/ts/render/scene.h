// The whole picture of one experiment: the tunnel lit by lamps that dim under smoke and by the
// fire's flickering light, the fire source box, an optional cross-section, the smoke and flame
// slices and the flame particles, drawn in the right order: opaque first, then every transparent
// piece back to front along x (smoke_slices.h says why sorting and not weighted OIT).
//
// What is sampled once per second of playback time (seed sections 5.3.3.2 and 5.3.7): the lamp
// intensities (LampIntensities), the fire's downstream direction and the particle emitters
// (PlaceEmitters). Particles move with playback time; a pause freezes them, a jump of more than a
// second (or the first frame) starts them afresh in full flow.
//
// Quality (render_options.h): the fast path (default) draws the transparent pieces into a volume
// layer of lower resolution and composites it (volume_layer.h), and lets the pieces use their
// specialised programs; kFull draws everything at full size with the original programs, for
// comparison and capture (docs/bench/viewer-frame-rate.md has the speed and the error). A window
// whose depth cannot be copied into the layer falls back to the full path. Options add distance
// markers every metre (visibility_markers.h); SetSensors marks the sensors (sensor_marks.h). The
// analysis view (RenderOptions::analysis) thins the smoke by a stated factor and draws the
// cross-section over it. With the smoke off the flame particles are still drawn (when on).
//
// Ownership: the Renderer passed to Create must outlive the Scene. Not thread-safe: use it on the
// renderer's thread.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "ts/render/camera.h"
#include "ts/render/cross_section.h"
#include "ts/render/fire_box.h"
#include "ts/render/flame_particles.h"
#include "ts/render/particle_draw.h"
#include "ts/render/render_options.h"
#include "ts/render/renderer.h"
#include "ts/render/sensor_marks.h"
#include "ts/render/smoke_slices.h"
#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_mesh.h"
#include "ts/render/tunnel_scene.h"
#include "ts/render/visibility_markers.h"
#include "ts/render/volume_layer.h"
#include "ts/status.h"

namespace ts::render {

// The default view: 5 m inside the upstream portal at head height (1.7 m), looking down the tunnel
// towards the fire.
Camera DefaultCamera(const TunnelScene& scene);

class Scene {
 public:
  static Result<std::unique_ptr<Scene>> Create(Renderer& renderer, const TunnelScene& scene);

  // See SmokeSlices::SetKeyframes. Keyframes may carry more fields than temperature
  // (TemperatureGrid::fields): "extinction" or "optical_density" set the smoke's opacity, and any
  // field can be shown on the cross-section. The cross-section, if any, follows the new keyframes;
  // if they lack its field it is cleared (the Status still reports OK for the smoke).
  Status SetKeyframes(const TemperatureGrid& before, const TemperatureGrid& after);
  void ClearKeyframes();

  // Shows `spec`'s cross-section from now on (nullopt: none). kInvalidArgument when the bound
  // keyframes lack its field, or when none are bound yet.
  Status SetCrossSection(const std::optional<CrossSectionSpec>& spec);
  // The shown cross-section's colour bar (the app draws it with ImGui), or null.
  const ColourBar* colour_bar() const;

  // Marks the experiment's sensors at `positions` (m), `picked` (index, or -1) highlighted
  // (sensor_marks.h), sized to the tunnel (LengthScale); drawn on every frame until set again
  // (empty: none).
  Status SetSensors(std::span<const glm::vec3> positions, int picked);

  void set_particles_enabled(bool on) { particles_on_ = on; }
  // Fast or full quality, markers (render_options.h); takes effect on the next Draw.
  void set_options(const RenderOptions& options) { options_ = options; }
  const RenderOptions& options() const { return options_; }
  // When on, Draw waits after each pass and keeps how long each took (pass_times()).
  void set_measure_passes(bool on) { measure_passes_ = on; }
  const PassTimes& pass_times() const { return pass_times_; }
  // The lamps' intensities (0..1) as last sampled, one per LampPositions entry.
  const std::vector<float>& lamp_intensity() const { return lamp_intensity_; }
  const ParticleSystem& particles() const { return particles_; }
  bool has_keyframes() const { return !smoke_->empty(); }

  // Clears the bound target and draws the scene from `camera` for a viewport of `aspect`
  // (width / height), the smoke at `mix` between the keyframes, animated at `time_s`.
  Status Draw(const Camera& camera, float aspect, float mix, float time_s);

  const TunnelScene& description() const { return scene_; }

 private:
  Scene(Renderer& renderer, const TunnelScene& scene) : renderer_(renderer), scene_(scene) {}
  void Sample(float mix, float time_s, FrameContext& frame);
  Status DrawOpaque(const FrameContext& frame, float mix);
  Status DrawTransparent(const FrameContext& frame, float mix);
  Status DrawOverlays(const FrameContext& frame, float mix);
  // Where the fast path's transparent pass drew: its slices' and particles' box.
  VolumeLayer::DrawnBox DrawnBox(const FrameContext& frame) const;
  Renderer& renderer_;
  TunnelScene scene_;
  std::optional<float> heat_release_peak_kw_;  // HeatReleasePeakKw(scene_), once
  float puffing_hz_ = 1.5f;                    // PuffingFrequencyHz(scene_), once
  std::unique_ptr<TunnelMesh> tunnel_;
  std::unique_ptr<FireBox> fire_box_;
  std::unique_ptr<SmokeSlices> smoke_;
  std::unique_ptr<CrossSection> section_;
  std::optional<CrossSectionSpec> section_spec_;
  std::unique_ptr<ParticleDraw> particle_draw_;
  std::unique_ptr<VisibilityMarkers> markers_;  // made on first use
  std::unique_ptr<VolumeLayer> layer_;
  std::unique_ptr<SensorMarks> sensors_;
  bool layer_failed_ = false;  // the picture's depth could not be copied: full path from then on
  RenderOptions options_;
  bool measure_passes_ = false;
  PassTimes pass_times_;
  ParticleSystem particles_;
  bool particles_on_ = true;
  std::optional<TemperatureGrid> before_, after_;
  std::vector<float> lamp_intensity_;
  glm::vec3 downstream_{0.0f};
  double sampled_second_ = -1e300;  // floor of the playback time of the last once-a-second sample
  bool resample_ = true;            // new keyframes: sample on the next draw
  std::optional<float> last_time_s_;
};

}  // namespace ts::render
