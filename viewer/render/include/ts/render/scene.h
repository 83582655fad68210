// The whole picture of one experiment: the tunnel, the fire source box and the smoke slices, drawn
// in the right order (opaque first, then the smoke back to front).
//
// Ownership: the Renderer passed to Create must outlive the Scene. Not thread-safe: use it on the
// renderer's thread.
#pragma once

#include <memory>

#include "ts/render/camera.h"
#include "ts/render/fire_box.h"
#include "ts/render/renderer.h"
#include "ts/render/smoke_slices.h"
#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_mesh.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::render {

// The default view: 5 m inside the upstream portal at head height (1.7 m), looking down the tunnel
// towards the fire.
Camera DefaultCamera(const TunnelScene& scene);

class Scene {
 public:
  static Result<std::unique_ptr<Scene>> Create(Renderer& renderer, const TunnelScene& scene);

  // See SmokeSlices::SetKeyframes.
  Status SetKeyframes(const TemperatureGrid& before, const TemperatureGrid& after);
  void ClearKeyframes();
  bool has_keyframes() const { return !smoke_->empty(); }

  // Clears the bound target and draws the scene from `camera` for a viewport of `aspect`
  // (width / height), the smoke at `mix` between the keyframes, animated at `time_s`.
  Status Draw(const Camera& camera, float aspect, float mix, float time_s);

  const TunnelScene& description() const { return scene_; }

 private:
  Scene(Renderer& renderer, const TunnelScene& scene) : renderer_(renderer), scene_(scene) {}
  Renderer& renderer_;
  TunnelScene scene_;
  std::unique_ptr<TunnelMesh> tunnel_;
  std::unique_ptr<FireBox> fire_box_;
  std::unique_ptr<SmokeSlices> smoke_;
};

}  // namespace ts::render
