#include "ts/render/flame_particles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts::render {

ParticleEmitters PlaceEmitters(const TemperatureGrid& grid, std::span<const float> temperature_c,
                               const TunnelScene& scene, int downstream_sign) {
  ParticleEmitters out;
  if (temperature_c.size() != grid.size()) return out;
  const glm::vec3 c = scene.fire_base_centre_m;
  const glm::vec3 half = 0.5f * scene.fire_size_m;
  const float top = c.z + scene.fire_size_m.z + grid.spacing_m.z;
  // Half a spacing of slack, so that a box narrower than the grid still holds its nearest points.
  const glm::vec2 reach = glm::vec2(half) + 0.5f * glm::vec2(grid.spacing_m);
  std::vector<glm::vec3> burning;
  for (int i = 0; i < grid.nx; ++i) {
    for (int j = 0; j < grid.ny; ++j) {
      for (int k = 0; k < grid.nz; ++k) {
        const float t = temperature_c[grid.Index(i, j, k)];
        if (!(t > scene.fire_temperature_c)) continue;
        const glm::vec3 p = grid.Point(i, j, k);
        const bool in_box = std::abs(p.x - c.x) <= reach.x && std::abs(p.y - c.y) <= reach.y && p.z >= c.z - 1e-3f &&
                            p.z <= top + 1e-3f;
        (in_box ? out.starts : burning).push_back(p);
      }
    }
  }
  if (out.starts.empty()) return out;
  std::vector<bool> has_end(out.starts.size(), false);
  for (const glm::vec3& p : burning) {
    int best = -1, nearest = 0;
    float best_d = std::numeric_limits<float>::max(), nearest_d = best_d;
    for (std::size_t s = 0; s < out.starts.size(); ++s) {
      const float d = glm::distance(p, out.starts[s]);
      if (d < nearest_d) nearest_d = d, nearest = static_cast<int>(s);
      const bool upstream = downstream_sign != 0 && (p.x - out.starts[s].x) * static_cast<float>(downstream_sign) > 0;
      if (upstream && d < best_d) best_d = d, best = static_cast<int>(s);
    }
    const int chosen = best >= 0 ? best : nearest;
    out.ends.push_back(p);
    out.end_start.push_back(chosen);
    has_end[chosen] = true;
  }
  for (std::size_t s = 0; s < out.starts.size(); ++s) {
    if (has_end[s]) continue;
    const float rise = std::max(2.0f * grid.spacing_m.z, 1.0f);
    out.ends.push_back(out.starts[s] + glm::vec3(0, 0, std::min(rise, scene.tunnel_size_m.z - out.starts[s].z)));
    out.end_start.push_back(static_cast<int>(s));
  }
  return out;
}

ParticleSystemOptions ParticleOptionsFor(const TunnelScene& scene) {
  ParticleSystemOptions options;
  options.speed_m_s = std::clamp(2.5f * std::sqrt(std::max(scene.tunnel_size_m.z, 0.0f) / 6.0f), 0.3f, 4.0f);
  options.spawn_radius_m = 0.4f * std::min(scene.fire_size_m.x, scene.fire_size_m.y);
  return options;
}

float ParticleAlpha(const Particle& particle) {
  const float f = particle.life_s > 0 ? particle.age_s / particle.life_s : 1.0f;
  return f <= 0.7f ? 1.0f : std::clamp((1.0f - f) / 0.3f, 0.0f, 1.0f);
}

void ParticleSystem::Step(float dt_s) {
  const float dt = std::clamp(dt_s, 0.0f, 0.25f);
  for (Particle& p : particles_) {
    p.age_s += dt;
    const float f = std::min(p.age_s / p.life_s, 1.0f);
    p.position = p.start + f * (p.end - p.start);
  }
  std::erase_if(particles_, [](const Particle& p) { return p.age_s >= p.life_s; });
  if (emitters_.ends.empty()) return;
  spawn_credit_ += dt * options_.spawn_per_s;
  std::uniform_int_distribution<std::size_t> pick(0, emitters_.ends.size() - 1);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  while (spawn_credit_ >= 1.0f && static_cast<int>(particles_.size()) < options_.max_particles) {
    spawn_credit_ -= 1.0f;
    const std::size_t e = pick(random_);
    Particle p;
    glm::vec2 offset;
    do offset = {unit(random_), unit(random_)};
    while (glm::dot(offset, offset) > 1.0f);
    p.start = emitters_.starts[emitters_.end_start[e]] + glm::vec3(options_.spawn_radius_m * offset, 0.0f);
    p.end = emitters_.ends[e];
    p.position = p.start;
    p.life_s = std::max(glm::distance(p.start, p.end) / options_.speed_m_s, 0.2f);
    particles_.push_back(p);
  }
  spawn_credit_ = std::min(spawn_credit_, 1.0f);
}

void ParticleSystem::WarmUp(float seconds) {
  for (float t = 0; t < seconds; t += 1.0f / 30.0f) Step(1.0f / 30.0f);
}

}  // namespace ts::render
