// The split view rendered without a visible window (compare_app.h says what it writes). Use from
// one thread.
#pragma once

#include <filesystem>
#include <ostream>

#include "compare_session.h"
#include "options.h"
#include "session.h"
#include "ts/status.h"

namespace ts::viewer {

Status RenderCompareOffscreen(Session& a, CompareSession& b, const ViewerOptions& options,
                              const std::filesystem::path& out, std::ostream& report);

// A's time an offscreen frame (or a wall tile) shows: options.time_s, or in a shared session the
// time its clock shows (a lead given --time has moved it there and shows that).
double OffscreenTimeA(const Session& a, const ViewerOptions& options);

}  // namespace ts::viewer
