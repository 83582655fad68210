#include "gl_context.h"

#include <cstdlib>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace ts::viewer {
namespace {

class GlfwContext final : public GlContext {
 public:
  explicit GlfwContext(GLFWwindow* window) : window_(window) {}
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  GLFWwindow* window() const override { return window_; }

 private:
  GLFWwindow* window_;
};

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  GLFWwindow* window() const override { return nullptr; }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

std::string GlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description != nullptr ? description : "unknown GLFW error";
}

}  // namespace

bool HasDisplay() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (display != nullptr && *display != '\0') || (wayland != nullptr && *wayland != '\0');
}

namespace {

// A GLFW window with an OpenGL 3.3 core context: of `width` x `height`, or over the whole primary
// monitor at its own mode when `fullscreen`.
Result<std::unique_ptr<GlContext>> CreateGlfwContext(int width, int height, const std::string& title, bool visible,
                                                     bool fullscreen) {
  if (glfwInit() != GLFW_TRUE) return Status::Unavailable("cannot open a window: " + GlfwError());
  GLFWmonitor* monitor = fullscreen ? glfwGetPrimaryMonitor() : nullptr;
  if (fullscreen) {
    const GLFWvidmode* mode = monitor != nullptr ? glfwGetVideoMode(monitor) : nullptr;
    if (mode == nullptr) {
      glfwTerminate();
      return Status::Unavailable("no monitor to go fullscreen on: " + GlfwError());
    }
    width = mode->width, height = mode->height;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), monitor, nullptr);
  if (window == nullptr) {
    std::string error = GlfwError();
    glfwTerminate();
    return Status::Unavailable("no OpenGL 3.3 core window: " + error);
  }
  glfwMakeContextCurrent(window);
  return std::unique_ptr<GlContext>(new GlfwContext(window));
}

}  // namespace

Result<std::unique_ptr<GlContext>> CreateWindowContext(int width, int height, const std::string& title,
                                                       bool visible) {
  return CreateGlfwContext(width, height, title, visible, /*fullscreen=*/false);
}

Result<std::unique_ptr<GlContext>> CreateFullscreenContext(const std::string& title) {
  return CreateGlfwContext(0, 0, title, /*visible=*/true, /*fullscreen=*/true);
}

Result<std::unique_ptr<GlContext>> CreateWallContext(const std::string& title) {
  auto context = CreateFullscreenContext(title);
  if (!context.ok()) return context.status();
  GLFWwindow* window = (*context)->window();
  glfwSwapInterval(1);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
    if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(w, GLFW_TRUE);
  });
  glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
  return context;
}

Result<std::unique_ptr<GlContext>> CreateHeadlessContext() {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay display = EGL_NO_DISPLAY;
  if (get_platform_display != nullptr) {
    display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  if (display == EGL_NO_DISPLAY) return Status::Unavailable("no headless EGL display (surfaceless platform)");
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    return Status::Unavailable("eglInitialize failed on the surfaceless platform");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    eglTerminate(display);
    return Status::Unavailable("EGL offers no desktop OpenGL");
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  // Rendering goes to framebuffer objects only, so no config or surface is needed
  // (EGL_KHR_no_config_context, EGL_KHR_surfaceless_context).
  EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return Status::Unavailable("no headless OpenGL 3.3 core context (EGL error " +
                               std::to_string(eglGetError()) + ")");
  }
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    return Status::Unavailable("cannot make the headless context current");
  }
  return std::unique_ptr<GlContext>(new EglContext(display, context));
}

}  // namespace ts::viewer
