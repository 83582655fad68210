#include "gl_mesh.h"

#include <string>

namespace ts::render::gl {

Result<std::unique_ptr<GlMesh>> GlMesh::Create(std::span<const VertexAttribute> layout,
                                               std::size_t vertex_count) {
  if (vertex_count == 0) return Status::InvalidArgument("a mesh needs at least one vertex");
  std::unique_ptr<GlMesh> mesh(new GlMesh());
  mesh->vertex_count_ = vertex_count;
  glGenVertexArrays(1, &mesh->vao_);
  glGenBuffers(1, &mesh->indices_);
  for (const VertexAttribute& attribute : layout) {
    if (attribute.components < 1 || attribute.components > 4) {
      return Status::InvalidArgument("attribute '" + attribute.name + "': 1 to 4 components, got " +
                                     std::to_string(attribute.components));
    }
    Buffer buffer{attribute, 0, false};
    glGenBuffers(1, &buffer.id);
    mesh->buffers_.push_back(buffer);
  }
  // The index buffer binding is part of the vertex array's state.
  glBindVertexArray(mesh->vao_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh->indices_);
  glBindVertexArray(0);
  if (std::string errors = TakeGlErrors(); !errors.empty()) {
    return Status::Internal("creating a mesh: GL error " + errors);
  }
  return mesh;
}

GlMesh::~GlMesh() {
  for (const Buffer& buffer : buffers_) glDeleteBuffers(1, &buffer.id);
  glDeleteBuffers(1, &indices_);
  glDeleteVertexArrays(1, &vao_);
}

Status GlMesh::SetAttribute(std::string_view name, std::span<const float> values) {
  for (Buffer& buffer : buffers_) {
    if (buffer.attribute.name != name) continue;
    const std::size_t want = vertex_count_ * static_cast<std::size_t>(buffer.attribute.components);
    if (values.size() != want) {
      return Status::InvalidArgument("attribute '" + std::string(name) + "': " + std::to_string(values.size()) +
                                     " floats given, " + std::to_string(want) + " expected");
    }
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(values.size_bytes()), values.data(), GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    buffer.filled = true;
    return Status::Ok();
  }
  return Status::InvalidArgument("the mesh has no attribute '" + std::string(name) + "'");
}

Status GlMesh::SetTriangles(std::span<const std::uint32_t> indices) {
  if (indices.size() % 3 != 0) {
    return Status::InvalidArgument(std::to_string(indices.size()) + " indices do not make whole triangles");
  }
  for (std::uint32_t index : indices) {
    if (index >= vertex_count_) {
      return Status::InvalidArgument("index " + std::to_string(index) + " is not below the vertex count " +
                                     std::to_string(vertex_count_));
    }
  }
  glBindVertexArray(vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size_bytes()), indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  index_count_ = static_cast<GLsizei>(indices.size());
  return Status::Ok();
}

Status GlMesh::BindFor(const GlProgram& program) {
  glBindVertexArray(vao_);
  if (wired_for_ == &program && wired_program_id_ == program.id()) return Status::Ok();
  const auto& wanted = program.spec().attributes;
  for (std::size_t location = 0; location < wanted.size(); ++location) {
    const Buffer* found = nullptr;
    for (const Buffer& buffer : buffers_) {
      if (buffer.attribute.name == wanted[location]) found = &buffer;
    }
    if (found == nullptr || !found->filled) {
      glBindVertexArray(0);
      wired_for_ = nullptr;
      return Status::InvalidArgument("shader '" + program.spec().name + "' needs attribute '" + wanted[location] +
                                     "', which the mesh " + (found ? "has not been given" : "lacks"));
    }
    const auto at = static_cast<GLuint>(location);
    glBindBuffer(GL_ARRAY_BUFFER, found->id);
    glEnableVertexAttribArray(at);
    glVertexAttribPointer(at, found->attribute.components, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  // Locations a program wired earlier may still be enabled.
  for (std::size_t location = wanted.size(); location < enabled_; ++location) {
    glDisableVertexAttribArray(static_cast<GLuint>(location));
  }
  enabled_ = wanted.size();
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  wired_for_ = &program;
  wired_program_id_ = program.id();
  return Status::Ok();
}

}  // namespace ts::render::gl
