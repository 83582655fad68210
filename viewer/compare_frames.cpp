#include "compare_frames.h"

#include "ts/render/gl/present.h"

namespace ts::viewer {

Result<std::unique_ptr<SplitFrames>> SplitFrames::Create(render::Renderer& renderer, const render::TunnelScene& a,
                                                         const render::TunnelScene& b) {
  std::unique_ptr<SplitFrames> frames(new SplitFrames(renderer));
  const render::TunnelScene* descriptions[] = {&a, &b};
  for (std::size_t i = 0; i < 2; ++i) {
    auto scene = render::Scene::Create(renderer, *descriptions[i]);
    if (!scene.ok()) return scene.status();
    frames->scenes_[i] = std::move(*scene);
    frames->drawers_[i] = std::make_unique<SceneDrawer>(*frames->scenes_[i]);
  }
  return frames;
}

// The drawers hold the scenes, the scenes and targets the renderer's objects: in that order.
SplitFrames::~SplitFrames() {
  for (auto& drawer : drawers_) drawer.reset();
  for (auto& target : targets_) target.reset();
  whole_.reset();
  for (auto& scene : scenes_) scene.reset();
}

namespace {

bool Same(const HalfBox& p, const HalfBox& q) {
  return p.x == q.x && p.y == q.y && p.width == q.width && p.height == q.height;
}

}  // namespace

Status SplitFrames::Layout(int width, int height, const SplitBoxes& boxes, bool offscreen) {
  if (width == width_ && height == height_ && Same(boxes.a, boxes_.a) && Same(boxes.b, boxes_.b) && targets_[0] &&
      offscreen == (whole_ != nullptr)) {
    return Status::Ok();
  }
  if (boxes.a.width < 1 || boxes.a.height < 1 || boxes.b.width < 1 || boxes.b.height < 1) {
    return Status::InvalidArgument("the split view needs a picture of at least 2x2 pixels");
  }
  boxes_ = boxes;
  const HalfBox* halves[] = {&boxes_.a, &boxes_.b};
  for (std::size_t i = 0; i < 2; ++i) {
    targets_[i].reset();
    auto target = renderer_.CreateTarget(halves[i]->width, halves[i]->height);
    if (!target.ok()) return target.status();
    targets_[i] = std::move(*target);
  }
  whole_.reset();
  if (offscreen) {
    auto whole = renderer_.CreateTarget(width, height);
    if (!whole.ok()) return whole.status();
    whole_ = std::move(*whole);
  }
  width_ = width, height_ = height;
  return Status::Ok();
}

float SplitFrames::Aspect(Half half) const {
  const HalfBox& box = half == Half::kA ? boxes_.a : boxes_.b;
  return box.height > 0 ? static_cast<float>(box.width) / static_cast<float>(box.height) : 1.0f;
}

Result<bool> SplitFrames::Draw(Half half, SceneStream& stream, double t_s, const render::Camera& camera) {
  if (!targets_[0]) return Status::Internal("SplitFrames::Draw before Layout");
  SceneDrawer& drawer = *drawers_[Index(half)];
  auto bound = drawer.Update(stream, t_s);
  if (!bound.ok()) return bound.status();
  renderer_.BindTarget(*targets_[Index(half)]);
  TS_RETURN_IF_ERROR(drawer.Draw(camera, Aspect(half), t_s));
  return *bound;
}

Status SplitFrames::Compose(std::optional<Half> only) {
  if (!targets_[0]) return Status::Internal("SplitFrames::Compose before Layout");
  if (only != Half::kB) {
    TS_RETURN_IF_ERROR(render::gl::CopyColourInto(*targets_[0], whole_.get(), boxes_.a.x, boxes_.a.y, width_, height_));
  }
  if (only != Half::kA) {
    TS_RETURN_IF_ERROR(render::gl::CopyColourInto(*targets_[1], whole_.get(), boxes_.b.x, boxes_.b.y, width_, height_));
  }
  if (whole_) {
    renderer_.BindTarget(*whole_);
  } else {
    renderer_.BindWindow(width_, height_);
  }
  return Status::Ok();
}

}  // namespace ts::viewer
