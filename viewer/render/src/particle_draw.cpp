#include "ts/render/particle_draw.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace ts::render {
namespace {

constexpr std::array kParticleLayout = {VertexAttribute{"a_centre", 3}, VertexAttribute{"a_corner", 2},
                                VertexAttribute{"a_alpha", 1}, VertexAttribute{"a_direction", 3}};

}  // namespace

float ParticleSizeM(const TunnelScene& scene) { return std::clamp(0.22f * scene.tunnel_size_m.z, 0.02f, 1.8f); }

std::vector<int> ParticlesBackToFront(std::span<const Particle> particles, const glm::vec3& eye) {
  std::vector<int> order(particles.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const float da = std::abs(particles[a].position.x - eye.x), db = std::abs(particles[b].position.x - eye.x);
    if (da != db) return da > db;
    return glm::distance(particles[a].position, eye) > glm::distance(particles[b].position, eye);
  });
  return order;
}

Result<std::unique_ptr<ParticleDraw>> ParticleDraw::Create(Renderer& renderer, const TunnelScene& scene) {
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kParticles);
  if (!program.ok()) return program.status();
  std::unique_ptr<ParticleDraw> draw(new ParticleDraw());
  draw->scene_ = scene;
  draw->program_ = std::move(*program);
  return draw;
}

Status ParticleDraw::Prepare(Renderer& renderer, std::span<const Particle> particles, const FrameContext& frame) {
  next_ = 0;
  distance_x_.clear();
  if (particles.empty()) return Status::Ok();
  if (mesh_ == nullptr || capacity_ < particles.size()) {
    capacity_ = std::max<std::size_t>(particles.size(), 256);
    auto mesh = renderer.CreateMesh(kParticleLayout, capacity_ * 4);
    if (!mesh.ok()) return mesh.status();
    std::vector<std::uint32_t> triangles;
    for (std::uint32_t q = 0; q < capacity_; ++q) {
      triangles.insert(triangles.end(), {4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3});
    }
    TS_RETURN_IF_ERROR((*mesh)->SetTriangles(triangles));
    mesh_ = std::move(*mesh);
  }
  std::vector<float> centres, corners, alphas, directions;
  directions.reserve(capacity_ * 12);
  centres.reserve(capacity_ * 12);
  corners.reserve(capacity_ * 8);
  alphas.reserve(capacity_ * 4);
  for (int i : ParticlesBackToFront(particles, frame.camera_position)) {
    const Particle& p = particles[i];
    const float alpha = ParticleAlpha(p);
    const glm::vec3 flight = p.end - p.start;
    const glm::vec3 dir = glm::length(flight) > 1e-6f ? glm::normalize(flight) : glm::vec3(0, 0, 1);
    for (glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      directions.insert(directions.end(), {dir.x, dir.y, dir.z});
      centres.insert(centres.end(), {p.position.x, p.position.y, p.position.z});
      corners.insert(corners.end(), {corner.x, corner.y});
      alphas.push_back(alpha);
    }
    distance_x_.push_back(std::abs(p.position.x - frame.camera_position.x));
  }
  // Unused quads of the buffer collapse to nothing (alpha 0) and are never in a drawn range.
  centres.resize(capacity_ * 12, 0.0f);
  corners.resize(capacity_ * 8, 0.0f);
  alphas.resize(capacity_ * 4, 0.0f);
  directions.resize(capacity_ * 12, 0.0f);
  TS_RETURN_IF_ERROR(mesh_->SetAttribute("a_direction", directions));
  TS_RETURN_IF_ERROR(mesh_->SetAttribute("a_centre", centres));
  TS_RETURN_IF_ERROR(mesh_->SetAttribute("a_corner", corners));
  return mesh_->SetAttribute("a_alpha", alphas);
}

Status ParticleDraw::DrawFartherThan(Renderer& renderer, const FrameContext& frame, float distance_x) {
  std::size_t end = next_;
  while (end < distance_x_.size() && (distance_x < 0 || distance_x_[end] > distance_x)) ++end;
  if (end == next_) return Status::Ok();
  ShaderProgram& p = *program_;
  p.SetUniform("u_view_projection", frame.view_projection);
  p.SetUniform("u_camera_position", frame.camera_position);
  p.SetUniform("u_size_m", ParticleSizeM(scene_));
  p.SetUniform("u_time_s", frame.time_s);
  p.SetUniform("u_tunnel_size", scene_.tunnel_size_m);
  p.SetUniform("u_emission", frame.flame_emission);
  DrawState state;
  state.depth_write = false;
  state.blend = frame.glow_blend();  // flames glow: light added, a little of what is behind covered
  Status drawn = renderer.DrawRange(p, *mesh_, state, next_ * 2, (end - next_) * 2);
  next_ = end;
  return drawn;
}

}  // namespace ts::render
