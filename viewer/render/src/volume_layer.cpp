#include "ts/render/volume_layer.h"

#include <array>

#include "ts/render/screen_bounds.h"

namespace ts::render {

Result<std::unique_ptr<VolumeLayer>> VolumeLayer::Create(Renderer& renderer) {
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kComposite);
  if (!program.ok()) return program.status();
  const std::array kLayout = {VertexAttribute{"a_position", 2}};
  auto triangle = renderer.CreateMesh(kLayout, 3);
  if (!triangle.ok()) return triangle.status();
  // One triangle over the whole viewport: cheaper to rasterise than two (no shared diagonal).
  constexpr std::array<float, 6> kCorners = {-1, -1, 3, -1, -1, 3};
  constexpr std::array<std::uint32_t, 3> kIndices = {0, 1, 2};
  TS_RETURN_IF_ERROR((*triangle)->SetAttribute("a_position", kCorners));
  TS_RETURN_IF_ERROR((*triangle)->SetTriangles(kIndices));
  std::unique_ptr<VolumeLayer> layer(new VolumeLayer());
  layer->program_ = std::move(*program);
  layer->triangle_ = std::move(*triangle);
  layer->program_->SetUniform("u_layer", 0);
  return layer;
}

Status VolumeLayer::Begin(Renderer& renderer, int scale) {
  picture_ = renderer.bound();
  scale_ = scale;
  const int w = std::max(1, (picture_.width + scale - 1) / scale);
  const int h = std::max(1, (picture_.height + scale - 1) / scale);
  if (!target_ || target_->width() != w || target_->height() != h) {
    auto target = renderer.CreateTarget(w, h);
    if (!target.ok()) return target.status();
    target_ = std::move(*target);
  }
  renderer.BindTarget(*target_);
  renderer.Clear(glm::vec3(0.0f));  // colour 0, transmittance (alpha) 1
  Status copied = renderer.CopyDepth(picture_, *target_);
  if (!copied.ok()) renderer.Rebind(picture_);
  return copied;
}

Status VolumeLayer::End(Renderer& renderer, const glm::mat4& view_projection, const std::optional<DrawnBox>& drawn) {
  renderer.Rebind(picture_);
  DrawState state;
  state.depth_test = false;
  state.depth_write = false;
  state.blend = Blend::kComposite;
  if (drawn && drawn->nothing) return Status::Ok();
  if (drawn) {
    // Bilinear upsampling reads a layer pixel (scale picture pixels) beyond what was drawn.
    const int margin = 2 * scale_ + 1;
    state.scissor = ScreenBoundsOfBox(view_projection, drawn->lo, drawn->hi, picture_.width, picture_.height, margin);
    if (state.scissor->width == 0 || state.scissor->height == 0) return Status::Ok();
  }
  renderer.BindTargetTexture(*target_, 0);
  return renderer.Draw(*program_, *triangle_, state);
}

}  // namespace ts::render
