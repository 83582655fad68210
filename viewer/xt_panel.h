// The window's x–t panel of the smoke front (issue 18, key X): asks the server for the front
// (AnalysisWorker, so that drawing never waits), draws the picture of xt_plot.h as a texture in a
// Dear ImGui window with the playhead and the camera's x on it, lets the field and level be
// changed, and saves the panel (PNG) with the front and arrivals (CSV) under var/. A click in the
// plot asks the caller to seek to that time and move the camera to that x.
//
// Render thread only, between ImGui::NewFrame and ImGui::Render, with the window's OpenGL context
// current (the texture).
// Failure: the server's error (e.g. a server without the front request) is shown in the panel.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "panel_layout.h"
#include "ts/render/gl/gl_image_texture.h"
#include "xt_option.h"
#include "xt_plot.h"
#include "xt_queries.h"

namespace ts::viewer {

struct XtActions {
  std::optional<double> seek_s;      // a click: seek playback there
  std::optional<double> camera_x_m;  // and move the camera to that x
};

class XtPanel {
 public:
  // `shown`: --front (the panel opens with it); `temperature_range`: the experiment's display range;
  // `ignition_s`: its ignition, for the saved CSV's second clock.
  XtPanel(AnalysisWorker& worker, std::string experiment, double ignition_s, const std::optional<FrontOption>& shown,
          std::optional<std::pair<double, double>> temperature_range, float ui_scale);

  bool open() const { return open_; }
  // Key X. The first opening asks the server.
  void Toggle();

  // The panel in `box` (nothing when closed or the box is empty).
  XtActions Draw(const PanelBox& box, double time_s, double camera_x_m);

 private:
  void Ask();
  Status Save();
  // Rebuilds the picture for `answer` at `width` x `height` when either changed, then the marks.
  Status Refresh(const FrontAnswer& answer, int width, int height, const XtMarks& marks);

  AnalysisWorker& worker_;
  const std::string experiment_;
  const double ignition_s_;
  const std::optional<std::pair<double, double>> temperature_range_;
  const render::BitmapFont font_;
  FrontOption option_;
  bool open_ = false;
  std::uint64_t asked_ = 0;
  // The picture on the texture: of which answer, at which size, with which marks (in pixels).
  std::shared_ptr<const FrontAnswer> drawn_;
  XtLayout layout_;
  render::Image base_, marked_;
  std::pair<int, int> marks_px_{-1, -1};
  render::gl::ImageTexture texture_;
  std::string note_;
};

}  // namespace ts::viewer
