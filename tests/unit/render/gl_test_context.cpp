#include "gl_test_context.h"

#include <cstdlib>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ts/render/gl/gl_renderer.h"

namespace ts::render::testing {
namespace {

struct SharedContext {
  GLFWwindow* window = nullptr;
  std::unique_ptr<Renderer> renderer;
  std::string error;
};

SharedContext Make() {
  SharedContext shared;
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    shared.error = "DISPLAY is not set: the render tests need an X server with OpenGL 3.3 "
                   "(run under Xvfb: Xvfb :77 -screen 0 1280x1024x24 & export DISPLAY=:77)";
    return shared;
  }
  if (glfwInit() != GLFW_TRUE) {
    shared.error = std::string("glfwInit failed on DISPLAY=") + display;
    return shared;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  shared.window = glfwCreateWindow(64, 64, "render_tests", nullptr, nullptr);
  if (shared.window == nullptr) {
    shared.error = std::string("no OpenGL 3.3 core context on DISPLAY=") + display;
    return shared;
  }
  glfwMakeContextCurrent(shared.window);
  auto renderer = gl::CreateGlRenderer();
  if (!renderer.ok()) {
    shared.error = renderer.status().ToString();
    return shared;
  }
  shared.renderer = std::move(*renderer);
  return shared;
}

}  // namespace

Renderer* SharedRenderer(std::string* error) {
  // Made once and kept until exit: GL objects of every test die before the context does, because
  // each test owns and destroys its own.
  static SharedContext shared = Make();
  if (shared.renderer == nullptr && error != nullptr) *error = shared.error;
  return shared.renderer.get();
}

}  // namespace ts::render::testing
