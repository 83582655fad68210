// The render tests' synthetic experiment: a 100 m x 10 m x 6 m tunnel with a fire box at x = 60 m,
// keyframes of 26 x 6 x 5 points (4 m, 2 m, 1.5 m apart) filled from functions of position, and a
// vector comparison. Header-only test helpers.
#pragma once

#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_scene.h"

namespace ts::render::testing {

inline constexpr float kSyntheticAmbient = 20.0f;

inline TunnelScene SyntheticTunnel() {
  TunnelScene scene;
  scene.tunnel_size_m = {100, 10, 6};
  scene.fire_base_centre_m = {60, 0, 0};
  scene.fire_size_m = {4, 3, 0.5f};
  scene.ambient_c = kSyntheticAmbient;
  scene.fire_temperature_c = 400;
  scene.display_min_c = 0;
  scene.display_max_c = 1000;
  return scene;
}

// Temperature from `temperature`; an "optical_density" field from `od` when given.
inline TemperatureGrid SyntheticKeyframe(const std::function<float(glm::vec3)>& temperature,
                                         const std::function<float(glm::vec3)>& od = nullptr, double time_s = 0) {
  TemperatureGrid g;
  g.time_s = time_s;
  g.origin_m = {0, -5, 0};
  g.spacing_m = {4, 2, 1.5f};
  g.nx = 26, g.ny = 6, g.nz = 5;
  std::vector<float> d;
  for (int i = 0; i < g.nx; ++i)
    for (int j = 0; j < g.ny; ++j)
      for (int k = 0; k < g.nz; ++k) {
        g.values_c.push_back(temperature(g.Point(i, j, k)));
        if (od) d.push_back(od(g.Point(i, j, k)));
      }
  if (od) g.fields["optical_density"] = std::move(d);
  return g;
}

inline void ExpectVecNear(const glm::vec3& got, const glm::vec3& want, float tolerance = 1e-4f) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_NEAR(got.z, want.z, tolerance);
}

}  // namespace ts::render::testing
