// Rendering without a visible window: a hidden GLFW window under an X server (or a headless EGL
// context without one) drawing into a framebuffer object of the requested size, read back. One
// frame to a PNG, a camera tour to a movie (an MP4 through ffmpeg, or numbered PNGs), and the
// benchmark. Each blocks until done. Use from one thread.
#pragma once

#include <filesystem>
#include <ostream>

#include "options.h"
#include "session.h"
#include "tour.h"
#include "ts/status.h"

namespace ts::viewer {

// Renders `session`'s experiment at options.time_s (default: its start; in a shared session the
// time its clock shows) from InitialCamera (a wall tile: SessionCamera), at
// options.width x options.height, into the PNG `out`. With options.click, then asks the server for
// the visibility through that pixel (as a click in the window does) and writes to `report`
//   click PX,PY: from X,Y,Z direction DX,DY,DZ t=T: D m (REASON) end X,Y,Z
//   probe at X,Y,Z: temperature 312 °C (interpolated); CO 480 ppm ± 120 (measured); ...
// (the probe where the ray crosses --section, else just short of the sight line's end; "± error"
// with --uncertainty).
Status RenderOffscreen(Session& session, const ViewerOptions& options, const std::filesystem::path& out,
                       std::ostream& report);

// Renders every frame of `tour` at options.width x options.height into `out` (capture.h),
// writing a progress line to `progress` ("\r"-updated on a terminal, one line per 10% otherwise)
// and a closing line "OUT: N frames, WxH, S s".
Status RecordTour(Session& session, const ViewerOptions& options, const Tour& tour, const std::filesystem::path& out,
                  std::ostream& progress);

// Flies BenchmarkTour at options.width x options.height and writes, as the last line,
// "frame_ms mean=M p50=A p99=B fps=F": per frame the keyframe upload, the drawing and reading the
// pixels back (which waits for the GPU); waiting for the network is not counted (each frame's
// keyframe pair is fetched before its clock starts).
Status RunBenchmark(Session& session, const ViewerOptions& options, std::ostream& out);

}  // namespace ts::viewer
