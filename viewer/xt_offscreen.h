// The analysis panels in an offscreen frame (issue 18): --front draws the smoke front's x–t panel
// over the frame's bottom (--front-out also writes PREFIX.png, PREFIX.csv, PREFIX-arrivals.csv);
// --history-out writes the clicked point's history as CSV and plots its temperature over the
// frame's bottom right corner. The server is asked on an AnalysisWorker, waited for up to
// kAnalysisTimeout, as the click is.
// Failure: with --front-out or --history-out, the server's error (or no answer in time) is the
// result, after the panel showing it is drawn; with --front alone the panel shows it, told on
// `report`, and the frame is still written.
#pragma once

#include <array>
#include <chrono>
#include <filesystem>
#include <ostream>

#include "session.h"
#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::viewer {

inline constexpr std::chrono::seconds kAnalysisTimeout{120};

// With options.front or options.front_out: the panel drawn into `frame` (the playhead at `t_s`,
// the camera at `camera_x_m`), and the files of --front-out.
Status AddOffscreenFront(const Session& session, const ViewerOptions& options, double t_s, double camera_x_m,
                         render::Image& frame, std::ostream& report);

// With options.history_out: the history of `point_m` to that file, its plot drawn into `frame`.
Status AddOffscreenHistory(const Session& session, const ViewerOptions& options, const std::array<double, 3>& point_m,
                           double t_s, render::Image& frame, std::ostream& report);

}  // namespace ts::viewer
