#include "wall_app.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "camera_control.h"
#include "gl_context.h"
#include "scene_drawer.h"
#include "ts/render/gl/gl_renderer.h"
#include "ts/render/scene.h"

namespace ts::viewer {
Status RunWall(Session& session, const ViewerOptions& options) {
  auto context =
      CreateWallContext("tunnelsight wall " + std::to_string(options.tile.x) + "," + std::to_string(options.tile.y));
  if (!context.ok()) return context.status();
  GLFWwindow* window = (*context)->window();
  auto renderer = render::gl::CreateGlRenderer();
  if (!renderer.ok()) return renderer.status();
  auto scene = render::Scene::Create(**renderer, session.scene);
  if (!scene.ok()) return scene.status();
  (*scene)->set_options(RenderOptionsOf(options));
  SceneDrawer drawer(**scene);
  SceneStream& stream = *session.stream;
  const render::Camera own = InitialCamera(options, session.scene);
  while (glfwWindowShouldClose(window) == GLFW_FALSE) {
    glfwPollEvents();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (width > 0 && height > 0) {
      const double t_s = stream.TimeNow();
      auto bound = drawer.Update(stream, t_s);
      if (!bound.ok()) return bound.status();
      const render::Camera camera = SessionCamera(options, stream, session.scene, width, height, own);
      (*renderer)->BindWindow(width, height);
      TS_RETURN_IF_ERROR(drawer.Draw(camera, static_cast<float>(width) / static_cast<float>(height), t_s));
    }
    glfwSwapBuffers(window);
  }
  return Status::Ok();
}

}  // namespace ts::viewer
