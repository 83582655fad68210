// Saving the tour one flies (tour.h's format, read back by ParseTour): TourRecorder collects a
// keyframe each time it is asked (the K key), at_s the wall-clock seconds since the first one,
// and TourJson / WriteTour write it. Plain values; WriteTour replaces the file whole (written to
// a temporary file beside it, then renamed). Not thread-safe: one thread records.
#pragma once

#include <filesystem>
#include <string>

#include "tour.h"
#include "ts/status.h"

namespace ts::viewer {

// `tour` as JSON. Positions are written with the digits that read back to the same floats, so
// ParseTour gives back equal keyframes.
std::string TourJson(const Tour& tour);

// Writes TourJson(tour) to `path` (its folder made when missing). kIoError naming the file.
// kInvalidArgument when the tour has no keyframes.
Status WriteTour(const Tour& tour, const std::filesystem::path& path);

// Writes `text` to `path` whole: a temporary file beside it, then renamed over it.
Status WriteFileWhole(const std::filesystem::path& path, const std::string& text);

class TourRecorder {
 public:
  explicit TourRecorder(double fps = 30) { tour_.fps = fps; }
  // Adds the camera at `position` looking at `look_at` at experiment time `t_s`, reached at movie
  // time `wall_s` (any clock's seconds; the first keyframe is at_s 0). A keyframe closer than one
  // frame to the one before is put one frame after it, so at_s keeps increasing.
  void Add(double wall_s, double t_s, const glm::vec3& position, const glm::vec3& look_at);
  const Tour& tour() const { return tour_; }
  std::size_t size() const { return tour_.keyframes.size(); }
  void Clear() { tour_.keyframes.clear(); }

 private:
  Tour tour_;
  double first_wall_s_ = 0;
};

}  // namespace ts::viewer
