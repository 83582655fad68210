// Small measurements of rendered images for the render tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>

#include <glm/glm.hpp>

#include "ts/render/renderer.h"

namespace ts::render::testing {

// Mean RGB (0..255) over the pixels in [x0, x1) x [y0, y1), given as fractions of the image.
inline glm::dvec3 MeanColour(const Image& image, double x0 = 0, double y0 = 0, double x1 = 1, double y1 = 1) {
  glm::dvec3 sum(0.0);
  std::size_t n = 0;
  const int px0 = static_cast<int>(x0 * image.width), px1 = static_cast<int>(x1 * image.width);
  const int py0 = static_cast<int>(y0 * image.height), py1 = static_cast<int>(y1 * image.height);
  for (int y = py0; y < py1; ++y) {
    for (int x = px0; x < px1; ++x) {
      const std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
      sum += glm::dvec3(p[0], p[1], p[2]);
      ++n;
    }
  }
  return n == 0 ? sum : sum / static_cast<double>(n);
}

// Mean absolute difference per channel (0..255) between two images of the same size.
inline double MeanDifference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    sum += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
  }
  return a.rgba.empty() ? 0 : sum / (0.75 * static_cast<double>(a.rgba.size()));
}

inline std::size_t DistinctColours(const Image& image) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    colours.insert(static_cast<std::uint32_t>(image.rgba[i]) << 16 | static_cast<std::uint32_t>(image.rgba[i + 1]) << 8 |
                   image.rgba[i + 2]);
  }
  return colours.size();
}

}  // namespace ts::render::testing
