// The viewer tests' PNG reader: a rendered picture read back as RGB (stb), with the small
// measurements the tests make of it. Header-only test helper.
#pragma once

#include <stb/stb_image.h>

#include <cstddef>
#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

#include "ts/status.h"

namespace ts::viewer::testing {

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  // Mean RGB over the middle fifth of the picture in each direction.
  glm::dvec3 CentreMean() const {
    glm::dvec3 sum(0);
    int n = 0;
    for (int y = height * 2 / 5; y < height * 3 / 5; ++y) {
      for (int x = width * 2 / 5; x < width * 3 / 5; ++x) {
        const unsigned char* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
        sum += glm::dvec3(p[0], p[1], p[2]);
        ++n;
      }
    }
    return sum / static_cast<double>(n);
  }
  std::size_t DistinctColours() const {
    std::vector<bool> seen(1u << 24);
    std::size_t n = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
      const std::size_t c = std::size_t{rgb[i]} << 16 | std::size_t{rgb[i + 1]} << 8 | rgb[i + 2];
      if (!seen[c]) seen[c] = true, ++n;
    }
    return n;
  }
};

inline Result<Png> ReadPng(const std::filesystem::path& path) {
  Png png;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &png.width, &png.height, &channels, 3);
  if (data == nullptr) return Status::IoError(path.string() + ": " + stbi_failure_reason());
  png.rgb.assign(data, data + static_cast<std::size_t>(png.width) * png.height * 3);
  stbi_image_free(data);
  return png;
}

}  // namespace ts::viewer::testing
