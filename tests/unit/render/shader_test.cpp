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

TEST(ShaderSpecTest, EveryBuiltinShaderHasEmbeddedSources) {
  for (BuiltinShader which : AllBuiltinShaders()) {
    auto spec = BuiltinShaderSpec(which);
    ASSERT_TRUE(spec.ok()) << spec.status().ToString();
    EXPECT_NE(spec->vertex.source.find("#version 330 core"), std::string::npos) << spec->vertex.file;
    EXPECT_NE(spec->fragment.source.find("#version 330 core"), std::string::npos) << spec->fragment.file;
  }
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
