// The window's screenshots (F12) and recording (R): the scene drawn a second time into a render
// target of the window's size and read back (ts_render reads targets, not the window), without the
// HUD; a screenshot goes to kWindowOutputFolder, a recording to the file it was made with.
//
// Ownership: a WindowCapture refers to the renderer (which must outlive it) and owns its target and
// its FrameSink (capture.h). Not thread-safe: the main thread, with the GL context current.
// Failure: a frame sink that cannot open, write or finish is a note (note()), not an error, and the
// recording stops; only a target that cannot be made or read is an error.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "capture.h"
#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::viewer {

// Where the window writes its screenshots and tours.
inline constexpr const char* kWindowOutputFolder = "var";
// What a window recording is encoded at.
inline constexpr double kRecordFps = 30;

class WindowCapture {
 public:
  WindowCapture(render::Renderer& renderer, std::filesystem::path recording)
      : renderer_(renderer), recording_path_(std::move(recording)) {}

  bool recording() const { return sink_ != nullptr; }
  const std::string& note() const { return note_; }

  Status ToggleRecording(int width, int height) {
    if (sink_) return StopRecording();
    auto sink = OpenFrameSink(recording_path_, width, height, kRecordFps);
    if (!sink.ok()) {
      note_ = sink.status().message();
      return Status::Ok();
    }
    sink_ = std::move(*sink);
    note_ = "recording to " + recording_path_.string();
    return Status::Ok();
  }

  // Draws with `draw` into the capture target and takes the frame where it is wanted.
  template <typename DrawFn>
  Status Capture(int width, int height, bool screenshot, DrawFn&& draw) {
    if (!screenshot && !sink_) return Status::Ok();
    if (sink_ && (width != record_width_ || height != record_height_) && record_width_ != 0) {
      note_ = "the window changed size: recording stopped";
      return StopRecording();
    }
    if (!target_ || target_->width() != width || target_->height() != height) {
      auto target = renderer_.CreateTarget(width, height);
      if (!target.ok()) return target.status();
      target_ = std::move(*target);
    }
    renderer_.BindTarget(*target_);
    TS_RETURN_IF_ERROR(draw());
    auto image = renderer_.ReadPixels(*target_);
    if (!image.ok()) return image.status();
    if (screenshot) {
      auto path = WriteScreenshot(*image, kWindowOutputFolder);
      note_ = path.ok() ? "screenshot " + path->string() : path.status().message();
    }
    if (sink_) {
      record_width_ = width, record_height_ = height;
      if (Status s = sink_->Write(*image); !s.ok()) {
        note_ = s.message();
        sink_.reset();
      }
    }
    return Status::Ok();
  }

  Status StopRecording() {
    if (!sink_) return Status::Ok();
    Status finished = sink_->Finish();
    note_ = finished.ok() ? recording_path_.string() + ": " + std::to_string(sink_->frames()) + " frames"
                          : finished.message();
    sink_.reset();
    record_width_ = record_height_ = 0;
    return Status::Ok();
  }

 private:
  render::Renderer& renderer_;
  std::filesystem::path recording_path_;
  std::unique_ptr<render::RenderTarget> target_;
  std::unique_ptr<FrameSink> sink_;
  int record_width_ = 0, record_height_ = 0;
  std::string note_;
};

}  // namespace ts::viewer
