// Internal: collects flat quads (position, normal, surface id) for the opaque scene pieces and
// uploads them as one mesh with the layout of the "tunnel" vertex stage.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::render {

// Surface ids, as tunnel.vert and the fragment stages read them.
inline constexpr float kSurfaceRoad = 0.0f;
inline constexpr float kSurfaceWall = 1.0f;
inline constexpr float kSurfaceCeiling = 2.0f;
inline constexpr float kSurfaceBoxSide = 3.0f;
inline constexpr float kSurfaceBoxTop = 4.0f;

class SurfaceGeometry {
 public:
  // Adds the quad a-b-c-d (in order around its edge) facing `normal`.
  void AddQuad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
               const glm::vec3& normal, float surface);
  Result<std::unique_ptr<Mesh>> Upload(Renderer& renderer) const;

 private:
  std::vector<float> positions_, normals_, surfaces_;
  std::vector<std::uint32_t> indices_;
};

}  // namespace ts::render
