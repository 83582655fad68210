// The viewer's command line:
//   tunnelsight-viewer --server HOST:PORT [--experiment NAME] [--size WxH] [--time T]
//                      [--camera X,Y,Z] [--look-at X,Y,Z] [--offscreen] [--out FILE.png]
// Parsing only: nothing is connected or opened here. Thread-safe (no state).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "ts/status.h"

namespace ts::viewer {

struct ViewerOptions {
  std::string server;                     // "HOST:PORT", as given
  std::optional<std::string> experiment;  // absent: the first of the server's list
  bool offscreen = false;
  int width = 1280, height = 720;
  std::optional<double> time_s;           // absent: the experiment's start
  std::optional<std::string> out;         // PNG path of an offscreen frame
  std::optional<glm::vec3> camera;        // eye, m
  std::optional<glm::vec3> look_at;       // target, m
  bool help = false;
};

// `args` without the program name. kInvalidArgument, naming the flag, for an unknown flag, a
// missing or malformed value, or a missing --server (unless --help).
Result<ViewerOptions> ParseViewerOptions(std::span<const std::string_view> args);

std::string ViewerUsage();

}  // namespace ts::viewer
