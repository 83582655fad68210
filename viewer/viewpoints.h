// Saved viewpoints: nine slots (Ctrl+1..9 save, 1..9 recall in the window), each a camera
// position, the point it looks at and the experiment time, kept in a small JSON file
//   {"experiment": "NAME", "viewpoints": [{"slot": 1, "position": [x, y, z], "look_at": [x, y, z], "t_s": 600}, ...]}
// (var/viewpoints-<experiment>.json unless --viewpoints names one). Plain values; the file is
// replaced whole on every save. Not thread-safe: the render thread owns them.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "ts/status.h"

namespace ts::viewer {

inline constexpr int kViewpointSlots = 9;

struct Viewpoint {
  glm::vec3 position{0.0f}, look_at{1.0f, 0.0f, 0.0f};
  double t_s = 0;
  friend bool operator==(const Viewpoint&, const Viewpoint&) = default;
};

struct Viewpoints {
  std::string experiment;
  std::array<std::optional<Viewpoint>, kViewpointSlots> slots;  // slot 1 at index 0
};

// The default file for `experiment`: var/viewpoints-<experiment>.json.
std::filesystem::path DefaultViewpointsFile(const std::string& experiment);

std::string ViewpointsJson(const Viewpoints& viewpoints);
// kInvalidArgument "NAME: viewpoints[1].slot: ..." naming the field (or, for text that is not
// JSON, "NAME: not a JSON object: LINE:COLUMN: ...").
Result<Viewpoints> ParseViewpoints(std::string_view text, const std::string& name);
// A missing file is no viewpoints (for `experiment`); an unreadable or bad one is an error.
Result<Viewpoints> ReadViewpoints(const std::filesystem::path& path, const std::string& experiment);
Status WriteViewpoints(const Viewpoints& viewpoints, const std::filesystem::path& path);

}  // namespace ts::viewer
