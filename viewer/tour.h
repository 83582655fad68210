// Camera tours: a movie's camera path and experiment times, read from a JSON file
//   {"fps": 30, "keyframes": [{"at_s": 0, "t_s": 120, "position": [x, y, z], "look_at": [x, y, z]}, ...]}
// with `at_s` the movie's time (strictly increasing, from any start), `t_s` the experiment's.
// Between keyframes, position and look_at follow a Catmull-Rom spline through them (the ends
// repeated) and t_s runs linearly. The movie has round(duration * fps) + 1 frames, at_s = first +
// i / fps, both ends included. Plain values, thread-safe.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::viewer {

struct TourKeyframe {
  double at_s = 0, t_s = 0;
  glm::vec3 position{0.0f}, look_at{1.0f, 0.0f, 0.0f};
};

struct TourPose {
  glm::vec3 position{0.0f}, look_at{1.0f, 0.0f, 0.0f};
  double t_s = 0;
};

struct Tour {
  double fps = 30;
  std::vector<TourKeyframe> keyframes;  // at least one

  int frame_count() const;
  // The pose of frame `i` (0 .. frame_count() - 1).
  TourPose Frame(int i) const;
  // The pose at movie time `at_s`, held at the ends outside the keyframes.
  TourPose At(double at_s) const;
};

// Parses `text`; errors are kInvalidArgument "NAME: keyframes[2].position: ..." naming the field
// (or, for text that is not JSON, "NAME: not a JSON object: LINE:COLUMN: ..."). fps must lie in
// (0, 240].
Result<Tour> ParseTour(std::string_view text, const std::string& name);
// Reads and parses a file; kIoError naming it when it cannot be read.
Result<Tour> ReadTour(const std::filesystem::path& path);

// The --benchmark tour: 10 s at 30 fps from the upstream portal along the tunnel, weaving across
// it, past the fire, over experiment times [t0, t1] (the hot phase held inside [start_s, end_s]).
Tour BenchmarkTour(const render::TunnelScene& scene, double start_s, double end_s);

}  // namespace ts::viewer
