// The interactive viewer: a GLFW window with the scene, seed-style camera keys, real-time playback
// fed by a background KeyframeFetcher, and a small Dear ImGui HUD. Returns when the window closes.
// Use from the main thread (GLFW requires it).
#pragma once

#include "options.h"
#include "session.h"
#include "ts/status.h"

namespace ts::viewer {

Status RunWindow(Session& session, const ViewerOptions& options);

}  // namespace ts::viewer
