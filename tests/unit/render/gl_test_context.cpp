#include "gl_test_context.h"

#include <chrono>
#include <cstdlib>
#include <thread>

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

// The description of GLFW's last error, for the failure message.
std::string& LastGlfwError() {
  static std::string error;
  return error;
}

// Under a parallel test run, Xvfb now and then refuses a connection for a moment (glfwInit failed
// 3 times in three repeated whole-suite runs at ctest -j4, about 2,400 render test runs): worth a
// few retries, since a failed context fails the test.
constexpr int kInitTries = 20;
constexpr auto kInitRetryAfter = std::chrono::milliseconds(100);

SharedContext Make() {
  SharedContext shared;
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    shared.error = "DISPLAY is not set: the render tests need an X server with OpenGL 3.3 "
                   "(run under Xvfb: Xvfb :77 -screen 0 1280x1024x24 & export DISPLAY=:77)";
    return shared;
  }
  glfwSetErrorCallback([](int, const char* description) { LastGlfwError() = description ? description : ""; });
  bool initialised = false;
  for (int attempt = 0; attempt < kInitTries && !initialised; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(kInitRetryAfter);
    initialised = glfwInit() == GLFW_TRUE;
  }
  if (!initialised) {
    shared.error = std::string("glfwInit failed on DISPLAY=") + display + " " + std::to_string(kInitTries) +
                   " times: " + LastGlfwError();
    return shared;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  shared.window = glfwCreateWindow(64, 64, "render_tests", nullptr, nullptr);
  if (shared.window == nullptr) {
    shared.error = std::string("no OpenGL 3.3 core context on DISPLAY=") + display + ": " + LastGlfwError();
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
