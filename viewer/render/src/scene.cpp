#include "ts/render/scene.h"

#include <algorithm>

namespace ts::render {

Camera DefaultCamera(const TunnelScene& scene) {
  constexpr float kEyeHeight = 1.7f;
  const float x = std::min(5.0f, 0.5f * scene.tunnel_size_m.x);
  Camera camera = Camera::LookingAt({x, 0.0f, kEyeHeight},
                                    {scene.fire_base_centre_m.x, 0.0f, kEyeHeight});
  camera.set_clip(0.1f, std::max(1000.0f, 1.5f * scene.tunnel_size_m.x));
  return camera;
}

Result<std::unique_ptr<Scene>> Scene::Create(Renderer& renderer, const TunnelScene& scene) {
  std::unique_ptr<Scene> out(new Scene(renderer, scene));
  auto tunnel = TunnelMesh::Create(renderer, scene);
  if (!tunnel.ok()) return tunnel.status();
  auto fire_box = FireBox::Create(renderer, scene);
  if (!fire_box.ok()) return fire_box.status();
  auto smoke = SmokeSlices::Create(renderer, scene);
  if (!smoke.ok()) return smoke.status();
  out->tunnel_ = std::move(*tunnel);
  out->fire_box_ = std::move(*fire_box);
  out->smoke_ = std::move(*smoke);
  return out;
}

Status Scene::SetKeyframes(const TemperatureGrid& before, const TemperatureGrid& after) {
  return smoke_->SetKeyframes(renderer_, before, after);
}

void Scene::ClearKeyframes() { smoke_->Clear(); }

Status Scene::Draw(const Camera& camera, float aspect, float mix, float time_s) {
  FrameContext frame;
  frame.view_projection = camera.Projection(aspect) * camera.View();
  frame.camera_position = camera.position();
  frame.time_s = time_s;
  // The fire glows as hot as the gas over the fire source is, relative to the flame threshold.
  const float half_x = 0.5f * scene_.fire_size_m.x;
  const float hottest = smoke_->MaxTemperature(scene_.fire_base_centre_m.x - half_x,
                                               scene_.fire_base_centre_m.x + half_x, mix);
  const float span = std::max(scene_.fire_temperature_c - scene_.ambient_c, 1.0f);
  frame.fire_glow = std::clamp((hottest - scene_.ambient_c) / span, 0.0f, 1.0f);

  renderer_.Clear(TunnelMesh::BackgroundColour());
  TS_RETURN_IF_ERROR(tunnel_->Draw(renderer_, frame));
  TS_RETURN_IF_ERROR(fire_box_->Draw(renderer_, frame));
  return smoke_->Draw(renderer_, frame, mix);
}

}  // namespace ts::render
