// Internal: a linked GLSL program built from a ShaderSpec. Attributes are bound to locations in
// the spec's order; after linking, the declared and the active attributes and uniforms must match
// exactly. Compile and link failures carry the GL info log and the numbered source.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "gl_api.h"
#include "ts/render/renderer.h"

namespace ts::render::gl {

class GlProgram final : public ShaderProgram {
 public:
  static Result<std::unique_ptr<GlProgram>> Create(const ShaderSpec& spec);
  ~GlProgram() override;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  const ShaderSpec& spec() const override { return spec_; }
  GLuint id() const { return id_; }

  void SetUniform(std::string_view name, int value) override;
  void SetUniform(std::string_view name, float value) override;
  void SetUniform(std::string_view name, const glm::vec3& value) override;
  void SetUniform(std::string_view name, const glm::mat4& value) override;
  void SetUniform(std::string_view name, std::span<const glm::vec3> values) override;
  void SetUniform(std::string_view name, std::span<const float> values) override;

 private:
  GlProgram(ShaderSpec spec, GLuint id) : spec_(std::move(spec)), id_(id) {}
  // Binds the program; -1 for a name the spec does not declare.
  GLint Use(std::string_view name);

  ShaderSpec spec_;
  GLuint id_ = 0;
  std::map<std::string, GLint, std::less<>> uniforms_;
};

}  // namespace ts::render::gl
