#include "surface_geometry.h"

#include <array>

namespace ts::render {

void SurfaceGeometry::AddQuad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                              const glm::vec3& d, const glm::vec3& normal, float surface) {
  const auto first = static_cast<std::uint32_t>(surfaces_.size());
  for (const glm::vec3& p : {a, b, c, d}) {
    positions_.insert(positions_.end(), {p.x, p.y, p.z});
    normals_.insert(normals_.end(), {normal.x, normal.y, normal.z});
    surfaces_.push_back(surface);
  }
  indices_.insert(indices_.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
}

Result<std::unique_ptr<Mesh>> SurfaceGeometry::Upload(Renderer& renderer) const {
  const std::array<VertexAttribute, 3> layout = {
      VertexAttribute{"a_position", 3}, VertexAttribute{"a_normal", 3}, VertexAttribute{"a_surface", 1}};
  auto mesh = renderer.CreateMesh(layout, surfaces_.size());
  if (!mesh.ok()) return mesh.status();
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_position", positions_));
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_normal", normals_));
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_surface", surfaces_));
  TS_RETURN_IF_ERROR((*mesh)->SetTriangles(indices_));
  return std::move(*mesh);
}

}  // namespace ts::render
