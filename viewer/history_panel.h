// The window's point history (issue 18, key H): the point the last click probed (the scene's
// click, queries.h ClickProbePoint) asked for its history of every field (AnalysisWorker, so that
// drawing never waits), one field plotted at a time (a chooser, temperature first) with the
// playhead, and saved as CSV (every field, a header with units) and PNG under var/.
//
// Render thread only, between ImGui::NewFrame and ImGui::Render, with the window's OpenGL context
// current (the texture).
// Failure: the server's error (e.g. a server without the history request) is shown in the panel.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "panel_layout.h"
#include "ts/render/gl/gl_image_texture.h"
#include "ts/render/plot_canvas.h"
#include "xt_queries.h"

namespace ts::viewer {

class HistoryPanel {
 public:
  // `ignition_s`: the experiment's ignition, for the saved CSV's second clock.
  HistoryPanel(AnalysisWorker& worker, std::string experiment, double ignition_s, float ui_scale);

  bool open() const { return open_; }
  void Toggle() { open_ = !open_; }
  // A clicked point: its history is asked for (and the panel opened).
  void AskAt(const std::array<double, 3>& point_m);

  void Draw(const PanelBox& box, double time_s);

 private:
  Status Save();

  AnalysisWorker& worker_;
  const std::string experiment_;
  const double ignition_s_;
  const render::BitmapFont font_;
  bool open_ = false;
  std::uint64_t asked_ = 0;
  std::size_t field_ = 0;  // in the answer's fields
  // The picture on the texture: of which answer, field, size and playhead column.
  std::shared_ptr<const HistoryAnswer> drawn_;
  std::size_t drawn_field_ = 0;
  int drawn_w_ = 0, drawn_h_ = 0, drawn_time_px_ = -1;
  render::Image picture_;
  render::gl::ImageTexture texture_;
  std::string note_;
};

}  // namespace ts::viewer
