// The analysis panels' text font: Dear ImGui's default (ProggyClean, Latin-1, so "°C" shows) at
// the window's UI size, rasterised on the CPU into a render::BitmapFont, so that the plots drawn
// on a render::PlotCanvas read like the rest of the window. Needs no ImGui context or OpenGL.
// Thread-safe (no shared state; each call builds its own atlas).
#pragma once

#include "ts/render/plot_canvas.h"

namespace ts::viewer {

// The font at 13 x `ui_scale` pixels (ImGui's default size on a screen of that content scale).
render::BitmapFont PanelFont(float ui_scale);

}  // namespace ts::viewer
