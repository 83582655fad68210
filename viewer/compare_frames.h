// The split view's drawing: one renderer, two scenes (A's and B's tunnels, each at its own scale),
// each drawn into a render target of its half's size (compare_layout.h), then both copied into the
// whole picture: a target of the full size (offscreen, which is then read back) or the window
// (render::gl::CopyColourInto). Each half is a whole picture of its own: its own aspect, its own
// fast-path volume layer.
//
// Ownership: the Renderer must outlive the SplitFrames. Not thread-safe: the render thread.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "compare_layout.h"
#include "options.h"
#include "scene_drawer.h"
#include "scene_stream.h"
#include "ts/render/camera.h"
#include "ts/render/renderer.h"
#include "ts/render/scene.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::viewer {

enum class Half { kA = 0, kB = 1 };

class SplitFrames {
 public:
  static Result<std::unique_ptr<SplitFrames>> Create(render::Renderer& renderer, const render::TunnelScene& a,
                                                     const render::TunnelScene& b);
  ~SplitFrames();
  SplitFrames(const SplitFrames&) = delete;
  SplitFrames& operator=(const SplitFrames&) = delete;

  // The picture's size and where the halves lie in it (SplitPicture; a wall tile showing one
  // experiment gives both the whole picture and draws one); the targets are made again when either
  // changes. `offscreen`: the halves are put together in a full-size target of their own (whole()).
  Status Layout(int width, int height, const SplitBoxes& boxes, bool offscreen);
  const SplitBoxes& boxes() const { return boxes_; }
  float Aspect(Half half) const;

  render::Scene& scene(Half half) { return *scenes_[Index(half)]; }
  SceneDrawer& drawer(Half half) { return *drawers_[Index(half)]; }

  // Binds `stream`'s pair around `t_s` (SceneDrawer::Update) and draws `half` from `camera` into its
  // target. Returns whether a pair is bound.
  Result<bool> Draw(Half half, SceneStream& stream, double t_s, const render::Camera& camera);
  // Both halves into the whole picture, left bound for the overlay drawn next: the full-size
  // target (offscreen) or, without one, the window's framebuffer (the Layout size, in pixels).
  // `only`: just that half (a wall tile showing one experiment).
  Status Compose(std::optional<Half> only = std::nullopt);
  // The full-size target Compose draws into offscreen, made by Layout when `offscreen`.
  render::RenderTarget* whole() { return whole_.get(); }

 private:
  SplitFrames(render::Renderer& renderer) : renderer_(renderer) {}
  static std::size_t Index(Half half) { return static_cast<std::size_t>(half); }
  render::Renderer& renderer_;
  std::array<std::unique_ptr<render::Scene>, 2> scenes_;
  std::array<std::unique_ptr<SceneDrawer>, 2> drawers_;
  std::array<std::unique_ptr<render::RenderTarget>, 2> targets_;
  std::unique_ptr<render::RenderTarget> whole_;
  int width_ = 0, height_ = 0;
  SplitBoxes boxes_;
};

}  // namespace ts::viewer
