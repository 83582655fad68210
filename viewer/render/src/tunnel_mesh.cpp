#include "ts/render/tunnel_mesh.h"

#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "surface_geometry.h"

namespace ts::render {
namespace {

// Pieces across each surface in the graded mesh (the light varies across the tunnel on the scale
// of its height, as along it near the camera).
constexpr int kAcross = 6;

// The tunnel program with TS_SURFACE = `surface` (and TS_VERTEX_LIGHT when `vertex_light`).
// Without the surface id varying, the vertex stage's a_surface is inactive (and u_tunnel_size off
// the road, only its markings read it).
Result<std::unique_ptr<ShaderProgram>> SurfaceProgram(Renderer& renderer, int surface, bool vertex_light) {
  auto spec = BuiltinShaderSpec(BuiltinShader::kTunnel);
  if (!spec.ok()) return spec.status();
  constexpr std::string_view kRoad[] = {"a_surface"};
  constexpr std::string_view kOther[] = {"a_surface", "u_tunnel_size"};
  auto specialised = Specialise(std::move(*spec), "TS_SURFACE " + std::to_string(surface),
                                surface == 0 ? std::span<const std::string_view>(kRoad) : kOther);
  if (!specialised.ok()) return specialised.status();
  if (vertex_light) {
    specialised = Specialise(std::move(*specialised), "TS_VERTEX_LIGHT", {});
    if (!specialised.ok()) return specialised.status();
  }
  return renderer.CreateProgram(*specialised);
}

// The tunnel's four surfaces between consecutive rings, `across` pieces each, road first, then
// both walls, then the ceiling; `ranges` gets each surface's triangles.
SurfaceGeometry TunnelGeometry(std::span<const float> rings, const glm::vec3& size, int across,
                               TunnelMesh::TriangleRange (&ranges)[3]) {
  const float w = 0.5f * size.y, h = size.z;
  SurfaceGeometry geometry;
  auto at = [&](int j, float from, float to) { return from + (to - from) * static_cast<float>(j) / static_cast<float>(across); };
  std::size_t triangles = 0;
  auto begin = [&](int surface) { ranges[surface].first = triangles; };
  auto end = [&](int surface) { ranges[surface].count = triangles - ranges[surface].first; };
  auto strip = [&](auto&& quad) {
    for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
      for (int j = 0; j < across; ++j) {
        quad(rings[i], rings[i + 1], j);
        triangles += 2;
      }
    }
  };
  begin(0);
  strip([&](float x0, float x1, int j) {
    const float y0 = at(j, -w, w), y1 = at(j + 1, -w, w);
    geometry.AddQuad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, {0, 0, 1}, kSurfaceRoad);
  });
  end(0);
  begin(1);
  strip([&](float x0, float x1, int j) {
    const float z0 = at(j, 0, h), z1 = at(j + 1, 0, h);
    geometry.AddQuad({x0, -w, z0}, {x0, -w, z1}, {x1, -w, z1}, {x1, -w, z0}, {0, 1, 0}, kSurfaceWall);
  });
  strip([&](float x0, float x1, int j) {
    const float z0 = at(j, 0, h), z1 = at(j + 1, 0, h);
    geometry.AddQuad({x0, w, z0}, {x1, w, z0}, {x1, w, z1}, {x0, w, z1}, {0, -1, 0}, kSurfaceWall);
  });
  end(1);
  begin(2);
  strip([&](float x0, float x1, int j) {
    const float y0 = at(j, -w, w), y1 = at(j + 1, -w, w);
    geometry.AddQuad({x0, y0, h}, {x0, y1, h}, {x1, y1, h}, {x1, y0, h}, {0, 0, -1}, kSurfaceCeiling);
  });
  end(2);
  return geometry;
}

}  // namespace

glm::vec3 TunnelMesh::BackgroundColour() { return {0.62f, 0.68f, 0.74f}; }

