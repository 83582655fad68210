#include "scene_drawer.h"

#include "playback.h"

namespace ts::viewer {

Result<bool> SceneDrawer::Update(SceneStream& stream, double t_s) {
  auto pair = stream.PairAt(t_s);
  if (pair && (pair->before != before_ || pair->after != after_)) {
    TS_RETURN_IF_ERROR(scene_.SetKeyframes(pair->before->grid, pair->after->grid));
    before_ = pair->before;
    after_ = pair->after;
  }
  return before_ != nullptr;
}

Status SceneDrawer::Draw(const render::Camera& camera, float aspect, double t_s) {
  float mix = 0;
  if (before_) mix = MixBetween(before_->grid.time_s, after_->grid.time_s, t_s);
  return scene_.Draw(camera, aspect, mix, static_cast<float>(t_s));
}

}  // namespace ts::viewer
