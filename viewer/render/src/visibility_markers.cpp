#include "ts/render/visibility_markers.h"

#include <cmath>

#include "surface_geometry.h"
#include "ts/render/tunnel_mesh.h"

namespace ts::render {

std::vector<glm::vec3> MarkerCentres(const TunnelScene& scene) {
  std::vector<glm::vec3> centres;
  const float s = LengthScale(scene);
  const float y = 0.5f * scene.tunnel_size_m.y - kMarkerWallGapM * s;
  const int last = static_cast<int>(std::ceil(scene.tunnel_size_m.x / s)) - 1;
  for (int metre = 1; metre <= last; ++metre) {
    for (float side : {-1.0f, 1.0f}) centres.emplace_back(static_cast<float>(metre) * s, side * y, kMarkerCentreZM * s);
  }
  return centres;
}

Result<std::unique_ptr<VisibilityMarkers>> VisibilityMarkers::Create(Renderer& renderer, const TunnelScene& scene) {
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kMarkers);
  if (!program.ok()) return program.status();
  SurfaceGeometry geometry;
  const float s = LengthScale(scene);
  const float hw = 0.5f * kMarkerWidthM * s, hh = 0.5f * kMarkerHeightM * s;
  for (const glm::vec3& c : MarkerCentres(scene)) {
    // A plate across the tunnel (constant x), seen from either way; its (full-scale) metre rides in
    // the surface id.
    const float surface = 100.0f + std::round(c.x / s);
    geometry.AddQuad({c.x, c.y - hw, c.z - hh}, {c.x, c.y + hw, c.z - hh}, {c.x, c.y + hw, c.z + hh},
                     {c.x, c.y - hw, c.z + hh}, {-1, 0, 0}, surface);
  }
  auto mesh = geometry.Upload(renderer);
  if (!mesh.ok()) return mesh.status();
  std::unique_ptr<VisibilityMarkers> markers(new VisibilityMarkers());
  markers->program_ = std::move(*program);
  markers->mesh_ = std::move(*mesh);
  markers->length_scale_ = s;
  return markers;
}

Status VisibilityMarkers::Draw(Renderer& renderer, const FrameContext& frame) {
  program_->SetUniform("u_view_projection", frame.view_projection);
  program_->SetUniform("u_camera_position", frame.camera_position);
  program_->SetUniform("u_background", TunnelMesh::BackgroundColour());
  program_->SetUniform("u_length_scale", length_scale_);
  return renderer.Draw(*program_, *mesh_, DrawState{});
}

}  // namespace ts::render
