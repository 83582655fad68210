// Writes rendered images as PNG files. Thread-safe (no state).
#pragma once

#include <filesystem>

#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::viewer {

// Writes `image` to `path`, creating missing parent folders. kIoError naming the path on failure.
Status WritePng(const render::Image& image, const std::filesystem::path& path);

}  // namespace ts::viewer
