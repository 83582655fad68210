#include "ts/render/fire_box.h"

#include "surface_geometry.h"

namespace ts::render {

Result<std::unique_ptr<FireBox>> FireBox::Create(Renderer& renderer, const TunnelScene& scene) {
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kFireBox);
  if (!program.ok()) return program.status();

  const glm::vec3 c = scene.fire_base_centre_m;
  const glm::vec3 half = 0.5f * scene.fire_size_m;
  const float x0 = c.x - half.x, x1 = c.x + half.x;
  const float y0 = c.y - half.y, y1 = c.y + half.y;
  const float z0 = c.z, z1 = c.z + scene.fire_size_m.z;
  SurfaceGeometry geometry;
  geometry.AddQuad({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1}, kSurfaceBoxTop);
  geometry.AddQuad({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0}, kSurfaceBoxSide);
  geometry.AddQuad({x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {0, 1, 0}, kSurfaceBoxSide);
  geometry.AddQuad({x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, {-1, 0, 0}, kSurfaceBoxSide);
  geometry.AddQuad({x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, {1, 0, 0}, kSurfaceBoxSide);
  auto mesh = geometry.Upload(renderer);
  if (!mesh.ok()) return mesh.status();

  std::unique_ptr<FireBox> box(new FireBox());
  box->program_ = std::move(*program);
  box->mesh_ = std::move(*mesh);
  box->lo_ = {x0, y0, z0};
  box->hi_ = {x1, y1, z1};
  return box;
}

Status FireBox::Draw(Renderer& renderer, const FrameContext& frame) {
  program_->SetUniform("u_view_projection", frame.view_projection);
  program_->SetUniform("u_time_s", frame.time_s);
  program_->SetUniform("u_fire_glow", frame.fire_glow);
  program_->SetUniform("u_box_lo", lo_);
  program_->SetUniform("u_box_hi", hi_);
  return renderer.Draw(*program_, *mesh_, DrawState{});
}

}  // namespace ts::render
