#include "ts/render/tunnel_mesh.h"

#include "surface_geometry.h"

namespace ts::render {

glm::vec3 TunnelMesh::BackgroundColour() { return {0.62f, 0.68f, 0.74f}; }

Result<std::unique_ptr<TunnelMesh>> TunnelMesh::Create(Renderer& renderer, const TunnelScene& scene) {
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kTunnel);
  if (!program.ok()) return program.status();

  const float l = scene.tunnel_size_m.x;
  const float w = 0.5f * scene.tunnel_size_m.y;
  const float h = scene.tunnel_size_m.z;
  SurfaceGeometry geometry;
  geometry.AddQuad({0, -w, 0}, {l, -w, 0}, {l, w, 0}, {0, w, 0}, {0, 0, 1}, kSurfaceRoad);
  geometry.AddQuad({0, -w, 0}, {0, -w, h}, {l, -w, h}, {l, -w, 0}, {0, 1, 0}, kSurfaceWall);
  geometry.AddQuad({0, w, 0}, {l, w, 0}, {l, w, h}, {0, w, h}, {0, -1, 0}, kSurfaceWall);
  geometry.AddQuad({0, -w, h}, {0, w, h}, {l, w, h}, {l, -w, h}, {0, 0, -1}, kSurfaceCeiling);
  auto mesh = geometry.Upload(renderer);
  if (!mesh.ok()) return mesh.status();

  std::unique_ptr<TunnelMesh> tunnel(new TunnelMesh());
  tunnel->scene_ = scene;
  tunnel->lamps_ = LampPositions(scene);
  tunnel->program_ = std::move(*program);
  tunnel->mesh_ = std::move(*mesh);
  return tunnel;
}

Status TunnelMesh::Draw(Renderer& renderer, const FrameContext& frame) {
  ShaderProgram& p = *program_;
  p.SetUniform("u_view_projection", frame.view_projection);
  p.SetUniform("u_tunnel_size", scene_.tunnel_size_m);
  p.SetUniform("u_lamp_count", static_cast<int>(lamps_.size()));
  p.SetUniform("u_lamp_positions", lamps_);
  p.SetUniform("u_fire_position", FireLightPosition(scene_));
  p.SetUniform("u_fire_glow", frame.fire_light);
  p.SetUniform("u_fire_downstream", frame.fire_downstream);
  std::vector<float> intensity(frame.lamp_intensity);
  intensity.resize(lamps_.size(), 1.0f);
  p.SetUniform("u_lamp_intensity", std::span<const float>(intensity));
  p.SetUniform("u_camera_position", frame.camera_position);
  p.SetUniform("u_background", BackgroundColour());
  return renderer.Draw(p, *mesh_, DrawState{});
}

}  // namespace ts::render
