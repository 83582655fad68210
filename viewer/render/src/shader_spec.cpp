#include "ts/render/shader_spec.h"

#include <fmt/format.h>

#include <array>
#include <iterator>
#include <string>

#include "shaders.h"

namespace ts::render {
namespace {

constexpr std::array kBuiltins = {BuiltinShader::kTunnel,       BuiltinShader::kFireBox,   BuiltinShader::kSmoke,
                                   BuiltinShader::kFlame,        BuiltinShader::kCrossSection,
                                   BuiltinShader::kParticles,    BuiltinShader::kComposite, BuiltinShader::kMarkers};

struct BuiltinDecl {
  const char* name;
  const char* vertex_file;
  const char* fragment_file;
  std::vector<std::string> attributes;
  std::vector<std::string> uniforms;
};

BuiltinDecl Declaration(BuiltinShader which) {
  switch (which) {
    case BuiltinShader::kTunnel:
      return {"tunnel", "tunnel.vert", "tunnel.frag", {"a_position", "a_normal", "a_surface"},
              {"u_view_projection", "u_tunnel_size", "u_lamp_count", "u_lamp_positions", "u_lamp_intensity",
               "u_fire_position", "u_fire_glow", "u_fire_downstream", "u_camera_position", "u_background"}};
    case BuiltinShader::kFireBox:
      // Shares the tunnel's vertex stage: same attributes, its own material.
      return {"fire_box", "tunnel.vert", "fire_box.frag", {"a_position", "a_normal", "a_surface"},
              {"u_view_projection", "u_time_s", "u_fire_glow", "u_box_lo", "u_box_hi"}};
    case BuiltinShader::kSmoke:
      return {"smoke", "smoke.vert", "smoke.frag", {"a_position", "a_temp0", "a_temp1", "a_ext0", "a_ext1"},
              {"u_view_projection", "u_mix", "u_offset_x", "u_lamp_count", "u_lamp_positions", "u_lamp_intensity",
               "u_fire_position", "u_fire_light", "u_fire_reach", "u_fire_temperature_c", "u_slice_spacing",
               "u_depth_scale", "u_extinction_scale", "u_tunnel_size", "u_time_s", "u_camera_position",
               "u_fire_box_lo", "u_fire_box_hi", "u_ambient_c", "u_flow", "u_section_normal",
               "u_section_position"}};
    case BuiltinShader::kFlame:
      // The smoke slices' meshes, their own emissive pass (Blend::kGlow).
      return {"flame", "flame.vert", "flame.frag", {"a_position", "a_temp0", "a_temp1"},
              {"u_view_projection", "u_mix", "u_offset_x", "u_fire_temperature_c", "u_display_max_c",
               "u_slice_spacing", "u_depth_scale", "u_tunnel_size", "u_time_s", "u_flame_scale", "u_emission",
               "u_fire_box_lo", "u_fire_box_hi", "u_ambient_c"}};
    case BuiltinShader::kCrossSection:
      return {"cross_section", "cross_section.vert", "cross_section.frag",
              {"a_position", "a_value0", "a_value1", "a_error0", "a_error1", "a_nearest"},
              {"u_view_projection", "u_mix", "u_scale", "u_lo", "u_hi", "u_threshold", "u_nearest_step"}};
    case BuiltinShader::kParticles:
      return {"particles", "particles.vert", "particles.frag", {"a_centre", "a_corner", "a_alpha", "a_direction"},
              {"u_view_projection", "u_camera_position", "u_size_m", "u_time_s", "u_tunnel_size", "u_emission"}};
    case BuiltinShader::kComposite:
      return {"composite", "composite.vert", "composite.frag", {"a_position"}, {"u_layer"}};
    case BuiltinShader::kMarkers:
      // Shares the tunnel's vertex stage: the surface id carries the marker's metre. Self-lit, so
      // the normal is not read.
      return {"markers", "tunnel.vert", "markers.frag", {"a_position", "a_surface"},
              {"u_view_projection", "u_camera_position", "u_background", "u_length_scale"}};
  }
  return {};
}

// `source` (the embedded file `file`) with each line `#include "name"` replaced by the embedded
// file `name`, itself expanded (at most kMaxIncludeDepth deep, so that a cycle ends in an error).
// Textual, before the GLSL preprocessor: an included file guards itself with #ifndef.
constexpr int kMaxIncludeDepth = 4;

Result<std::string> ExpandIncludes(std::string_view file, std::string_view source, int depth) {
  std::string out;
  out.reserve(source.size());
  int line_number = 0;
  std::size_t start = 0;
  while (start < source.size()) {
    std::size_t end = source.find('\n', start);
    if (end == std::string_view::npos) end = source.size();
    const std::string_view line = source.substr(start, end - start);
    ++line_number;
    start = end + 1;
    constexpr std::string_view kDirective = "#include \"";
    if (!line.starts_with(kDirective)) {
      out.append(line);
      out += '\n';
      continue;
    }
    const std::string where = std::string(file) + ":" + std::to_string(line_number);
    const std::size_t close = line.find('"', kDirective.size());
    if (close == std::string_view::npos) return Status::InvalidArgument(where + ": #include without a closing quote");
    const std::string_view name = line.substr(kDirective.size(), close - kDirective.size());
    if (depth >= kMaxIncludeDepth) {
      return Status::InvalidArgument(where + ": #include \"" + std::string(name) + "\" nested more than " +
                                     std::to_string(kMaxIncludeDepth) + " deep (a cycle?)");
    }
    auto included = EmbeddedShaderSource(name);
    if (!included.ok()) return Status::NotFound(where + ": " + included.status().message());
    auto expanded = ExpandIncludes(name, *included, depth + 1);
    if (!expanded.ok()) return expanded.status();
    out += *expanded;
  }
  return out;
}

Result<ShaderStage> BuiltinStage(const char* file) {
  auto source = EmbeddedShaderSource(file);
  if (!source.ok()) return source.status();
  auto expanded = ExpandIncludes(file, *source, 0);
  if (!expanded.ok()) return expanded.status();
  return ShaderStage{file, std::move(*expanded)};
}

}  // namespace

Result<std::string> ExpandShaderIncludes(std::string_view file, std::string_view source) {
  return ExpandIncludes(file, source, 0);
}

std::span<const BuiltinShader> AllBuiltinShaders() { return kBuiltins; }

Result<std::string_view> EmbeddedShaderSource(std::string_view file) {
  for (const auto& embedded : ts::shaders::Files()) {
    if (embedded.name == file) return embedded.data;
  }
  return Status::NotFound("no embedded shader file '" + std::string(file) + "'");
}

Result<ShaderSpec> BuiltinShaderSpec(BuiltinShader which) {
  BuiltinDecl decl = Declaration(which);
  if (decl.name == nullptr) return Status::Internal("unknown built-in shader");
  auto vertex = BuiltinStage(decl.vertex_file);
  if (!vertex.ok()) return vertex.status();
  auto fragment = BuiltinStage(decl.fragment_file);
  if (!fragment.ok()) return fragment.status();
  return ShaderSpec{decl.name, std::move(*vertex), std::move(*fragment), std::move(decl.attributes),
                    std::move(decl.uniforms)};
}

Result<ShaderSpec> Specialise(ShaderSpec spec, const std::string& define, std::span<const std::string_view> inactive) {
  for (ShaderStage* stage : {&spec.vertex, &spec.fragment}) {
    std::string& source = stage->source;
    const std::size_t line_end = source.find('\n');
    if (!source.starts_with("#version") || line_end == std::string::npos) {
      return Status::InvalidArgument(stage->file + ": no #version line to put '#define " + define + "' after");
    }
    source.insert(line_end + 1, "#define " + define + "\n");
  }
  spec.name += " (" + define + ")";
  for (std::string_view name : inactive) {
    std::erase(spec.attributes, name);
    std::erase(spec.uniforms, name);
  }
  return spec;
}

std::string NumberSourceLines(std::string_view source) {
  std::string out;
  int line = 1;
  std::size_t start = 0;
  while (start <= source.size()) {
    std::size_t end = source.find('\n', start);
    if (end == std::string_view::npos) end = source.size();
    if (start == source.size() && end == start) break;  // no empty line after a final newline
    fmt::format_to(std::back_inserter(out), "{:4} | ", line++);
    out.append(source.substr(start, end - start));
    out += '\n';
    start = end + 1;
  }
  return out;
}

}  // namespace ts::render
