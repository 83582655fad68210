#include "window_viewpoints.h"

#include <chrono>
#include <utility>

#include "session_camera.h"

namespace ts::viewer {

ViewpointBook::ViewpointBook(const ViewerOptions& options, const std::string& experiment,
                             const std::filesystem::path& folder)
    : path_(options.viewpoints ? std::filesystem::path(*options.viewpoints) : DefaultViewpointsFile(experiment)),
      tour_path_(folder / ("tour-" + experiment + ".json")) {
  auto read = ReadViewpoints(path_, experiment);
  if (read.ok()) {
    viewpoints_ = std::move(*read);
  } else {
    viewpoints_.experiment = experiment;
    note_ = read.status().message();
  }
}

std::optional<double> ViewpointBook::Apply(const ViewpointActions& a, render::Camera& camera, double t_s, float near_m,
                                           float far_m) {
  const glm::vec3 look_at = camera.position() + kLookAtDistance * camera.Forward();
  std::optional<double> seek;
  if (a.save_slot) {
    viewpoints_.slots[static_cast<std::size_t>(*a.save_slot) - 1] = Viewpoint{camera.position(), look_at, t_s};
    Status saved = WriteViewpoints(viewpoints_, path_);
    note_ = saved.ok() ? "viewpoint " + std::to_string(*a.save_slot) + " saved to " + path_.string() : saved.message();
  }
  if (a.recall_slot) {
    if (const auto& v = viewpoints_.slots[static_cast<std::size_t>(*a.recall_slot) - 1]) {
      camera = render::Camera::LookingAt(v->position, v->look_at);
      camera.set_clip(near_m, far_m);
      seek = v->t_s;
      note_ = "viewpoint " + std::to_string(*a.recall_slot);
    } else {
      note_ = "viewpoint " + std::to_string(*a.recall_slot) + " is empty (Ctrl+" +
              std::to_string(*a.recall_slot) + " saves it)";
    }
  }
  if (a.add_tour_key) {
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    tour_.Add(wall_s, t_s, camera.position(), look_at);
    note_ = "tour keyframe " + std::to_string(tour_.size());
  }
  if (a.write_tour) {
    Status written = WriteTour(tour_.tour(), tour_path_);
    note_ = written.ok() ? "tour of " + std::to_string(tour_.size()) + " keyframes written to " + tour_path_.string()
                         : written.message();
  }
  return seek;
}

}  // namespace ts::viewer
