// Draws the scene at a playback time: binds the keyframe pair around it from the SceneStream when
// that pair changed, and interpolates by the time between the bound pair's keyframes. Until a new
// pair has arrived the old one is held at its nearest end, so drawing never waits for the network.
// Shared by the window, the offscreen frame, tours and the benchmark.
//
// Ownership: `scene` must outlive the drawer. Not thread-safe: the render thread uses it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "options.h"
#include "scene_stream.h"
#include "section_spec.h"
#include "ts/render/camera.h"
#include "ts/render/scene.h"
#include "ts/status.h"

namespace ts::viewer {

class SceneDrawer {
 public:
  explicit SceneDrawer(render::Scene& scene) : scene_(scene) {}

  // Binds the pair around `t_s` if it has arrived and is not bound yet. Returns whether a pair is
  // bound now (new or held).
  Result<bool> Update(SceneStream& stream, double t_s);
  // The cross-section to show from now on (nullopt: none). Shown as soon as a bound pair carries
  // its field (after SceneStream::ShowField the next keyframes do); until then the picture has none.
  void WantSection(std::optional<render::CrossSectionSpec> spec);
  const std::optional<render::CrossSectionSpec>& section() const { return section_; }

  // Draws into the bound target (Update first).
  Status Draw(const render::Camera& camera, float aspect, double t_s);

  // The bound pair (nullptr before the first).
  const std::shared_ptr<const ViewerKeyframe>& before() const { return before_; }
  const std::shared_ptr<const ViewerKeyframe>& after() const { return after_; }

 private:
  render::Scene& scene_;
  std::shared_ptr<const ViewerKeyframe> before_, after_;
  std::optional<render::CrossSectionSpec> section_;
  bool section_shown_ = false;  // section_ is on the scene now
};

}  // namespace ts::viewer
