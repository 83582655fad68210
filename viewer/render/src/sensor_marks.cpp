#include "ts/render/sensor_marks.h"

#include "surface_geometry.h"
#include "ts/render/tunnel_mesh.h"

namespace ts::render {
namespace {

// Surface ids markers.frag colours: a sensor, the picked sensor.
constexpr float kSurfaceSensor = 10.0f;
constexpr float kSurfacePicked = 11.0f;

void AddBox(SurfaceGeometry& geometry, const glm::vec3& c, float edge, float surface) {
  const float h = 0.5f * edge;
  const glm::vec3 lo = c - glm::vec3(h), hi = c + glm::vec3(h);
  geometry.AddQuad({lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {0, 0, 1}, surface);
  geometry.AddQuad({lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}, {0, 0, -1}, surface);
  geometry.AddQuad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}, {0, -1, 0}, surface);
  geometry.AddQuad({lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {0, 1, 0}, surface);
  geometry.AddQuad({lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}, {-1, 0, 0}, surface);
  geometry.AddQuad({hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}, {1, 0, 0}, surface);
}

}  // namespace

Result<std::unique_ptr<SensorMarks>> SensorMarks::Create(Renderer& renderer) {
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kMarkers);
  if (!program.ok()) return program.status();
  std::unique_ptr<SensorMarks> marks(new SensorMarks());
  marks->program_ = std::move(*program);
  return marks;
}

Status SensorMarks::Set(Renderer& renderer, std::span<const glm::vec3> positions, int picked, float length_scale) {
  mesh_.reset();
  if (positions.empty()) return Status::Ok();
  SurfaceGeometry geometry;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const bool is_picked = static_cast<int>(i) == picked;
    AddBox(geometry, positions[i], (is_picked ? kPickedSensorBoxM : kSensorBoxM) * length_scale,
           is_picked ? kSurfacePicked : kSurfaceSensor);
  }
  auto mesh = geometry.Upload(renderer);
  if (!mesh.ok()) return mesh.status();
  mesh_ = std::move(*mesh);
  return Status::Ok();
}

Status SensorMarks::Draw(Renderer& renderer, const FrameContext& frame) {
  if (mesh_ == nullptr) return Status::Ok();
  program_->SetUniform("u_view_projection", frame.view_projection);
  program_->SetUniform("u_camera_position", frame.camera_position);
  program_->SetUniform("u_background", TunnelMesh::BackgroundColour());
  // Closed boxes wound counter-clockwise from outside: the back faces are never seen, and culling
  // them halves the triangles a CPU rasterizer sets up for thousands of sensors.
  DrawState state;
  state.cull_back_faces = true;
  return renderer.Draw(*program_, *mesh_, state);
}

}  // namespace ts::render
