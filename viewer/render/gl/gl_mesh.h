// Internal: a Mesh as a vertex array object with one buffer per attribute and an index buffer.
// The attribute pointers are (re)wired to a program's locations the first time it draws the mesh.
#pragma once

#include <memory>
#include <vector>

#include "gl_api.h"
#include "gl_program.h"
#include "ts/render/renderer.h"

namespace ts::render::gl {

class GlMesh final : public Mesh {
 public:
  static Result<std::unique_ptr<GlMesh>> Create(std::span<const VertexAttribute> layout,
                                                std::size_t vertex_count);
  ~GlMesh() override;
  GlMesh(const GlMesh&) = delete;
  GlMesh& operator=(const GlMesh&) = delete;

  std::size_t vertex_count() const override { return vertex_count_; }
  Status SetAttribute(std::string_view name, std::span<const float> values) override;
  Status SetTriangles(std::span<const std::uint32_t> indices) override;

  // Binds the vertex array wired for `program`. kInvalidArgument when the mesh lacks an attribute
  // the program declares.
  Status BindFor(const GlProgram& program);
  GLsizei index_count() const { return index_count_; }

 private:
  struct Buffer {
    VertexAttribute attribute;
    GLuint id = 0;
    bool filled = false;
  };
  GlMesh() = default;

  std::size_t vertex_count_ = 0;
  GLuint vao_ = 0;
  GLuint indices_ = 0;
  GLsizei index_count_ = 0;
  std::vector<Buffer> buffers_;
  const GlProgram* wired_for_ = nullptr;
  GLuint wired_program_id_ = 0;
  std::size_t enabled_ = 0;  // attribute locations 0..enabled_-1 are enabled
};

}  // namespace ts::render::gl