Result<std::unique_ptr<TunnelMesh>> TunnelMesh::Create(Renderer& renderer, const TunnelScene& model) {
  std::unique_ptr<TunnelMesh> tunnel(new TunnelMesh());
  // The materials and the light (shaders/tunnel.frag, tunnel_light.glsl) are written in a road
  // tunnel's metres: a model is shaded as its full-scale twin.
  const float unit = LengthScale(model);
  TunnelScene scene = model;
  scene.tunnel_size_m /= unit;
  scene.fire_base_centre_m /= unit;
  scene.fire_size_m /= unit;
  tunnel->unit_ = unit;
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kTunnel);
  if (!program.ok()) return program.status();
  tunnel->program_ = std::move(*program);
  const float ends[] = {0.0f, scene.tunnel_size_m.x};
  auto mesh = TunnelGeometry(ends, scene.tunnel_size_m, 1, tunnel->whole_ranges_).Upload(renderer);
  if (!mesh.ok()) return mesh.status();
  tunnel->whole_mesh_ = std::move(*mesh);
  for (int surface = 0; surface < 3; ++surface) {
    for (bool vertex_light : {false, true}) {
      auto specialised = SurfaceProgram(renderer, surface, vertex_light);
      if (!specialised.ok()) return specialised.status();
      (vertex_light ? tunnel->vertex_lit_programs_ : tunnel->surface_programs_)[surface] = std::move(*specialised);
    }
  }
  tunnel->scene_ = scene;
  tunnel->grading_ = TunnelRingGrading(scene.tunnel_size_m.y, scene.tunnel_size_m.z);
  tunnel->lamps_ = LampPositions(scene);
  return tunnel;
}

Status TunnelMesh::UpdateGradedMesh(Renderer& renderer, float camera_x_m) {
  std::vector<float> rings = GradedRings(scene_.tunnel_size_m.x, camera_x_m, grading_);
  if (graded_mesh_ != nullptr && rings == rings_) return Status::Ok();
  auto mesh = TunnelGeometry(rings, scene_.tunnel_size_m, kAcross, graded_ranges_).Upload(renderer);
  if (!mesh.ok()) return mesh.status();
  graded_mesh_ = std::move(*mesh);
  rings_ = std::move(rings);
  return Status::Ok();
}

Status TunnelMesh::Draw(Renderer& renderer, const FrameContext& frame) {
  std::vector<float> intensity(frame.lamp_intensity);
  intensity.resize(lamps_.size(), 1.0f);
  const glm::mat4 to_model = glm::scale(glm::mat4(1.0f), glm::vec3(unit_));
  auto set = [&](ShaderProgram& p) {
    p.SetUniform("u_view_projection", frame.view_projection * to_model);
    p.SetUniform("u_tunnel_size", scene_.tunnel_size_m);
    p.SetUniform("u_lamp_count", static_cast<int>(lamps_.size()));
    p.SetUniform("u_lamp_positions", lamps_);
    p.SetUniform("u_fire_position", FireLightPosition(scene_));
    p.SetUniform("u_fire_glow", frame.fire_light);
    p.SetUniform("u_fire_downstream", frame.fire_downstream);
    p.SetUniform("u_lamp_intensity", std::span<const float>(intensity));
    p.SetUniform("u_camera_position", frame.camera_position / unit_);
    p.SetUniform("u_background", BackgroundColour());
  };
  if (frame.quality == Quality::kFull) {
    set(*program_);
    return renderer.Draw(*program_, *whole_mesh_, DrawState{});
  }
  const bool vertex_light = frame.vertex_light;
  if (vertex_light) TS_RETURN_IF_ERROR(UpdateGradedMesh(renderer, frame.camera_position.x / unit_));
  Mesh& mesh = vertex_light ? *graded_mesh_ : *whole_mesh_;
  for (int surface = 0; surface < 3; ++surface) {
    ShaderProgram& p = vertex_light ? *vertex_lit_programs_[surface] : *surface_programs_[surface];
    const TriangleRange& range = (vertex_light ? graded_ranges_ : whole_ranges_)[surface];
    set(p);
    TS_RETURN_IF_ERROR(renderer.DrawRange(p, mesh, DrawState{}, range.first, range.count));
  }
  return Status::Ok();
}

}  // namespace ts::render
