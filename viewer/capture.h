// Where rendered frames go: a screenshot PNG, a numbered PNG sequence, or an MP4 encoded by an
// ffmpeg child process reading raw RGBA frames from a pipe (H.264, yuv420p, so any player opens it).
//
// Ownership: a FrameSink owns its files and its ffmpeg process; Finish (or the destructor, which
// cannot report) closes the pipe and waits for ffmpeg. Not thread-safe: one thread writes.
// Failure: kIoError naming the file, or ffmpeg's exit status; SIGPIPE is ignored once an MP4 sink
// is opened so that an ffmpeg that died is an error, not the viewer's end.
#pragma once

#include <filesystem>
#include <memory>

#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::viewer {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // REQUIRES: the image has the size the sink was opened with.
  virtual Status Write(const render::Image& image) = 0;
  virtual Status Finish() = 0;
  virtual int frames() const = 0;
};

// `out` ending in .mp4: through ffmpeg at `fps` (width and height even: H.264 in yuv420p needs
// it); anything else is a folder that receives frame-000000.png, frame-000001.png, ...
Result<std::unique_ptr<FrameSink>> OpenFrameSink(const std::filesystem::path& out, int width, int height, double fps);

// Writes `image` to the first free `folder`/screenshot-NNNN.png and returns that path.
Result<std::filesystem::path> WriteScreenshot(const render::Image& image, const std::filesystem::path& folder);

}  // namespace ts::viewer
