#include "ts/render/flame_particles.h"

#include <functional>

#include <gtest/gtest.h>

#include "synthetic_tunnel.h"

namespace ts::render {
namespace {

TunnelScene FireScene() { return testing::SyntheticTunnel(); }

TemperatureGrid Grid(const std::function<float(glm::vec3)>& t) { return testing::SyntheticKeyframe(t); }

// Burning over the box and in a plume 8 m either side of it.
float Plume(glm::vec3 p) { return std::abs(p.x - 60) <= 8 && std::abs(p.y) < 2 ? 800.0f : 20.0f; }

TEST(FlameParticlesTest, StartsAreBurningPointsAtTheFireBox) {
  TemperatureGrid g = Grid(Plume);
  ParticleEmitters e = PlaceEmitters(g, g.values_c, FireScene(), 1);
  ASSERT_FALSE(e.starts.empty());
  for (const glm::vec3& s : e.starts) {
    EXPECT_NEAR(s.x, 60, 2.0f + 2.0f);  // half the box, and half a grid spacing of slack
    EXPECT_LE(s.z, 0.5f + 1.5f + 1e-3f);
  }
  ASSERT_EQ(e.ends.size(), e.end_start.size());
}

TEST(FlameParticlesTest, EndsLeanDownstreamOfTheirStart) {
  TemperatureGrid g = Grid(Plume);
  for (int sign : {1, -1}) {
    ParticleEmitters e = PlaceEmitters(g, g.values_c, FireScene(), sign);
    for (std::size_t i = 0; i < e.ends.size(); ++i) {
      const glm::vec3 start = e.starts[e.end_start[i]];
      // Where there is a start point upstream of an end, that is the one it belongs to.
      if ((e.ends[i].x - 60) * sign > 1) {
        EXPECT_GT((e.ends[i].x - start.x) * sign, 0) << "sign " << sign;
      }
    }
  }
}

TEST(FlameParticlesTest, NoVentilationTakesTheClosestStart) {
  TemperatureGrid g = Grid(Plume);
  ParticleEmitters e = PlaceEmitters(g, g.values_c, FireScene(), 0);
  for (std::size_t i = 0; i < e.ends.size(); ++i) {
    const glm::vec3 start = e.starts[e.end_start[i]];
    if (e.ends[i].x == start.x && e.ends[i].y == start.y) continue;  // a start's own end straight above
    const float chosen = glm::distance(e.ends[i], start);
    for (const glm::vec3& s : e.starts) EXPECT_LE(chosen, glm::distance(e.ends[i], s) + 1e-4f);
  }
}

TEST(FlameParticlesTest, NothingBurningGivesNoEmitters) {
  TemperatureGrid g = Grid([](glm::vec3) { return 20.0f; });
  EXPECT_TRUE(PlaceEmitters(g, g.values_c, FireScene(), 1).starts.empty());
}

TEST(FlameParticlesTest, ParticlesFlyFromStartToEndAndFade) {
  ParticleEmitters e;
  e.starts = {{60, 0, 0.5f}};
  e.ends = {{70, 0, 0.5f}};
  e.end_start = {0};
  ParticleSystem system(ParticleSystem::Options{.max_particles = 50, .speed_m_s = 2, .spawn_radius_m = 0.5f,
                                                .spawn_per_s = 30, .seed = 7});
  system.SetEmitters(e);
  system.WarmUp(2);
  ASSERT_FALSE(system.particles().empty());
  for (const Particle& p : system.particles()) {
    EXPECT_LE(glm::distance(glm::vec2(p.start), glm::vec2(60, 0)), 0.5f + 1e-4f);
    EXPECT_GE(p.position.x, p.start.x - 1e-4f);
    EXPECT_LE(p.position.x, 70.0f + 1e-4f);
  }
  Particle young{.age_s = 1, .life_s = 5}, old{.age_s = 4.25f, .life_s = 5};
  EXPECT_EQ(ParticleAlpha(young), 1.0f);
  EXPECT_NEAR(ParticleAlpha(old), 0.5f, 1e-5f);
  // Without emitters no new particle is born and the living ones die at their ends.
  system.SetEmitters({});
  system.WarmUp(6);
  EXPECT_TRUE(system.particles().empty());
}

}  // namespace
}  // namespace ts::render
