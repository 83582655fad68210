#include <string>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "ts/render/shader_spec.h"

namespace ts::render {
namespace {

using testing::GlTest;

ShaderSpec MinimalSpec(std::string fragment_source) {
  return ShaderSpec{"minimal",
                    {"minimal.vert",
                     "#version 330 core\nin vec3 a_position;\nvoid main() { gl_Position = vec4(a_position, 1.0); }\n"},
                    {"minimal.frag", std::move(fragment_source)},
                    {"a_position"},
                    {"u_colour"}};
}

const char* kGoodFragment =
    "#version 330 core\nuniform vec3 u_colour;\nout vec4 o_colour;\nvoid main() { o_colour = vec4(u_colour, 1.0); }\n";

TEST(ShaderSpecTest, NumberSourceLinesCountsFromOne) {
  EXPECT_EQ(NumberSourceLines("a\nb\n"), "   1 | a\n   2 | b\n");
  EXPECT_EQ(NumberSourceLines("a\n\nc"), "   1 | a\n   2 | \n   3 | c\n");
}

TEST(ShaderSpecTest, EveryBuiltinShaderHasEmbeddedSourcesWithIncludesExpanded) {
  for (BuiltinShader which : AllBuiltinShaders()) {
    auto spec = BuiltinShaderSpec(which);
    ASSERT_TRUE(spec.ok()) << spec.status().ToString();
    for (const ShaderStage* stage : {&spec->vertex, &spec->fragment}) {
      EXPECT_NE(stage->source.find("#version 330 core"), std::string::npos) << stage->file;
      EXPECT_EQ(stage->source.find("#include"), std::string::npos) << stage->file;
    }
  }
  auto tunnel = BuiltinShaderSpec(BuiltinShader::kTunnel);
  ASSERT_TRUE(tunnel.ok());
  EXPECT_NE(tunnel->fragment.source.find("vec3 TunnelLight(vec3 p, vec3 n)"), std::string::npos);
}

TEST(ShaderSpecTest, AnIncludedFileIsPutInPlaceOfItsLine) {
  auto noise = EmbeddedShaderSource("noise.glsl");
  ASSERT_TRUE(noise.ok());
  auto expanded = ExpandShaderIncludes("x.frag", "#version 330 core\n#include \"noise.glsl\"\nvoid main() {}\n");
  ASSERT_TRUE(expanded.ok()) << expanded.status().ToString();
  EXPECT_EQ(*expanded, "#version 330 core\n" + std::string(*noise) + "void main() {}\n");
}

TEST(ShaderSpecTest, AnUnknownIncludeNamesTheFileAndLine) {
  auto expanded = ExpandShaderIncludes("x.frag", "#version 330 core\n\n#include \"nope.glsl\"\n");
  ASSERT_FALSE(expanded.ok());
  EXPECT_EQ(expanded.status().code(), StatusCode::kNotFound);
  EXPECT_NE(expanded.status().message().find("x.frag:3"), std::string::npos) << expanded.status().ToString();
  EXPECT_NE(expanded.status().message().find("nope.glsl"), std::string::npos) << expanded.status().ToString();
  EXPECT_EQ(ExpandShaderIncludes("x.frag", "#include \"noise.glsl\n").status().code(), StatusCode::kInvalidArgument);
}

TEST(ShaderSpecTest, ADefineGoesIntoBothStages) {
  auto spec = BuiltinShaderSpec(BuiltinShader::kTunnel);
  ASSERT_TRUE(spec.ok());
  auto specialised = Specialise(std::move(*spec), "TS_VERTEX_LIGHT", {});
  ASSERT_TRUE(specialised.ok());
  EXPECT_TRUE(specialised->vertex.source.starts_with("#version 330 core\n#define TS_VERTEX_LIGHT\n"));
  EXPECT_TRUE(specialised->fragment.source.starts_with("#version 330 core\n#define TS_VERTEX_LIGHT\n"));
  EXPECT_EQ(specialised->name, "tunnel (TS_VERTEX_LIGHT)");
}

TEST(ShaderSpecTest, UnknownEmbeddedFileIsNotFound) {
  EXPECT_EQ(EmbeddedShaderSource("nope.frag").status().code(), StatusCode::kNotFound);
}

class ShaderProgramTest : public GlTest {};

TEST_F(ShaderProgramTest, EveryBuiltinShaderCompilesAndLinks) {
  for (BuiltinShader which : AllBuiltinShaders()) {
    auto spec = BuiltinShaderSpec(which);
    ASSERT_TRUE(spec.ok());
    auto program = renderer().CreateProgram(*spec);
    EXPECT_TRUE(program.ok()) << program.status().ToString();
  }
}

TEST_F(ShaderProgramTest, MinimalProgramLinks) {
  auto program = renderer().CreateProgram(MinimalSpec(kGoodFragment));
  EXPECT_TRUE(program.ok()) << program.status().ToString();
}

TEST_F(ShaderProgramTest, BrokenShaderReportsLogAndNumberedSource) {
  auto program = renderer().CreateProgram(MinimalSpec(
      "#version 330 core\nuniform vec3 u_colour;\nout vec4 o_colour;\nvoid main() { o_colour = vec4(u_colour, 1.0) }\n"));
  ASSERT_FALSE(program.ok());
  const std::string message = program.status().message();
  EXPECT_NE(message.find("minimal.frag failed to compile"), std::string::npos) << message;
  EXPECT_NE(message.find("error"), std::string::npos) << message;  // the compiler's own log
  EXPECT_NE(message.find("   4 | void main() { o_colour = vec4(u_colour, 1.0) }"), std::string::npos) << message;
}

TEST_F(ShaderProgramTest, DeclaredUniformMissingFromSourceIsRejected) {
  ShaderSpec spec = MinimalSpec(kGoodFragment);
  spec.uniforms.push_back("u_not_there");
  auto program = renderer().CreateProgram(spec);
  ASSERT_FALSE(program.ok());
  EXPECT_NE(program.status().message().find("u_not_there"), std::string::npos) << program.status().ToString();
}

TEST_F(ShaderProgramTest, UndeclaredActiveUniformIsRejected) {
  ShaderSpec spec = MinimalSpec(kGoodFragment);
  spec.uniforms.clear();
  auto program = renderer().CreateProgram(spec);
  ASSERT_FALSE(program.ok());
  EXPECT_NE(program.status().message().find("missing from the spec: u_colour"), std::string::npos)
      << program.status().ToString();
}

}  // namespace
}  // namespace ts::render
