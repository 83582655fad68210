#include "gl_program.h"

#include <algorithm>
#include <iterator>
#include <set>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

namespace ts::render::gl {
namespace {

std::string ShaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

std::string ProgramLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

Result<GLuint> Compile(const std::string& program_name, GLenum type, const ShaderStage& stage) {
  GLuint shader = glCreateShader(type);
  if (shader == 0) return Status::Internal("glCreateShader failed for " + stage.file);
  const char* text = stage.source.c_str();
  const auto length = static_cast<GLint>(stage.source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = ShaderLog(shader);
    glDeleteShader(shader);
    return Status::InvalidArgument("shader '" + program_name + "': " + stage.file + " failed to compile:\n" +
                                   log + "\n" + stage.file + ":\n" + NumberSourceLines(stage.source));
  }
  return shader;
}

// The names of the program's active attributes or uniforms, arrays by their base name.
std::set<std::string> ActiveNames(GLuint program, bool attributes) {
  GLint count = 0, max_length = 0;
  glGetProgramiv(program, attributes ? GL_ACTIVE_ATTRIBUTES : GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, attributes ? GL_ACTIVE_ATTRIBUTE_MAX_LENGTH : GL_ACTIVE_UNIFORM_MAX_LENGTH,
                 &max_length);
  std::set<std::string> names;
  std::vector<char> buffer(static_cast<std::size_t>(std::max(max_length, 1)) + 1);
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    if (attributes) {
      glGetActiveAttrib(program, static_cast<GLuint>(i), static_cast<GLsizei>(buffer.size()), &length, &size,
                        &type, buffer.data());
    } else {
      glGetActiveUniform(program, static_cast<GLuint>(i), static_cast<GLsizei>(buffer.size()), &length, &size,
                         &type, buffer.data());
    }
    std::string name(buffer.data(), static_cast<std::size_t>(length));
    if (name.ends_with("[0]")) name.resize(name.size() - 3);
    if (!name.starts_with("gl_")) names.insert(name);
  }
  return names;
}

std::string Join(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Declared and active names must agree, both ways.
Status CheckInterface(const ShaderSpec& spec, GLuint program) {
  for (bool attributes : {true, false}) {
    const auto& declared_list = attributes ? spec.attributes : spec.uniforms;
    std::set<std::string> declared(declared_list.begin(), declared_list.end());
    std::set<std::string> active = ActiveNames(program, attributes);
    std::set<std::string> missing, undeclared;
    std::set_difference(declared.begin(), declared.end(), active.begin(), active.end(),
                        std::inserter(missing, missing.end()));
    std::set_difference(active.begin(), active.end(), declared.begin(), declared.end(),
                        std::inserter(undeclared, undeclared.end()));
    const char* what = attributes ? "attribute" : "uniform";
    if (!missing.empty()) {
      return Status::InvalidArgument("shader '" + spec.name + "': declared " + what + "(s) not active in " +
                                     spec.vertex.file + "/" + spec.fragment.file + ": " + Join(missing));
    }
    if (!undeclared.empty()) {
      return Status::InvalidArgument("shader '" + spec.name + "': active " + what + "(s) missing from the spec: " +
                                     Join(undeclared));
    }
  }
  return Status::Ok();
}

}  // namespace

Result<std::unique_ptr<GlProgram>> GlProgram::Create(const ShaderSpec& spec) {
  auto vertex = Compile(spec.name, GL_VERTEX_SHADER, spec.vertex);
  if (!vertex.ok()) return vertex.status();
  auto fragment = Compile(spec.name, GL_FRAGMENT_SHADER, spec.fragment);
  if (!fragment.ok()) {
    glDeleteShader(*vertex);
    return fragment.status();
  }
  GLuint id = glCreateProgram();
  glAttachShader(id, *vertex);
  glAttachShader(id, *fragment);
  for (std::size_t i = 0; i < spec.attributes.size(); ++i) {
    glBindAttribLocation(id, static_cast<GLuint>(i), spec.attributes[i].c_str());
  }
  glBindFragDataLocation(id, 0, "o_colour");
  glLinkProgram(id);
  glDetachShader(id, *vertex);
  glDetachShader(id, *fragment);
  glDeleteShader(*vertex);
  glDeleteShader(*fragment);
  // From here the program is owned, so every failure path below releases it.
  std::unique_ptr<GlProgram> program(new GlProgram(spec, id));
  GLint ok = GL_FALSE;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    return Status::InvalidArgument("shader '" + spec.name + "' failed to link:\n" + ProgramLog(id) + "\n" +
                                   spec.vertex.file + ":\n" + NumberSourceLines(spec.vertex.source) + "\n" +
                                   spec.fragment.file + ":\n" + NumberSourceLines(spec.fragment.source));
  }
  TS_RETURN_IF_ERROR(CheckInterface(spec, id));
  for (const auto& name : spec.uniforms) {
    program->uniforms_[name] = glGetUniformLocation(id, name.c_str());
  }
  if (std::string errors = TakeGlErrors(); !errors.empty()) {
    return Status::Internal("shader '" + spec.name + "': GL error " + errors);
  }
  return program;
}

GlProgram::~GlProgram() { glDeleteProgram(id_); }

GLint GlProgram::Use(std::string_view name) {
  auto it = uniforms_.find(name);
  if (it == uniforms_.end()) return -1;
  glUseProgram(id_);
  return it->second;
}

void GlProgram::SetUniform(std::string_view name, int value) {
  if (GLint at = Use(name); at >= 0) glUniform1i(at, value);
}

void GlProgram::SetUniform(std::string_view name, float value) {
  if (GLint at = Use(name); at >= 0) glUniform1f(at, value);
}

void GlProgram::SetUniform(std::string_view name, const glm::vec3& value) {
  if (GLint at = Use(name); at >= 0) glUniform3fv(at, 1, glm::value_ptr(value));
}

void GlProgram::SetUniform(std::string_view name, const glm::mat4& value) {
  if (GLint at = Use(name); at >= 0) glUniformMatrix4fv(at, 1, GL_FALSE, glm::value_ptr(value));
}

void GlProgram::SetUniform(std::string_view name, std::span<const glm::vec3> values) {
  if (values.empty()) return;
  if (GLint at = Use(name); at >= 0) {
    glUniform3fv(at, static_cast<GLsizei>(values.size()), glm::value_ptr(values.front()));
  }
}

void GlProgram::SetUniform(std::string_view name, std::span<const float> values) {
  if (values.empty()) return;
  if (GLint at = Use(name); at >= 0) glUniform1fv(at, static_cast<GLsizei>(values.size()), values.data());
}

}  // namespace ts::render::gl
