// The window's saved viewpoints and the tour being flown (Ctrl+digit saves, digit recalls, K adds
// a tour keyframe, J writes the tour; the viewpoint panel asks the same): done on the camera (and,
// for a recall, the clock) and written to their files (viewpoints.h, tour_writer.h).
//
// Ownership: owns the viewpoints and the tour; the files are written at each save. Not thread-safe:
// the main thread. Failure: a file that cannot be read or written is a note (note()), not an error.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "options.h"
#include "tour_writer.h"
#include "ts/render/camera.h"
#include "viewpoint_panel.h"
#include "viewpoints.h"

namespace ts::viewer {

class ViewpointBook {
 public:
  // The slots of --viewpoints (or the experiment's default file); the tour is written into `folder`.
  ViewpointBook(const ViewerOptions& options, const std::string& experiment, const std::filesystem::path& folder);
  const Viewpoints& viewpoints() const { return viewpoints_; }
  std::size_t tour_keys() const { return tour_.size(); }
  const std::string& note() const { return note_; }

  // Applies `a`; a recall moves `camera` and returns the time to seek to.
  std::optional<double> Apply(const ViewpointActions& a, render::Camera& camera, double t_s, float near_m, float far_m);

 private:
  std::filesystem::path path_, tour_path_;
  Viewpoints viewpoints_;
  TourRecorder tour_;
  std::string note_;
};

}  // namespace ts::viewer
