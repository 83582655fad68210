// Distance markers every metre along the tunnel (issue 5: "the seed checked this with markers every
// metre"): small striped plates on both walls at eye height, self-lit, opaque, drawn with the
// opaque scene so that the smoke in front of them hides them by Beer–Lambert. How far one still
// sees a marker through the smoke is the picture's visibility, to hold against the server's.
//
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/frame_context.h"
#include "ts/render/renderer.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::render {

// The plates' size and height (m) in a road tunnel, centred at eye height; in a model tunnel each
// length (and the spacing) times LengthScale, so that a 1:N model shows a full-scale metre's marks.
inline constexpr float kMarkerWidthM = 0.3f;
inline constexpr float kMarkerHeightM = 0.4f;
inline constexpr float kMarkerCentreZM = 1.7f;
// How far in from each wall a plate's centre stands.
inline constexpr float kMarkerWallGapM = 0.3f;

// The centre of each marker: at x = 1, 2, .. full-scale metres (LengthScale each; inside the tunnel),
// one per wall (y < 0 first).
std::vector<glm::vec3> MarkerCentres(const TunnelScene& scene);

class VisibilityMarkers {
 public:
  static Result<std::unique_ptr<VisibilityMarkers>> Create(Renderer& renderer, const TunnelScene& scene);
  Status Draw(Renderer& renderer, const FrameContext& frame);

 private:
  VisibilityMarkers() = default;
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<Mesh> mesh_;
  float length_scale_ = 1.0f;  // LengthScale of the tunnel the plates were made for
};

}  // namespace ts::render
