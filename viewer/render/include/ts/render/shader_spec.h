// Shader programs as data: each program names its two GLSL stages (sources embedded from shaders/
// at build time) and declares the attributes and uniforms it uses. A backend binds the attributes
// to locations 0..n-1 in the declared order and, after linking, checks that every declared name is
// active, so a spec and its GLSL cannot drift apart silently.
//
// Plain values; the functions are thread-safe (they read only the embedded, immutable sources).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ts/status.h"

namespace ts::render {

struct ShaderStage {
  std::string file;    // e.g. "smoke.frag": names the stage in error messages
  std::string source;  // GLSL
};

struct ShaderSpec {
  std::string name;  // e.g. "smoke"
  ShaderStage vertex;
  ShaderStage fragment;
  std::vector<std::string> attributes;  // location i = attributes[i]
  std::vector<std::string> uniforms;    // arrays by their base name ("u_lamp_positions")
};

// The programs the scene pieces use.
enum class BuiltinShader { kTunnel, kFireBox, kSmoke, kFlame, kCrossSection, kParticles, kComposite, kMarkers };

std::span<const BuiltinShader> AllBuiltinShaders();

// The spec of a built-in program with its embedded sources, their #include lines expanded
// (ExpandShaderIncludes). kNotFound when a stage's file was not embedded (a build mistake).
Result<ShaderSpec> BuiltinShaderSpec(BuiltinShader which);

// `source`, the embedded file `file`, with every line `#include "name"` replaced by the embedded
// file `name`, expanded in turn (GLSL 3.30 has no #include; the pieces two stages share, such as
// the tunnel's lighting, live in one .glsl file). Textual, before the GLSL preprocessor, so a file
// included twice guards itself with #ifndef. kNotFound naming "file:line" for an unknown file,
// kInvalidArgument for a malformed line or nesting over 4 deep.
Result<std::string> ExpandShaderIncludes(std::string_view file, std::string_view source);

// `spec` specialised: `define` ("TS_SURFACE 1") #defined in both stages after the #version line,
// " (define)" added to its name, and the attributes and uniforms the specialised program no
// longer reads (`inactive`) left out of its interface. kInvalidArgument when a stage has no
// #version line.
Result<ShaderSpec> Specialise(ShaderSpec spec, const std::string& define, std::span<const std::string_view> inactive);

// The embedded file `file` ("smoke.vert"); kNotFound when there is none.
Result<std::string_view> EmbeddedShaderSource(std::string_view file);

// `source` with each line prefixed by its 1-based number ("   7 | ..."), as shader compilers count
// lines, so that a log's "0:7(12): error" can be read against it.
std::string NumberSourceLines(std::string_view source);

}  // namespace ts::render
