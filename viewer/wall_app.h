// The viewer as one tile of a video wall (--session NAME --wall COLSxROWS --tile C,R [--bezel PX]):
// fullscreen on the primary monitor, the session's clock and presenter camera through the tile's
// part of the wall's frustum, no GUI chrome (no ImGui, no HUD). Esc quits. When the server goes
// away the last frame stays up and SceneStream says so on stderr and reconnects.
// Blocks until the window closes; use from the main thread.
#pragma once

#include "options.h"
#include "session.h"
#include "ts/status.h"

namespace ts::viewer {

// REQUIRES: options.wall and options.session.
Status RunWall(Session& session, const ViewerOptions& options);

}  // namespace ts::viewer
