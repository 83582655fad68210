// The renderer's backend-neutral interface (the Polyscope split): scene pieces create programs,
// meshes and render targets through a Renderer and draw with them; only the backend (gl/) knows
// which graphics API is live.
//
// Ownership: objects created by a Renderer belong to the caller and must be destroyed before the
// Renderer and while its graphics context is still current. A Renderer accepts only objects it
// created itself.
// Thread-safety: none. A Renderer and everything it created are used from the one thread on which
// its context is current.
// Failure: creation and drawing return Status; nothing throws.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/shader_spec.h"
#include "ts/status.h"

namespace ts::render {

class ShaderProgram {
 public:
  virtual ~ShaderProgram() = default;
  virtual const ShaderSpec& spec() const = 0;
  // Setting a uniform the spec does not declare is ignored (the spec is the contract).
  virtual void SetUniform(std::string_view name, int value) = 0;
  virtual void SetUniform(std::string_view name, float value) = 0;
  virtual void SetUniform(std::string_view name, const glm::vec3& value) = 0;
  virtual void SetUniform(std::string_view name, const glm::mat4& value) = 0;
  virtual void SetUniform(std::string_view name, std::span<const glm::vec3> values) = 0;
  virtual void SetUniform(std::string_view name, std::span<const float> values) = 0;
};

// A vertex attribute of a mesh: `components` floats per vertex.
struct VertexAttribute {
  std::string name;
  int components = 1;
};

// Indexed triangles; one tightly packed float buffer per attribute.
class Mesh {
 public:
  virtual ~Mesh() = default;
  virtual std::size_t vertex_count() const = 0;
  // Replaces the values of attribute `name`: vertex_count() * components floats.
  // kInvalidArgument for an unknown name or a wrong size.
  virtual Status SetAttribute(std::string_view name, std::span<const float> values) = 0;
  // Replaces the triangle list (three indices per triangle, each < vertex_count()).
  virtual Status SetTriangles(std::span<const std::uint32_t> indices) = 0;
};

// RGBA8 pixels, top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// An offscreen colour + depth buffer of a fixed size; its colour can be sampled as a texture
// (BindTargetTexture), bilinearly filtered.
class RenderTarget {
 public:
  virtual ~RenderTarget() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
};

// How a draw's colour combines with what is there.
enum class Blend {
  kNone,
  // Source alpha over what is there; alpha accumulates coverage, so a read-back is opaque.
  kOver,
  // Into a transparent layer cleared to (0, 0, 0, 1): colour as kOver (so it is premultiplied over
  // black), alpha keeps the transmittance, times (1 - source alpha) each draw.
  kLayer,
  // Such a layer put over what is there: colour + transmittance * what is there; alpha kept.
  kComposite,
  // Glowing (flames): the source's colour is premultiplied light added to what is there, which it
  // also covers by its alpha: colour = source + (1 - source alpha) * what is there. Covering a
  // little keeps the hue: pure addition saturates red first and turns orange over a light
  // background yellow, olive once smoke dims it. kGlow onto the picture keeps its alpha; kGlowLayer
  // into a kLayer layer multiplies the transmittance by (1 - source alpha).
  kGlow,
  kGlowLayer,
};

// A rectangle of pixels of the bound target, origin at the bottom left (OpenGL's window
// coordinates).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool operator==(const PixelRect&) const = default;
};

struct DrawState {
  bool depth_test = true;
  bool depth_write = true;
  Blend blend = Blend::kNone;
  bool cull_back_faces = false;
  std::optional<PixelRect> scissor;  // set: only these pixels are drawn
};

// Where drawing goes now: a target, or the window's framebuffer (target null) of that size.
struct Binding {
  RenderTarget* target = nullptr;
  int width = 0, height = 0;
};

class Renderer {
 public:
  virtual ~Renderer() = default;

  // Compiles and links `spec`. On failure the Status carries the compiler's log and the failing
  // stage's source with numbered lines.
  virtual Result<std::unique_ptr<ShaderProgram>> CreateProgram(const ShaderSpec& spec) = 0;
  // One of the built-in shaders (shader_spec.h), compiled and linked.
  Result<std::unique_ptr<ShaderProgram>> CreateBuiltinProgram(BuiltinShader which) {
    auto spec = BuiltinShaderSpec(which);
    if (!spec.ok()) return spec.status();
    return CreateProgram(*spec);
  }
  virtual Result<std::unique_ptr<Mesh>> CreateMesh(std::span<const VertexAttribute> layout,
                                                   std::size_t vertex_count) = 0;
  virtual Result<std::unique_ptr<RenderTarget>> CreateTarget(int width, int height) = 0;

  // Directs drawing to `target` (viewport = its size), or to the window's own framebuffer.
  virtual void BindTarget(RenderTarget& target) = 0;
  virtual void BindWindow(int width, int height) = 0;
  virtual Binding bound() const = 0;
  void Rebind(const Binding& binding) {
    binding.target != nullptr ? BindTarget(*binding.target) : BindWindow(binding.width, binding.height);
  }
  // Copies the depth buffer of `from` into `to`, scaled to its size (nearest sample), and leaves
  // `to` bound. kUnavailable when the two depth formats differ (a window of another format).
  virtual Status CopyDepth(const Binding& from, RenderTarget& to) = 0;
  // Samples `target`'s colour on texture unit `unit` (0..7) for the draws that follow.
  virtual void BindTargetTexture(RenderTarget& target, int unit) = 0;
  // Waits until every draw issued so far has finished (for timing passes).
  virtual void Finish() = 0;
  virtual void Clear(const glm::vec3& colour) = 0;
  // Draws `mesh` with `program`; kInvalidArgument when the mesh lacks an attribute the program
  // declares.
  virtual Status Draw(ShaderProgram& program, Mesh& mesh, const DrawState& state) = 0;
  // Draws only the triangles [first_triangle, first_triangle + triangle_count) of `mesh` (clamped
  // to its triangle list): how sorted transparent pieces interleave with other draws.
  virtual Status DrawRange(ShaderProgram& program, Mesh& mesh, const DrawState& state, std::size_t first_triangle,
                           std::size_t triangle_count) = 0;
  // Waits for drawing to finish and reads `target` back.
  virtual Result<Image> ReadPixels(RenderTarget& target) = 0;
};

}  // namespace ts::render
