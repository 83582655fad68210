// The split view in a window and on a wall tile (compare_app.h). The window: A's panels (status,
// timeline, cross-section, effects, sensors) drive as in the single view, the keys move A's camera
// and clock, B follows both; G switches side by side and stacked, Ctrl+D the difference section
// (D alone steps right, as always); the picked sensor is compared in the "sensor A vs B" panel. A
// wall tile: fullscreen, no GUI, the session's clock and presenter camera (compare_wall.h).
// Render thread; each returns when the window is closed (Esc).
#pragma once

#include "compare_session.h"
#include "options.h"
#include "session.h"
#include "ts/status.h"

namespace ts::viewer {

Status RunCompareWindow(Session& a, CompareSession& b, const ViewerOptions& options);
Status RunCompareWall(Session& a, CompareSession& b, const ViewerOptions& options);

}  // namespace ts::viewer
