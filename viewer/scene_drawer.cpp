#include "scene_drawer.h"

#include "playback.h"

namespace ts::viewer {

Result<bool> SceneDrawer::Update(SceneStream& stream, double t_s) {
  auto pair = stream.PairAt(t_s);
  if (pair && (pair->before != before_ || pair->after != after_)) {
    TS_RETURN_IF_ERROR(scene_.SetKeyframes(pair->before->grid, pair->after->grid));
    before_ = pair->before;
    after_ = pair->after;
    // The scene's section followed the new pair, or was cleared when the pair lacks its field.
    section_shown_ = section_shown_ && scene_.colour_bar() != nullptr;
  }
  if (section_ && !section_shown_ && before_) section_shown_ = scene_.SetCrossSection(section_).ok();
  return before_ != nullptr;
}

void SceneDrawer::WantSection(std::optional<render::CrossSectionSpec> spec) {
  section_ = std::move(spec);
  // Cleared first: a section of another field must not stay up while this one waits for its field.
  (void)scene_.SetCrossSection(std::nullopt);
  section_shown_ = section_ && before_ && scene_.SetCrossSection(section_).ok();
}

Status SceneDrawer::Draw(const render::Camera& camera, float aspect, double t_s) {
  float mix = 0;
  if (before_) mix = MixBetween(before_->grid.time_s, after_->grid.time_s, t_s);
  return scene_.Draw(camera, aspect, mix, static_cast<float>(t_s));
}

}  // namespace ts::viewer
