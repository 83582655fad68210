// The interactive viewer: a GLFW window with the scene played by the server's clock (SceneStream),
// seed-style arrow keys plus WASD and mouse look, clicks that ask the server for the visibility
// that way (and the values at the clicked point), the walk's dose with its band, U for the
// uncertainty view, the Dear ImGui HUD and timeline (hud.h), F12 screenshots and R
// recording (capture.h). Returns when the window closes. Use from the main thread (GLFW needs it).
#pragma once

#include "options.h"
#include "session.h"
#include "ts/status.h"

namespace ts::viewer {

Status RunWindow(Session& session, const ViewerOptions& options);

}  // namespace ts::viewer
