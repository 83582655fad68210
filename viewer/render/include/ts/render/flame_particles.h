// The flames' particle system (seed section 5.3.3.2, Algorithm 2) as pure logic; FlameParticleDraw
// (particle_draw.h) only draws it.
//
// Emitters, recomputed every second from the keyframes: start points are the burning grid points
// (temperature above the fire threshold) over the fire box's footprint, from its base up to one
// grid spacing above its top (grid points rarely fall inside a box a few decimetres tall); end
// points are all other burning points, each given to the closest start point upstream of it, so
// that flames lean downstream (with `downstream_sign` -1 under reversed flow), or to the closest
// start point when there is none upstream or no ventilation (sign 0). A start point without any end
// point gets one straight above it, so that a fire that burns only at its box still rises.
//
// Particles: a new particle takes a random end point, starts at that end's start point moved by up
// to the spawn radius across the box top, flies straight to its end at a constant speed and dies
// there; it is opaque until 70 % of its life and fades to nothing at its end.
//
// Not thread-safe; deterministic for a given seed.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_scene.h"

namespace ts::render {

struct ParticleEmitters {
  std::vector<glm::vec3> starts;
  std::vector<glm::vec3> ends;
  std::vector<int> end_start;  // per end point, the index of its start point
};

// Algorithm 2 over `temperature_c` (one value per point of `grid`; NaN is not burning).
ParticleEmitters PlaceEmitters(const TemperatureGrid& grid, std::span<const float> temperature_c,
                               const TunnelScene& scene, int downstream_sign);

struct Particle {
  glm::vec3 position{0.0f}, start{0.0f}, end{0.0f};
  float age_s = 0, life_s = 1;
};

// 1 until 70 % of the particle's life, then linearly down to 0 at its end.
float ParticleAlpha(const Particle& particle);

struct ParticleSystemOptions {
  int max_particles = 300;
  float speed_m_s = 2.5f;
  float spawn_radius_m = 1.0f;
  float spawn_per_s = 240.0f;
  std::uint32_t seed = 1;
};

// Options to `scene`'s scale: speed 2.5 m/s in a 6 m tall tunnel, by the square root of the height
// (Froude), within 0.3 .. 4 m/s; spawned over 0.4 of the fire box's smaller side.
ParticleSystemOptions ParticleOptionsFor(const TunnelScene& scene);

class ParticleSystem {
 public:
  using Options = ParticleSystemOptions;
  ParticleSystem() : ParticleSystem(Options{}) {}
  explicit ParticleSystem(const Options& options) : options_(options), random_(options.seed) {}

  // Replaces the emitters; living particles fly on to their own ends. No end point: no new ones.
  void SetEmitters(ParticleEmitters emitters) { emitters_ = std::move(emitters); }
  const ParticleEmitters& emitters() const { return emitters_; }

  // Advances `dt_s` (clamped to [0, 0.25] s): kills particles that reached their end, moves the
  // rest, and spawns new ones up to the rate and the maximum.
  void Step(float dt_s);
  // Steps for `seconds` in steps of 1/30 s, so that a first frame shows a fire in full flow.
  void WarmUp(float seconds);

  std::span<const Particle> particles() const { return particles_; }
  void Clear() { particles_.clear(); }

 private:
  Options options_;
  std::minstd_rand random_;
  ParticleEmitters emitters_;
  std::vector<Particle> particles_;
  float spawn_credit_ = 0;
};

}  // namespace ts::render
