#include "ts/render/tunnel_mesh.h"

#include <string>

#include "surface_geometry.h"

namespace ts::render {
namespace {

// The tunnel program with TS_SURFACE = `surface`. Without the surface id varying, the vertex
// stage's a_surface is inactive (and u_tunnel_size off the road, only its markings read it).
Result<std::unique_ptr<ShaderProgram>> SurfaceProgram(Renderer& renderer, int surface) {
  auto spec = BuiltinShaderSpec(BuiltinShader::kTunnel);
  if (!spec.ok()) return spec.status();
  constexpr std::string_view kRoad[] = {"a_surface"};
  constexpr std::string_view kOther[] = {"a_surface", "u_tunnel_size"};
  auto specialised = SpecialiseFragment(std::move(*spec), "TS_SURFACE " + std::to_string(surface),
                                        surface == 0 ? std::span<const std::string_view>(kRoad) : kOther);
  if (!specialised.ok()) return specialised.status();
  return renderer.CreateProgram(*specialised);
}

// The triangles of each surface in the mesh, in the order Create adds the quads.
constexpr std::size_t kFirstTriangle[3] = {0, 2, 6};
constexpr std::size_t kTriangleCount[3] = {2, 4, 2};

}  // namespace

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
  for (int surface = 0; surface < 3; ++surface) {
    auto specialised = SurfaceProgram(renderer, surface);
    if (!specialised.ok()) return specialised.status();
    tunnel->surface_programs_[surface] = std::move(*specialised);
  }
  tunnel->scene_ = scene;
  tunnel->lamps_ = LampPositions(scene);
  tunnel->program_ = std::move(*program);
  tunnel->mesh_ = std::move(*mesh);
  return tunnel;
}

Status TunnelMesh::Draw(Renderer& renderer, const FrameContext& frame) {
  std::vector<float> intensity(frame.lamp_intensity);
  intensity.resize(lamps_.size(), 1.0f);
  auto set = [&](ShaderProgram& p) {
    p.SetUniform("u_view_projection", frame.view_projection);
    p.SetUniform("u_tunnel_size", scene_.tunnel_size_m);
    p.SetUniform("u_lamp_count", static_cast<int>(lamps_.size()));
    p.SetUniform("u_lamp_positions", lamps_);
    p.SetUniform("u_fire_position", FireLightPosition(scene_));
    p.SetUniform("u_fire_glow", frame.fire_light);
    p.SetUniform("u_fire_downstream", frame.fire_downstream);
    p.SetUniform("u_lamp_intensity", std::span<const float>(intensity));
    p.SetUniform("u_camera_position", frame.camera_position);
    p.SetUniform("u_background", BackgroundColour());
  };
  if (frame.quality == Quality::kFull) {
    set(*program_);
    return renderer.Draw(*program_, *mesh_, DrawState{});
  }
  for (int surface = 0; surface < 3; ++surface) {
    ShaderProgram& p = *surface_programs_[surface];
    set(p);
    TS_RETURN_IF_ERROR(renderer.DrawRange(p, *mesh_, DrawState{}, kFirstTriangle[surface], kTriangleCount[surface]));
  }
  return Status::Ok();
}

}  // namespace ts::render
