// The fast path's volume layer: smoke slices, flames and particles drawn into an offscreen target
// of a lower resolution (1/scale per side) over a copy of the picture's depth, then put over the
// picture with bilinear upsampling (composite.frag). With scale 2 that is a quarter of the
// fragments of the transparent passes, which are most of a frame on a CPU rasterizer.
//
// Begin/End bracket the transparent draws: Begin binds the layer, cleared to "nothing in front"
// (colour 0, transmittance 1), with the picture's depth scaled down into it; End binds the picture
// again and composites. The draws in between blend with Blend::kLayer.
//
// Ownership: created from and used with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>
#include <optional>

#include <glm/glm.hpp>

#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::render {

class VolumeLayer {
 public:
  static Result<std::unique_ptr<VolumeLayer>> Create(Renderer& renderer);

  // REQUIRES: `scale` >= 1. kUnavailable when the picture's depth cannot be copied (a window whose
  // depth format differs from the targets'); nothing is bound differently then.
  Status Begin(Renderer& renderer, int scale);
  // What was drawn into the layer lies inside the box [lo, hi] (world space, m).
  struct DrawnBox {
    glm::vec3 lo{0.0f}, hi{0.0f};
    bool nothing = false;  // nothing was drawn at all
  };
  // Composites the layer over the picture bound at Begin, and leaves that picture bound. With
  // `drawn`, only over the pixels the box can cover (ScreenBoundsOfBox, grown by the upsampling's
  // reach): elsewhere the layer holds nothing, so those pixels stay as they are either way, and a
  // CPU rasterizer is spared blending them. Nothing at all when the box is off screen.
  Status End(Renderer& renderer, const glm::mat4& view_projection, const std::optional<DrawnBox>& drawn);

  // The layer's size after the last Begin.
  int width() const { return target_ ? target_->width() : 0; }
  int height() const { return target_ ? target_->height() : 0; }

 private:
  VolumeLayer() = default;
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<Mesh> triangle_;
  std::unique_ptr<RenderTarget> target_;
  Binding picture_;
  int scale_ = 1;
};

}  // namespace ts::render
